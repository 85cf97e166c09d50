//! `corner-centered-jitter`: a pixel index plus a random offset of mean 0
//! (`rand() - 0.5`, `gen_range(-0.5..0.5)`, a helper's `[-0.5, 0.5)`
//! sample) normalized by its extent: the samples straddle the pixel's
//! corner; or truncated back to a pixel (`vec2<u32>(vec2<f32>(id) +
//! sample_disk(r, rng))`): the neighbours picked lean half a pixel toward
//! the origin.

use super::{Finding, FixPlan, Q};
use crate::analysis::{strip_use, ModuleFacts};
use crate::facts::{Evidence, Fact, Index, Offset};
use crate::ir::*;

/// `corner-centered-jitter`: an index whose random offset has mean 0,
/// divided by the index's extent, or truncated to a pixel index.
pub fn corner_centered_jitter(m: &Module, facts: &ModuleFacts) -> Vec<Finding> {
    let mut out = Vec::new();
    for (f, ff) in m.functions.iter().zip(&facts.functions) {
        let q = Q { f, facts: ff };
        for block in &f.blocks {
            for &v in &block.values {
                if let Some(finding) = q.truncated_jitter(v) {
                    out.push(finding);
                    continue;
                }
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
    /// Only a name ties the index to the divisor or makes it a pixel
    /// coordinate (`params.cell_size`, an integer parameter `px`): the
    /// finding gets no safe fix.
    name_tied: bool,
    /// The extent as written, without its conversion to float.
    extent: Option<ValueId>,
}

impl Q<'_> {
    /// `vec2<u32>(vec2<f32>(id) + sample_disk(r, rng))`, `(x as f32 +
    /// rng.gen_range(-2.0..2.0)) as u32`: a pixel index the code proves
    /// (an invocation id, a loop over an image, through the parameters
    /// every caller passes) converted to float, a random offset of mean 0
    /// added (a library draw, or a disk of any radius), and the sum
    /// truncated or floored back to a pixel (through a clamp to the
    /// image). `floor(i + d)` has mean `i - 0.5`: the picks lean half a
    /// pixel toward the origin. The fix adds the half to the index.
    fn truncated_jitter(&self, v: ValueId) -> Option<Finding> {
        let f = self.f;
        let Op::Cast(x) = *self.op(v) else {
            return None;
        };
        if !f.values[v].ty.is_int() || !f.values[x].ty.is_float() {
            return None;
        }
        let (sum, floored) = self.before_truncation(x)?;
        let Op::Binary(op @ (BinOp::Add | BinOp::Sub), a, b) = *self.op(sum) else {
            return None;
        };
        // The index operand and the sample: `i + d`, `d + i`, `i - d`.
        let disk = |x: ValueId| {
            let x = strip_use(f, x);
            (self.effect(x) == Some(crate::api::Effect::RandomDisk)).then_some(x)
        };
        let zero_mean = |x: ValueId| match self.facts.facts[strip_use(f, x)] {
            Fact::Random { lo, hi } => hi > lo && (lo + hi).abs() < MEAN_TOLERANCE,
            _ => false,
        };
        let centerless = |x: ValueId| match &self.facts.facts[x] {
            Fact::Index(i) if i.float && i.offset == Offset::Exact(0.0) && self.is_pixel(i) => {
                Some(i.clone())
            }
            _ => None,
        };
        let mut pairs = vec![(a, b)];
        if op == BinOp::Add {
            pairs.push((b, a));
        }
        let by_terms = pairs.into_iter().find_map(|(i, d)| {
            let index = centerless(i)?;
            let sample = disk(d).or_else(|| zero_mean(d).then(|| strip_use(f, d)))?;
            Some((i, sample, index))
        });
        // `x as f32 + rand() - 0.5`: the sum is the index, offset by mean 0.
        let (operand, sample, index) = match by_terms {
            Some(found) => found,
            None => {
                let Fact::Index(i) = &self.facts.facts[sum] else {
                    return None;
                };
                let Offset::Random { lo, hi } = i.offset else {
                    return None;
                };
                if !(hi > lo && (lo + hi).abs() < MEAN_TOLERANCE && i.float && self.is_pixel(i)) {
                    return None;
                }
                let operand = self.centerless_index(sum, 0)?;
                let sample = self.random_term(sum, 0)?;
                (operand, sample, i.clone())
            }
        };
        // An integer offset picks a neighbour whole: no half is lost.
        if f.values[sample].ty.is_int() {
            return None;
        }
        let name = self.name(&index);
        let mut labels = self.labels(&index);
        labels.push(Evidence {
            span: f.values[sample].span,
            message: "a random offset of mean 0 here".to_string(),
        });
        labels.push(Evidence {
            span: f.values[operand].span,
            message: "added to the pixel index here, which has no center offset".to_string(),
        });
        labels.push(Evidence {
            span: f.values[v].span,
            message: format!(
                "{} to a pixel here",
                if floored { "floored" } else { "truncated" }
            ),
        });
        let primary = f.values[sum].span;
        let target = f.values[operand].span;
        Some(Finding {
            rule: "corner-centered-jitter",
            message: format!(
                "random offset of mean 0 around the corner of pixel `{name}` is truncated to a pixel"
            ),
            primary,
            primary_label: format!(
                "`{name} + d` with `d` of mean 0 truncates to `{name} - 0.5` on average"
            ),
            labels,
            notes: vec![format!(
                "pixel `{name}` covers `[{name}, {name} + 1)`: an offset of mean 0 from `{name}` is centered on its corner, so the pixels picked lean half a pixel up and left (toward lower indices); from its center, `{name} + 0.5`, they spread evenly"
            )],
            fix: match self.minus_half_in_sum(sum, 0) {
                // `x + rand() - 0.5`: the half that moved it goes.
                Some((minus, keep, _)) => {
                    let (minus, keep) = (f.values[minus].span, f.values[keep].span);
                    primary.contains(minus).then(|| FixPlan::DropOffset {
                        parts: vec![(minus, keep)],
                    })
                }
                None => primary
                    .contains(target)
                    .then_some(FixPlan::AddHalf { target }),
            },
            fix_is_safe: true,
        })
    }

    /// The value truncated by a conversion `x` (through `floor`, `trunc`
    /// and a clamp or bound: truncation and floor agree above zero), and
    /// whether it was floored.
    fn before_truncation(&self, x: ValueId) -> Option<(ValueId, bool)> {
        use crate::api::Effect;
        let mut v = x;
        let mut floored = false;
        for _ in 0..6 {
            v = strip_use(self.f, v);
            match (self.effect(v), self.op(v)) {
                (Some(e @ (Effect::Floor | Effect::Trunc)), Op::Call(_, args))
                    if args.len() == 1 =>
                {
                    floored |= e == Effect::Floor;
                    v = args[0];
                }
                (Some(Effect::Clamp), Op::Call(_, args)) if args.len() == 3 => v = args[0],
                (Some(Effect::Max | Effect::Min), Op::Call(_, args)) if args.len() == 2 => {
                    v = args[0]
                }
                (_, Op::Binary(BinOp::Add | BinOp::Sub, ..)) => return Some((v, floored)),
                _ => return None,
            }
        }
        None
    }

    /// `v` divides a jittered pixel index by its extent: the extent the
    /// index runs over (an image dimension, or a loop bound where the
    /// index and the extent are named like a pixel coordinate and its
    /// extent), or a divisor named like an extent (`camera.resolution`)
    /// for an index the code proves addresses pixels (an invocation id)
    /// or an integer parameter named like a pixel coordinate.
    fn jittered_sample(&self, v: ValueId) -> Option<Jittered> {
        let Op::Binary(op, n, d) = *self.op(v) else {
            return None;
        };
        let divisor = (op == BinOp::Div).then(|| self.unconverted(d, true));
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
                name_tied: false,
                extent: (op == BinOp::Div).then(|| self.unconverted(d, false)),
            });
        }
        // `2.0 * (p + j) / res`: a constant factor is no other grid.
        let n = match *self.op(strip_use(self.f, n)) {
            Op::Binary(BinOp::Mul, a, b) if self.constant(a).is_some() => b,
            Op::Binary(BinOp::Mul, a, b) if self.constant(b).is_some() => a,
            _ => n,
        };
        let named = |is: fn(&str) -> bool| {
            divisor.is_some_and(|d| self.extent_names(d).iter().any(|n| is(n)))
        };
        if op != BinOp::Div
            || !self.f.values[v].ty.is_float()
            || !named(crate::names::is_extent_name)
            || self.const_of(d)
        {
            return None;
        }
        let index = match &self.facts.facts[n] {
            Fact::Index(index) if index.float && index.extent.is_none() && self.is_pixel(index) => {
                index.clone()
            }
            // Both ends by name: an image's extent (not `kernel_size`).
            Fact::Unknown if named(crate::names::is_image_extent_name) => {
                self.jittered_parameter(n, 0)?
            }
            _ => return None,
        };
        Some(Jittered {
            index,
            numerator: n,
            divisor: self.f.values[d].span,
            name_tied: true,
            extent: Some(self.unconverted(d, false)),
        })
    }

    /// `px as f32 + jx` with `px` an integer parameter named like a pixel
    /// coordinate and `jx` a random sample: the parameter as an index,
    /// offset by the sample (and the constants added).
    fn jittered_parameter(&self, v: ValueId, depth: usize) -> Option<Index> {
        if depth > 8 {
            return None;
        }
        match *self.op(v) {
            Op::Use(x) => self.jittered_parameter(x, depth + 1),
            Op::Binary(op @ (BinOp::Add | BinOp::Sub), a, b) => {
                let offset = |x: ValueId, sign: f64| match self.facts.facts[x] {
                    Fact::Random { lo, hi } if sign > 0.0 => Some(Offset::Random { lo, hi }),
                    Fact::Random { lo, hi } => Some(Offset::Random { lo: -hi, hi: -lo }),
                    _ => self.constant(x).map(|c| Offset::Exact(c * sign)),
                };
                let sign = if op == BinOp::Add { 1.0 } else { -1.0 };
                let (index, other) = match self.jittered_parameter(a, depth + 1) {
                    Some(i) => (i, offset(b, sign)?),
                    None if op == BinOp::Add => (
                        self.pixel_parameter(b)
                            .or_else(|| self.jittered_parameter(b, depth + 1))?,
                        offset(a, 1.0)?,
                    ),
                    None => return None,
                };
                let offset = index.offset.combined(other)?;
                Some(Index { offset, ..index })
            }
            // `pixel.as_vec2()`
            Op::Call(_, ref args)
                if args.len() == 1
                    && self.f.values[v].ty.is_float()
                    && self.effect(v) == Some(crate::api::Effect::Convert) =>
            {
                let i = self.pixel_parameter(args[0])?;
                Some(Index { float: true, ..i })
            }
            _ => self.pixel_parameter(v).filter(|i| i.float),
        }
    }

    /// [`Q::named_parameter_index`], but not a step (`dx`), a world
    /// position (`world_x`) or a tile's coordinate (`tile_x`): their
    /// jitter is no pixel's.
    fn pixel_parameter(&self, v: ValueId) -> Option<Index> {
        let i = self.named_parameter_index(v)?;
        let Op::Param(n) = *self.op(i.root) else {
            return None;
        };
        let name = &self.f.params[n].name;
        let other = crate::names::is_offset_name(name)
            || crate::names::is_world_position_name(name)
            || crate::names::is_tile_coordinate_name(name);
        (!other).then_some(i)
    }

    /// The term of the sum `v` that is the jittered parameter (where the
    /// label goes).
    fn parameter_term(&self, v: ValueId, depth: usize) -> Option<ValueId> {
        if depth > 8 {
            return None;
        }
        match *self.op(v) {
            Op::Use(x) => self.parameter_term(x, depth + 1),
            Op::Binary(BinOp::Add | BinOp::Sub, a, b) => self
                .parameter_term(a, depth + 1)
                .or_else(|| self.parameter_term(b, depth + 1)),
            _ => self.jittered_parameter(v, depth + 1).map(|_| v),
        }
    }

    /// The value `v` converts (`dims` of `vec2<f32>(dims)`, `w` of `w as
    /// f32`): as the code reads it, or, `through_lets`, as it was made.
    fn unconverted(&self, mut v: ValueId, through_lets: bool) -> ValueId {
        for _ in 0..6 {
            match self.op(v) {
                Op::Cast(x) | Op::Unary(UnOp::Deref, x) => v = *x,
                Op::Use(x) if through_lets => v = *x,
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
        // An integer offset (`gen_range(-1..=1)`, also converted to float
        // before the add) picks a neighbour: no sub-pixel jitter.
        if self.integer_offset(sample) {
            return None;
        }
        let root_is_int = f.values[index.root].ty.is_int() || !f.values[index.root].ty.is_float();
        let mut safe = root_is_int && !c.name_tied;
        // The offset alone has mean 0 (`rand() - 0.5`, a `let` or a helper
        // holding it): the finding and the fix go on it.
        let offset = strip_use(f, sample);
        // A value the branches merge (`let jx = if … { … } else { … }`, a
        // `let mut` assigned again on a branch) has no text of its own: the
        // finding goes on its read, and there is no fix (the half would
        // have to go into each branch).
        let merged = matches!(self.op(offset), Op::Phi(_))
            || f.values[offset].span.end <= f.values[offset].span.start;
        let zero_mean = matches!(self.facts.facts[offset], Fact::Random { lo, hi } if (lo + hi).abs() < MEAN_TOLERANCE);
        let (primary, fix) = if zero_mean {
            let span = if merged {
                [sample, numerator, v]
                    .map(|x| f.values[x].span)
                    .into_iter()
                    .find(|s| s.end > s.start)?
            } else {
                f.values[offset].span
            };
            // A `let` read elsewhere too would change there as well.
            // A tuple destructured by `let (jx, jy) = (…, …)` that nothing
            // reads whole is no read of its parts.
            let unread = |u: ValueId| {
                self.facts.users[u]
                    .iter()
                    .all(|w| matches!(self.op(*w), Op::Opaque(_)))
            };
            let reads = self.facts.users[offset]
                .iter()
                .filter(|u| match self.op(**u) {
                    Op::Opaque(_) => false,
                    Op::Construct(_) => !unread(**u),
                    _ => true,
                })
                .count();
            safe &= reads <= 1 && !self.components_read_elsewhere(offset);
            let plan = match (self.minus_half_each(offset), self.centered_range(offset)) {
                _ if merged => None,
                (Some(parts), _) => Some(FixPlan::DropOffset { parts }),
                (None, Some((range, inclusive))) => Some(FixPlan::UnitRange { range, inclusive }),
                // A part of a tuple made elsewhere (`let (jx, jy) = if …`):
                // its span is a pattern, no place for `+ 0.5`.
                (None, None) if self.field_of_unknown(offset) => None,
                (None, None) => Some(FixPlan::AddHalf { target: span }),
            };
            (span, plan)
        } else {
            let minus_half = self.minus_half_in_sum(numerator, 0);
            let plan = match minus_half {
                Some((sum, keep, _)) => Some(FixPlan::DropOffset {
                    parts: vec![(f.values[sum].span, f.values[keep].span)],
                }),
                None => self
                    .centerless_index(numerator, 0)
                    .map(|t| FixPlan::AddHalf {
                        target: f.values[t].span,
                    }),
            };
            let inside = |s: Span| mapped.contains(s);
            let plan = plan.filter(|p| match p {
                FixPlan::DropOffset { parts } => parts.iter().all(|(sum, _)| inside(*sum)),
                FixPlan::AddHalf { target } => inside(*target),
                _ => false,
            });
            // `x + rand() - 0.5`: the offset is the sample and the half.
            let offset = minus_half.and_then(|(_, _, half)| {
                let (s, h) = (f.values[sample].span, f.values[half].span);
                let joined = Span::new(s.start.min(h.start), s.end.max(h.end));
                mapped.contains(joined).then_some(joined)
            });
            (offset.unwrap_or(mapped), plan)
        };
        // A WGSL `var` read has no text: the merged offset is reported on
        // the sum it is added in.
        let read_has_text = f.values[sample].span.end > f.values[sample].span.start;
        let offset_alone = (zero_mean && (read_has_text || !merged)) || primary != mapped;
        let mut labels = self.labels(index);
        if !offset_alone && read_has_text {
            labels.push(Evidence {
                span: f.values[sample].span,
                message: "a random sample here".to_string(),
            });
        }
        let operand = self
            .centerless_index(numerator, 0)
            .or_else(|| self.parameter_term(numerator, 0))
            .map_or(at, |i| f.values[i].span);
        labels.push(Evidence {
            span: operand,
            message: "added to the pixel index here, which has no center offset".to_string(),
        });
        // A WGSL `let` is its initializer: then the conversion's argument
        // as written.
        let extent = match c.extent {
            Some(e) if divisor.contains(f.values[e].span) => super::text_of(f.values[e].span),
            Some(_) => format!("{{inner:{}:{}}}", divisor.start, divisor.end),
            None => "{text}".to_string(),
        };
        labels.push(Evidence {
            span: divisor,
            message: format!("then divided by the extent `{extent}` here"),
        });
        let (lo, hi) = (shown(lo), shown(hi));
        // `gen_range(-0.5..=0.5)` reaches its end.
        let close = if self.inclusive_range(sample) {
            ']'
        } else {
            ')'
        };
        let range = format!("[{}, {}{close}", signed(&name, lo), signed(&name, hi));
        Some(Finding {
            rule: "corner-centered-jitter",
            message: format!(
                "random offset in `[{lo}, {hi}{close}` centers the samples of pixel `{name}` on its corner"
            ),
            primary,
            primary_label: if offset_alone {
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

    /// The values the offset `v` is read from, through lets and
    /// conversions (`dy` of `dy as f32`, the call of `f32::from(…)`).
    fn converted_from(&self, v: ValueId) -> Vec<ValueId> {
        let mut chain = vec![v];
        let mut v = v;
        for _ in 0..8 {
            v = match self.op(v) {
                Op::Use(x) | Op::Cast(x) => *x,
                Op::Call(_, args)
                    if args.len() == 1 && self.effect(v) == Some(crate::api::Effect::Convert) =>
                {
                    args[0]
                }
                _ => break,
            };
            chain.push(v);
        }
        chain
    }

    /// The offset `v` is an integer before it is converted: typed so, a
    /// draw from a range of integers (`gen_range(-1..=1) as f32`), or an
    /// untyped draw the integer arithmetic it takes part in types (`x as
    /// i32 + gen_range(-1..=1)`). Other integer users (`bitcast<u32>(j)`
    /// reseeding a hash) say nothing of the offset.
    fn integer_offset(&self, v: ValueId) -> bool {
        self.converted_from(v).into_iter().any(|x| {
            self.f.values[x].ty.is_int()
                || self.integer_range(x)
                || self.facts.users[x].iter().any(|u| {
                    self.f.values[*u].ty.is_int()
                        && matches!(
                            self.op(*u),
                            Op::Binary(
                                BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div | BinOp::Rem,
                                ..
                            )
                        )
                })
        })
    }

    /// The range `rng.gen_range(…)` draws `v` from, as its op.
    fn drawn_range(&self, v: ValueId) -> Option<&Op> {
        let Op::Call(callee, args) = self.op(v) else {
            return None;
        };
        if self.effect(v) != Some(crate::api::Effect::RandomRange) {
            return None;
        }
        let range = *args.get(usize::from(matches!(callee, Callee::Method(_))))?;
        Some(self.op(range))
    }

    /// `gen_range(-1..=1)`: a draw from a range whose ends are integers.
    fn integer_range(&self, v: ValueId) -> bool {
        let int = |x: &Option<ValueId>| x.is_some_and(|x| self.f.values[x].ty.is_int());
        matches!(self.drawn_range(v), Some(Op::Range { start, end, .. }) if int(start) || int(end))
    }

    /// The offset `v` is drawn from an inclusive range (`gen_range(-0.5..=0.5)`).
    fn inclusive_range(&self, v: ValueId) -> bool {
        self.converted_from(v).into_iter().any(|x| {
            matches!(
                self.drawn_range(x),
                Some(Op::Range {
                    inclusive: true,
                    ..
                })
            )
        })
    }

    /// `rng.gen_range(-0.5..0.5)`: the range's span, and whether it is
    /// inclusive.
    fn centered_range(&self, v: ValueId) -> Option<(Span, bool)> {
        let Op::Call(callee, args) = self.op(v) else {
            return None;
        };
        if self.effect(v) != Some(crate::api::Effect::RandomRange) {
            return None;
        }
        let range = *args.get(usize::from(matches!(callee, Callee::Method(_))))?;
        let Op::Range {
            start: Some(lo),
            end: Some(hi),
            inclusive,
        } = *self.op(range)
        else {
            return None;
        };
        (self.constant(lo) == Some(-0.5) && self.constant(hi) == Some(0.5))
            .then_some((self.f.values[range].span, inclusive))
    }

    /// `v` is a field of a value that is no literal aggregate (a tuple a
    /// branch or a call made).
    fn field_of_unknown(&self, v: ValueId) -> bool {
        matches!(*self.op(v), Op::Field(base, _)
            if !matches!(self.op(strip_use(self.f, base)), Op::Construct(_)))
    }

    /// The vector offset `v` is built of `let`s some other code reads too
    /// (`vec2(jx, jy)` with `jx` a weight as well): editing their
    /// initializers changes that code.
    fn components_read_elsewhere(&self, v: ValueId) -> bool {
        let parts = match self.op(v) {
            Op::Construct(parts) => parts,
            Op::Call(_, args) if self.effect(v) == Some(crate::api::Effect::VectorNew) => args,
            _ => return false,
        };
        parts.iter().any(|p| {
            let c = strip_use(self.f, *p);
            self.facts.users[c]
                .iter()
                .any(|u| *u != v && !parts.contains(u) && !matches!(self.op(*u), Op::Opaque(_)))
        })
    }

    /// [`Self::minus_half`] of the offset, or of each component of a
    /// vector of them (`vec2(rand() - 0.5, rand() - 0.5)`).
    fn minus_half_each(&self, v: ValueId) -> Option<Vec<(Span, Span)>> {
        let span =
            |(sum, keep): (ValueId, ValueId)| (self.f.values[sum].span, self.f.values[keep].span);
        if let Some(one) = self.minus_half(v) {
            return Some(vec![span(one)]);
        }
        let parts = match self.op(v) {
            Op::Construct(parts) => parts,
            Op::Call(_, args) if self.effect(v) == Some(crate::api::Effect::VectorNew) => args,
            _ => return None,
        };
        // `vec2(r, r)`: one edit of `r`.
        let mut edits: Vec<(Span, Span)> = parts
            .iter()
            .map(|p| self.minus_half(strip_use(self.f, *p)).map(span))
            .collect::<Option<_>>()?;
        edits.sort();
        edits.dedup();
        Some(edits)
    }

    /// The `- 0.5` in the sum of an index and a sample in `[0, 1)`
    /// (`x + rand() - 0.5`, `x - 0.5 + rand()`): the sum it is subtracted
    /// in, the operand that stays and the half.
    fn minus_half_in_sum(&self, v: ValueId, depth: usize) -> Option<(ValueId, ValueId, ValueId)> {
        if depth > 8 {
            return None;
        }
        match *self.op(v) {
            Op::Use(x) | Op::Cast(x) => self.minus_half_in_sum(x, depth + 1),
            Op::Binary(BinOp::Sub, a, h) if self.constant(h) == Some(0.5) && self.indexed(a) => {
                Some((v, a, h))
            }
            Op::Binary(BinOp::Add | BinOp::Sub, a, b) => [a, b]
                .into_iter()
                .filter(|x| self.indexed(*x))
                .find_map(|x| self.minus_half_in_sum(x, depth + 1)),
            _ => None,
        }
    }

    /// `v` is an index, or a sum with a jittered parameter in it.
    fn indexed(&self, v: ValueId) -> bool {
        matches!(self.facts.facts[v], Fact::Index(_)) || self.parameter_term(v, 0).is_some()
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
                        // A jittered parameter's sum has no fact of its own.
                        Fact::Unknown => self.random_term(x, depth + 1),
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

/// A bound as a message prints it: a sample made of 32 bits reaches
/// `0.5000000000000002`, which reads as `0.5`.
fn shown(c: f64) -> f64 {
    (c * 1e6).round() / 1e6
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
