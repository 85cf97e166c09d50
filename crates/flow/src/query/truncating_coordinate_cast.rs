//! `truncating-coordinate-cast`: a float coordinate that can be negative
//! converted to an integer coordinate by truncation toward zero.

use super::{Finding, FixPlan, Q};
use crate::analysis::{strip_use, ModuleFacts};
use crate::api::Effect;
use crate::facts::Evidence;
use crate::ir::*;

const NOTE: &str = "cell `i` covers `[i, i + 1)`: -0.25 lies in cell -1 but truncates to cell 0, so cell 0 covers twice its share of space; `floor` keeps every cell the same size";

/// `truncating-coordinate-cast`: `x as i32` (`i32(x)`, `x.as_ivec2()`, and
/// through an explicit `trunc`) where the interval of `x` says it can be
/// negative and the integer is then used as a coordinate: wrapped (`%`,
/// `rem_euclid`, `& mask`) or read from a texture.
pub fn truncating_coordinate_cast(m: &Module, facts: &ModuleFacts) -> Vec<Finding> {
    let mut out = Vec::new();
    for (f, ff) in m.functions.iter().zip(&facts.functions) {
        let q = Q { f, facts: ff };
        for block in &f.blocks {
            for &v in &block.values {
                let operand = match &f.values[v].op {
                    Op::Cast(x) => *x,
                    Op::Call(Callee::Method(_), args) if q.effect(v) == Some(Effect::Convert) => {
                        match args.first() {
                            Some(x) => *x,
                            None => continue,
                        }
                    }
                    _ => continue,
                };
                let to = f.values[v].ty;
                let signed = to.scalar == Scalar::Int { signed: true };
                if !signed || !f.values[operand].ty.is_float() {
                    continue;
                }
                if let Some(finding) = q.truncation(v, operand) {
                    out.push(finding);
                }
            }
        }
    }
    out
}

impl Q<'_> {
    fn truncation(&self, v: ValueId, operand: ValueId) -> Option<Finding> {
        let f = self.f;
        let inner = strip_use(f, operand);
        let (value, plan, how) = match (self.effect(inner), self.op(inner)) {
            (Some(Effect::Trunc), Op::Call(_, args)) if !args.is_empty() => (
                args[0],
                FixPlan::TruncToFloor {
                    call: f.values[inner].span,
                    arg: f.values[args[0]].span,
                },
                "`trunc` rounds toward zero: -0.5 becomes 0, not -1",
            ),
            _ => (
                operand,
                FixPlan::Floor {
                    operand: f.values[operand].span,
                },
                "the conversion truncates toward zero: -0.5 becomes 0, not -1",
            ),
        };
        if self.integral(value, 0) {
            return None;
        }
        let negative = self
            .facts
            .interval_at(value, f.values[v].block)
            .negative()?
            .clone();
        let (used, wrap) = self.wrapped_use(v, None, 0)?;
        let mut labels = vec![negative];
        if let Some(w) = wrap {
            labels.push(Evidence {
                span: f.values[w].span,
                message: "wrapped as a coordinate here".to_string(),
            });
        }
        if wrap.is_none_or(|w| !f.values[w].span.contains(f.values[used].span)) {
            labels.push(Evidence {
                span: f.values[used].span,
                message: "used as a coordinate here".to_string(),
            });
        }
        Some(Finding {
            rule: "truncating-coordinate-cast",
            message:
                "`{primary}` truncates a coordinate that can be negative toward zero instead of flooring it"
                    .to_string(),
            primary: f.values[v].span,
            primary_label: how.to_string(),
            labels,
            notes: vec![NOTE.to_string()],
            // A WGSL `let` operand's span is its definition: edit only
            // what the finding points at.
            fix: match plan {
                FixPlan::Floor { operand: s } | FixPlan::TruncToFloor { call: s, .. }
                    if !f.values[v].span.contains(s) =>
                {
                    None
                }
                plan => Some(plan),
            },
            fix_is_safe: true,
        })
    }

    /// Already a whole number: `x.floor()`, `x.round() + 1.0`.
    fn integral(&self, v: ValueId, depth: usize) -> bool {
        if depth > 8 {
            return false;
        }
        match self.op(v) {
            Op::Use(x) | Op::Unary(UnOp::Neg, x) => self.integral(*x, depth + 1),
            Op::Const(c) => c.fract() == 0.0,
            // An integer converted to float (`vec2<f32>(gid.xy) - 1.0`).
            Op::Cast(x) => self.f.values[*x].ty.is_int() || self.integral(*x, depth + 1),
            Op::Construct(parts) => parts.iter().all(|p| self.integral(*p, depth + 1)),
            Op::Field(x, _) => self.f.values[*x].ty.is_int() || self.integral(*x, depth + 1),
            _ if self.f.values[v].ty.is_int() => true,
            Op::Binary(BinOp::Add | BinOp::Sub | BinOp::Mul, a, b) => {
                self.integral(*a, depth + 1) && self.integral(*b, depth + 1)
            }
            Op::Call(..) => matches!(
                self.effect(v),
                Some(Effect::Floor | Effect::Ceil | Effect::Round)
            ),
            _ => false,
        }
    }

    /// Where the integer `v` is used as a coordinate, and the wrap on the
    /// way (`%`, `rem_euclid`, `& mask`). A subscript or a Rust pixel read
    /// counts only after a wrap (a negative index fails either way); a
    /// clamp or `max` ends the search (truncation and floor then agree).
    fn wrapped_use(
        &self,
        v: ValueId,
        wrap: Option<ValueId>,
        depth: usize,
    ) -> Option<(ValueId, Option<ValueId>)> {
        if depth > 8 {
            return None;
        }
        self.facts.users[v].iter().find_map(|&u| match self.op(u) {
            Op::Index(_, i) if *i == v => wrap.map(|w| (u, Some(w))),
            Op::Binary(BinOp::Rem | BinOp::BitAnd, l, _) if *l == v => {
                self.wrapped_use(u, wrap.or(Some(u)), depth + 1)
            }
            Op::Use(_)
            | Op::Cast(_)
            | Op::Field(..)
            | Op::Construct(_)
            | Op::Binary(BinOp::Add | BinOp::Sub | BinOp::Mul, ..) => {
                self.wrapped_use(u, wrap, depth + 1)
            }
            Op::Call(callee, args) => match self.effect(u) {
                Some(Effect::RemEuclid) if args.first() == Some(&v) => {
                    self.wrapped_use(u, wrap.or(Some(u)), depth + 1)
                }
                Some(Effect::Min | Effect::Convert | Effect::Unwrap | Effect::VectorNew) => {
                    self.wrapped_use(u, wrap, depth + 1)
                }
                Some(Effect::Load | Effect::Store) => {
                    let at = args.iter().position(|a| *a == v);
                    match callee {
                        Callee::Method(_) if matches!(at, Some(1 | 2)) => {
                            wrap.map(|w| (u, Some(w)))
                        }
                        Callee::Path(_) if at == Some(1) => Some((u, wrap)),
                        _ => None,
                    }
                }
                _ => None,
            },
            _ => None,
        })
    }
}
