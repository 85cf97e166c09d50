//! The rules, as queries over the facts: each returns findings with the
//! evidence they rest on and a typed [`FixPlan`] that the caller spells in
//! the file's language.

use crate::analysis::FunctionFacts;
use crate::api::{self, Effect};
use crate::facts::{Evidence, Fact, Index, Offset, Pixelness};
use crate::ir::*;
use crate::names;
use std::cell::OnceCell;
use std::collections::HashSet;

mod corner_aligned_extent;
mod corner_centered_jitter;
mod double_half_offset;
mod index_as_position;
mod integer_division_before_cast;
mod missing_half_offset;
mod round_to_pixel;
mod signed_remainder_wrap;
mod texels;
mod truncating_coordinate_cast;
mod unclamped_texel_index;

pub use corner_aligned_extent::corner_aligned_extent;
pub use corner_centered_jitter::corner_centered_jitter;
pub use double_half_offset::double_half_offset;
pub use index_as_position::index_as_position;
pub use integer_division_before_cast::integer_division_before_cast;
pub use missing_half_offset::{missing_half_offset, periodic_normalizations};
pub use round_to_pixel::round_to_pixel;
pub use signed_remainder_wrap::signed_remainder_wrap;
pub use truncating_coordinate_cast::truncating_coordinate_cast;
pub use unclamped_texel_index::unclamped_texel_index;

/// A change a fix makes, independent of the language it is spelled in.
#[derive(Clone, Debug, PartialEq)]
pub enum FixPlan {
    /// `e` → `(e + 0.5)`.
    AddHalf { target: Span },
    /// `E / 2` → `(E - 1) / 2` for each halved float extent `E`: the
    /// center of an extent where the code puts pixel centers on integers.
    MoveCenterToIntegerCenters { extents: Vec<Span> },
    /// `round` → `floor` in the call `call`; the word is the first
    /// `round` after `after` (a method's receiver) or in the call.
    RoundToFloor { call: Span, after: Option<usize> },
    /// `p + 0.5` (`sum`) → `p` (`keep`); before a truncation to a signed
    /// integer, `floor(p)` (truncation is not floor below zero).
    DropHalf { sum: Span, keep: Span, signed: bool },
    /// Each `s - 0.5` (`sum`) → `s` (`keep`): a random offset (or each
    /// component of a vector of them) moved from `[-0.5, 0.5)` back onto
    /// the pixel, `[0, 1)`.
    DropOffset { parts: Vec<(Span, Span)> },
    /// `c + 0.5` (`sum`) → `c`: the `half` and its `+` go, a second
    /// half-pixel offset on a value already at pixel centers.
    DropSecondHalf { sum: Span, half: Span },
    /// The range `-0.5..0.5` of a random draw → `0.0..1.0` (`..=` kept).
    UnitRange { range: Span, inclusive: bool },
    /// `i` → `min(i, E - 1)`, in the type of the conversion `target` that
    /// made the index.
    ClampToLast {
        target: Span,
        /// The extent, before its conversion to float (a WGSL `let` is
        /// its initializer: then not inside `scaled_extent`).
        extent: Span,
        /// The extent converted to float, as the product reads it.
        scaled_extent: Span,
        /// The extent is a parameter declared here with a type.
        declared: Option<Span>,
        /// The conversion is a method (`.as_uvec2()`).
        method: bool,
    },
    /// Each `E - 1` → `E`, and, for a bare index, `center` →
    /// `(center + 0.5)`; `index` and `extent` name them in the message.
    DropMinusOne {
        edits: Vec<MinusOneEdit>,
        center: Option<Span>,
        index: String,
        extent: String,
    },
    /// `conversion` (of the integer `quotient`) → the numerator and the
    /// denominator converted the same way, divided.
    DivideInFloat { conversion: Span, quotient: Span },
    /// Floor `operand` before it is converted to an integer.
    Floor { operand: Span },
    /// `trunc(x)` (`x.trunc()`, `libm::truncf(x)`) → the same call of
    /// `floor`; `arg` is `x`.
    TruncToFloor { call: Span, arg: Span },
    /// `a % m` (or `a %= m`) → the Euclidean remainder.
    RemEuclid {
        whole: Span,
        dividend: Span,
        modulus: Span,
        /// A float wrapped by `1.0`.
        unit: bool,
    },
    /// Rust's `x.fract()` (`f32::fract(x)`) → `x.rem_euclid(1.0)`.
    FractToRemEuclid { call: Span, arg: Span },
    /// A coordinate split into a pixel and a weight: floor each cast
    /// operand, and each Rust `x.fract()` (`call` of `arg`) → `x - x.floor()`.
    SplitToFloor {
        /// A `Floor` or `TruncToFloor` plan per cast.
        floors: Vec<FixPlan>,
        fracts: Vec<(Span, Span)>,
    },
}

/// A marker the caller replaces by the source text of `s` (messages and
/// notes quote the code as written).
pub fn text_of(s: Span) -> String {
    format!("{{text:{}:{}}}", s.start, s.end)
}

/// [`text_of`] an operand, with the grouping parentheses around it.
pub fn operand_text(s: Span) -> String {
    format!("{{operand:{}:{}}}", s.start, s.end)
}

/// How one `E - 1` becomes `E`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MinusOneEdit {
    /// `E - 1` is written here: keep its left operand.
    Sub(Span),
    /// A read of a local holding `E - 1`: write `E` (the text at `extent`).
    Read { read: Span, extent: Span },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Finding {
    pub rule: &'static str,
    pub message: String,
    pub primary: Span,
    pub primary_label: String,
    pub labels: Vec<Evidence>,
    pub notes: Vec<String>,
    pub fix: Option<FixPlan>,
    /// `--fix` may apply the fix: the code, not a name, says what the
    /// value is.
    pub fix_is_safe: bool,
}

/// Answers about a whole function that queries ask per candidate, each
/// built in one pass on first use: a per-candidate scan of the function
/// makes a query quadratic in its size.
#[derive(Default)]
pub(crate) struct Tables {
    /// [`Q::proven_extent`]'s keys.
    proven_extents: OnceCell<HashSet<crate::facts::Key>>,
    /// [`Q::strides_past_extent`]'s extents `E` of a subscript's `(E + 1)`.
    one_wider: OnceCell<HashSet<ValueId>>,
}

pub(crate) struct Q<'a> {
    pub(crate) f: &'a Function,
    pub(crate) facts: &'a FunctionFacts,
}

impl Q<'_> {
    pub(crate) fn op(&self, v: ValueId) -> &Op {
        &self.f.values[v].op
    }

    pub(crate) fn name(&self, i: &Index) -> String {
        self.name_of(i.root, 0)
            .unwrap_or_else(|| "index".to_string())
    }

    /// A local's name, or `gid.x` for a field of one.
    pub(crate) fn name_of(&self, v: ValueId, depth: usize) -> Option<String> {
        if depth > 4 {
            return None;
        }
        if let Some(n) = &self.f.values[v].name {
            return Some(n.clone());
        }
        match self.op(v) {
            Op::Use(x) | Op::Cast(x) => self.name_of(*x, depth + 1),
            Op::Field(b, f) => Some(format!("{}.{f}", self.name_of(*b, depth + 1)?)),
            Op::Param(n) => Some(self.f.params[*n].name.clone()),
            _ => None,
        }
    }

    /// The index's evidence, with its name filled in (`{text}`, the text of
    /// a label's span, is the caller's to fill).
    pub(crate) fn labels(&self, i: &Index) -> Vec<Evidence> {
        let name = self.name(i);
        i.evidence
            .iter()
            .map(|e| Evidence {
                span: e.span,
                message: e.message.replace("{name}", &name),
            })
            .collect()
    }

    pub(crate) fn effect(&self, v: ValueId) -> Option<Effect> {
        match self.op(v) {
            Op::Call(Callee::Method(m), _) => api::method_effect(m),
            Op::Call(Callee::Path(p), _) => api::path_effect(p),
            _ => None,
        }
    }

    /// The code proves `i` addresses pixels.
    pub(crate) fn is_pixel(&self, i: &Index) -> bool {
        i.pixel == Pixelness::Proven
            || self
                .facts
                .pixel_coordinates
                .contains(&self.facts.keys[i.root])
    }

    /// Only names say `i` (divided by `divisor`) is a pixel index: the
    /// index is named like a pixel coordinate and its extent like one.
    pub(crate) fn named_pixel(&self, i: &Index, divisor: Option<ValueId>) -> bool {
        let named = |v: ValueId| {
            self.f.values[crate::analysis::strip_use(self.f, v)]
                .name
                .clone()
                .or_else(|| match &self.f.values[v].op {
                    Op::Global(g) => g.rsplit("::").next().map(str::to_string),
                    Op::Field(_, n) => Some(n.clone()),
                    _ => None,
                })
        };
        named(i.root).is_some_and(|n| names::is_pixel_index_name(&n))
            && divisor
                .and_then(named)
                .is_some_and(|n| names::is_extent_name(&n))
    }

    /// The function walks a grid one wider than the extent of `divisor` (a
    /// subscript `y * (E + 1) + x`, with `E` that extent or a component of
    /// it): the (w + 1) × (h + 1) pixel corners, where no half belongs.
    pub(crate) fn strides_past_extent(&self, divisor: Option<ValueId>) -> bool {
        let Some(d) = divisor else {
            return false;
        };
        let one_wider = self
            .facts
            .tables
            .one_wider
            .get_or_init(|| self.one_wider_extents());
        one_wider.contains(&self.extent_base(d))
    }

    /// The value under conversions, fields, dereferences and reads.
    fn extent_base(&self, mut v: ValueId) -> ValueId {
        for _ in 0..4 {
            match self.op(v) {
                Op::Cast(x) | Op::Field(x, _) | Op::Unary(UnOp::Deref, x) | Op::Use(x) => v = *x,
                _ => break,
            }
        }
        v
    }

    /// The bases of every `E` in a factor `E + 1` of a product within six
    /// steps of a subscript, through sums, products and conversions.
    fn one_wider_extents(&self) -> HashSet<ValueId> {
        let mut out = HashSet::new();
        let mut one_wider = |factor: ValueId| {
            if let Op::Binary(BinOp::Add, e, one) = self.op(factor) {
                if matches!(self.op(*one), Op::Const(c) if *c == 1.0) {
                    out.insert(self.extent_base(*e));
                }
            }
        };
        for val in &self.f.values {
            let Op::Index(_, s) = val.op else {
                continue;
            };
            let mut stack = vec![(s, 0)];
            while let Some((v, depth)) = stack.pop() {
                if depth > 6 {
                    continue;
                }
                match self.op(v) {
                    Op::Binary(BinOp::Mul, a, b) => {
                        one_wider(*a);
                        one_wider(*b);
                        stack.extend([(*a, depth + 1), (*b, depth + 1)]);
                    }
                    Op::Binary(BinOp::Add, a, b) => {
                        stack.extend([(*a, depth + 1), (*b, depth + 1)])
                    }
                    Op::Cast(x) => stack.push((*x, depth + 1)),
                    _ => {}
                }
            }
        }
        out
    }

    /// The value feeds a periodic quantity: an angle (`* 360.0`, `* TAU`,
    /// `sin`) or a hue, where half a pixel changes nothing visible.
    pub(crate) fn periodic(&self, v: ValueId, depth: usize) -> bool {
        if depth > 6 || self.facts.users[v].is_empty() {
            return false;
        }
        // Every use: one term of a sum that is not an angle is no hue.
        self.facts.users[v].iter().all(|&u| {
            match (self.effect(u), self.op(u)) {
                (Some(Effect::Periodic), _) => return true,
                (Some(Effect::Hue), Op::Call(_, args)) => return args.first() == Some(&v),
                _ => {}
            }
            let other = match self.op(u) {
                Op::Binary(_, a, b) => Some(if *a == v { *b } else { *a }),
                _ => None,
            };
            match self.op(u) {
                Op::Binary(BinOp::Mul, ..) => {
                    let other = other.unwrap_or(v);
                    let angle = match self.op(other) {
                        Op::Const(c) => [360.0, std::f64::consts::TAU, std::f64::consts::PI]
                            .iter()
                            .any(|k| (c - k).abs() < 1e-3),
                        Op::Global(g) => {
                            let last = g.rsplit("::").next().unwrap_or(g);
                            matches!(last, "TAU" | "PI")
                        }
                        _ => false,
                    };
                    angle || self.periodic(u, depth + 1)
                }
                // `(u + 0.25) * TAU`, `u / 2.0`: still the same quantity.
                Op::Binary(BinOp::Add | BinOp::Sub | BinOp::Div, ..)
                    if other.is_some_and(|o| matches!(self.op(o), Op::Const(_))) =>
                {
                    self.periodic(u, depth + 1)
                }
                Op::Cast(_) | Op::Use(_) => self.periodic(u, depth + 1),
                _ => false,
            }
        })
    }

    /// A term added to the normalized value `v` (or to it scaled) that
    /// does not come from `root` alone: it may carry the half
    /// (`x / w + 0.5 / w`), so the mapping is not reported.
    pub(crate) fn compensated(&self, v: ValueId, root: ValueId, depth: usize) -> bool {
        let derived = self.derived_set(root);
        self.compensated_in(v, depth, &derived)
    }

    fn compensated_in(&self, v: ValueId, depth: usize, derived: &[bool]) -> bool {
        if depth > 8 {
            return false;
        }
        self.facts.users[v].iter().any(|&u| match self.op(u) {
            Op::Binary(BinOp::Add | BinOp::Sub, a, b) => {
                let other = if *a == v { *b } else { *a };
                // `s += x / w`: summed into an accumulator, not offset.
                let accumulated = matches!(
                    self.op(crate::analysis::strip_use(self.f, other)),
                    Op::Phi(ins) if ins.iter().any(|(_, x)| crate::analysis::strip_use(self.f, *x) == u)
                );
                !accumulated && (!derived[other] || self.compensated_in(u, depth + 1, derived))
            }
            // Scaled by a constant, the half is scaled with it.
            Op::Binary(BinOp::Mul | BinOp::Div, a, b) => {
                let other = if *a == v { *b } else { *a };
                self.const_of(other) && self.compensated_in(u, depth + 1, derived)
            }
            Op::Cast(_) | Op::Use(_) => self.compensated_in(u, depth + 1, derived),
            _ => false,
        })
    }

    /// The value of a constant, the one reader of constants the queries
    /// share: a literal through reads, conversions and negations, or a
    /// vector of one constant (`vec2(0.5, 0.5)`, `Vec2::splat(0.5)`,
    /// WGSL's `vec2<f32>(0.5)`, a splat of a scalar operand).
    pub(crate) fn constant(&self, v: ValueId) -> Option<f64> {
        match self.op(v) {
            Op::Const(c) => Some(*c),
            Op::Use(x) | Op::Cast(x) => self.constant(*x),
            Op::Unary(UnOp::Neg, x) => self.constant(*x).map(|c| -c),
            Op::Construct(parts) => self.one_constant(parts),
            Op::Call(_, parts)
                if matches!(self.effect(v), Some(Effect::Splat | Effect::VectorNew)) =>
            {
                self.one_constant(parts)
            }
            _ => None,
        }
    }

    /// The constant every one of `parts` is.
    fn one_constant(&self, parts: &[ValueId]) -> Option<f64> {
        let first = self.constant(*parts.first()?)?;
        parts[1..]
            .iter()
            .all(|p| self.constant(*p) == Some(first))
            .then_some(first)
    }

    /// `v` is a constant (see [`Q::constant`]).
    pub(crate) fn const_of(&self, v: ValueId) -> bool {
        self.constant(v).is_some()
    }

    /// Which values are computed from constants and `root` only, in one
    /// pass over the function (operands come before their users; a phi
    /// is not).
    pub(crate) fn derived_set(&self, root: ValueId) -> Vec<bool> {
        let mut d = vec![false; self.f.values.len()];
        for (id, val) in self.f.values.iter().enumerate() {
            let known = |x: ValueId| x < id && d[x];
            d[id] = id == root
                || match &val.op {
                    Op::Const(_) => true,
                    Op::Use(x) | Op::Cast(x) | Op::Unary(UnOp::Neg, x) => known(*x),
                    Op::Binary(_, a, b) => known(*a) && known(*b),
                    // WGSL's splat of a scalar operand (`uv * 2.0 - 1.0`).
                    Op::Construct(parts) => !parts.is_empty() && parts.iter().all(|p| known(*p)),
                    // `sx - sx.floor()`: the fraction of the value itself.
                    Op::Call(_, args) => {
                        matches!(
                            self.effect(id),
                            Some(
                                Effect::Floor
                                    | Effect::Ceil
                                    | Effect::Round
                                    | Effect::Trunc
                                    | Effect::FractTrunc
                                    | Effect::FractFloor
                            )
                        ) && args.iter().all(|a| known(*a))
                    }
                    _ => false,
                };
        }
        d
    }

    /// `v` is computed from constants and `root` only.
    pub(crate) fn derived_from(&self, v: ValueId, root: ValueId, depth: usize) -> bool {
        if v == root {
            return true;
        }
        if depth > 12 {
            return false;
        }
        match self.op(v) {
            Op::Const(_) => true,
            Op::Use(x) | Op::Cast(x) | Op::Unary(UnOp::Neg, x) => {
                self.derived_from(*x, root, depth + 1)
            }
            Op::Binary(_, a, b) => {
                self.derived_from(*a, root, depth + 1) && self.derived_from(*b, root, depth + 1)
            }
            _ => false,
        }
    }

    /// The value, converted to an integer, subscripts a buffer or reads a
    /// pixel: it picks a pixel of another grid (nearest-neighbour
    /// resampling).
    pub(crate) fn picks_a_pixel(&self, v: ValueId, depth: usize) -> bool {
        if depth > 8 {
            return false;
        }
        self.facts.users[v].iter().any(|&u| match self.op(u) {
            Op::Index(_, i) if *i == v => !self.f.values[v].ty.is_float(),
            Op::Cast(_)
            | Op::Use(_)
            | Op::Binary(BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div, ..) => {
                self.picks_a_pixel(u, depth + 1)
            }
            Op::Call(..) => match self.effect(u) {
                Some(
                    Effect::Floor
                    | Effect::Round
                    | Effect::Trunc
                    | Effect::Min
                    | Effect::Clamp
                    | Effect::Convert
                    | Effect::Unwrap,
                ) => self.picks_a_pixel(u, depth + 1),
                Some(Effect::Load) => true,
                _ => false,
            },
            _ => false,
        })
    }

    /// Keys of the values the function compares with zero (`<`, `<=`,
    /// `>`, `>=`, a sign test): code that handles negatives itself.
    pub(crate) fn zero_tested(&self) -> std::collections::HashSet<crate::facts::Key> {
        let mut out = std::collections::HashSet::new();
        for val in &self.f.values {
            match &val.op {
                Op::Binary(BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge, l, r) => {
                    for (x, zero) in [(*l, *r), (*r, *l)] {
                        if self.constant(zero) == Some(0.0) {
                            out.insert(self.facts.keys[x]);
                        }
                    }
                }
                Op::Call(Callee::Method(m), args)
                    if matches!(api::method_effect(m), Some(Effect::SignTest { .. })) =>
                {
                    out.extend(args.first().map(|a| self.facts.keys[*a]));
                }
                _ => {}
            }
        }
        out
    }

    /// Where `v` (through conversions and arithmetic) is used as a
    /// coordinate: a subscript, a pixel or texel read or write, a sample.
    pub(crate) fn coordinate_use(&self, v: ValueId, depth: usize) -> Option<ValueId> {
        if depth > 8 {
            return None;
        }
        self.facts.users[v].iter().find_map(|&u| match self.op(u) {
            Op::Index(_, i) if *i == v => Some(u),
            Op::Use(_)
            | Op::Cast(_)
            | Op::Field(..)
            | Op::Construct(_)
            | Op::Binary(
                BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div | BinOp::Rem | BinOp::BitAnd,
                ..,
            ) => self.coordinate_use(u, depth + 1),
            Op::Call(callee, args) => match self.effect(u) {
                Some(Effect::Load | Effect::Store | Effect::Sample) => {
                    // The coordinate arguments, not the image or the colour.
                    let at = args.iter().position(|a| *a == v);
                    let coordinate = match (callee, self.effect(u)) {
                        (Callee::Method(_), _) => matches!(at, Some(1 | 2)),
                        (_, Some(Effect::Sample)) => at == Some(2),
                        _ => at == Some(1),
                    };
                    coordinate.then_some(u)
                }
                Some(
                    Effect::Floor
                    | Effect::Round
                    | Effect::RemEuclid
                    | Effect::Min
                    | Effect::Convert
                    | Effect::Unwrap
                    | Effect::VectorNew,
                ) => self.coordinate_use(u, depth + 1),
                _ => None,
            },
            _ => None,
        })
    }

    /// The indices normalized at `+ 1` too (`(x + 1) / w` beside `x / w`:
    /// the two edges of a cell), once per function.
    pub(crate) fn far_edges(&self) -> std::collections::HashSet<ValueId> {
        self.facts
            .facts
            .iter()
            .filter_map(|f| match f {
                Fact::Normalized { index, .. } if index.offset == Offset::Exact(1.0) => {
                    Some(index.root)
                }
                _ => None,
            })
            .collect()
    }
}

/// A divisor or factor `E - 1`: the extent `E`, and how the fix turns it
/// into `E`.
#[derive(Clone, Debug)]
pub(crate) struct MinusOne {
    /// The value `E`.
    pub(crate) extent: ValueId,
    /// The span whose text becomes `E`'s text (the `E - 1` itself, or the
    /// read of a local holding it); `None` when no plain edit does it
    /// (a `let` that converts its minus one).
    pub(crate) edit: Option<MinusOneEdit>,
}

impl Q<'_> {
    /// `E - 1`, `(E - 1) as f32`, `f32(E) - 1.0`, `vec2<f32>(dims - 1u)`,
    /// or a local holding `E - 1` (`let wm1 = w - 1`).
    pub(crate) fn minus_one(&self, d: ValueId) -> Option<MinusOne> {
        let mut v = d;
        let mut read: Option<ValueId> = None;
        let mut converted_after_read = false;
        for _ in 0..8 {
            match self.op(v) {
                Op::Cast(x) | Op::Unary(UnOp::Deref, x) => {
                    converted_after_read |= read.is_some();
                    v = *x;
                }
                Op::Call(_, args)
                    if matches!(self.effect(v), Some(Effect::Convert | Effect::Unwrap))
                        && !args.is_empty() =>
                {
                    converted_after_read |= read.is_some();
                    v = args[0];
                }
                Op::Use(x) => {
                    read.get_or_insert(v);
                    v = *x;
                }
                Op::Binary(BinOp::Sub, e, one) if self.is_one(*one) => {
                    let e = *e;
                    let edit = match read {
                        None => Some(MinusOneEdit::Sub(self.f.values[v].span)),
                        Some(r) if !converted_after_read && self.is_atom(e) => {
                            Some(MinusOneEdit::Read {
                                read: self.f.values[r].span,
                                extent: self.f.values[e].span,
                            })
                        }
                        Some(_) => None,
                    };
                    return Some(MinusOne { extent: e, edit });
                }
                _ => return None,
            }
        }
        None
    }

    /// An integer parameter named like a pixel coordinate (`fn f(x: u32,
    /// width: u32)`), read at `v` (converted or not): nothing but its name
    /// says it is a pixel index, so findings on it get no safe fix.
    pub(crate) fn named_parameter_index(&self, v: ValueId) -> Option<Index> {
        let mut x = v;
        let mut float = false;
        for _ in 0..4 {
            match self.op(x) {
                Op::Cast(y) => {
                    float |= self.f.values[x].ty.is_float();
                    x = *y;
                }
                Op::Use(y) | Op::Unary(UnOp::Deref, y) => x = *y,
                _ => break,
            }
        }
        let Op::Param(n) = self.op(x) else {
            return None;
        };
        let p = &self.f.params[*n];
        if !p.ty.is_int()
            || !names::is_pixel_index_name(&p.name)
            || names::is_counter_name(&p.name)
            || !matches!(self.facts.facts[x], Fact::Unknown)
        {
            return None;
        }
        Some(Index {
            extent: None,
            offset: Offset::Exact(0.0),
            root: x,
            float,
            width: p.ty.width.max(1),
            pixel: Pixelness::Counter,
            evidence: vec![Evidence {
                span: p.span,
                message: format!(
                    "`{}` is an integer parameter named like a pixel coordinate",
                    p.name
                ),
            }],
        })
    }

    /// `1`, `1.0`, `1u`, a splat of ones.
    pub(crate) fn is_one(&self, v: ValueId) -> bool {
        match self.op(v) {
            Op::Const(c) => *c == 1.0,
            Op::Use(x) | Op::Cast(x) => self.is_one(*x),
            Op::Construct(parts) => !parts.is_empty() && parts.iter().all(|p| self.is_one(*p)),
            Op::Global(g) => g.ends_with("::ONE"),
            Op::Call(_, args) if self.effect(v) == Some(Effect::Splat) => {
                args.len() == 1 && self.is_one(args[0])
            }
            _ => false,
        }
    }

    /// A value whose text can stand alone in place of `E - 1`: a local, a
    /// field, a call, a constant.
    pub(crate) fn is_atom(&self, v: ValueId) -> bool {
        matches!(
            self.op(v),
            Op::Use(_) | Op::Param(_) | Op::Global(_) | Op::Field(..) | Op::Call(..) | Op::Const(_)
        )
    }

    /// The names an extent goes by, for the weak priors: the local's name,
    /// the fields read (`params.resolution.x`: `resolution`), a constant's
    /// last segment.
    pub(crate) fn extent_names(&self, v: ValueId) -> Vec<String> {
        let mut out = Vec::new();
        let mut v = v;
        for _ in 0..6 {
            if let Some(n) = &self.f.values[v].name {
                out.push(n.clone());
            }
            match self.op(v) {
                Op::Use(x) | Op::Cast(x) | Op::Unary(UnOp::Deref, x) | Op::Index(x, _) => v = *x,
                Op::Field(b, name) => {
                    if !is_axis_component(name) {
                        out.push(name.clone());
                    }
                    v = *b;
                }
                Op::Param(n) => {
                    out.push(self.f.params[*n].name.clone());
                    break;
                }
                Op::Global(g) => {
                    out.push(g.rsplit("::").next().unwrap_or(g).to_string());
                    break;
                }
                _ => break,
            }
        }
        out
    }

    /// The code gives `key` the role of an extent: an image or texture
    /// dimension, or the end of a loop over pixels.
    pub(crate) fn proven_extent(&self, key: crate::facts::Key) -> bool {
        self.facts.api_extents.contains(&key)
            || self
                .facts
                .tables
                .proven_extents
                .get_or_init(|| {
                    self.facts
                        .facts
                        .iter()
                        .filter_map(|f| match f {
                            Fact::Index(i) if self.is_pixel(i) => i.extent,
                            _ => None,
                        })
                        .collect()
                })
                .contains(&key)
    }
}

fn is_axis_component(name: &str) -> bool {
    matches!(name, "x" | "y" | "z" | "0" | "1" | "2" | "xy" | "zw")
}
