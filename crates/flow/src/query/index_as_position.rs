//! `index-as-position`: a pixel index used as a point in continuous space.

use super::{Finding, FixPlan, Q};
use crate::analysis::ModuleFacts;
use crate::api::Effect;
use crate::facts::{Evidence, Fact, Index, Offset};
use crate::ir::*;
use crate::names;

/// `index-as-position`: a pixel index used as a point in continuous space,
/// measured against an extent's center `E / 2`, with no division by E.
pub fn index_as_position(m: &Module, facts: &ModuleFacts) -> Vec<Finding> {
    let mut out = Vec::new();
    for (f, ff) in m.functions.iter().zip(&facts.functions) {
        let q = Q { f, facts: ff };
        for block in &f.blocks {
            for &v in &block.values {
                let pairs: Vec<(ValueId, ValueId)> = match &f.values[v].op {
                    Op::Binary(BinOp::Sub, a, b) => vec![(*a, *b)],
                    Op::Call(..) if q.effect(v) == Some(Effect::Distance) => match q.op(v) {
                        Op::Call(_, args) if args.len() == 2 => {
                            vec![(args[0], args[1]), (args[1], args[0])]
                        }
                        _ => vec![],
                    },
                    _ => vec![],
                };
                for (a, b) in pairs {
                    if let Some(finding) = q.index_against_center(a, b, v) {
                        out.push(finding);
                        break;
                    }
                }
            }
        }
    }
    out
}

impl Q<'_> {
    fn index_against_center(&self, a: ValueId, b: ValueId, at: ValueId) -> Option<Finding> {
        let fa = &self.facts.facts[a];
        let fb = &self.facts.facts[b];
        let pairs: Vec<(&Fact, &Fact)> = match (fa, fb) {
            (Fact::Tuple(xs), Fact::Tuple(cs)) if xs.len() == cs.len() => {
                xs.iter().zip(cs).collect()
            }
            (Fact::Index(_), Fact::Center { .. }) => vec![(fa, fb)],
            _ => return None,
        };
        let mut first: Option<(&Index, Span)> = None;
        for (x, c) in pairs {
            let (Fact::Index(i), Fact::Center { extent, span }) = (x, c) else {
                return None;
            };
            let same = i.extent == Some(*extent)
                || (i.extent.is_none() && self.facts.api_extents.contains(extent));
            let pixel = self.is_pixel(i) || names::is_pixel_index_name(&self.name(i));
            if !i.float || i.offset != Offset::Exact(0.0) || !same || !pixel {
                return None;
            }
            first.get_or_insert((i, *span));
        }
        let (index, center) = first?;
        // Divided by an extent somewhere after: a normalized mapping, the
        // other rule's business.
        if self.reaches_division(at, 0) {
            return None;
        }
        let name = self.name(index);
        let mut labels = self.labels(index);
        labels.push(Evidence {
            span: center,
            message: "an extent's center, in the edge convention (pixel centers are at i + 0.5)"
                .to_string(),
        });
        Some(Finding {
            rule: "index-as-position",
            message: format!("pixel index `{name}` is used as a position without the half-pixel offset"),
            primary: self.f.values[a].span,
            primary_label: "this is the pixel's corner, not its center".to_string(),
            labels,
            notes: vec![
                "measured from the center at extent / 2, pixel 0 and pixel extent - 1 are not symmetric: the result is off by half a pixel".to_string(),
            ],
            fix: Some(FixPlan::AddHalf {
                target: self.f.values[a].span,
            }),
            fix_is_safe: self.is_pixel(index),
        })
    }

    fn reaches_division(&self, v: ValueId, depth: usize) -> bool {
        if depth > 4 {
            return false;
        }
        self.facts.users[v].iter().any(|&u| match self.op(u) {
            Op::Binary(BinOp::Div, a, _) if *a == v => true,
            Op::Binary(BinOp::Mul | BinOp::Add | BinOp::Sub, ..) | Op::Cast(_) | Op::Use(_) => {
                self.reaches_division(u, depth + 1)
            }
            _ => false,
        })
    }
}
