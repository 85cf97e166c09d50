//! `unclamped-texel-index`: a coordinate in [0, 1] times an extent,
//! converted to an integer and used as a pixel index with nothing that
//! keeps it at or below `extent - 1`.

use super::texels::Coordinate;
use super::{Finding, FixPlan, Q};
use crate::analysis::{strip_use, ModuleFacts};
use crate::api::Effect;
use crate::facts::Evidence;
use crate::ir::*;

pub fn unclamped_texel_index(m: &Module, facts: &ModuleFacts) -> Vec<Finding> {
    let mut out = Vec::new();
    for (f, ff) in m.functions.iter().zip(&facts.functions) {
        let q = Q { f, facts: ff };
        for block in &f.blocks {
            for &v in &block.values {
                if let Some(finding) = q.unclamped_texel(v) {
                    out.push(finding);
                }
            }
        }
    }
    out
}

impl Q<'_> {
    fn unclamped_texel(&self, c: ValueId) -> Option<Finding> {
        let (scaled, method) = self.float_to_int(c)?;
        let mut product = strip_use(self.f, scaled);
        if self.effect(product) == Some(Effect::Floor) {
            let Op::Call(_, args) = self.op(product) else {
                return None;
            };
            product = strip_use(self.f, *args.first()?);
        }
        let Op::Binary(BinOp::Mul, a, b) = *self.op(product) else {
            return None;
        };
        if !self.f.values[product].ty.is_float() {
            return None;
        }
        let (extent_factor, extent, coord) = [(a, b), (b, a)]
            .into_iter()
            .find_map(|(e, u)| Some((e, self.scaled_extent(e)?, u)))?;
        if self.scaled_extent(coord).is_some() || self.strides_past_extent(Some(extent)) {
            return None;
        }
        let Coordinate::ReachesOne(coord_evidence) = self.unit_coordinate(coord, 0)? else {
            return None;
        };
        if self.tested_below_one(coord, self.f.values[product].block) {
            return None;
        }
        let site = self.index_sites(c).into_iter().find(|s| !s.bounded)?.at;
        let coord_evidence = self.read_at(coord_evidence, coord);
        let extent_at = self.extent_span(extent, extent_factor);
        let extent_text = if extent_at == self.f.values[extent].span {
            format!("{{text:{}:{}}}", extent_at.start, extent_at.end)
        } else {
            format!("{{inner:{}:{}}}", extent_at.start, extent_at.end)
        };
        let extent_int = !self.f.values[extent].ty.is_float();
        let declared = match self.op(self.origin(extent)) {
            Op::Param(n) if self.f.params[*n].annotated && extent_int => {
                Some(self.f.params[*n].span)
            }
            _ => None,
        };
        Some(Finding {
            rule: "unclamped-texel-index",
            message: format!("texel index `{{primary}}` is not clamped to `{extent_text} - 1`"),
            primary: self.f.values[c].span,
            primary_label: format!("equals `{extent_text}` when the coordinate is 1.0"),
            labels: vec![
                coord_evidence,
                Evidence {
                    span: extent_at,
                    message: "scaled by the extent `{text}` here".to_string(),
                },
                self.site_label(site),
            ],
            notes: vec![format!(
                "for `{extent_text} = 1000`: a coordinate of 1.0 gives index 1000, one past the last pixel 999; clamp it to `{extent_text} - 1` (point sampling is `floor(u * w)` clamped to `w - 1`)"
            )],
            fix: (!method || extent_int).then_some(FixPlan::ClampToLast {
                target: self.f.values[c].span,
                extent: self.f.values[extent].span,
                scaled_extent: self.f.values[extent_factor].span,
                declared,
                method,
            }),
            fix_is_safe: false,
        })
    }

    /// `x as usize`, `u32(x)`, `v.as_uvec2()` of a float `x`: the float
    /// and whether the conversion is a method.
    fn float_to_int(&self, c: ValueId) -> Option<(ValueId, bool)> {
        if !self.f.values[c].ty.is_int() {
            return None;
        }
        let (x, method) = match self.op(c) {
            Op::Cast(x) => (*x, false),
            Op::Call(Callee::Method(_), args) if self.effect(c) == Some(Effect::Convert) => {
                (*args.first()?, true)
            }
            _ => return None,
        };
        self.f.values[x].ty.is_float().then_some((x, method))
    }
}
