//! `double-half-offset`: `+ 0.5` added to a value that is already at pixel
//! centers: an integer converted to float that already got its `+ 0.5`
//! (directly, through a helper's summary or from every caller), a
//! fragment's `@builtin(position)`, or a scaled index whose base already
//! holds half a pixel delta (RTIOW v4's `pixel00_loc`).

use super::{Finding, FixPlan, Q};
use crate::analysis::{strip_use, ModuleFacts};
use crate::api::{self, Effect};
use crate::facts::{Evidence, Fact, Key, Offset};
use crate::ir::*;
use std::collections::HashSet;

/// Where a sum lies against the paths from its base: see
/// [`Q::paths_around`].
#[derive(Default)]
struct Paths {
    conditional: bool,
    stagger: bool,
}

/// `double-half-offset`: a second half-pixel offset, decided by value.
pub fn double_half_offset(m: &Module, facts: &ModuleFacts) -> Vec<Finding> {
    let mut out = Vec::new();
    let gathering = gathering_params(m, facts);
    for (f, ff) in m.functions.iter().zip(&facts.functions) {
        let q = Q { f, facts: ff };
        let mut twins: Option<HashSet<Key>> = None;
        for block in &f.blocks {
            for &v in &block.values {
                let Op::Binary(BinOp::Add, l, r) = *q.op(v) else {
                    continue;
                };
                let (base, half) = if q.is_half(r) {
                    (l, r)
                } else if q.is_half(l) {
                    (r, l)
                } else {
                    continue;
                };
                let (evidence, on_base) = match q.carries_half(base, 0) {
                    Some(e) => (e, false),
                    None => match q.base_carries_half(v, base) {
                        Some(e) => (e, true),
                        None => continue,
                    },
                };
                let twins = twins.get_or_insert_with(|| q.minus_half_keys());
                if twins.contains(&ff.keys[strip_use(f, base)])
                    || q.gathers_at(v, &gathering, 0)
                    || q.merged_with_base(v, base)
                    || (!on_base && q.interval_end(v, 0))
                {
                    continue;
                }
                let paths = q.paths_around(v, base);
                if paths.stagger {
                    continue;
                }
                let mut finding = q.double_half_finding(v, base, half, evidence, on_base);
                if !on_base && q.centered_here(base, 0) {
                    // Both halves written in one function: the second may
                    // be meant as the pixel's far edge (`c + 0.5` of the
                    // box `[c - 0.5, c + 0.5]`), which no code here says.
                    finding.fix_is_safe = false;
                    finding.notes.push(
                        "both offsets are added in this function; if the second is meant as the pixel's right or bottom edge, keep it".to_string(),
                    );
                } else if paths.conditional {
                    // Some paths from the center skip the half: dropping it
                    // changes only the others, which the code may mean.
                    finding.fix_is_safe = false;
                    finding.notes.push(
                        "the offset is added on some paths only; removing it changes what those paths compute".to_string(),
                    );
                }
                out.push(finding);
            }
        }
    }
    out
}

/// Per function, per parameter: the parameter reaches a `textureGather`
/// coordinate, in the function or through the helpers it is passed to. A
/// corner passed to a gathering helper is the gather's point, as it is
/// when the gather is written in place.
fn gathering_params(m: &Module, facts: &ModuleFacts) -> Vec<Vec<bool>> {
    let mut gathering: Vec<Vec<bool>> = m
        .functions
        .iter()
        .map(|f| vec![false; f.params.len()])
        .collect();
    let gathers = m.functions.iter().any(|f| {
        f.values
            .iter()
            .any(|v| matches!(&v.op, Op::Call(Callee::Path(p), _) if api::is_gather(p)))
    });
    if !gathers {
        return gathering;
    }
    // Helpers of helpers: a round per level, as far as calls nest.
    for _ in 0..m.functions.len().min(8) {
        let mut changed = false;
        for (g, (f, ff)) in m.functions.iter().zip(&facts.functions).enumerate() {
            let q = Q { f, facts: ff };
            for (v, val) in f.values.iter().enumerate() {
                if let Op::Param(n) = val.op {
                    if n < gathering[g].len() && !gathering[g][n] && q.gathers_at(v, &gathering, 0)
                    {
                        gathering[g][n] = true;
                        changed = true;
                    }
                }
            }
        }
        if !changed {
            break;
        }
    }
    gathering
}

impl Q<'_> {
    /// `0.5`, `Vec2::splat(0.5)`, `vec2(0.5, 0.5)`, `vec2<f32>(0.5)`.
    fn is_half(&self, v: ValueId) -> bool {
        self.constant(v) == Some(0.5)
    }

    /// Why `v` is already at pixel centers: an integer (converted to
    /// float) that got `+ 0.5`, a fragment position or its `x`/`y`/`xy`,
    /// whole pixels away from either, or a vector of them.
    fn carries_half(&self, v: ValueId, depth: usize) -> Option<Evidence> {
        if depth > 8 {
            return None;
        }
        let f = self.f;
        let v = strip_use(f, v);
        if let Fact::Index(i) = &self.facts.facts[v] {
            let centered = i.float
                && matches!(i.offset, Offset::Exact(c) if (c - 0.5).fract() == 0.0 && c > 0.0);
            if centered {
                return Some(self.center_evidence(v));
            }
        }
        match self.op(v) {
            Op::Param(n) => {
                let p = &f.params[*n];
                (p.builtin == Some(Builtin::FragPosition)).then(|| Evidence {
                    span: p.span,
                    message: format!(
                        "`{}` is the fragment position, already at pixel centers",
                        p.name
                    ),
                })
            }
            // A conversion to an integer drops the half.
            Op::Cast(x) if f.values[v].ty.is_float() && !f.values[*x].ty.is_int() => {
                self.carries_half(*x, depth + 1)
            }
            Op::Field(x, comp) if matches!(comp.as_str(), "x" | "y" | "xy") => {
                self.carries_half(*x, depth + 1)
            }
            Op::Binary(op @ (BinOp::Add | BinOp::Sub), a, b) => {
                let (a, b) = (*a, *b);
                if *op == BinOp::Add {
                    for (x, h) in [(a, b), (b, a)] {
                        if self.is_half(h) && self.integer_as_float(x) {
                            return Some(self.center_evidence(v));
                        }
                    }
                }
                // Whole-pixel steps keep a center a center.
                let whole = |x: ValueId| self.constant(x).is_some_and(|c| c.fract() == 0.0);
                if whole(b) {
                    self.carries_half(a, depth + 1)
                } else if *op == BinOp::Add && whole(a) {
                    self.carries_half(b, depth + 1)
                } else {
                    None
                }
            }
            Op::Construct(parts) | Op::Call(_, parts)
                if parts.len() >= 2
                    && (matches!(self.op(v), Op::Construct(_))
                        || self.effect(v) == Some(Effect::VectorNew)) =>
            {
                let first = self.carries_half(parts[0], depth + 1)?;
                self.carries_half(parts[1], depth + 1)?;
                Some(first)
            }
            _ => None,
        }
    }

    /// The label of a value that is a pixel center: where its half was
    /// added, or the parameter every caller passes a center.
    fn center_evidence(&self, v: ValueId) -> Evidence {
        match self.op(v) {
            Op::Param(n) => Evidence {
                span: self.f.params[*n].span,
                message: format!(
                    "every call passes `{}` a pixel center",
                    self.f.params[*n].name
                ),
            },
            Op::Call(Callee::Local(_), _) => Evidence {
                span: self.f.values[v].span,
                message: "`{text}` returns the pixel center".to_string(),
            },
            _ => Evidence {
                span: self.f.values[v].span,
                message: "`{text}` already is the pixel center".to_string(),
            },
        }
    }

    /// A hex or brick stagger spelled as one expression: the sum (or a
    /// value computed from it, a closure returning it) is merged with the
    /// unshifted base by a phi or a call: `if odd { c + 0.5 } else { c }`,
    /// `select(c, c + 0.5, odd)`, `odd.then(|| c + 0.5).unwrap_or(c)`,
    /// `if odd { (c + 0.5) / w } else { c / w }`. No value gets the
    /// offset twice; half the cells get it once.
    fn merged_with_base(&self, add: ValueId, base: ValueId) -> bool {
        let key = self.facts.keys[strip_use(self.f, base)];
        let mut frontier = vec![add];
        for _ in 0..6 {
            let mut next = Vec::new();
            for d in frontier {
                for &u in &self.facts.users[d] {
                    let op = self.op(u);
                    let merged = match op {
                        Op::Phi(ins) => ins
                            .iter()
                            .any(|&(_, x)| x != d && self.mentions(x, key, add, 0)),
                        // A vector's parts are no alternatives.
                        Op::Call(_, args)
                            if !matches!(
                                self.effect(u),
                                Some(Effect::VectorNew | Effect::Splat)
                            ) =>
                        {
                            args.iter()
                                .any(|&a| a != d && self.mentions(a, key, add, 0))
                        }
                        _ => false,
                    };
                    if merged {
                        return true;
                    }
                    if matches!(
                        op,
                        Op::Use(_)
                            | Op::Cast(_)
                            | Op::Unary(..)
                            | Op::Binary(..)
                            | Op::Lambda(_)
                            | Op::Call(..)
                    ) {
                        next.push(u);
                    }
                }
            }
            frontier = next;
        }
        false
    }

    /// `v` is the value of `key` or computed from it (not through the sum
    /// `add`): `c`, `c / w`.
    fn mentions(&self, v: ValueId, key: Key, add: ValueId, depth: usize) -> bool {
        let v = strip_use(self.f, v);
        if v == add || depth > 4 {
            return false;
        }
        if self.facts.keys[v] == key {
            return true;
        }
        match self.op(v) {
            Op::Cast(x) | Op::Unary(_, x) => self.mentions(*x, key, add, depth + 1),
            Op::Binary(_, a, b) => {
                self.mentions(*a, key, add, depth + 1) || self.mentions(*b, key, add, depth + 1)
            }
            _ => false,
        }
    }

    /// Where the sum is, against the paths from its base's definition:
    /// `conditional` when a path from there returns without passing the
    /// sum's block (a branch, an early return, a loop that may not run);
    /// `stagger` when such a path also reads the unshifted base, as a hex
    /// or brick stagger does (`if odd { c.x += 0.5; }`, `if odd { return
    /// (c + 0.5) / w; } c / w`).
    fn paths_around(&self, add: ValueId, base: ValueId) -> Paths {
        let f = self.f;
        let root = self.root_of(base);
        let (from, at) = (f.values[root].block, f.values[add].block);
        let mut paths = Paths::default();
        if from == at {
            return paths;
        }
        let mut reach = vec![false; f.blocks.len()];
        reach[from] = true;
        let mut stack = vec![from];
        while let Some(b) = stack.pop() {
            let t = &f.blocks[b].terminator;
            paths.conditional |= matches!(t, Terminator::Return(_));
            for s in t.successors() {
                if s != at && !reach[s] {
                    reach[s] = true;
                    stack.push(s);
                }
            }
        }
        // Reads of the base on those paths, after the point where they part.
        let mut reads = vec![root];
        let mut seen = HashSet::new();
        while let Some(r) = reads.pop() {
            if !seen.insert(r) || seen.len() > 256 {
                continue;
            }
            for &u in &self.facts.users[r] {
                if matches!(self.op(u), Op::Use(_)) {
                    reads.push(u);
                    continue;
                }
                let b = f.values[u].block;
                if u != add && reach[b] && !self.dominates(b, at) {
                    paths.stagger = true;
                    return paths;
                }
            }
        }
        paths
    }

    /// The value a base reads: through uses, field reads, casts, derefs.
    fn root_of(&self, v: ValueId) -> ValueId {
        let mut v = strip_use(self.f, v);
        for _ in 0..8 {
            match *self.op(v) {
                Op::Field(x, _) | Op::Cast(x) | Op::Unary(UnOp::Deref, x) => {
                    v = strip_use(self.f, x)
                }
                _ => break,
            }
        }
        v
    }

    /// Block `a` dominates block `b`.
    fn dominates(&self, a: BlockId, mut b: BlockId) -> bool {
        let idom = &self.facts.idom;
        for _ in 0..10_000 {
            if a == b {
                return true;
            }
            match idom.get(b) {
                Some(&d) if d != b => b = d,
                _ => return false,
            }
        }
        false
    }

    /// A pixel index (or a pixel parameter) converted to float; a computed
    /// integer such as `(x * 2) as f32`, a block's first pixel, is not.
    fn integer_as_float(&self, v: ValueId) -> bool {
        let v = strip_use(self.f, v);
        if matches!(&self.facts.facts[v], Fact::Index(i) if i.float && i.offset == Offset::Exact(0.0))
        {
            return true;
        }
        // `Vec2::new(x as f32, y as f32)`: a vector of converted indices.
        if let Op::Construct(parts) | Op::Call(_, parts) = self.op(v) {
            if parts.len() >= 2
                && (matches!(self.op(v), Op::Construct(_))
                    || self.effect(v) == Some(Effect::VectorNew))
            {
                return parts.iter().all(|&p| self.integer_as_float(p));
            }
        }
        let converted = match self.op(v) {
            Op::Cast(x) => Some(*x),
            Op::Call(_, args) if self.effect(v) == Some(Effect::Convert) => args.first().copied(),
            _ => None,
        };
        self.f.values[v].ty.is_float() && converted.is_some_and(|x| self.pixel_integer(x, 0))
    }

    /// An integer that counts pixels: an index, a parameter or a field of
    /// one (`pixel.x`, `p.0`), or whole pixels from one (`x0 + x`,
    /// `width - 1 - x`); not a multiple or a shift of an index (`x * 2`,
    /// a block's first pixel).
    fn pixel_integer(&self, x: ValueId, depth: usize) -> bool {
        let x = strip_use(self.f, x);
        if depth > 6 {
            return false;
        }
        if matches!(&self.facts.facts[x], Fact::Index(i) if !i.float) {
            return true;
        }
        let ty = self.f.values[x].ty;
        match *self.op(x) {
            // A field of a struct or tuple the front end cannot type.
            Op::Field(a, _) => !ty.is_float() && self.of_param(a, depth + 1),
            _ if !ty.is_int() => false,
            Op::Param(_) => true,
            Op::Binary(BinOp::Add | BinOp::Sub, a, b) => {
                (self.pixel_integer(a, depth + 1) && self.whole(b, depth + 1))
                    || (self.whole(a, depth + 1) && self.pixel_integer(b, depth + 1))
            }
            _ => false,
        }
    }

    /// A parameter, through derefs and field reads (`&Px`, `self.pos`).
    fn of_param(&self, v: ValueId, depth: usize) -> bool {
        let v = strip_use(self.f, v);
        depth <= 6
            && match *self.op(v) {
                Op::Param(_) => true,
                Op::Unary(UnOp::Deref, a) | Op::Field(a, _) => self.of_param(a, depth + 1),
                _ => false,
            }
    }

    /// A whole number of pixels: a pixel integer, an integer constant, a
    /// global, or a sum or difference of them (`width - 1`).
    fn whole(&self, x: ValueId, depth: usize) -> bool {
        let x = strip_use(self.f, x);
        if depth > 6 {
            return false;
        }
        if self.constant(x).is_some_and(|c| c.fract() == 0.0) || self.pixel_integer(x, depth) {
            return true;
        }
        match *self.op(x) {
            Op::Global(_) => self.f.values[x].ty.is_int(),
            Op::Binary(BinOp::Add | BinOp::Sub, a, b) => {
                self.whole(a, depth + 1) && self.whole(b, depth + 1)
            }
            _ => false,
        }
    }

    /// RTIOW v4's camera with v3's loop: `(i as f64 + 0.5) * du` added to
    /// a base `pixel00_loc` that already holds `0.5 * (du + dv)`. By value:
    /// the half in the base must be of the step `du` that scales the
    /// index, added with the same sign; half of another delta (a map's
    /// size, a viewport, a margin) or `upper_left - 0.5 * du` is no
    /// second half step.
    fn base_carries_half(&self, add: ValueId, base: ValueId) -> Option<Evidence> {
        if !self.integer_as_float(base) {
            return None;
        }
        let f = self.f;
        let mut up = add;
        for _ in 0..4 {
            match &self.facts.users[up] {
                [u] if matches!(self.op(*u), Op::Cast(_) | Op::Use(_)) => up = *u,
                _ => break,
            }
        }
        let (product, step) = self.facts.users[up]
            .iter()
            .find_map(|&u| match *self.op(u) {
                Op::Binary(BinOp::Mul, a, b) => Some((u, if a == up { b } else { a })),
                _ => None,
            })?;
        let step = self.facts.keys[strip_use(f, step)];
        // The sums the scaled index is a term of, and its sign in them.
        let (mut term, mut sign) = (product, 1.0);
        for _ in 0..8 {
            let sum = *self.facts.users[term].iter().find(|u| {
                matches!(
                    self.op(**u),
                    Op::Binary(BinOp::Add | BinOp::Sub, ..) | Op::Use(_)
                )
            })?;
            if let Op::Binary(op, a, b) = *self.op(sum) {
                let minus = if op == BinOp::Sub { -1.0 } else { 1.0 };
                let (other, other_sign) = if a == term {
                    (b, minus)
                } else {
                    sign *= minus;
                    (a, 1.0)
                };
                let def = strip_use(f, other);
                if def != other && self.holds_half_delta(def, step, other_sign * sign, 0) {
                    let name = f.values[other]
                        .name
                        .clone()
                        .or_else(|| f.values[def].name.clone())
                        .unwrap_or_else(|| "the base".to_string());
                    return Some(Evidence {
                        span: f.values[def].span,
                        message: format!("`{name}` already includes half a pixel here"),
                    });
                }
            }
            term = sum;
        }
        None
    }

    /// A sum with a term `0.5 * d`, `d * 0.5` or `d / 2.0` where `d` has
    /// the term `step`, the whole with `sign` (the scaled index's sign).
    fn holds_half_delta(&self, v: ValueId, step: Key, sign: f64, depth: usize) -> bool {
        if depth > 8 {
            return false;
        }
        let f = self.f;
        match *self.op(v) {
            Op::Binary(op @ (BinOp::Add | BinOp::Sub), a, b) => {
                let minus = if op == BinOp::Sub { -sign } else { sign };
                self.holds_half_delta(strip_use(f, a), step, sign, depth + 1)
                    || self.holds_half_delta(strip_use(f, b), step, minus, depth + 1)
            }
            Op::Binary(BinOp::Mul, a, b) if sign > 0.0 => {
                (self.is_half(a) && self.has_term(b, step, 1.0, 0))
                    || (self.is_half(b) && self.has_term(a, step, 1.0, 0))
            }
            Op::Binary(BinOp::Div, a, b) if sign > 0.0 => {
                self.constant(b) == Some(2.0) && self.has_term(a, step, 1.0, 0)
            }
            _ => false,
        }
    }

    /// `v` is `step`, or a sum with `step` as a term of `sign`.
    fn has_term(&self, v: ValueId, step: Key, sign: f64, depth: usize) -> bool {
        let v = strip_use(self.f, v);
        if self.facts.keys[v] == step {
            return sign > 0.0;
        }
        if depth > 8 {
            return false;
        }
        match *self.op(v) {
            Op::Binary(BinOp::Add, a, b) => {
                self.has_term(a, step, sign, depth + 1) || self.has_term(b, step, sign, depth + 1)
            }
            Op::Binary(BinOp::Sub, a, b) => {
                self.has_term(a, step, sign, depth + 1) || self.has_term(b, step, -sign, depth + 1)
            }
            _ => false,
        }
    }

    /// `textureGather(…, (center + 0.5) / dims)`: a gather reads the 2×2
    /// texels around a corner, so the corner is the point; so is a corner
    /// passed as a parameter that reaches a gather (`gathering`).
    fn gathers_at(&self, v: ValueId, gathering: &[Vec<bool>], depth: usize) -> bool {
        if depth > 8 {
            return false;
        }
        self.facts.users[v].iter().any(|&u| match self.op(u) {
            Op::Cast(_) | Op::Use(_) | Op::Binary(BinOp::Mul | BinOp::Div, ..) => {
                self.gathers_at(u, gathering, depth + 1)
            }
            Op::Call(Callee::Path(p), _) => api::is_gather(p),
            Op::Call(callee, args) => {
                let g = match callee {
                    Callee::Local(g) => Some(*g),
                    Callee::Method(_) => self.f.method_target(u),
                    _ => None,
                };
                g.and_then(|g| gathering.get(g)).is_some_and(|params| {
                    args.iter()
                        .zip(params)
                        .any(|(&a, &gathers)| gathers && a == v)
                })
            }
            _ => false,
        })
    }

    /// The sum is an end of an interval: compared (`p < c + 0.5`), a
    /// range's end, clipped by `min`/`max` or a `clamp`'s bound. Half a
    /// pixel from a center is then the pixel's edge (its right or bottom
    /// side, a coverage box), not a second center offset.
    fn interval_end(&self, v: ValueId, depth: usize) -> bool {
        if depth > 4 {
            return false;
        }
        self.facts.users[v].iter().any(|&u| match self.op(u) {
            Op::Use(_) => self.interval_end(u, depth + 1),
            Op::Cast(_) if self.f.values[u].ty.is_float() => self.interval_end(u, depth + 1),
            Op::Binary(BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge, ..) => true,
            Op::Range { .. } => true,
            Op::Call(_, args) => match self.effect(u) {
                Some(Effect::Min | Effect::Max) => true,
                Some(Effect::Clamp) => args.iter().skip(1).any(|&a| a == v),
                _ => false,
            },
            _ => false,
        })
    }

    /// The keys of every `c` in a `c - 0.5` of the function: `c - 0.5`
    /// beside `c + 0.5` are the two edges of the pixel around its center,
    /// not a second offset. By value: a `c - 0.5` on another `c` (a
    /// shadowing `let`) says nothing of this one.
    fn minus_half_keys(&self) -> HashSet<Key> {
        self.f
            .values
            .iter()
            .filter_map(|val| match val.op {
                Op::Binary(BinOp::Sub, l, r) if self.is_half(r) => {
                    Some(self.facts.keys[strip_use(self.f, l)])
                }
                _ => None,
            })
            .collect()
    }

    /// The base's own half is added in this function: `base` is (a read
    /// of) a sum with `0.5`, whole pixels from it, or a vector of such.
    fn centered_here(&self, base: ValueId, depth: usize) -> bool {
        if depth > 8 {
            return false;
        }
        let v = strip_use(self.f, base);
        match self.op(v) {
            Op::Binary(BinOp::Add, a, b) => {
                self.is_half(*a)
                    || self.is_half(*b)
                    || self.centered_here(*a, depth + 1)
                    || self.centered_here(*b, depth + 1)
            }
            Op::Binary(BinOp::Sub, a, _) | Op::Cast(a) => self.centered_here(*a, depth + 1),
            _ => false,
        }
    }

    fn double_half_finding(
        &self,
        add: ValueId,
        base: ValueId,
        half: ValueId,
        evidence: Evidence,
        on_base: bool,
    ) -> Finding {
        let f = self.f;
        let (sum, keep) = (f.values[add].span, f.values[base].span);
        // A WGSL `let` operand's span is its definition: then its name.
        let base_text = match &f.values[base].name {
            Some(name) if !sum.contains(keep) => name.clone(),
            _ => super::text_of(keep),
        };
        let message = if on_base {
            format!(
                "`{}` gets a half-pixel offset on top of a base that already holds one",
                super::text_of(sum)
            )
        } else {
            format!("`{base_text}` is already at pixel centers; adding 0.5 again moves it to a pixel corner")
        };
        let half = f.values[half].span;
        let fix = sum
            .contains(half)
            .then_some(FixPlan::DropSecondHalf { sum, half });
        Finding {
            rule: "double-half-offset",
            message,
            primary: sum,
            primary_label: "the second half-pixel offset".to_string(),
            labels: vec![evidence],
            notes: vec![
                "pixel `i` has its center at `i + 0.5`; `i + 1.0` is the corner it shares with pixel `i + 1`, so every sample lands between four pixels".to_string(),
            ],
            fix,
            fix_is_safe: true,
        }
    }
}
