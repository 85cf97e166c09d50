//! `signed-remainder-wrap`: a coordinate that can be negative wrapped with
//! `%`, or with Rust's `fract`, both of which keep the dividend's sign.

use std::collections::HashSet;

use super::{Finding, FixPlan, Q};
use crate::analysis::{strip_use, ModuleFacts};
use crate::api::Effect;
use crate::facts::{Evidence, Fact, Key};
use crate::ir::*;
use crate::names;

/// `signed-remainder-wrap`: `a % m` where the interval of `a` says it can
/// be negative and the code says it wraps a coordinate (`m` is an image or
/// loop extent, or the remainder picks a pixel); `x.fract()` of such a
/// value used as a coordinate.
pub fn signed_remainder_wrap(m: &Module, facts: &ModuleFacts) -> Vec<Finding> {
    let mut out = Vec::new();
    for (f, ff) in m.functions.iter().zip(&facts.functions) {
        let q = Q { f, facts: ff };
        let mut zero_tested = None;
        let mut extents = None;
        for block in &f.blocks {
            for &v in &block.values {
                match f.values[v].op {
                    Op::Binary(BinOp::Rem, a, md) => {
                        let zero_tested = zero_tested.get_or_insert_with(|| q.zero_tested());
                        let extents = extents.get_or_insert_with(|| index_extents(ff));
                        out.extend(q.remainder(v, a, md, zero_tested, extents));
                    }
                    Op::Call(_, ref args) if q.effect(v) == Some(Effect::FractTrunc) => {
                        if let Some(&x) = args.first() {
                            let zero_tested = zero_tested.get_or_insert_with(|| q.zero_tested());
                            out.extend(q.fract_wrap(v, x, zero_tested));
                        }
                    }
                    _ => {}
                }
            }
        }
    }
    out
}

/// The extents the function's pixel indices run over.
fn index_extents(ff: &crate::analysis::FunctionFacts) -> HashSet<Key> {
    ff.facts
        .iter()
        .filter_map(|fact| match fact {
            Fact::Index(i) => i.extent,
            _ => None,
        })
        .collect()
}

impl Q<'_> {
    fn remainder(
        &self,
        v: ValueId,
        a: ValueId,
        md: ValueId,
        zero_tested: &HashSet<Key>,
        extents: &HashSet<Key>,
    ) -> Option<Finding> {
        let f = self.f;
        let ty = f.values[a].ty;
        if !(ty.is_float() || self.signed_by_code(a, 0)) {
            return None;
        }
        let interval = self.facts.interval_at(a, f.values[v].block);
        let negative = interval.negative()?.clone();
        let keys = &self.facts.keys;
        let mk = keys[md];
        // What says this wraps a coordinate: a literal modulus is a parity
        // or a pattern, unless a float wrapped by 1.0 is sampled.
        let unit = match self.constant(md) {
            Some(c) if ty.is_float() && c == 1.0 => true,
            Some(_) => return None,
            None => false,
        };
        let wraps = self.coordinate_use(v, 0).is_some()
            || (!unit && (self.facts.api_extents.contains(&mk) || extents.contains(&mk)));
        // Failing that, a name: `x % map_width`, `(u - t) % 1.0`; a prior
        // only, so the fix is not safe.
        let named = !wraps
            && if unit {
                let mut terms = Vec::new();
                self.sum_terms(a, &mut terms);
                terms.iter().any(|&(t, _)| {
                    self.name_of(t, 0)
                        .is_some_and(|n| names::is_unit_coordinate_name(&n))
                })
            } else {
                self.name_of(md, 0)
                    .or_else(|| self.global_name(md))
                    .is_some_and(|n| names::is_wrap_extent_name(&n))
            };
        if !wraps && !named {
            return None;
        }
        // `(x % w) == 0`, `((x % w) + w) % w`, `(x + w - 1) % w`, and
        // dividends (or results) whose sign the code tests itself.
        let mut terms = Vec::new();
        self.sum_terms(a, &mut terms);
        if terms.iter().any(|&(t, neg)| !neg && keys[t] == mk)
            || terms.iter().any(|&(t, _)| zero_tested.contains(&keys[t]))
            || zero_tested.contains(&keys[a])
            || zero_tested.contains(&keys[v])
            || self.divisibility_test(v)
            || self.euclid_idiom(v, mk)
        {
            return None;
        }
        let mty = f.values[md].ty;
        // glam's `IVec2::rem_euclid` takes a vector: `v % 4` has no twin.
        let fix = (ty.width <= 1 || mty.width == ty.width).then_some(FixPlan::RemEuclid {
            whole: f.values[v].span,
            dividend: f.values[a].span,
            modulus: f.values[md].span,
            unit,
        });
        let example = if ty.is_float() {
            "`-0.25 % 1.0` is -0.25, not 0.75".to_string()
        } else {
            "`-1 % w` is -1, not `w - 1`".to_string()
        };
        Some(Finding {
            rule: "signed-remainder-wrap",
            message:
                "`%` keeps the sign of the dividend, which can be negative, so it does not wrap it"
                    .to_string(),
            primary: f.values[v].span,
            primary_label: "the remainder is negative for a negative dividend".to_string(),
            labels: vec![
                negative,
                Evidence {
                    span: f.values[md].span,
                    message: "wrapped around `{text}` here".to_string(),
                },
            ],
            notes: vec![format!(
                "{example}; a wrapped coordinate needs the Euclidean remainder"
            )],
            fix,
            fix_is_safe: wraps,
        })
    }

    /// `CHUNK_SIZE`: the name of a constant declared outside the function.
    /// `x.fract()` of a value that can be negative, used as a coordinate:
    /// Rust's `fract` is `x - x.trunc()`, in `(-1, 0]` for a negative `x`.
    fn fract_wrap(&self, v: ValueId, x: ValueId, zero_tested: &HashSet<Key>) -> Option<Finding> {
        let f = self.f;
        let ty = f.values[v].ty;
        if !(ty.is_float() && ty.width == 1) {
            return None;
        }
        let interval = self.facts.interval_at(x, f.values[v].block);
        if interval.non_negative() {
            return None;
        }
        let negative = interval
            .negative()
            .filter(|e| !crate::interval::from_parameter(e))
            .cloned();
        let (negative, used) = match (negative, self.coordinate_use(v, 0)) {
            (Some(n), Some(used)) => (n, used),
            _ => return self.floored_twin(v, x, zero_tested),
        };
        Some(Finding {
            rule: "signed-remainder-wrap",
            message: "`fract()` keeps the sign of a coordinate that can be negative, so it does not wrap it into `0..1`".to_string(),
            primary: f.values[v].span,
            primary_label: "Rust's `fract` is `x - x.trunc()`: -0.25 gives -0.25, not 0.75"
                .to_string(),
            labels: vec![
                negative,
                Evidence {
                    span: f.values[used].span,
                    message: "used as a coordinate here".to_string(),
                },
            ],
            notes: vec![
                "`fract` wraps into `[0, 1)` only non-negative values; `rem_euclid(1.0)` (like WGSL's `fract`) wraps every value"
                    .to_string(),
            ],
            fix: Some(FixPlan::FractToRemEuclid {
                call: f.values[v].span,
                arg: f.values[x].span,
            }),
            fix_is_safe: true,
        })
    }

    /// `x.fract()` where the function also floors the same `x` into a
    /// signed integer (`POINT { x: x.floor() as i32 }` … `p.x as f64 +
    /// x.fract()`): flooring to a signed type says `x` goes below zero,
    /// and there the two disagree (`-1.5` floors to -2 but keeps the
    /// fraction -0.5). For `x >= 0` the fix changes nothing.
    fn floored_twin(&self, v: ValueId, x: ValueId, zero_tested: &HashSet<Key>) -> Option<Finding> {
        let f = self.f;
        let key = self.facts.keys[x];
        // `x.fract().abs()`: the code weighs the fraction's size and
        // handles its sign itself (a shear that swaps its weights when
        // the shear is negative).
        let magnitude = self.facts.users[v]
            .iter()
            .any(|&u| self.effect(u) == Some(Effect::Abs));
        if magnitude || zero_tested.contains(&key) {
            return None;
        }
        let floor = f
            .values
            .iter()
            .enumerate()
            .find_map(|(w, val)| match &val.op {
                Op::Call(_, args)
                    if self.effect(w) == Some(Effect::Floor)
                        && args.first().is_some_and(|a| self.facts.keys[*a] == key) =>
                {
                    self.facts.users[w]
                        .iter()
                        .any(|&u| {
                            matches!(self.op(u), Op::Cast(_))
                                && f.values[u].ty.scalar == (Scalar::Int { signed: true })
                        })
                        .then_some(w)
                }
                _ => None,
            })?;
        Some(Finding {
            rule: "signed-remainder-wrap",
            message: "`fract()` of a value the code also floors disagrees with `floor` below zero"
                .to_string(),
            primary: f.values[v].span,
            primary_label: "Rust's `fract` is `x - x.trunc()`: the fraction of -1.5 is -0.5, not 0.5"
                .to_string(),
            labels: vec![Evidence {
                span: f.values[floor].span,
                message: "floored into a signed integer here, so the value can be negative: its integer part is `floor`'s, and `x - floor(x)` is the fraction that goes with it".to_string(),
            }],
            notes: vec![
                "`floor(x) + fract(x)` is `x` only for `x >= 0`; `rem_euclid(1.0)` is `x - floor(x)` for every `x`, and the same as `fract` where `x >= 0`"
                    .to_string(),
            ],
            fix: Some(FixPlan::FractToRemEuclid {
                call: f.values[v].span,
                arg: f.values[x].span,
            }),
            fix_is_safe: true,
        })
    }

    /// The code makes `v` a signed integer: a conversion to a signed type,
    /// a declared type, not an unsuffixed literal (`len - 1` with `len` of
    /// unknown type may be unsigned).
    fn signed_by_code(&self, v: ValueId, depth: usize) -> bool {
        let ty = self.f.values[v].ty;
        if depth > 8 || !ty.is_int() || ty.is_unsigned() {
            return false;
        }
        match self.op(v) {
            Op::Const(_) => false,
            Op::Use(x) | Op::Unary(_, x) => self.signed_by_code(*x, depth + 1),
            Op::Binary(_, a, b) => {
                self.signed_by_code(*a, depth + 1) || self.signed_by_code(*b, depth + 1)
            }
            Op::Phi(ins) => ins
                .iter()
                .any(|(_, x)| *x < v && self.signed_by_code(*x, depth + 1)),
            _ => true,
        }
    }

    /// The terms of a sum, each with whether it is subtracted; through
    /// the values a phi joins (`if tx < 0 { tx += w }`: both `tx`s).
    fn sum_terms(&self, v: ValueId, out: &mut Vec<(ValueId, bool)>) {
        let mut seen = HashSet::new();
        let mut stack = vec![(v, false)];
        while let Some((v, negated)) = stack.pop() {
            if !seen.insert(v) || seen.len() > 64 {
                continue;
            }
            match self.op(v) {
                Op::Use(x) => stack.push((*x, negated)),
                Op::Phi(ins) => {
                    out.push((v, negated));
                    stack.extend(ins.iter().map(|(_, x)| (*x, negated)));
                }
                Op::Binary(BinOp::Add, l, r) => stack.extend([(*l, negated), (*r, negated)]),
                Op::Binary(BinOp::Sub, l, r) => stack.extend([(*l, negated), (*r, !negated)]),
                Op::Unary(UnOp::Neg, x) => stack.push((*x, !negated)),
                _ => out.push((v, negated)),
            }
        }
    }

    /// `(x - x0) % spacing == 0`: the sign of the remainder does not matter.
    fn divisibility_test(&self, v: ValueId) -> bool {
        self.facts.users[v].iter().any(|&u| match self.op(u) {
            Op::Binary(BinOp::Eq | BinOp::Ne, l, r) => {
                let other = if *l == v { *r } else { *l };
                self.constant(other) == Some(0.0)
            }
            Op::Use(_) | Op::Cast(_) => self.divisibility_test(u),
            _ => false,
        })
    }

    /// `((x % w) + w) % w`: the hand-written Euclidean remainder.
    fn euclid_idiom(&self, v: ValueId, mk: Key) -> bool {
        self.facts.users[v].iter().any(|&u| match self.op(u) {
            Op::Binary(BinOp::Add, l, r) => {
                let other = if *l == v { *r } else { *l };
                self.facts.keys[other] == mk
                    && self.facts.users[u].iter().any(|&w| {
                        matches!(self.op(w), Op::Binary(BinOp::Rem, d, _) if strip_use(self.f, *d) == u || *d == u)
                            || matches!(self.op(w), Op::Use(_) | Op::Cast(_))
                    })
            }
            Op::Use(_) | Op::Cast(_) => self.euclid_idiom(u, mk),
            _ => false,
        })
    }
}
