//! The numeric part of the lattice: each value's interval `[lo, hi]` and,
//! when the code gives a reason, the evidence that it can be negative (a
//! difference, a negation, a negative constant, a dot product, a sine).
//! "Not proven non-negative" is not "negative": a query that reports a
//! negative value needs that evidence.
//!
//! One forward pass over the blocks in reverse post-order, repeated while a
//! loop-header phi still changes; a bound that moves between passes is
//! widened to infinity, so a few linear passes reach the fixpoint (a counter
//! that only grows from 0 stays non-negative). A branch condition bounds
//! the values it tests (by key) in the blocks it dominates.

use crate::hash::{HashMap, HashSet};

use crate::api::{self, Effect};
use crate::facts::{Evidence, Fact, Key, Offset};
use crate::ir::*;

#[derive(Clone, Debug, PartialEq)]
pub struct Interval {
    pub lo: f64,
    pub hi: f64,
    /// Why the value can be negative: `None` when it cannot (`lo >= 0`) or
    /// when nothing in the code says it can.
    pub negative: Option<Evidence>,
}

impl Interval {
    pub const TOP: Interval = Interval {
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
        negative: None,
    };

    fn new(lo: f64, hi: f64, negative: Option<Evidence>) -> Interval {
        let lo = if lo.is_nan() { f64::NEG_INFINITY } else { lo };
        let hi = if hi.is_nan() { f64::INFINITY } else { hi };
        Interval {
            lo,
            hi,
            negative: if lo >= 0.0 { None } else { negative },
        }
    }

    fn point(c: f64, negative: Option<Evidence>) -> Interval {
        Interval::new(c, c, negative)
    }

    fn non_negative_from(lo: f64) -> Interval {
        Interval::new(lo.max(0.0), f64::INFINITY, None)
    }

    pub fn non_negative(&self) -> bool {
        self.lo >= 0.0
    }

    /// The evidence that the value can be negative, when there is some.
    pub fn negative(&self) -> Option<&Evidence> {
        self.negative.as_ref().filter(|_| self.lo < 0.0)
    }

    /// The interval intersected with `[lo, hi]` (kept whole where that is
    /// empty: dead code).
    fn meet(&self, lo: f64, hi: f64) -> Interval {
        let (nlo, nhi) = (self.lo.max(lo), self.hi.min(hi));
        if nlo > nhi {
            return self.clone();
        }
        Interval::new(nlo, nhi, self.negative.clone())
    }

    fn join(items: &[Interval]) -> Interval {
        let Some(first) = items.first() else {
            return Interval::TOP;
        };
        let lo = items.iter().map(|i| i.lo).fold(first.lo, f64::min);
        let hi = items.iter().map(|i| i.hi).fold(first.hi, f64::max);
        Interval::new(lo, hi, witness(items))
    }

    /// The same bounds and evidence (spans aside: loops compare passes).
    fn same(&self, other: &Interval) -> bool {
        self.lo == other.lo
            && self.hi == other.hi
            && self.negative.is_some() == other.negative.is_some()
    }
}

/// The evidence of a signed parameter nothing bounds: enough for a
/// position (`x + dx`), not for a factor (`n * scale`), whose callers pass
/// a non-negative scale as a rule.
const PARAMETER: &str = "`{text}` is a parameter nothing bounds, it can be negative";

pub fn from_parameter(e: &Evidence) -> bool {
    e.message == PARAMETER
}

/// The evidence of operands used as factors: a parameter's does not count.
fn factor_witness(items: &[Interval]) -> Option<Evidence> {
    items
        .iter()
        .find_map(|i| i.negative().filter(|e| !from_parameter(e)).cloned())
}

/// The first evidence of a negative value among operands that can be
/// negative.
fn witness(items: &[Interval]) -> Option<Evidence> {
    factor_witness(items).or_else(|| items.iter().find_map(|i| i.negative().cloned()))
}

/// `x * y` of bounds, where `0 * ∞` is 0.
fn mul(x: f64, y: f64) -> f64 {
    if x == 0.0 || y == 0.0 {
        0.0
    } else {
        x * y
    }
}

/// A bound learned from a branch, in the blocks it dominates.
#[derive(Clone, Debug)]
struct Refinement {
    key: Key,
    /// A bound on one component of the vector `key` (`v.x < 0.0`).
    component: Option<u8>,
    lo: f64,
    hi: f64,
}

/// The intervals of one function's values.
#[derive(Default)]
pub struct Intervals {
    values: Vec<Interval>,
    refinements: HashMap<BlockId, Vec<Refinement>>,
    refined_keys: HashSet<Key>,
    widths: Vec<u8>,
}

impl Intervals {
    /// The interval of `v` where it is used, in `block`: narrowed by the
    /// branches that dominate `block`.
    pub fn at(&self, keys: &[Key], idom: &[BlockId], v: ValueId, block: BlockId) -> Interval {
        let i = self.values.get(v).cloned().unwrap_or(Interval::TOP);
        refined(
            &self.refinements,
            &self.refined_keys,
            keys,
            idom,
            i,
            (v, self.widths.get(v).copied().unwrap_or(0)),
            block,
        )
    }
}

fn refined(
    refinements: &HashMap<BlockId, Vec<Refinement>>,
    refined_keys: &HashSet<Key>,
    keys: &[Key],
    idom: &[BlockId],
    mut i: Interval,
    (v, width): (ValueId, u8),
    mut block: BlockId,
) -> Interval {
    let key = keys[v];
    if !refined_keys.contains(&key) {
        return i;
    }
    // Per component: the bounds its tests give (a vector whose every
    // component is bounded is bounded by the loosest).
    let mut parts = [(f64::NEG_INFINITY, f64::INFINITY); 4];
    for _ in 0..10_000 {
        for r in refinements.get(&block).into_iter().flatten() {
            if r.key != key {
                continue;
            }
            match r.component {
                None => i = i.meet(r.lo, r.hi),
                Some(c) => {
                    let p = &mut parts[c as usize];
                    *p = (p.0.max(r.lo), p.1.min(r.hi));
                }
            }
        }
        if block >= idom.len() || idom[block] == block {
            break;
        }
        block = idom[block];
    }
    if (2..=4).contains(&width) {
        let parts = &parts[..width as usize];
        let lo = parts.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
        let hi = parts.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        i = i.meet(lo, hi);
    }
    i
}

pub(crate) fn analyze(
    f: &Function,
    keys: &[Key],
    facts: &[Fact],
    idom: &[BlockId],
    order: &[BlockId],
) -> Intervals {
    let mut reachable = vec![false; f.blocks.len()];
    let mut stack = vec![Function::ENTRY];
    while let Some(b) = stack.pop() {
        if b < reachable.len() && !reachable[b] {
            reachable[b] = true;
            stack.extend(f.blocks[b].terminator.successors());
        }
    }
    let mut pass = Pass {
        f,
        reachable,
        keys,
        facts,
        idom,
        values: vec![None; f.values.len()],
        refinements: HashMap::default(),
        refined_keys: HashSet::default(),
    };
    const PASSES: usize = 8;
    for n in 0..=PASSES {
        // The last pass, reached only if loops still change, gives up on
        // their phis: sound, if imprecise.
        let give_up = n == PASSES;
        pass.refinements.clear();
        pass.refined_keys.clear();
        let mut changed = false;
        for &b in order {
            for &v in &f.blocks[b].values {
                let mut i = pass.transfer(v, b);
                if let (Op::Phi(_), Some(prev)) = (&f.values[v].op, &pass.values[v]) {
                    if give_up {
                        i = Interval::new(f64::NEG_INFINITY, f64::INFINITY, i.negative.clone());
                    }
                    if i.lo < prev.lo {
                        i.lo = f64::NEG_INFINITY;
                    }
                    if i.hi > prev.hi {
                        i.hi = f64::INFINITY;
                    }
                    changed |= !i.same(prev);
                }
                pass.values[v] = Some(i);
            }
            pass.refine(b);
        }
        if !changed && n > 0 {
            break;
        }
    }
    Intervals {
        values: pass
            .values
            .into_iter()
            .map(|i| i.unwrap_or(Interval::TOP))
            .collect(),
        refinements: pass.refinements,
        refined_keys: pass.refined_keys,
        widths: f.values.iter().map(|v| v.ty.width).collect(),
    }
}

struct Pass<'a> {
    f: &'a Function,
    reachable: Vec<bool>,
    keys: &'a [Key],
    facts: &'a [Fact],
    idom: &'a [BlockId],
    values: Vec<Option<Interval>>,
    refinements: HashMap<BlockId, Vec<Refinement>>,
    refined_keys: HashSet<Key>,
}

impl Pass<'_> {
    fn op(&self, v: ValueId) -> &Op {
        &self.f.values[v].op
    }

    fn span(&self, v: ValueId) -> Span {
        self.f.values[v].span
    }

    /// The interval of operand `x` read in `block` (`None`: not computed
    /// yet, a loop's back edge in the first pass).
    fn get_opt(&self, x: ValueId, block: BlockId) -> Option<Interval> {
        let i = self.values.get(x)?.clone()?;
        Some(refined(
            &self.refinements,
            &self.refined_keys,
            self.keys,
            self.idom,
            i,
            (x, self.f.values[x].ty.width),
            block,
        ))
    }

    /// The interval of `x` flowing from `pred` into `block`: narrowed by
    /// the branch that takes that edge too (`if tx < 0 { tx += w }` joins a
    /// `tx` that is non-negative on the edge that skips the body).
    fn on_edge(&self, x: ValueId, pred: BlockId, block: BlockId) -> Option<Interval> {
        let mut i = self.get_opt(x, pred)?;
        if let Terminator::Branch {
            cond,
            then,
            otherwise,
        } = self.f.blocks[pred].terminator
        {
            if then != otherwise && (then == block || otherwise == block) {
                let mut found = Vec::new();
                self.conditions(cond, then == block, pred, &mut found, 0);
                for r in found
                    .iter()
                    .filter(|r| r.key == self.keys[x] && r.component.is_none())
                {
                    i = i.meet(r.lo, r.hi);
                }
            }
        }
        Some(i)
    }

    fn get(&self, x: ValueId, block: BlockId) -> Interval {
        self.get_opt(x, block).unwrap_or(Interval::TOP)
    }

    fn point_of(&self, i: &Interval) -> Option<f64> {
        (i.lo == i.hi).then_some(i.lo)
    }

    fn evidence(&self, v: ValueId, message: &str) -> Option<Evidence> {
        Some(Evidence {
            span: self.span(v),
            message: message.to_string(),
        })
    }

    fn transfer(&self, v: ValueId, b: BlockId) -> Interval {
        let value = &self.f.values[v];
        let ty = value.ty;
        let corner = match value.op {
            Op::Call(..) | Op::Field(..) => crate::analysis::bounds_corner(self.f, v),
            _ => None,
        };
        let mut i = match &value.op {
            Op::Const(c) => Interval::point(*c, self.evidence(v, "`{text}` is negative")),
            Op::Param(n) => match self.f.params.get(*n).and_then(|p| p.builtin) {
                Some(_) => Interval::non_negative_from(0.0),
                // A signed integer parameter: the type says the callers
                // may pass a negative value (a float parameter is signed
                // by default, not by choice: `frag_coord: vec2<f32>`).
                None if ty.scalar == Scalar::Int { signed: true } => Interval::new(
                    f64::NEG_INFINITY,
                    f64::INFINITY,
                    self.evidence(v, PARAMETER),
                ),
                None => Interval::TOP,
            },
            Op::Use(x) | Op::Unary(UnOp::Deref | UnOp::Ref, x) => self.get(*x, b),
            Op::Cast(x) => self.cast(*x, ty, b),
            Op::Unary(UnOp::Neg, x) => {
                let x = self.get(*x, b);
                let negative = (x.hi > 0.0)
                    .then(|| self.evidence(v, "`{text}` is negated, it can be negative"))
                    .flatten();
                Interval::new(-x.hi, -x.lo, negative)
            }
            Op::Unary(UnOp::Not, _) if ty.scalar == Scalar::Bool => Interval::new(0.0, 1.0, None),
            Op::Binary(op, l, r) => self.binary(v, *op, *l, *r, b),
            Op::Phi(ins) => {
                let items: Vec<Interval> = ins
                    .iter()
                    .filter(|(pred, _)| self.reachable.get(*pred) == Some(&true))
                    .filter_map(|(pred, x)| self.on_edge(*x, *pred, b))
                    .collect();
                Interval::join(&items)
            }
            Op::Call(..)
                if !self.f.negative_elsewhere.is_empty()
                    && self.f.negative_elsewhere(v).is_some() =>
            {
                Interval::new(
                    f64::NEG_INFINITY,
                    f64::INFINITY,
                    Some(Evidence {
                        span: self.span(v),
                        message: self.f.negative_elsewhere(v).unwrap_or_default().to_string(),
                    }),
                )
            }
            Op::Call(..) | Op::Field(..) if corner.is_some() => self.bounds_corner(v, corner),
            Op::Field(base, name) => match self.f.negative_elsewhere(v) {
                Some(why) => Interval::new(
                    f64::NEG_INFINITY,
                    f64::INFINITY,
                    Some(Evidence {
                        span: self.span(v),
                        message: why.to_string(),
                    }),
                ),
                None => self.field(*base, name, b),
            },
            Op::Construct(parts) => {
                let items: Vec<Interval> = parts.iter().map(|p| self.get(*p, b)).collect();
                Interval::join(&items)
            }
            Op::Call(callee, args) => self.call(v, callee, args, b),
            Op::Next(it) => match self.op(crate::analysis::strip_use(self.f, *it)) {
                Op::Range {
                    start: Some(s),
                    end: Some(e),
                    ..
                } => {
                    let (s, e) = (self.get(*s, b), self.get(*e, b));
                    Interval::new(s.lo, e.hi.max(s.lo), s.negative().cloned())
                }
                _ => Interval::TOP,
            },
            _ => Interval::TOP,
        };
        if ty.is_unsigned() {
            i = i.meet(0.0, f64::INFINITY);
        }
        if ty.scalar == Scalar::Bool {
            i = i.meet(0.0, 1.0);
        }
        // A pixel index or a counter from zero: never below its offset.
        if let Some(Fact::Index(index)) = self.facts.get(v) {
            let lo = match index.offset {
                Offset::Exact(c) => c,
                Offset::Random { lo, .. } => lo,
            };
            i = i.meet(lo, f64::INFINITY);
        }
        i
    }

    /// `v`, a corner of the library's float bounding box `call` returned:
    /// it can be negative.
    fn bounds_corner(&self, v: ValueId, call: Option<ValueId>) -> Interval {
        let method = call.and_then(|call| match self.op(call) {
            Op::Call(Callee::Method(m), _) => Some(m.clone()),
            Op::Call(Callee::Path(p), _) => Some(p.rsplit("::").next().unwrap_or(p).to_string()),
            _ => None,
        });
        Interval::new(
            f64::NEG_INFINITY,
            f64::INFINITY,
            method.and_then(|m| {
                self.evidence(
                    v,
                    &format!("`{{text}}` is a coordinate of the bounding box `{m}()` returns: a box that reaches past the origin has negative coordinates"),
                )
            }),
        )
    }

    fn cast(&self, x: ValueId, to: Ty, b: BlockId) -> Interval {
        let i = self.get(x, b);
        let from = self.f.values[x].ty;
        if to.is_int() && from.is_float() {
            // Truncation toward zero: `(-0.5) as i32` is 0.
            return Interval::new(i.lo.trunc(), i.hi.trunc(), i.negative.clone());
        }
        i
    }

    fn field(&self, base: ValueId, name: &str, b: BlockId) -> Interval {
        let index = match name {
            "x" | "0" | "r" => Some(0),
            "y" | "1" | "g" => Some(1),
            "z" | "2" | "b" => Some(2),
            "w" | "3" | "a" => Some(3),
            _ => None,
        };
        let root = crate::analysis::strip_use(self.f, base);
        let parts = match self.op(root) {
            Op::Construct(parts) => Some(parts),
            Op::Call(Callee::Path(p), parts) if api::path_effect(p) == Some(Effect::VectorNew) => {
                Some(parts)
            }
            _ => None,
        };
        if let (Some(parts), Some(n)) = (parts, index) {
            if let Some(p) = parts.get(n) {
                return self.get(*p, b);
            }
        }
        let swizzle =
            !name.is_empty() && name.len() <= 4 && name.chars().all(|c| "xyzwrgba".contains(c));
        // A fragment's `position.xy` is a pixel center: at least 0.5.
        if let Op::Param(n) = self.op(root) {
            if self.f.params.get(*n).and_then(|p| p.builtin) == Some(Builtin::FragPosition)
                && name.chars().all(|c| c == 'x' || c == 'y')
                && !name.is_empty()
            {
                return Interval::non_negative_from(0.5);
            }
        }
        if swizzle && self.f.values[base].ty.width > 1 {
            // A vector's interval covers all its components.
            return self.get(base, b);
        }
        Interval::TOP
    }

    fn binary(&self, v: ValueId, op: BinOp, l: ValueId, r: ValueId, b: BlockId) -> Interval {
        let (x, y) = (self.get(l, b), self.get(r, b));
        let same = self.keys[l] == self.keys[r];
        match op {
            BinOp::Add => Interval::new(x.lo + y.lo, x.hi + y.hi, witness(&[x, y])),
            BinOp::Sub => {
                if same {
                    return Interval::point(0.0, None);
                }
                let mut lo = x.lo - y.hi;
                let hi = x.hi - y.lo;
                if self.bounded_below_by(l, r) || self.extent_minus_index(l, r) {
                    lo = lo.max(0.0);
                }
                let negative = if lo >= 0.0 {
                    None
                } else if let Some(w) = x.negative().filter(|e| !from_parameter(e)) {
                    Some(w.clone())
                } else if self.point_of(&x).is_some() {
                    // `1.0 - uv.y`: a flip, not a difference of positions.
                    None
                } else {
                    match self.point_of(&y) {
                        // `n - 1` of a parameter: what it says of `n`.
                        Some(c) if c > 0.0 && x.negative().is_some() => x.negative().cloned(),
                        Some(c) if c > 0.0 => Some(Evidence {
                            span: self.span(v),
                            message: format!("`{{text}}` can be negative: it subtracts {c}"),
                        }),
                        Some(_) => x.negative().cloned(),
                        None => self.evidence(v, "`{text}` is a difference, it can be negative"),
                    }
                };
                Interval::new(lo, hi, negative)
            }
            BinOp::Mul => {
                if same {
                    let m = mul(x.lo, x.lo).max(mul(x.hi, x.hi));
                    return Interval::new(0.0, m, None);
                }
                let c = [
                    mul(x.lo, y.lo),
                    mul(x.lo, y.hi),
                    mul(x.hi, y.lo),
                    mul(x.hi, y.hi),
                ];
                let lo = c.iter().copied().fold(f64::INFINITY, f64::min);
                let hi = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                Interval::new(lo, hi, factor_witness(&[x, y]))
            }
            BinOp::Div => {
                // A quotient of a position (`world_x / TILE_SIZE`) keeps
                // the position's evidence; a divisor's parameter does not.
                let negative = x
                    .negative()
                    .cloned()
                    .or_else(|| factor_witness(std::slice::from_ref(&y)));
                if y.lo > 0.0 || y.hi < 0.0 {
                    let c = [x.lo / y.lo, x.lo / y.hi, x.hi / y.lo, x.hi / y.hi];
                    if c.iter().all(|q| !q.is_nan()) {
                        let lo = c.iter().copied().fold(f64::INFINITY, f64::min);
                        let hi = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                        return Interval::new(lo, hi, negative);
                    }
                }
                // The divisor's sign is unknown: only both non-negative
                // says something.
                if x.lo >= 0.0 && y.lo >= 0.0 {
                    Interval::non_negative_from(0.0)
                } else {
                    Interval::new(f64::NEG_INFINITY, f64::INFINITY, negative)
                }
            }
            BinOp::Rem => {
                // The truncated remainder has the sign of the dividend.
                let m = y.lo.abs().max(y.hi.abs());
                let lo = if x.lo >= 0.0 { 0.0 } else { x.lo.max(-m) };
                let hi = if x.hi <= 0.0 { 0.0 } else { x.hi.min(m) };
                Interval::new(lo, hi, x.negative().cloned())
            }
            BinOp::BitAnd if x.lo >= 0.0 || y.lo >= 0.0 => {
                let hi = [x, y]
                    .iter()
                    .filter(|i| i.lo >= 0.0)
                    .map(|i| i.hi)
                    .fold(f64::INFINITY, f64::min);
                Interval::new(0.0, hi, None)
            }
            BinOp::BitOr | BinOp::BitXor if x.lo >= 0.0 && y.lo >= 0.0 => {
                Interval::non_negative_from(0.0)
            }
            BinOp::Shl | BinOp::Shr if x.lo >= 0.0 => Interval::non_negative_from(0.0),
            _ if op.is_comparison() || matches!(op, BinOp::And | BinOp::Or) => {
                Interval::new(0.0, 1.0, None)
            }
            _ => Interval::TOP,
        }
    }

    /// `x - lo` where `x` was clamped to at least `lo` (`x.clamp(lo, hi)`,
    /// `x.max(lo)`).
    fn bounded_below_by(&self, x: ValueId, lo: ValueId) -> bool {
        let x = crate::analysis::strip_use(self.f, x);
        let Op::Call(callee, args) = self.op(x) else {
            return false;
        };
        match (effect(callee), args.as_slice()) {
            (Some(Effect::Clamp), [_, min, _]) | (Some(Effect::Max), [_, min]) => {
                self.keys[*min] == self.keys[lo]
            }
            _ => false,
        }
    }

    /// `w - x` with `x` an index over `w`.
    fn extent_minus_index(&self, e: ValueId, x: ValueId) -> bool {
        matches!(self.facts.get(x), Some(Fact::Index(i))
            if i.extent == Some(self.keys[e]) && i.offset == Offset::Exact(0.0))
    }

    fn call(&self, v: ValueId, callee: &Callee, args: &[ValueId], b: BlockId) -> Interval {
        let arg = |n: usize| {
            args.get(n)
                .map(|a| self.get(*a, b))
                .unwrap_or(Interval::TOP)
        };
        let ty = self.f.values[v].ty;
        match effect(callee) {
            Some(Effect::Floor) => self.monotone(arg(0), f64::floor),
            Some(Effect::Ceil) => self.monotone(arg(0), f64::ceil),
            Some(Effect::Round) => self.monotone(arg(0), f64::round),
            Some(Effect::Trunc) => self.monotone(arg(0), f64::trunc),
            Some(Effect::FractTrunc) => {
                let x = arg(0);
                if x.lo >= 0.0 {
                    Interval::new(0.0, 1.0, None)
                } else {
                    // Only a scalar's `fract` is surely Rust's: glam's
                    // vectors floored before 0.27.
                    let negative = x.negative().cloned().filter(|_| ty.width == 1);
                    Interval::new(-1.0, if x.hi <= 0.0 { 0.0 } else { 1.0 }, negative)
                }
            }
            Some(Effect::FractFloor | Effect::UnitInterval | Effect::RandomUnit) => {
                Interval::new(0.0, 1.0, None)
            }
            Some(Effect::RemEuclid) => {
                let m = arg(1);
                Interval::new(0.0, m.lo.abs().max(m.hi.abs()), None)
            }
            Some(Effect::Clamp) => {
                let (x, lo, hi) = (arg(0), arg(1), arg(2));
                let min = x.lo.max(lo.lo);
                let max = x.hi.min(hi.hi).max(min);
                Interval::new(min, max, lo.negative().cloned())
            }
            Some(Effect::Max) => {
                let (x, y) = (arg(0), arg(1));
                let negative = (x.negative().is_some() && y.negative().is_some())
                    .then(|| x.negative.clone())
                    .flatten();
                Interval::new(x.lo.max(y.lo), x.hi.max(y.hi), negative)
            }
            Some(Effect::Min) => {
                let (x, y) = (arg(0), arg(1));
                Interval::new(x.lo.min(y.lo), x.hi.min(y.hi), witness(&[x, y]))
            }
            Some(Effect::Abs | Effect::NonNegative | Effect::Distance | Effect::Dimension(_)) => {
                Interval::non_negative_from(0.0)
            }
            Some(Effect::Dot) => match args {
                [a, c] if self.keys[*a] == self.keys[*c] => Interval::non_negative_from(0.0),
                _ => Interval::new(
                    f64::NEG_INFINITY,
                    f64::INFINITY,
                    self.evidence(v, "`{text}` is a dot product, it can be negative"),
                ),
            },
            Some(Effect::Periodic) => {
                Interval::new(-1.0, 1.0, self.evidence(v, "`{text}` lies in -1..1"))
            }
            Some(Effect::Convert) => match args.first() {
                Some(a) => self.cast(*a, ty, b),
                None => Interval::TOP,
            },
            Some(Effect::Unwrap | Effect::Splat) => arg(0),
            Some(Effect::VectorNew) => {
                let items: Vec<Interval> = args.iter().map(|a| self.get(*a, b)).collect();
                Interval::join(&items)
            }
            Some(Effect::RandomRange) => {
                let range = if matches!(callee, Callee::Method(_)) {
                    args.get(1)
                } else {
                    args.first()
                };
                match range.map(|r| self.op(crate::analysis::strip_use(self.f, *r))) {
                    Some(Op::Range {
                        start: Some(s),
                        end: Some(e),
                        ..
                    }) => {
                        let (s, e) = (self.get(*s, b), self.get(*e, b));
                        Interval::new(s.lo, e.hi, s.negative().cloned())
                    }
                    _ => Interval::TOP,
                }
            }
            Some(Effect::SignTest { .. }) => Interval::new(0.0, 1.0, None),
            _ => Interval::TOP,
        }
    }

    fn monotone(&self, x: Interval, g: fn(f64) -> f64) -> Interval {
        Interval::new(g(x.lo), g(x.hi), x.negative.clone())
    }

    /// The bounds the branch ending block `b` establishes, in each
    /// successor where it holds (when `b` is its only predecessor).
    fn refine(&mut self, b: BlockId) {
        let Terminator::Branch {
            cond,
            then,
            otherwise,
        } = self.f.blocks[b].terminator
        else {
            return;
        };
        for (target, holds) in [(then, true), (otherwise, false)] {
            if self.f.blocks[target].preds != [b] {
                continue;
            }
            let mut found = Vec::new();
            self.conditions(cond, holds, b, &mut found, 0);
            for r in &found {
                self.refined_keys.insert(r.key);
            }
            if !found.is_empty() {
                self.refinements.entry(target).or_default().extend(found);
            }
        }
    }

    fn conditions(
        &self,
        cond: ValueId,
        holds: bool,
        b: BlockId,
        out: &mut Vec<Refinement>,
        depth: usize,
    ) {
        if depth > 8 {
            return;
        }
        match self.op(cond) {
            Op::Use(c) => self.conditions(*c, holds, b, out, depth + 1),
            Op::Unary(UnOp::Not, c) => self.conditions(*c, !holds, b, out, depth + 1),
            Op::Binary(BinOp::And, l, r) if holds => {
                self.conditions(*l, true, b, out, depth + 1);
                self.conditions(*r, true, b, out, depth + 1);
            }
            Op::Binary(BinOp::Or, l, r) if !holds => {
                self.conditions(*l, false, b, out, depth + 1);
                self.conditions(*r, false, b, out, depth + 1);
            }
            // `a || b` lowered as a branch: the one input of the phi that
            // can take this value, and what held where it came from.
            Op::Phi(ins) => {
                let impossible = if holds { 0.0 } else { 1.0 };
                let feasible: Vec<&(BlockId, ValueId)> = ins
                    .iter()
                    .filter(|(_, x)| !matches!(self.op(*x), Op::Const(c) if *c == impossible))
                    .collect();
                if let [(p, x)] = feasible[..] {
                    self.conditions(*x, holds, b, out, depth + 1);
                    out.extend(self.refinements.get(p).into_iter().flatten().cloned());
                }
            }
            Op::Binary(op, l, r) if op.is_comparison() => {
                let op = if holds { *op } else { op.negated() };
                self.compare(*l, op, *r, b, out);
                self.compare(*r, op.swapped(), *l, b, out);
            }
            Op::Call(callee, args) => {
                if let (Some(Effect::SignTest { negative }), Some(x)) =
                    (effect(callee), args.first())
                {
                    let (lo, hi) = if negative == holds {
                        (f64::NEG_INFINITY, 0.0)
                    } else {
                        (0.0, f64::INFINITY)
                    };
                    out.push(Refinement {
                        key: self.keys[*x],
                        component: None,
                        lo,
                        hi,
                    });
                }
            }
            _ => {}
        }
    }

    /// `x op y` holds: bound `x` by what is known of `y`.
    fn compare(&self, x: ValueId, op: BinOp, y: ValueId, b: BlockId, out: &mut Vec<Refinement>) {
        let yi = self.get(y, b);
        let int = self.f.values[x].ty.is_int();
        let (lo, hi) = match op {
            BinOp::Lt | BinOp::Le => (f64::NEG_INFINITY, yi.hi),
            // `x > -1` on integers: `x >= 0`.
            BinOp::Gt if int && yi.lo.is_finite() => (yi.lo.floor() + 1.0, f64::INFINITY),
            BinOp::Gt | BinOp::Ge => (yi.lo, f64::INFINITY),
            BinOp::Eq => (yi.lo, yi.hi),
            _ => return,
        };
        if lo.is_finite() || hi.is_finite() {
            out.push(Refinement {
                key: self.keys[x],
                component: None,
                lo,
                hi,
            });
            // `v.x < 0.0` bounds a component of `v`.
            if let Op::Field(base, name) = self.op(crate::analysis::strip_use(self.f, x)) {
                let component = match name.as_str() {
                    "x" | "r" => Some(0),
                    "y" | "g" => Some(1),
                    "z" | "b" => Some(2),
                    "w" | "a" => Some(3),
                    _ => None,
                };
                if let Some(c) = component.filter(|_| self.f.values[*base].ty.width >= 2) {
                    out.push(Refinement {
                        key: self.keys[*base],
                        component: Some(c),
                        lo,
                        hi,
                    });
                }
            }
        }
    }
}

fn effect(callee: &Callee) -> Option<Effect> {
    match callee {
        Callee::Method(m) => api::method_effect(m),
        Callee::Path(p) => api::path_effect(p),
        _ => None,
    }
}
