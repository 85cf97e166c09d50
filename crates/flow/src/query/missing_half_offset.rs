//! `missing-half-offset`: an integer pixel index normalized by its extent
//! (or scaled to another grid's pixel) without the half.

use super::{Finding, FixPlan, Q};
use crate::analysis::ModuleFacts;
use crate::facts::{Evidence, Fact, Offset};
use crate::ir::*;

const NOTE_SCALE: &str = "for an extent of 1000: pixel 0 maps to 0.000 and pixel 999 to 0.999; pixel centers should map to 0.0005..0.9995";

/// `missing-half-offset`: an integer pixel index normalized by its extent
/// (or scaled to another grid's pixel) without the half.
pub fn missing_half_offset(m: &Module, facts: &ModuleFacts) -> Vec<Finding> {
    let mut out = Vec::new();
    for (f, ff) in m.functions.iter().zip(&facts.functions) {
        let q = Q { f, facts: ff };
        let far_edges = q.far_edges();
        for block in &f.blocks {
            for &v in &block.values {
                // The mapping itself, not the reads of the local holding it.
                let (
                    Op::Binary(..),
                    Fact::Normalized {
                        index,
                        numerator,
                        divisor,
                        scaled,
                    },
                ) = (&f.values[v].op, &ff.facts[v])
                else {
                    continue;
                };
                let proven = q.is_pixel(index);
                if index.offset != Offset::Exact(0.0)
                    || !(proven || q.named_pixel(index, q.divisor_value(v)))
                {
                    continue;
                }
                if q.periodic(v, 0)
                    || far_edges.contains(&index.root)
                    || q.compensated(v, v, 0)
                    || q.strides_past_extent(q.divisor_value(v))
                {
                    continue;
                }
                if *scaled && !q.picks_a_pixel(v, 0) {
                    continue;
                }
                let name = q.name(index);
                let mut labels = q.labels(index);
                labels.push(Evidence {
                    span: *divisor,
                    message: if *scaled {
                        "scaled by a factor over its extent here".to_string()
                    } else {
                        "divided by its extent here".to_string()
                    },
                });
                let root_is_int =
                    f.values[index.root].ty.is_int() || !f.values[index.root].ty.is_float();
                out.push(Finding {
                    rule: "missing-half-offset",
                    message: if *scaled {
                        format!("pixel index `{name}` is mapped to another grid without the half-pixel offset")
                    } else {
                        format!("pixel index `{name}` is normalized without the half-pixel offset")
                    },
                    primary: f.values[*numerator].span,
                    primary_label: "this index is a pixel's left edge, not its center".to_string(),
                    labels,
                    notes: vec![NOTE_SCALE.to_string()],
                    fix: index.float.then_some(FixPlan::AddHalf {
                        target: f.values[*numerator].span,
                    }),
                    fix_is_safe: !*scaled && root_is_int && proven,
                });
            }
        }
    }
    out
}

/// The indices normalized into a periodic quantity (a hue, an angle):
/// there half a pixel changes nothing a user can see.
pub fn periodic_normalizations(m: &Module, facts: &ModuleFacts) -> Vec<Span> {
    let mut out = Vec::new();
    for (f, ff) in m.functions.iter().zip(&facts.functions) {
        let q = Q { f, facts: ff };
        for block in &f.blocks {
            for &v in &block.values {
                if !matches!(f.values[v].op, Op::Binary(..)) {
                    continue;
                }
                if let Fact::Normalized { numerator, .. } = &ff.facts[v] {
                    if q.periodic(v, 0) {
                        out.push(f.values[*numerator].span);
                    }
                }
            }
        }
    }
    out
}
