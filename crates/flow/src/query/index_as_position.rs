//! `index-as-position`: a pixel index used as a point in continuous space.

use super::{Finding, FixPlan, Q};
use crate::analysis::ModuleFacts;
use crate::api::Effect;
use crate::facts::{Evidence, Fact, Index, Key, Offset};
use crate::ir::*;
use crate::names;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Convention {
    /// Pixel `i`'s center is at `i`.
    IntegerCenters,
    /// Pixel `i` covers `[i, i + 1)`.
    Edges,
}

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
        let by_component: Vec<Fact>;
        let pairs: Vec<(&Fact, &Fact)> = match (fa, fb) {
            (Fact::Tuple(xs), Fact::Tuple(cs)) if xs.len() == cs.len() => {
                xs.iter().zip(cs).collect()
            }
            (
                Fact::Tuple(xs),
                Fact::Center {
                    parts,
                    span,
                    halved,
                    ..
                },
            ) if xs.len() == parts.len() => {
                by_component = parts
                    .iter()
                    .map(|&extent| Fact::Center {
                        extent,
                        span: *span,
                        parts: vec![],
                        halved: *halved,
                    })
                    .collect();
                xs.iter().zip(&by_component).collect()
            }
            (Fact::Index(_), Fact::Center { .. }) => vec![(fa, fb)],
            _ => return None,
        };
        let mut first: Option<(&Index, Span)> = None;
        let mut halved_extents: Vec<Option<Span>> = Vec::new();
        let mut centered: Vec<Key> = Vec::new();
        for (x, c) in pairs {
            let (
                Fact::Index(i),
                Fact::Center {
                    extent,
                    span,
                    halved,
                    ..
                },
            ) = (x, c)
            else {
                return None;
            };
            let same = i.extent == Some(*extent)
                || (i.extent.is_none() && self.facts.api_extents.contains(extent));
            let pixel = self.is_pixel(i) || names::is_pixel_index_name(&self.name(i));
            if !i.float || i.offset != Offset::Exact(0.0) || !same || !pixel {
                return None;
            }
            first.get_or_insert((i, *span));
            centered.push(*extent);
            if !halved_extents.contains(halved) {
                halved_extents.push(*halved);
            }
        }
        let (index, center) = first?;
        // Divided by an extent somewhere after: a normalized mapping, the
        // other rule's business. A radius or a zoom keeps it a position.
        if self.divided_by_extent(at, &centered, 0) {
            return None;
        }
        let name = self.name(index);
        let mut labels = self.labels(index);
        labels.push(Evidence {
            span: center,
            message: "an extent's center, in the edge convention (pixel centers are at i + 0.5)"
                .to_string(),
        });
        let mut notes = vec![
            "measured from the center at extent / 2, pixel 0 and pixel extent - 1 are not symmetric: the result is off by half a pixel".to_string(),
        ];
        let fix = match self.sampling_convention(at) {
            Some((Convention::IntegerCenters, evidence)) => {
                labels.push(Evidence {
                    span: self.f.values[evidence].span,
                    message: "the position is read back with integer pixel centers here"
                        .to_string(),
                });
                notes.push("the code reads its positions with pixel centers on integers: in that convention the center of an extent E is (E - 1) / 2".to_string());
                let extents: Option<Vec<Span>> = halved_extents.into_iter().collect();
                extents.map(|extents| FixPlan::MoveCenterToIntegerCenters { extents })
            }
            _ => Some(FixPlan::AddHalf {
                target: self.f.values[a].span,
            }),
        };
        Some(Finding {
            rule: "index-as-position",
            message: format!(
                "pixel index `{name}` is used as a position without the half-pixel offset"
            ),
            primary: self.f.values[a].span,
            primary_label: "this is the pixel's corner, not its center".to_string(),
            labels,
            notes,
            fix,
            fix_is_safe: self.is_pixel(index),
        })
    }

    /// How the code reads back the position computed at `v` after a
    /// rotation or any affine transform and the center added back: `round()`,
    /// bilinear weights `p - p.floor()` or `fract(p)`, or `(p + 0.5) / E`
    /// put pixel centers on integers; `floor()`, truncation or `p - 0.5`
    /// put them at `i + 0.5`. `None` when nothing says, or the reads
    /// disagree. The value returned with the convention is its evidence.
    fn sampling_convention(&self, v: ValueId) -> Option<(Convention, ValueId)> {
        let mut found: Option<(Convention, ValueId)> = None;
        let mut seen = std::collections::HashSet::new();
        let mut stack = vec![(v, false, 0usize)];
        while let Some((x, recentered, depth)) = stack.pop() {
            if depth > 12 || !seen.insert((x, recentered)) {
                continue;
            }
            for &u in &self.facts.users[x] {
                let other = match self.op(u) {
                    Op::Binary(_, a, b) => Some(if *a == x { *b } else { *a }),
                    _ => None,
                };
                let half = other.is_some_and(|o| self.const_value(o) == Some(0.5));
                let is_center = other.is_some_and(|o| self.is_center(o));
                let float = self.f.values[u].ty.is_float();
                let mut follow = |still: bool| stack.push((u, still, depth + 1));
                let verdict = match self.op(u) {
                    Op::Binary(BinOp::Add, ..) if recentered && half => {
                        Some(Convention::IntegerCenters)
                    }
                    Op::Binary(BinOp::Sub, a, _) if recentered && half && *a == x => {
                        Some(Convention::Edges)
                    }
                    Op::Binary(BinOp::Add, ..) if is_center && !recentered => {
                        follow(true);
                        None
                    }
                    Op::Binary(BinOp::Add | BinOp::Sub | BinOp::Mul, ..)
                    | Op::Unary(UnOp::Neg, _)
                        if !recentered =>
                    {
                        follow(false);
                        None
                    }
                    Op::Use(_) | Op::Field(..) | Op::Construct(_) => {
                        follow(recentered);
                        None
                    }
                    Op::Cast(_) if float => {
                        follow(recentered);
                        None
                    }
                    Op::Cast(_) if recentered && self.f.values[u].ty.is_int() => {
                        Some(Convention::Edges)
                    }
                    Op::Call(..) => match self.effect(u) {
                        Some(Effect::Round | Effect::FractFloor | Effect::FractTrunc)
                            if recentered =>
                        {
                            Some(Convention::IntegerCenters)
                        }
                        Some(Effect::Floor | Effect::Trunc) if recentered => {
                            if self.weights_by_distance_to_floor(x, u) {
                                Some(Convention::IntegerCenters)
                            } else {
                                Some(Convention::Edges)
                            }
                        }
                        Some(Effect::VectorNew | Effect::Clamp | Effect::Min | Effect::Max) => {
                            follow(recentered);
                            None
                        }
                        _ => None,
                    },
                    _ => None,
                };
                match (verdict, found) {
                    (Some(c), Some((prev, _))) if prev != c => return None,
                    (Some(c), None) => found = Some((c, u)),
                    _ => {}
                }
            }
        }
        found
    }

    /// An extent's center, or a vector of them.
    fn is_center(&self, v: ValueId) -> bool {
        match &self.facts.facts[v] {
            Fact::Center { .. } => true,
            Fact::Tuple(parts) => parts.iter().all(|p| matches!(p, Fact::Center { .. })),
            _ => false,
        }
    }

    /// `p - floor(p)` beside `floor(p)` (the call `floor`): bilinear
    /// weights, which put the pixel centers on integers.
    fn weights_by_distance_to_floor(&self, p: ValueId, floor: ValueId) -> bool {
        let strip = |mut v: ValueId| {
            for _ in 0..4 {
                match self.op(v) {
                    Op::Use(x) | Op::Cast(x) => v = *x,
                    _ => break,
                }
            }
            v
        };
        let floored_of = |v: ValueId| match self.op(strip(v)) {
            Op::Call(_, args) if self.effect(strip(v)) == Some(self.effect(floor)?) => {
                args.first().map(|a| strip(*a))
            }
            _ => None,
        };
        let p = strip(p);
        self.f.values.iter().any(|val| match &val.op {
            Op::Binary(BinOp::Sub, a, b) => strip(*a) == p && floored_of(*b) == Some(p),
            _ => false,
        })
    }

    fn const_value(&self, v: ValueId) -> Option<f64> {
        match self.op(v) {
            Op::Const(c) => Some(*c),
            Op::Use(x) | Op::Cast(x) => self.const_value(*x),
            Op::Call(..) if self.effect(v) == Some(Effect::Splat) => match self.op(v) {
                Op::Call(_, args) => args.last().and_then(|a| self.const_value(*a)),
                _ => None,
            },
            Op::Construct(parts) | Op::Call(_, parts)
                if !parts.is_empty()
                    && (matches!(self.op(v), Op::Construct(_))
                        || self.effect(v) == Some(Effect::VectorNew)) =>
            {
                let first = self.const_value(parts[0])?;
                parts
                    .iter()
                    .all(|p| self.const_value(*p) == Some(first))
                    .then_some(first)
            }
            _ => None,
        }
    }

    fn divided_by_extent(&self, v: ValueId, extents: &[Key], depth: usize) -> bool {
        if depth > 4 {
            return false;
        }
        self.facts.users[v].iter().any(|&u| match self.op(u) {
            Op::Binary(BinOp::Div, a, b) if *a == v => {
                self.extent_derived(*b, extents, 0) || self.divided_by_extent(u, extents, depth + 1)
            }
            Op::Binary(BinOp::Mul, a, b)
                if matches!(
                    self.facts.facts[if *a == v { *b } else { *a }],
                    Fact::PerExtent { .. }
                ) =>
            {
                true
            }
            // The center added back: a position again, read back by the
            // division (a sampling coordinate), not a normalized mapping.
            Op::Binary(BinOp::Add, a, b) if self.is_center(if *a == v { *b } else { *a }) => false,
            Op::Binary(BinOp::Mul | BinOp::Add | BinOp::Sub, ..) | Op::Cast(_) | Op::Use(_) => {
                self.divided_by_extent(u, extents, depth + 1)
            }
            _ => false,
        })
    }

    /// `v` is computed from an extent (one of `extents`, or one an image
    /// API proves), its center or a reciprocal of one.
    fn extent_derived(&self, v: ValueId, extents: &[Key], depth: usize) -> bool {
        if depth > 6 {
            return false;
        }
        let key = self.facts.keys[v];
        if extents.contains(&key)
            || self.facts.api_extents.contains(&key)
            || matches!(
                self.facts.facts[v],
                Fact::Center { .. } | Fact::PerExtent { .. }
            )
        {
            return true;
        }
        match self.op(v) {
            Op::Use(x) | Op::Cast(x) | Op::Unary(_, x) | Op::Field(x, _) => {
                self.extent_derived(*x, extents, depth + 1)
            }
            Op::Binary(_, a, b) => {
                self.extent_derived(*a, extents, depth + 1)
                    || self.extent_derived(*b, extents, depth + 1)
            }
            Op::Call(_, args) | Op::Construct(args) => args
                .iter()
                .any(|a| self.extent_derived(*a, extents, depth + 1)),
            _ => false,
        }
    }
}
