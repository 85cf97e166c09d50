//! `corner-centered-jitter`: a pixel index plus a random offset of mean 0
//! (`rand() - 0.5`, `gen_range(-0.5..0.5)`, a helper's `[-0.5, 0.5)`
//! sample) normalized by its extent: the samples straddle the pixel's
//! corner.

use super::{Finding, FixPlan, Q};
use crate::analysis::{strip_use, ModuleFacts};
use crate::facts::{Evidence, Fact, Index, Offset};
use crate::ir::*;

/// `corner-centered-jitter`: an index whose random offset has mean 0,
/// divided by the index's extent.
pub fn corner_centered_jitter(m: &Module, facts: &ModuleFacts) -> Vec<Finding> {
    let mut out = Vec::new();
    for (f, ff) in m.functions.iter().zip(&facts.functions) {
        let q = Q { f, facts: ff };
        for block in &f.blocks {
            for &v in &block.values {
                let Some(c) = q.jittered_sample(v) else {
                    continue;
                };
                let Offset::Random { lo, hi } = c.index.offset else {
                    continue;
                };
                if hi <= lo || (lo + hi).abs() > MEAN_TOLERANCE {
                    continue;
                }
                if q.compensated(v, v, 0) || q.periodic(v, 0) {
                    continue;
                }
                if let Some(finding) = q.jitter_finding(v, &c, lo, hi) {
                    out.push(finding);
                }
            }
        }
    }
    out
}

/// How far from 0 a mean may be and still be 0: a sample of 32 bits
/// reaches `1.0` in `f32`.
const MEAN_TOLERANCE: f64 = 1e-9;

/// A jittered index divided by its extent.
struct Jittered {
    index: Index,
    numerator: ValueId,
    divisor: Span,
    /// The code ties the divisor to the index (not only its name).
    by_value: bool,
}

impl Q<'_> {
    /// `v` divides a jittered pixel index by its extent: one the index runs
    /// over (an image dimension, or a loop bound where the index and the
    /// extent are named like a pixel coordinate and its extent), or, for an
    /// index the code proves addresses pixels (an invocation id), a
    /// divisor named like an extent (`camera.resolution`).
    fn jittered_sample(&self, v: ValueId) -> Option<Jittered> {
        let Op::Binary(op, n, d) = *self.op(v) else {
            return None;
        };
        let divisor = (op == BinOp::Div).then(|| self.jitter_through_conversions(d));
        if let Fact::Normalized {
            index,
            numerator,
            divisor: span,
            scaled: false,
        } = &self.facts.facts[v]
        {
            let pixel = self.is_pixel(index) || self.named_pixel(index, divisor);
            return pixel.then(|| Jittered {
                index: index.clone(),
                numerator: *numerator,
                divisor: *span,
                by_value: true,
            });
        }
        // `2.0 * (p + j) / res`: a constant factor is no other grid.
        let n = match *self.op(strip_use(self.f, n)) {
            Op::Binary(BinOp::Mul, a, b) if self.constant(a).is_some() => b,
            Op::Binary(BinOp::Mul, a, b) if self.constant(b).is_some() => a,
            _ => n,
        };
        let Fact::Index(index) = &self.facts.facts[n] else {
            return None;
        };
        let named_extent = divisor.is_some_and(|d| {
            self.extent_names(d)
                .iter()
                .any(|n| crate::names::is_extent_name(n))
        });
        (op == BinOp::Div
            && self.f.values[v].ty.is_float()
            && index.float
            && index.extent.is_none()
            && self.is_pixel(index)
            && named_extent
            && !self.const_of(d))
        .then(|| Jittered {
            index: index.clone(),
            numerator: n,
            divisor: self.f.values[d].span,
            by_value: false,
        })
    }

    fn jitter_through_conversions(&self, mut v: ValueId) -> ValueId {
        for _ in 0..6 {
            match self.op(v) {
                Op::Cast(x) | Op::Use(x) | Op::Unary(UnOp::Deref, x) => v = *x,
                Op::Call(_, args)
                    if !args.is_empty()
                        && matches!(
                            self.effect(v),
                            Some(crate::api::Effect::Convert | crate::api::Effect::Unwrap)
                        ) =>
                {
                    v = args[0]
                }
                _ => break,
            }
        }
        v
    }

    fn jitter_finding(&self, v: ValueId, c: &Jittered, lo: f64, hi: f64) -> Option<Finding> {
        let (index, numerator, divisor) = (&c.index, c.numerator, c.divisor);
        let f = self.f;
        let sample = self.random_term(numerator, 0)?;
        let name = self.name(index);
        let at = f.values[numerator].span;
        let mapped = if f.values[v].span.contains(at) {
            at
        } else {
            f.values[v].span
        };
        let root_is_int = f.values[index.root].ty.is_int() || !f.values[index.root].ty.is_float();
        let mut safe = root_is_int && c.by_value;
        // The offset alone has mean 0 (`rand() - 0.5`, a `let` or a helper
        // holding it): the finding and the fix go on it.
        let offset = strip_use(f, sample);
        let zero_mean = matches!(self.facts.facts[offset], Fact::Random { lo, hi } if (lo + hi).abs() < MEAN_TOLERANCE);
        let (primary, fix) = if zero_mean {
            let span = f.values[offset].span;
            // A `let` read elsewhere too would change there as well.
            let reads = self.facts.users[offset]
                .iter()
                .filter(|u| !matches!(self.op(**u), Op::Opaque(_)))
                .count();
            safe &= reads <= 1;
            let plan = match self.minus_half(offset) {
                Some((sum, keep)) => FixPlan::DropOffset {
                    sum: f.values[sum].span,
                    keep: f.values[keep].span,
                },
                None => FixPlan::AddHalf { target: span },
            };
            (span, Some(plan))
        } else {
            let plan = match self.minus_half_in_sum(numerator, 0) {
                Some((sum, keep)) => Some(FixPlan::DropOffset {
                    sum: f.values[sum].span,
                    keep: f.values[keep].span,
                }),
                None => self
                    .centerless_index(numerator, 0)
                    .map(|t| FixPlan::AddHalf {
                        target: f.values[t].span,
                    }),
            };
            let inside = |s: Span| mapped.contains(s);
            let plan = plan.filter(|p| match p {
                FixPlan::DropOffset { sum, .. } => inside(*sum),
                FixPlan::AddHalf { target } => inside(*target),
                _ => false,
            });
            (mapped, plan)
        };
        let mut labels = self.labels(index);
        if !zero_mean {
            labels.push(Evidence {
                span: f.values[sample].span,
                message: "a random sample here".to_string(),
            });
        }
        let operand = self
            .centerless_index(numerator, 0)
            .map_or(at, |i| f.values[i].span);
        labels.push(Evidence {
            span: operand,
            message: "added to the pixel index here, which has no center offset".to_string(),
        });
        labels.push(Evidence {
            span: divisor,
            message: "then divided by the extent `{text}` here".to_string(),
        });
        let range = format!("[{}, {})", signed(&name, lo), signed(&name, hi));
        Some(Finding {
            rule: "corner-centered-jitter",
            message: format!(
                "random offset in `[{lo}, {hi})` centers the samples of pixel `{name}` on its corner"
            ),
            primary,
            primary_label: if zero_mean {
                "this offset has mean 0, not 0.5"
            } else {
                "the offsets added to this index have mean 0, not 0.5"
            }
            .to_string(),
            labels,
            notes: vec![format!(
                "samples of pixel `{name}` cover `{range}` instead of `[{name}, {name} + 1)`: the image is shifted by half a pixel; `{name} + rand()` with `rand()` in `[0, 1)` is already centered"
            )],
            fix,
            fix_is_safe: safe,
        })
    }

    /// `s - 0.5`, `-0.5 + s` or `0.5 - s` with `s` a sample in `[0, 1)`:
    /// the sum and `s`.
    fn minus_half(&self, v: ValueId) -> Option<(ValueId, ValueId)> {
        let unit = |x: ValueId| matches!(self.facts.facts[x], Fact::Random { lo, hi } if lo == 0.0 && (hi - 1.0).abs() < MEAN_TOLERANCE);
        match *self.op(v) {
            Op::Binary(BinOp::Sub, s, h) if self.constant(h) == Some(0.5) && unit(s) => {
                Some((v, s))
            }
            Op::Binary(BinOp::Add, h, s) if self.constant(h) == Some(-0.5) && unit(s) => {
                Some((v, s))
            }
            // `0.5 - s` has the distribution of `s - 0.5`; `s` that of `1 - s`.
            Op::Binary(BinOp::Sub, h, s) if self.constant(h) == Some(0.5) && unit(s) => {
                Some((v, s))
            }
            _ => None,
        }
    }

    /// The `- 0.5` in the sum of an index and a sample in `[0, 1)`
    /// (`x + rand() - 0.5`, `x - 0.5 + rand()`): the sum it is subtracted
    /// in and the operand that stays.
    fn minus_half_in_sum(&self, v: ValueId, depth: usize) -> Option<(ValueId, ValueId)> {
        if depth > 8 {
            return None;
        }
        match *self.op(v) {
            Op::Use(x) | Op::Cast(x) => self.minus_half_in_sum(x, depth + 1),
            Op::Binary(BinOp::Sub, a, h)
                if self.constant(h) == Some(0.5)
                    && matches!(self.facts.facts[a], Fact::Index(_)) =>
            {
                Some((v, a))
            }
            Op::Binary(BinOp::Add | BinOp::Sub, a, b) => [a, b]
                .into_iter()
                .filter(|x| matches!(self.facts.facts[*x], Fact::Index(_)))
                .find_map(|x| self.minus_half_in_sum(x, depth + 1)),
            _ => None,
        }
    }

    /// The random sample added to the index `v` (through conversions and
    /// the constants added to it).
    fn random_term(&self, v: ValueId, depth: usize) -> Option<ValueId> {
        if depth > 8 {
            return None;
        }
        match self.op(v) {
            Op::Use(x) | Op::Cast(x) => self.random_term(*x, depth + 1),
            Op::Binary(BinOp::Add | BinOp::Sub, a, b) => {
                [*a, *b]
                    .into_iter()
                    .find_map(|x| match &self.facts.facts[x] {
                        Fact::Random { .. } => Some(x),
                        Fact::Index(i) if matches!(i.offset, Offset::Random { .. }) => {
                            self.random_term(x, depth + 1)
                        }
                        _ => None,
                    })
            }
            _ => None,
        }
    }

    /// The index operand of the jittered sum `v` before any offset: where
    /// the half belongs.
    fn centerless_index(&self, v: ValueId, depth: usize) -> Option<ValueId> {
        if depth > 8 {
            return None;
        }
        let Fact::Index(i) = &self.facts.facts[v] else {
            return None;
        };
        if i.offset == Offset::Exact(0.0) {
            return i.float.then_some(v);
        }
        match self.op(v) {
            Op::Use(x) | Op::Cast(x) => self.centerless_index(*x, depth + 1),
            Op::Binary(BinOp::Add | BinOp::Sub, a, b) => [*a, *b]
                .into_iter()
                .find(|x| matches!(self.facts.facts[*x], Fact::Index(_)))
                .and_then(|x| self.centerless_index(x, depth + 1)),
            _ => None,
        }
    }
}

/// `x - 0.5`, `x + 0.5`, `x`: the name plus a constant, as a note reads it.
fn signed(name: &str, c: f64) -> String {
    if c < 0.0 {
        format!("{name} - {}", -c)
    } else if c > 0.0 {
        format!("{name} + {c}")
    } else {
        name.to_string()
    }
}
