//! `truncating-coordinate-cast`: a float coordinate that can be negative
//! converted to an integer coordinate by truncation toward zero.

use super::{Finding, FixPlan, Q};
use crate::analysis::{strip_use, ModuleFacts};
use crate::api::Effect;
use crate::facts::{Evidence, Fact, Key};
use crate::ir::*;
use crate::names;
use std::collections::HashSet;

const NOTE: &str = "cell `i` covers `[i, i + 1)`: -0.25 lies in cell -1 but truncates to cell 0, so cell 0 covers twice its share of space; `floor` keeps every cell the same size";

/// `truncating-coordinate-cast`: `x as i32` (`i32(x)`, `x.as_ivec2()`, and
/// through an explicit `trunc`) where the interval of `x` says it can be
/// negative and the integer is then used as a coordinate: wrapped (`%`,
/// `rem_euclid`, `& mask`) or read from a texture.
pub fn truncating_coordinate_cast(m: &Module, facts: &ModuleFacts) -> Vec<Finding> {
    let mut out = Vec::new();
    let callees = Callees {
        m,
        facts,
        clipped: Default::default(),
        truncating: Default::default(),
        wrapping: Default::default(),
    };
    for (f, ff) in m.functions.iter().zip(&facts.functions) {
        let q = Q { f, facts: ff };
        // Built once per function, on the first cast that needs it.
        let zero_tested = std::cell::OnceCell::new();
        // The casts no other form reports, by the key of what they truncate.
        let mut unreported: Vec<(Key, ValueId, ValueId)> = Vec::new();
        // Calls of helpers that truncate their argument (`ipart(y)`).
        let mut helper_calls: Vec<(ValueId, ValueId, FunctionId)> = Vec::new();
        for block in &f.blocks {
            for &v in &block.values {
                if let Op::Call(Callee::Local(h), args) = &f.values[v].op {
                    if let (Some(&a), true) = (args.first(), callees.truncates(*h).is_some()) {
                        helper_calls.push((v, a, *h));
                    }
                    continue;
                }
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
                let from = f.values[operand].ty;
                if !signed || !(from.is_float() || from.scalar == Scalar::Unknown) {
                    continue;
                }
                match q.truncation(&callees, v, operand, &zero_tested) {
                    Some(finding) => out.push(finding),
                    None => {
                        let value = q.through_trunc(operand);
                        unreported.push((ff.keys[value], v, operand));
                    }
                }
            }
        }
        let (clipped, reported) = q.clipped(&callees, &unreported, &helper_calls);
        out.extend(clipped);
        unreported.retain(|(_, v, _)| !reported.contains(v));
        out.extend(q.splits(&unreported));
    }
    out
}

/// Parameter `n` is one of a signed pair (`x: i32, y: i32`, `isize`)
/// beside an unsigned pair (`w: u32, h: u32`), before or after it: a
/// rectangle's position, which may lie left of or above the canvas: the
/// label on the parameter. A `color: u32` after the pair is no size. Each
/// pair `n` can be in is tried (`layer: i32, x: i32, y: i32, w: u32, h:
/// u32`: `x` is in `layer, x` and in `x, y`, only the second a position).
fn rectangle_position(params: &[Param], n: usize, callee: &str) -> Option<Evidence> {
    let written = |i: usize, signed: bool| {
        params.get(i).is_some_and(|p| {
            p.annotated && p.ty.width == 1 && p.ty.scalar == (Scalar::Int { signed })
        })
    };
    let name = |i: usize| &params[i].name;
    let (pair, size) = [n.checked_sub(1), Some(n)]
        .into_iter()
        .flatten()
        .filter(|&first| written(first, true) && written(first + 1, true))
        .find_map(|pair| {
            let size = [Some(pair + 2), pair.checked_sub(2)]
                .into_iter()
                .flatten()
                .find(|&first| written(first, false) && written(first + 1, false))?;
            // Types alone also fit an audio mix (`left: i32, right: i32,
            // rate: u32, channels: u32`) or a range: the names must be a
            // point's and a size's, a prior, so the fix is unsafe
            // (`drawn_at`).
            let (x, y, w, h) = (name(pair), name(pair + 1), name(size), name(size + 1));
            ((crate::names::is_position_pair(x, y) && crate::names::is_size_pair(w, h))
                || crate::names::is_lettered_rectangle(x, y, w, h))
            .then_some((pair, size))
        })?;
    Some(Evidence {
        span: params[n].span,
        message: format!(
            "`{callee}` takes `{}, {}` as a signed position beside the unsigned size `{}, {}`: it draws at negative positions",
            name(pair),
            name(pair + 1),
            name(size),
            name(size + 1)
        ),
    })
}

/// What the module's functions do with their parameters, asked of the
/// callees of truncated values, each once.
struct Callees<'a> {
    m: &'a Module,
    facts: &'a ModuleFacts,
    /// Per function, per parameter: the test against zero of a parameter
    /// the function clips as a pixel coordinate.
    clipped: std::cell::RefCell<std::collections::HashMap<FunctionId, Vec<Option<Span>>>>,
    /// Per function: the conversion by which it returns its one float
    /// parameter truncated to a signed integer.
    truncating: std::cell::RefCell<std::collections::HashMap<FunctionId, Option<Span>>>,
    /// Per function and parameter: whether it wraps the parameter.
    wrapping: std::cell::RefCell<std::collections::HashMap<(FunctionId, usize), bool>>,
}

impl Callees<'_> {
    /// `fn spread(x: i32) -> i32 { … x & 255 … }`: the helper returns an
    /// integer and wraps its signed integer parameter `n` with `%`, `&`
    /// or `rem_euclid` on some path.
    fn wraps(&self, g: FunctionId, n: usize) -> bool {
        if let Some(&found) = self.wrapping.borrow().get(&(g, n)) {
            return found;
        }
        let found = self.wraps_parameter(g, n);
        self.wrapping.borrow_mut().insert((g, n), found);
        found
    }

    fn wraps_parameter(&self, g: FunctionId, n: usize) -> bool {
        let Some(f) = self.m.functions.get(g) else {
            return false;
        };
        let signed = f
            .params
            .get(n)
            .is_some_and(|p| p.ty.scalar == (Scalar::Int { signed: true }) && p.ty.width == 1);
        let returns_int = f.blocks.iter().any(
            |b| matches!(b.terminator, Terminator::Return(Some(r)) if f.values[r].ty.is_int()),
        );
        if !signed || !returns_int {
            return false;
        }
        let param = |mut x: ValueId| loop {
            match &f.values[x].op {
                Op::Use(y) | Op::Cast(y) => x = *y,
                Op::Param(k) => break *k == n,
                _ => break false,
            }
        };
        f.values.iter().any(|val| match &val.op {
            Op::Binary(BinOp::Rem | BinOp::BitAnd, l, _) => param(*l),
            Op::Call(Callee::Method(m), args) if m == "rem_euclid" => {
                args.first().is_some_and(|a| param(*a))
            }
            _ => false,
        })
    }

    /// `fn ipart(x: f64) -> i32 { x.trunc() as i32 }`: the helper returns
    /// its float parameter truncated to a signed integer.
    fn truncates(&self, g: FunctionId) -> Option<Span> {
        if let Some(found) = self.truncating.borrow().get(&g) {
            return *found;
        }
        let found = self.truncation_returned(g);
        self.truncating.borrow_mut().insert(g, found);
        found
    }

    fn truncation_returned(&self, g: FunctionId) -> Option<Span> {
        let f = self.m.functions.get(g)?;
        let ff = self.facts.functions.get(g)?;
        if f.params.len() != 1 || !f.params[0].ty.is_float() {
            return None;
        }
        let q = Q { f, facts: ff };
        let mut cast = None;
        for b in &f.blocks {
            let Terminator::Return(r) = b.terminator else {
                continue;
            };
            let r = strip_use(f, r?);
            if f.values[r].ty.scalar != (Scalar::Int { signed: true }) {
                return None;
            }
            let operand = match q.op(r) {
                Op::Cast(x) => *x,
                Op::Call(Callee::Method(_), args) if q.effect(r) == Some(Effect::Convert) => {
                    *args.first()?
                }
                _ => return None,
            };
            let truncated = strip_use(f, q.through_trunc(operand));
            if !matches!(q.op(truncated), Op::Param(0)) {
                return None;
            }
            cast = Some(f.values[r].span);
        }
        cast
    }

    /// The zero test of parameter `n` of `g`, when `g` clips it as a pixel
    /// coordinate: a signed integer tested against zero and against a
    /// bound that is not a constant, then used as a subscript or a pixel
    /// read or write (`if x >= 0 && x < w { data[(y * w + x) as usize] }`).
    fn clips(&self, g: FunctionId, n: usize) -> Option<Span> {
        if let Some(params) = self.clipped.borrow().get(&g) {
            return params.get(n).copied().flatten();
        }
        let params = self.clipped_params(g);
        let found = params.get(n).copied().flatten();
        self.clipped.borrow_mut().insert(g, params);
        found
    }

    fn clipped_params(&self, g: FunctionId) -> Vec<Option<Span>> {
        let (Some(f), Some(ff)) = (self.m.functions.get(g), self.facts.functions.get(g)) else {
            return Vec::new();
        };
        let q = Q { f, facts: ff };
        let mut out = vec![None; f.params.len()];
        for (v, val) in f.values.iter().enumerate() {
            let Op::Param(n) = val.op else {
                continue;
            };
            if f.params[n].ty.scalar != (Scalar::Int { signed: true }) || out[n].is_some() {
                continue;
            }
            let key = ff.keys[v];
            let mut zero = None;
            let mut bounded = false;
            for t in &f.values {
                let Op::Binary(op, l, r) = t.op else {
                    continue;
                };
                let (op, other) = if ff.keys[l] == key {
                    (op, r)
                } else if ff.keys[r] == key {
                    (op.swapped(), l)
                } else {
                    continue;
                };
                match (op, q.constant(other)) {
                    (BinOp::Ge | BinOp::Gt | BinOp::Lt, Some(0.0)) => {
                        zero.get_or_insert(t.span);
                    }
                    (BinOp::Lt | BinOp::Le, None) => bounded = true,
                    _ => {}
                }
            }
            if bounded && q.coordinate_use(v, 0).is_some() {
                out[n] = zero;
            }
        }
        out
    }
}

impl Q<'_> {
    fn truncation(
        &self,
        callees: &Callees,
        v: ValueId,
        operand: ValueId,
        zero_tested: &std::cell::OnceCell<HashSet<Key>>,
    ) -> Option<Finding> {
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
        let interval = self.facts.interval_at(value, f.values[v].block);
        if interval.non_negative() {
            return None;
        }
        let wrapped = match interval.negative() {
            Some(_) if f.values[operand].ty.is_float() => self.wrapped_use(callees, v, None, 0),
            _ => None,
        };
        if let Some(found) = self.offset_tested(v, operand, zero_tested, &plan, how) {
            return Some(found);
        }
        if let Some(found) = self.drawn_at(callees, v, operand, value, &interval, &plan, how) {
            return Some(found);
        }
        if let Some(found) = self.rounded_by_truncation(v, operand, value) {
            return Some(found);
        }
        // No evidence, but a texture read or a wrap of a value named like a
        // world position (`world_pos / TILE_SIZE`, the constant splatted):
        // a name only, so the fix is not safe.
        let named_world = interval.negative().is_none()
            && f.values[operand].ty.is_float()
            && self.named_like(value, names::is_world_position_name);
        let wrapped = match wrapped {
            None if named_world => self.wrapped_use(callees, v, None, 0),
            w => w,
        };
        let negative = interval.negative().cloned().or_else(|| {
            named_world.then(|| Evidence {
                span: f.values[value].span,
                message: "`{text}` is named like a world position, which can be negative"
                    .to_string(),
            })
        });
        let (Some(negative), Some((used, wrap))) = (negative, wrapped) else {
            return self.binned(v, value, plan, how, interval.negative().cloned());
        };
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
            fix: self.floor_fix(v, operand, plan),
            fix_is_safe: !named_world,
        })
    }

    /// `self.pixel(x as i32, y as i32, c)` or `plot(ipart(y), x)` where the
    /// callee tests the coordinate against zero and its extent before it
    /// writes the pixel: the callee expects negative coordinates, and
    /// truncation draws -0.5 on pixel 0 instead of clipping it. The calls
    /// of one helper are one finding; a cast summed with a term that
    /// can go negative itself (`x as i32 + dx`) says nothing of the cast.
    /// Returns the findings and the casts they report.
    fn clipped(
        &self,
        callees: &Callees,
        casts: &[(Key, ValueId, ValueId)],
        helper_calls: &[(ValueId, ValueId, FunctionId)],
    ) -> (Vec<Finding>, HashSet<ValueId>) {
        let f = self.f;
        let mut out = Vec::new();
        let mut reported = HashSet::new();
        let candidates = casts
            .iter()
            .map(|&(_, v, o)| (v, o, None))
            .chain(helper_calls.iter().map(|&(v, a, h)| (v, a, Some(h))));
        // Calls of one helper: one finding, the bug is the helper's.
        let mut groups: Vec<(FunctionId, Vec<ValueId>, usize)> = Vec::new();
        for (v, operand, helper) in candidates {
            let value = match helper {
                Some(_) => operand,
                None => self.through_trunc(operand),
            };
            if !f.values[operand].ty.is_float()
                || f.values[v].ty.width > 1
                || self.integral(value, 0)
                || self.seeded_unsigned(value)
            {
                continue;
            }
            let interval = self.facts.interval_at(value, f.values[v].block);
            if interval.non_negative() || self.scaled_non_negative(value) {
                continue;
            }
            let Some((call, arg, test, param)) = self.clipped_use(callees, v, 0) else {
                continue;
            };
            if let Some(g) = groups.iter_mut().find(|g| Some(g.0) == helper) {
                g.1.push(v);
                continue;
            }
            let how = match helper {
                Some(h) => format!(
                    "`{}` truncates its argument toward zero: -0.5 becomes 0, not -1",
                    callees.m.functions[h].name
                ),
                None if value != operand => {
                    "`trunc` rounds toward zero: -0.5 becomes 0, not -1".to_string()
                }
                None => "the conversion truncates toward zero: -0.5 becomes 0, not -1".to_string(),
            };
            let callee = match self.op(call) {
                Op::Call(Callee::Method(m), _) => m.clone(),
                _ => callees.m.functions[self.local_callee(call).unwrap_or(0)]
                    .name
                    .clone(),
            };
            let mut labels = Vec::new();
            if let Some(h) = helper.and_then(|h| callees.truncates(h)) {
                labels.push(Evidence {
                    span: h,
                    message: "the helper truncates here".to_string(),
                });
            }
            labels.push(Evidence {
                span: f.values[arg].span,
                message: format!("passed to `{callee}` as `{param}`"),
            });
            labels.push(Evidence {
                span: test,
                message: format!(
                    "`{{text}}`: `{callee}` clips `{param}` below zero, so it expects negatives"
                ),
            });
            labels.extend(interval.negative().cloned());
            let plan = if value != operand {
                FixPlan::TruncToFloor {
                    call: f.values[strip_use(f, operand)].span,
                    arg: f.values[value].span,
                }
            } else {
                FixPlan::Floor {
                    operand: f.values[operand].span,
                }
            };
            reported.insert(v);
            let finding = Finding {
                rule: "truncating-coordinate-cast",
                message:
                    "`{primary}` truncates a coordinate the callee clips below zero toward zero instead of flooring it"
                        .to_string(),
                primary: f.values[v].span,
                primary_label: how,
                labels,
                notes: vec![NOTE.to_string()],
                // The helper's truncation is outside the call: its fix is
                // the helper's, with whatever splits the same value.
                fix: match helper {
                    Some(_) => None,
                    None => self.floor_fix(v, operand, plan),
                },
                fix_is_safe: true,
            };
            if let Some(h) = helper {
                groups.push((h, Vec::new(), out.len()));
            }
            out.push(finding);
        }
        for (_, others, at) in groups {
            out[at].labels.extend(others.into_iter().map(|c| Evidence {
                span: f.values[c].span,
                message: "truncated here too".to_string(),
            }));
        }
        (out, reported)
    }

    /// `col as f32 * scale`: a non-negative value times (or over) a
    /// factor nothing says is negative. Factors are positive as a rule,
    /// so the product is no evidence of a negative coordinate.
    fn scaled_non_negative(&self, value: ValueId) -> bool {
        let Op::Binary(BinOp::Mul | BinOp::Div, a, b) = self.op(strip_use(self.f, value)) else {
            return false;
        };
        let block = self.f.values[value].block;
        let at = |x: ValueId| self.facts.interval_at(x, block);
        let (ia, ib) = (at(*a), at(*b));
        let weak = |i: &crate::interval::Interval| {
            i.negative().is_none_or(crate::interval::from_parameter)
        };
        (ia.non_negative() && weak(&ib)) || (ib.non_negative() && weak(&ia))
    }

    fn local_callee(&self, call: ValueId) -> Option<FunctionId> {
        match self.op(call) {
            Op::Call(Callee::Local(g), _) => Some(*g),
            Op::Call(Callee::Method(_), _) => self.f.method_target(call),
            _ => None,
        }
    }

    /// The call where `v` (or `v + 1`) is an argument its callee clips, the
    /// argument, the callee's zero test and the parameter's name.
    fn clipped_use(
        &self,
        callees: &Callees,
        v: ValueId,
        depth: usize,
    ) -> Option<(ValueId, ValueId, Span, String)> {
        if depth > 4 {
            return None;
        }
        self.facts.users[v].iter().find_map(|&u| match self.op(u) {
            Op::Use(_) => self.clipped_use(callees, u, depth + 1),
            Op::Binary(BinOp::Add | BinOp::Sub, a, b)
                if self.constant(if *a == v { *b } else { *a }).is_some() =>
            {
                self.clipped_use(callees, u, depth + 1)
            }
            Op::Call(_, args) => {
                let g = self.local_callee(u)?;
                let n = args.iter().position(|a| *a == v)?;
                let callee = callees.m.functions.get(g)?;
                if matches!(self.op(u), Op::Call(Callee::Method(_), _))
                    && callee.params.first().is_none_or(|p| p.name != "self")
                {
                    return None;
                }
                let test = callees.clips(g, n)?;
                Some((u, v, test, callee.params.get(n)?.name.clone()))
            }
            _ => None,
        })
    }

    /// `canvas.draw_pixmap(dx as i32, dy as i32, …)`: the integer is the
    /// position of an API that draws an image partly off the canvas, so
    /// its callers mean it to go below zero; or of a function or method of
    /// the file whose signature is a rectangle's, a signed position beside
    /// an unsigned size (`fn rectangle(&mut self, x: i32, y: i32, w: u32,
    /// h: u32, …)`, a trait's declaration too). The float must be negative
    /// by the code (a difference, a negation…), or named like an offset, a
    /// prior only, which gets no safe fix; a size or a margin is neither.
    #[allow(clippy::too_many_arguments)]
    fn drawn_at(
        &self,
        callees: &Callees,
        v: ValueId,
        operand: ValueId,
        value: ValueId,
        interval: &crate::interval::Interval,
        plan: &FixPlan,
        how: &str,
    ) -> Option<Finding> {
        let f = self.f;
        if f.values[v].ty.width > 1 || self.scaled_non_negative(value) {
            return None;
        }
        let (call, at, signature) = self.signed_position_use(callees, v, 0)?;
        // Fields of a struct of another file have no type here: a term
        // that is a float elsewhere says what the number is.
        // A library's float box (`bbox.x()`): float by the table, which
        // matches the method by name, so the fix is not safe.
        let corner = match self.op(strip_use(f, value)) {
            Op::Unary(UnOp::Neg, x) => *x,
            _ => value,
        };
        let boxed = f.values[operand].ty.scalar == Scalar::Unknown
            && crate::analysis::bounds_corner(f, corner).is_some();
        let float = f.values[operand].ty.is_float()
            || boxed
            || (signature.is_some()
                && f.values[operand].ty.scalar == Scalar::Unknown
                && self.float_by_use(operand));
        if !float {
            return None;
        }
        let negative = interval
            .negative()
            .filter(|e| !crate::interval::from_parameter(e))
            .cloned();
        let named = negative.is_none() && self.named_like(value, names::is_offset_name);
        let negative = match negative {
            Some(e) => e,
            None if named => Evidence {
                span: f.values[value].span,
                message: "`{text}` is named like an offset, which can be negative".to_string(),
            },
            None => return None,
        };
        let callee = match self.op(call) {
            Op::Call(Callee::Method(m), _) => m.clone(),
            Op::Call(Callee::Path(p), _) => p.rsplit("::").next().unwrap_or(p).to_string(),
            // A function of the file: its own name (`T::rect` is `rect`).
            Op::Call(Callee::Local(g), _) => {
                let name = &callees.m.functions.get(*g)?.name;
                name.rsplit("::").next().unwrap_or(name).to_string()
            }
            _ => return None,
        };
        let mut labels = vec![negative];
        if at != v {
            labels.push(Evidence {
                span: f.values[at].span,
                message: format!("the position `{callee}` draws at"),
            });
        }
        let by_signature = signature.is_some();
        labels.extend(signature);
        Some(Finding {
            rule: "truncating-coordinate-cast",
            message: format!(
                "`{{primary}}` truncates a position for `{callee}` that can be negative toward zero instead of flooring it"
            ),
            primary: f.values[v].span,
            primary_label: how.to_string(),
            labels,
            notes: vec![
                format!("`{callee}` draws left of or above the canvas at negative positions; an offset of -0.5 truncates to 0 like +0.5, so the image moves toward the origin from both sides, while `floor` moves it the same way everywhere"),
            ],
            fix: self.floor_fix_of(v, plan.clone(), float),
            fix_is_safe: !named && !by_signature && !boxed,
        })
    }

    /// `run.line_y - metrics.offset * font_size`, cast with `as`, so a
    /// number: the arithmetic of numbers takes operands of one type, so
    /// the value is a float when one of its terms is one, or is the value
    /// of a float elsewhere (`(thickness * font_size).max(1.0)`: `max`
    /// with a float literal is `f32::max`).
    fn float_by_use(&self, v: ValueId) -> bool {
        let f = self.f;
        let arithmetic = |x: ValueId| {
            matches!(
                self.op(x),
                Op::Binary(BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div, ..)
            )
        };
        // A sum or product that a float-only call receives, or with a
        // float operand.
        let float_result = |u: ValueId| {
            let Op::Binary(_, a, b) = *self.op(u) else {
                return false;
            };
            let scalar_float = |x: ValueId| {
                let t = f.values[x].ty;
                t.is_float() && t.width == 1
            };
            scalar_float(u)
                || scalar_float(a)
                || scalar_float(b)
                || self.facts.users[u]
                    .iter()
                    .any(|&c| match (self.effect(c), self.op(c)) {
                        (Some(Effect::Max | Effect::Min | Effect::Clamp), Op::Call(_, args)) => {
                            args.first() == Some(&u)
                                && args[1..]
                                    .iter()
                                    .any(|&x| matches!(self.op(x), Op::Const(_)) && scalar_float(x))
                        }
                        _ => false,
                    })
        };
        let mut stack = vec![(v, 0)];
        while let Some((t, depth)) = stack.pop() {
            if depth > 6 {
                continue;
            }
            if f.values[t].ty.is_float() {
                return true;
            }
            match *self.op(t) {
                Op::Use(x) | Op::Unary(UnOp::Neg, x) => stack.push((x, depth + 1)),
                Op::Binary(BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div, a, b) => {
                    stack.extend([(a, depth + 1), (b, depth + 1)])
                }
                _ => {
                    // Every read of this term: one in a float's sum.
                    let reads = self.facts.users[t]
                        .iter()
                        .copied()
                        .filter(|&r| matches!(self.op(r), Op::Use(_)));
                    let found = std::iter::once(t).chain(reads).any(|r| {
                        self.facts.users[r]
                            .iter()
                            .any(|&u| arithmetic(u) && float_result(u))
                    });
                    if found {
                        return true;
                    }
                }
            }
        }
        false
    }

    /// The call `v` (or a sum of it: `x as i32 + left`) is a signed
    /// drawing position of, the argument, and for a callee of the file,
    /// the parameters that make it one.
    fn signed_position_use(
        &self,
        callees: &Callees,
        v: ValueId,
        depth: usize,
    ) -> Option<(ValueId, ValueId, Option<Evidence>)> {
        if depth > 4 {
            return None;
        }
        self.facts.users[v].iter().find_map(|&u| match self.op(u) {
            Op::Use(_) | Op::Binary(BinOp::Add | BinOp::Sub, ..) => {
                self.signed_position_use(callees, u, depth + 1)
            }
            Op::Call(callee, args) => {
                let at = args.iter().position(|a| *a == v)?;
                if crate::api::signed_position_args(callee).contains(&at) {
                    return Some((u, v, None));
                }
                let g = self.local_callee(u)?;
                let callee = callees.m.functions.get(g)?;
                if matches!(self.op(u), Op::Call(Callee::Method(_), _))
                    && callee.params.first().is_none_or(|p| p.name != "self")
                {
                    return None;
                }
                // A method found by name alone (`row.fill(v)` beside the
                // file's `Canvas::fill(x, y, w, h)`) must at least take as
                // many arguments.
                if args.len() != callee.params.len() {
                    return None;
                }
                let mut e = rectangle_position(&callee.params, at, &callee.name)?;
                // A method of another file: the label goes on the call.
                if let Some(declared) = &callee.declared_in {
                    e.span = self.f.values[u].span;
                    e.message = e.message.replacen(
                        &format!("`{}`", callee.name),
                        &format!("`{}` (declared at {declared})", callee.name),
                        1,
                    );
                }
                Some((u, v, Some(e)))
            }
            _ => None,
        })
    }

    /// `(position * scale + 0.5).as_ivec3()`: round half up by truncation,
    /// which is right only above -0.5; a position named like one in an
    /// unbounded space goes below (`-0.7 + 0.5` truncates to 0, not -1).
    /// The name is the only reason, so the fix (floor the sum) is unsafe.
    fn rounded_by_truncation(
        &self,
        v: ValueId,
        operand: ValueId,
        value: ValueId,
    ) -> Option<Finding> {
        let f = self.f;
        if value != operand {
            return None;
        }
        let Op::Binary(BinOp::Add, a, b) = self.op(strip_use(f, value)) else {
            return None;
        };
        let (a, b) = (*a, *b);
        let position = match (self.constant(a), self.constant(b)) {
            (None, Some(0.5)) => a,
            (Some(0.5), None) => b,
            _ => return None,
        };
        if !f.values[position].ty.is_float() && !f.values[operand].ty.is_float() {
            return None;
        }
        let interval = self.facts.interval_at(position, f.values[v].block);
        if interval.non_negative()
            || self.integral(position, 0)
            || self.clamped_at_zero(v, 0)
            || !self.named_like(position, names::is_world_position_name)
        {
            return None;
        }
        Some(Finding {
            rule: "truncating-coordinate-cast",
            message: "`{primary}` rounds a position that can be negative by adding 0.5 and truncating toward zero".to_string(),
            primary: f.values[v].span,
            primary_label: "`+ 0.5` then truncation rounds half up only above -0.5: -0.7 becomes 0, not -1".to_string(),
            labels: vec![interval.negative().cloned().unwrap_or_else(|| Evidence {
                span: f.values[position].span,
                message: "`{text}` is named like a world position, which can be negative"
                    .to_string(),
            })],
            notes: vec![
                "truncation moves every negative value toward zero, so 0 takes everything in (-1.5, 0.5), twice its share; `floor` the sum, or round it".to_string(),
            ],
            fix: self.floor_fix(
                v,
                operand,
                FixPlan::Floor {
                    operand: f.values[operand].span,
                },
            ),
            fix_is_safe: false,
        })
    }

    /// The fix of a truncating `cast` of `operand`, if it can be spelled:
    /// `floor` is a float method (on an integer it does not compile), and a
    /// WGSL `let` operand's span is its definition, so only a span inside
    /// the cast is edited.
    fn floor_fix(&self, cast: ValueId, operand: ValueId, plan: FixPlan) -> Option<FixPlan> {
        self.floor_fix_of(cast, plan, self.f.values[operand].ty.is_float())
    }

    /// [`Self::floor_fix`] of an operand that is a float (`float`) by its
    /// type or its uses.
    fn floor_fix_of(&self, cast: ValueId, plan: FixPlan, float: bool) -> Option<FixPlan> {
        if !float {
            return None;
        }
        match plan {
            FixPlan::Floor { operand: s } | FixPlan::TruncToFloor { call: s, .. }
                if !self.f.values[cast].span.contains(s) =>
            {
                None
            }
            plan => Some(plan),
        }
    }

    /// The value, its numerator, or what it is a field or element of, is
    /// named so that `test` holds.
    fn named_like(&self, v: ValueId, test: fn(&str) -> bool) -> bool {
        let mut v = match self.op(strip_use(self.f, v)) {
            Op::Binary(BinOp::Div | BinOp::Mul, n, _) => *n,
            _ => v,
        };
        for _ in 0..8 {
            let name = self.name_of(v, 0).or_else(|| self.global_name(v));
            if name.is_some_and(|n| test(&n)) {
                return true;
            }
            match self.op(v) {
                Op::Use(x) | Op::Index(x, _) | Op::Field(x, _) => v = *x,
                _ => return false,
            }
        }
        false
    }

    /// `(world_x / TILE_SIZE) as i32`, `(p * inv_cell) as i32`: a position
    /// that can be negative divided by a size (not a literal), so the
    /// quotient is a cell coordinate. Truncation and floor agree when the
    /// integer is clamped at zero next.
    fn binned(
        &self,
        v: ValueId,
        value: ValueId,
        plan: FixPlan,
        how: &str,
        negative: Option<Evidence>,
    ) -> Option<Finding> {
        let f = self.f;
        let size = self.cell_size(value)?;
        if self.clamped_at_zero(v, 0) || self.box_span(value) {
            return None;
        }
        // Only a difference (an offset, a dot product…) of a float says by
        // code that the quotient can be negative. A parameter nothing
        // bounds, a value of unknown type or from a buffer is a position
        // only by its name (`pos_x / zoom`, `view_width / tile_size` are
        // not), and so is the cell size: such a finding gets no safe fix.
        let weak = negative
            .as_ref()
            .is_none_or(crate::interval::from_parameter)
            || !f.values[value].ty.is_float();
        let numerator = match self.op(strip_use(f, value)) {
            Op::Binary(_, n, _) => *n,
            _ => value,
        };
        let named = self.named_like(value, names::is_world_position_name)
            && self.named_like(size, names::is_cell_size_name);
        if weak && !named {
            return None;
        }
        // A difference over a divisor is also a count (`(end - start) /
        // step`, `(now - last) / dt`): the quotient must be used as a cell
        // coordinate, or both names say position and cell size.
        if !named && !self.cell_use(v, 0) {
            return None;
        }
        let negative = negative.unwrap_or_else(|| Evidence {
            span: f.values[numerator].span,
            message: "`{text}` is named like a world position, which can be negative".to_string(),
        });
        Some(Finding {
            rule: "truncating-coordinate-cast",
            message:
                "`{primary}` truncates a cell coordinate that can be negative toward zero instead of flooring it"
                    .to_string(),
            primary: f.values[v].span,
            primary_label: how.to_string(),
            labels: vec![
                negative,
                Evidence {
                    span: f.values[size].span,
                    message: "divided by the cell size `{text}` here".to_string(),
                },
            ],
            notes: vec![NOTE.to_string()],
            fix: self.floor_fix(v, value, plan),
            fix_is_safe: !weak,
        })
    }

    /// `let d = r as i32 + rmax; if d >= 0 { acc.put_pixel(d as u32, …) }`:
    /// the code shifts the truncated value and tests the sum against zero,
    /// so it expects the value below zero, where truncation moves it one
    /// bin up (bin 0 gets twice its share).
    fn offset_tested(
        &self,
        v: ValueId,
        operand: ValueId,
        zero_tested: &std::cell::OnceCell<HashSet<Key>>,
        plan: &FixPlan,
        how: &str,
    ) -> Option<Finding> {
        let f = self.f;
        if !f.values[v].ty.is_int() || f.values[v].ty.width > 1 {
            return None;
        }
        let zero_tested = zero_tested.get_or_init(|| self.zero_tested());
        // The zero test must be about the truncated value: when the other
        // term can go below zero itself (`pos.x as i32 + dx` for `dx` in
        // `-r..=r`, a brush offset), it says nothing of this one.
        let block = f.values[v].block;
        let sum = self.facts.users[v].iter().copied().find(|&u| {
            matches!(self.op(u), Op::Binary(BinOp::Add, a, b)
            if (*a == v || *b == v) && {
                let other = if *a == v { *b } else { *a };
                self.constant(other).is_none()
                    && self
                        .facts
                        .interval_at(other, block)
                        .negative()
                        .is_none_or(crate::interval::from_parameter)
            }) && zero_tested.contains(&self.facts.keys[u])
        })?;
        let used = self.coordinate_use(sum, 0)?;
        let test = f.values.iter().position(|x| {
            matches!(x.op, Op::Binary(BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge, l, r)
                if (self.facts.keys[l] == self.facts.keys[sum] && self.constant(r) == Some(0.0))
                    || (self.facts.keys[r] == self.facts.keys[sum] && self.constant(l) == Some(0.0)))
        })?;
        Some(Finding {
            rule: "truncating-coordinate-cast",
            message:
                "`{primary}` truncates a coordinate the code expects below zero toward zero instead of flooring it"
                    .to_string(),
            primary: f.values[v].span,
            primary_label: how.to_string(),
            labels: vec![
                Evidence {
                    span: f.values[test].span,
                    message: "`{text}`: the code tests the shifted value against zero, so it expects negatives".to_string(),
                },
                Evidence {
                    span: f.values[used].span,
                    message: "used as a coordinate here".to_string(),
                },
            ],
            notes: vec![NOTE.to_string()],
            fix: self.floor_fix(v, operand, plan.clone()),
            fix_is_safe: true,
        })
    }

    /// The integer is used as a cell of a grid: a subscript or texel, a
    /// wrap or parity (`% n`, `& 1`), or one of the components of a cell
    /// returned as a pair or vector (`(col, row)`).
    fn cell_use(&self, v: ValueId, depth: usize) -> bool {
        if depth > 8 {
            return false;
        }
        if depth == 0 && self.coordinate_use(v, 0).is_some() {
            return true;
        }
        let returned = |c: ValueId| {
            self.f.blocks.iter().any(|b| {
                matches!(b.terminator, Terminator::Return(Some(r)) if strip_use(self.f, r) == c)
            })
        };
        self.facts.users[v].iter().any(|&u| match self.op(u) {
            Op::Binary(BinOp::Rem | BinOp::BitAnd, l, _) => *l == v,
            Op::Construct(parts) if parts.len() >= 2 && returned(u) => true,
            Op::Use(_)
            | Op::Cast(_)
            | Op::Construct(_)
            | Op::Binary(BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div, ..) => {
                self.cell_use(u, depth + 1)
            }
            _ => false,
        })
    }

    /// `(bounds.max.x - bounds.min.x) / tile_size`: the size of a box.
    fn box_span(&self, value: ValueId) -> bool {
        let Op::Binary(_, n, _) = self.op(strip_use(self.f, value)) else {
            return false;
        };
        match self.op(strip_use(self.f, *n)) {
            Op::Binary(BinOp::Sub, hi, lo) => match (self.name_of(*hi, 0), self.name_of(*lo, 0)) {
                (Some(h), Some(l)) => names::is_span_pair(&h, &l),
                _ => false,
            },
            _ => false,
        }
    }

    /// The size `value` divides by: `n / size` with a size that is not a
    /// literal, or `n * inv` with `inv = 1.0 / size`.
    fn cell_size(&self, value: ValueId) -> Option<ValueId> {
        let sized = |d: ValueId| {
            self.constant(d).is_none() && self.facts.interval_at(d, self.f.values[d].block).hi > 0.0
        };
        match self.op(strip_use(self.f, value)) {
            Op::Binary(BinOp::Div, _, d) if sized(*d) => Some(*d),
            Op::Binary(BinOp::Mul, a, b) => {
                [*a, *b]
                    .into_iter()
                    .find_map(|r| match self.op(strip_use(self.f, r)) {
                        Op::Binary(BinOp::Div, one, d)
                            if self.constant(*one) == Some(1.0) && sized(*d) =>
                        {
                            Some(*d)
                        }
                        _ => None,
                    })
            }
            _ => None,
        }
    }

    /// `v.max(0)`, `v.clamp(0, n)`: the integer is clamped at zero next.
    fn clamped_at_zero(&self, v: ValueId, depth: usize) -> bool {
        if depth > 4 {
            return false;
        }
        self.facts.users[v].iter().any(|&u| match self.op(u) {
            Op::Use(_) => self.clamped_at_zero(u, depth + 1),
            Op::Call(_, args) => match (self.effect(u), args.as_slice()) {
                (Some(Effect::Max), [a, b]) => {
                    let other = if *a == v { *b } else { *a };
                    self.constant(other).is_some_and(|c| c >= 0.0)
                }
                (Some(Effect::Clamp), [x, lo, _]) if *x == v => {
                    self.constant(*lo).is_some_and(|c| c >= 0.0)
                }
                (Some(Effect::Convert | Effect::Unwrap), _) => self.clamped_at_zero(u, depth + 1),
                _ => false,
            },
            _ => false,
        })
    }

    /// `x` of `x.trunc()`, `trunc(x)`; else the operand itself.
    fn through_trunc(&self, operand: ValueId) -> ValueId {
        let inner = strip_use(self.f, operand);
        match (self.effect(inner), self.op(inner)) {
            (Some(Effect::Trunc), Op::Call(_, args)) if !args.is_empty() => args[0],
            _ => operand,
        }
    }

    /// `plot(x, fy as i32, 1.0 - fy.fract())`: a coordinate split into a
    /// pixel and a coverage weight (Wu's lines, bilinear taps). Rust's
    /// `fract` truncates too, so a negative coordinate lands on the wrong
    /// pixel with weights outside `[0, 1]`. One finding per coordinate.
    fn splits(&self, casts: &[(Key, ValueId, ValueId)]) -> Vec<Finding> {
        let f = self.f;
        let mut out = Vec::new();
        // One pass over the function for every key: the cost stays linear.
        let mut groups: Vec<(Key, Vec<(ValueId, ValueId)>)> = Vec::new();
        for &(key, cast, operand) in casts {
            match groups.iter_mut().find(|g| g.0 == key) {
                Some(g) => g.1.push((cast, operand)),
                None => groups.push((key, vec![(cast, operand)])),
            }
        }
        let mut fracts_of: std::collections::HashMap<Key, Vec<(ValueId, ValueId)>> =
            Default::default();
        for u in 0..f.values.len() {
            if self.effect(u) != Some(Effect::FractTrunc) {
                continue;
            }
            if let Op::Call(_, args) = self.op(u) {
                if args.len() == 1 {
                    fracts_of
                        .entry(self.facts.keys[args[0]])
                        .or_default()
                        .push((u, args[0]));
                }
            }
        }
        if fracts_of.is_empty() {
            return out;
        }
        let sign_tests = self.sign_tests();
        for (key, group) in &groups {
            let (key, group) = (*key, group.as_slice());
            let first = group[0].0;
            let Some(fracts) = fracts_of.get(&key) else {
                continue;
            };
            // A sign test before the pixel is used handles the negative
            // side (`if pos.is_sign_negative() { (trunc - 1, fract + 1.0) }`).
            let first_use = group
                .iter()
                .flat_map(|&(c, _)| self.facts.users[c].iter().copied())
                .min()
                .unwrap_or(ValueId::MAX);
            if sign_tests
                .get(&key)
                .is_some_and(|ts| ts.iter().any(|&t| t < first_use))
            {
                continue;
            }
            let value = self.through_trunc(group[0].1);
            if self.integral(value, 0) || self.seeded_unsigned(value) {
                continue;
            }
            let Some(negative) = self
                .facts
                .interval_at(value, f.values[first].block)
                .negative()
                .cloned()
            else {
                continue;
            };
            // What says it is a coordinate: the code (a pixel index beside
            // it, a subscript), else only its name.
            let by_code = group.iter().any(|&(c, _)| {
                self.beside_pixel_index(c, 0) || self.coordinate_use(c, 0).is_some()
            });
            let named = self
                .name_of(value, 0)
                .is_some_and(|n| names::is_pixel_index_name(&n));
            if !by_code && !named {
                continue;
            }
            let mut labels: Vec<Evidence> = group[1..]
                .iter()
                .map(|&(c, _)| Evidence {
                    span: f.values[c].span,
                    message: "truncated here too".to_string(),
                })
                .collect();
            labels.extend(fracts.iter().map(|&(u, _)| Evidence {
                span: f.values[u].span,
                message: "`fract()` truncates too: it is the weight of that pixel".to_string(),
            }));
            labels.push(negative);
            let floors = group
                .iter()
                .map(|&(_, o)| {
                    let value = self.through_trunc(o);
                    if value == o {
                        FixPlan::Floor {
                            operand: f.values[o].span,
                        }
                    } else {
                        FixPlan::TruncToFloor {
                            call: f.values[strip_use(f, o)].span,
                            arg: f.values[value].span,
                        }
                    }
                })
                .collect::<Vec<_>>();
            let inside = group
                .iter()
                .all(|&(c, o)| f.values[c].span.contains(f.values[o].span));
            out.push(Finding {
                rule: "truncating-coordinate-cast",
                message: format!(
                    "coordinate `{}` is split into a pixel and a weight by truncation instead of floor",
                    super::text_of(f.values[value].span)
                ),
                primary: f.values[first].span,
                primary_label: "`as` truncates toward zero: -0.8 becomes 0, not -1".to_string(),
                labels,
                notes: vec![
                    "for -0.8 the pixel is 0 with weight 1.8 and its neighbour 1 with weight -0.8; with `floor` it is pixel -1 with weight 0.8 and pixel 0 with 0.2".to_string(),
                ],
                fix: (inside && !self.literal_seed(value)).then(|| FixPlan::SplitToFloor {
                    floors,
                    fracts: fracts
                        .iter()
                        .map(|&(u, a)| (f.values[u].span, f.values[a].span))
                        .collect(),
                }),
                fix_is_safe: by_code,
            });
        }
        out
    }

    /// The comparisons of `key` with zero and its sign tests, in order.
    fn sign_tests(&self) -> std::collections::HashMap<Key, Vec<ValueId>> {
        let keys = &self.facts.keys;
        let mut out: std::collections::HashMap<Key, Vec<ValueId>> = Default::default();
        for t in 0..self.f.values.len() {
            match self.op(t) {
                Op::Binary(BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge, l, r) => {
                    for (x, zero) in [(*l, *r), (*r, *l)] {
                        if self.constant(zero) == Some(0.0) {
                            out.entry(keys[x]).or_default().push(t);
                        }
                    }
                }
                Op::Call(_, args) if matches!(self.effect(t), Some(Effect::SignTest { .. })) => {
                    if let Some(a) = args.first() {
                        out.entry(keys[*a]).or_default().push(t);
                    }
                }
                _ => {}
            }
        }
        out
    }

    /// `plot(x, fy as i32 + 1, …)`: the cast is an argument next to a pixel
    /// index or a loop counter.
    fn beside_pixel_index(&self, v: ValueId, depth: usize) -> bool {
        if depth > 4 {
            return false;
        }
        self.facts.users[v].iter().any(|&u| match self.op(u) {
            Op::Use(_) => self.beside_pixel_index(u, depth + 1),
            Op::Binary(BinOp::Add | BinOp::Sub, _, r) if self.constant(*r).is_some() => {
                self.beside_pixel_index(u, depth + 1)
            }
            Op::Call(_, args) => args.iter().any(|&o| {
                o != v
                    && (matches!(self.facts.facts[o], Fact::Index(_))
                        || matches!(self.op(strip_use(self.f, o)), Op::Next(_)))
            }),
            _ => false,
        })
    }

    /// `let mut fy = y0 as f32; … fy += gradient`: a line from an unsigned
    /// row, which stays between its unsigned endpoints.
    fn seeded_unsigned(&self, v: ValueId) -> bool {
        match self.op(strip_use(self.f, v)) {
            Op::Phi(ins) => ins.iter().any(|&(_, x)| {
                matches!(self.op(strip_use(self.f, x)),
                    Op::Cast(i) if self.f.values[*i].ty.is_unsigned())
            }),
            _ => false,
        }
    }

    /// `let mut x = 0.0;`: a literal seed leaves the float type to
    /// inference, where rustc cannot call `floor`.
    fn literal_seed(&self, v: ValueId) -> bool {
        match self.op(strip_use(self.f, v)) {
            Op::Phi(ins) => ins
                .iter()
                .any(|&(_, x)| matches!(self.op(strip_use(self.f, x)), Op::Const(_))),
            _ => false,
        }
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
        callees: &Callees,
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
                self.wrapped_use(callees, u, wrap.or(Some(u)), depth + 1)
            }
            Op::Use(_)
            | Op::Cast(_)
            | Op::Field(..)
            | Op::Construct(_)
            | Op::Binary(BinOp::Add | BinOp::Sub | BinOp::Mul, ..) => {
                self.wrapped_use(callees, u, wrap, depth + 1)
            }
            // `lut[spread(t as i32) as usize]` with `fn spread(x: i32) ->
            // i32 { x & 255 }`: a helper of the file that wraps it.
            Op::Call(..)
                if self.local_callee(u).is_some_and(|g| {
                    let at = match self.op(u) {
                        Op::Call(_, args) => args.iter().position(|a| *a == v),
                        _ => None,
                    };
                    at.is_some_and(|n| callees.wraps(g, n))
                }) =>
            {
                self.wrapped_use(callees, u, wrap.or(Some(u)), depth + 1)
            }
            Op::Call(callee, args) => match self.effect(u) {
                Some(Effect::RemEuclid) if args.first() == Some(&v) => {
                    self.wrapped_use(callees, u, wrap.or(Some(u)), depth + 1)
                }
                Some(Effect::Min | Effect::Convert | Effect::Unwrap | Effect::VectorNew) => {
                    self.wrapped_use(callees, u, wrap, depth + 1)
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
