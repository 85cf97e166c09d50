//! `integer-division-before-cast`: an integer quotient of a pixel index by
//! its extent (or of two extents) converted to float after the division.

use std::collections::HashSet;

use super::{operand_text, Finding, FixPlan, Q};
use crate::analysis::{strip_use, ModuleFacts};
use crate::api::Effect;
use crate::facts::{Evidence, Fact, Key};
use crate::ir::*;
use crate::names;

/// `integer-division-before-cast`: `(x / w) as f32` is 0 for every pixel;
/// `(width / height) as f32` is an aspect ratio truncated to an integer.
pub fn integer_division_before_cast(m: &Module, facts: &ModuleFacts) -> Vec<Finding> {
    let mut out = Vec::new();
    for (f, ff) in m.functions.iter().zip(&facts.functions) {
        let q = Q { f, facts: ff };
        let mut remainders: Option<HashSet<(Key, Key)>> = None;
        for block in &f.blocks {
            for &v in &block.values {
                let Some((div, num, den)) = q.converted_quotient(v) else {
                    continue;
                };
                // `n / w` beside `n % w` splits a linear index into a row
                // and a column: that integer division is the point.
                let split = remainders
                    .get_or_insert_with(|| q.remainders())
                    .contains(&(ff.keys[num], ff.keys[den]));
                if split {
                    continue;
                }
                if let Some(finding) = q
                    .index_quotient(v, div, num, den)
                    .or_else(|| q.extent_ratio(v, div, num, den))
                {
                    out.push(finding);
                }
            }
        }
    }
    out
}

impl Q<'_> {
    /// `v` converts an integer quotient `num / den` to float: `(x / w) as
    /// f32`, `f32::from(x / w)`, `(p / s).as_vec2()`, `f32(x / w)`.
    fn converted_quotient(&self, v: ValueId) -> Option<(ValueId, ValueId, ValueId)> {
        if !self.f.values[v].ty.is_float() {
            return None;
        }
        let inner = match self.op(v) {
            Op::Cast(x) => *x,
            Op::Call(_, args) if self.effect(v) == Some(Effect::Convert) && args.len() == 1 => {
                args[0]
            }
            _ => return None,
        };
        let Op::Binary(BinOp::Div, num, den) = self.op(inner) else {
            return None;
        };
        let ty = |x: ValueId| self.f.values[x].ty;
        // Rust and WGSL have no mixed arithmetic: an integer operand (or
        // quotient) means an integer division.
        // An integer index, or an image's dimension (`(w, h) =
        // img.dimensions()`), whatever the front end could type.
        let integer = matches!(&self.facts.facts[*num], Fact::Index(i) if !i.float)
            || self.facts.api_extents.contains(&self.facts.keys[*num]);
        if !(ty(*num).is_int() || ty(inner).is_int() || integer)
            || ty(*num).is_float()
            || ty(*den).is_float()
        {
            return None;
        }
        Some((inner, *num, *den))
    }

    fn remainders(&self) -> HashSet<(Key, Key)> {
        self.f
            .values
            .iter()
            .filter_map(|val| match val.op {
                Op::Binary(BinOp::Rem, n, w) => Some((self.facts.keys[n], self.facts.keys[w])),
                _ => None,
            })
            .collect()
    }

    /// `(x / w) as f32` with `x` an index over `w` (or `w - 1`).
    fn index_quotient(
        &self,
        conversion: ValueId,
        div: ValueId,
        num: ValueId,
        den: ValueId,
    ) -> Option<Finding> {
        let block = self.f.values[div].block;
        let (index, parameter) = match self.facts.fact_at(self.f, num, block) {
            Fact::Index(i) if !i.float => (i, false),
            Fact::Unknown => (self.named_parameter_index(num)?, true),
            _ => return None,
        };
        let minus_one = self.minus_one(den);
        let extent = minus_one.as_ref().map_or(den, |m| m.extent);
        let key = self.facts.keys[extent];
        let image_named = self
            .extent_names(extent)
            .iter()
            .any(|n| names::is_image_extent_name(n));
        let index_name = self.name(&index);
        // A linear index (`i` over a flat buffer) divided by the width is
        // its row: only an index along one axis counts.
        let along_an_axis = !names::is_counter_name(&index_name);
        let proven = match index.extent {
            // An index is less than its own extent: the quotient is 0.
            Some(k) if k == key => !parameter,
            Some(_) => return None,
            None if self.facts.api_extents.contains(&key) => {
                if !(along_an_axis && (self.is_pixel(&index) || parameter)) {
                    return None;
                }
                !parameter
            }
            // Only the divisor's name says it is the extent: no safe fix.
            None => {
                if !(image_named && along_an_axis && (parameter || self.is_pixel(&index))) {
                    return None;
                }
                false
            }
        };
        let (n, d) = (self.operand(num, div), self.operand(den, div));
        let note = if minus_one.is_some() {
            format!(
                "for every pixel but the last, `{n} / {d}` is 0; the mapping collapses to a single value"
            )
        } else if parameter {
            format!(
                "if `{n}` is a pixel of an image `{d}` wide, it is less than `{d}`, so `{n} / {d}` is 0"
            )
        } else {
            format!("for every pixel `{n}` is less than `{d}`, so `{n} / {d}` is 0")
        };
        let mut labels = self.labels(&index);
        labels.push(Evidence {
            span: self.f.values[den].span,
            message: "`{text}` is an integer extent".to_string(),
        });
        Some(self.quotient_finding(
            conversion,
            div,
            format!("`{n} / {d}` is an integer division, truncated before the conversion to float"),
            labels,
            note,
            proven,
        ))
    }

    /// `(width / height) as f32`: an aspect ratio of one image's two
    /// extents, truncated to an integer (1 for 1920 × 1080).
    fn extent_ratio(
        &self,
        conversion: ValueId,
        div: ValueId,
        num: ValueId,
        den: ValueId,
    ) -> Option<Finding> {
        let (a, b) = (self.axis_of(num)?, self.axis_of(den)?);
        if a.axis == b.axis || !matches!(self.facts.facts[num], Fact::Unknown) {
            return None;
        }
        // `let w = 2 * h; (w / h) as f32` is exact by construction.
        if let Op::Binary(BinOp::Mul, x, y) = self.op(strip_use(self.f, num)) {
            let dk = self.facts.keys[den];
            if self.facts.keys[*x] == dk || self.facts.keys[*y] == dk {
                return None;
            }
        }
        // The same image's two extents, or two extents named for the axes:
        // only then an aspect ratio, and only the code makes the fix safe.
        let safe = match (a.image, b.image) {
            (Some(i), Some(j)) if i == j => a.proven && b.proven,
            (None, None) => false,
            _ => return None,
        };
        let (n, d) = (self.operand(num, div), self.operand(den, div));
        let labels = vec![
            Evidence {
                span: self.f.values[num].span,
                message: format!("`{{text}}` is an extent along {}", a.axis),
            },
            Evidence {
                span: self.f.values[den].span,
                message: format!("`{{text}}` is an extent along {}", b.axis),
            },
        ];
        Some(self.quotient_finding(
            conversion,
            div,
            format!(
                "`{n} / {d}` divides two extents in integer arithmetic before the conversion to float"
            ),
            labels,
            "the aspect ratio of a 1920 × 1080 image comes out as 1, not 1.778".to_string(),
            safe,
        ))
    }

    /// An operand of the quotient as written, or (a WGSL `let`, whose value
    /// carries its initializer's span) as named.
    fn operand(&self, v: ValueId, div: ValueId) -> String {
        let s = self.f.values[v].span;
        if self.f.values[div].span.contains(s) && s.start < s.end {
            operand_text(s)
        } else {
            self.name_of(v, 0)
                .unwrap_or_else(|| "the operand".to_string())
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn quotient_finding(
        &self,
        conversion: ValueId,
        div: ValueId,
        message: String,
        labels: Vec<Evidence>,
        note: String,
        safe: bool,
    ) -> Finding {
        Finding {
            rule: "integer-division-before-cast",
            message,
            primary: self.f.values[conversion].span,
            primary_label: "the quotient is truncated to an integer first".to_string(),
            labels,
            notes: vec![note],
            fix: Some(FixPlan::DivideInFloat {
                conversion: self.f.values[conversion].span,
                quotient: self.f.values[div].span,
            }),
            fix_is_safe: safe,
        }
    }

    /// Which axis of an image the extent `v` measures, and of which image
    /// when the code says (`img.width()`, `dims.y`, `(w, h) =
    /// img.dimensions()`); otherwise by its name (`width`, `rows`).
    fn axis_of(&self, v: ValueId) -> Option<AxisExtent> {
        let mut v = v;
        for _ in 0..4 {
            match self.op(v) {
                Op::Use(x) | Op::Cast(x) | Op::Unary(UnOp::Deref, x) => v = *x,
                _ => break,
            }
        }
        let key = self.facts.keys[v];
        let api = self.facts.api_extents.contains(&key);
        let by_code = match self.op(v) {
            Op::Call(Callee::Method(m), args) if api && args.len() == 1 => match m.as_str() {
                "width" => Some(("x", self.facts.keys[args[0]])),
                "height" => Some(("y", self.facts.keys[args[0]])),
                _ => None,
            },
            Op::Field(b, f) if api => match f.as_str() {
                "x" | "0" => Some(("x", self.facts.keys[*b])),
                "y" | "1" => Some(("y", self.facts.keys[*b])),
                _ => None,
            },
            _ => None,
        };
        if let Some((axis, image)) = by_code {
            return Some(AxisExtent {
                axis,
                image: Some(image),
                proven: true,
            });
        }
        let names = self.extent_names(v);
        if let Some(axis) = names.iter().find_map(|n| names::axis_of_extent_name(n)) {
            return Some(AxisExtent {
                axis,
                image: None,
                proven: false,
            });
        }
        // `params.resolution.x`: a component of a vector named as an extent.
        let Op::Field(b, f) = self.op(v) else {
            return None;
        };
        let axis = match f.as_str() {
            "x" | "0" => "x",
            "y" | "1" => "y",
            _ => return None,
        };
        self.extent_names(*b)
            .iter()
            .any(|n| names::is_image_extent_name(n))
            .then_some(AxisExtent {
                axis,
                image: Some(self.facts.keys[*b]),
                proven: false,
            })
    }
}

struct AxisExtent {
    axis: &'static str,
    /// The image, texture or size vector it belongs to.
    image: Option<Key>,
    /// An image or texture API says it is an extent (not a name).
    proven: bool,
}
