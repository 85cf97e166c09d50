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
        out.extend(q.uncentered_siblings());
        out.extend(q.helper_measures(m, facts));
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
            // A name alone (`x` over `0..GRID_W`, a grid of world cells)
            // is no pixel: it needs an image's extent or a pixel API too.
            let pixel = self.is_pixel(i)
                || (names::is_pixel_index_name(&self.name(i))
                    && (self.proven_extent(*extent)
                        || self.reaches_pixel_api(at)
                        || self.stored_at(i.root)));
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
        // other rule's business. A radius or a zoom keeps it a position,
        // and so does a distance, whatever it is divided by (a radial
        // fade over its largest radius `min(w, h) / 2`).
        if self.effect(at) != Some(Effect::Distance) && self.divided_by_extent(at, &centered, 0) {
            return None;
        }
        // A position in the image's own space: one laid out about the
        // center and handed on (instances placed in world units) is no
        // pixel's position.
        if self.effect(at) != Some(Effect::Distance) && !self.reaches_pixel_use(at) {
            return None;
        }
        // The half added to the difference on the way to what measures
        // it (`x - cx + 0.5`): the center measured after all. Added to
        // another use only, the fix would move that use too.
        let shifted_elsewhere = match self.op(at) {
            Op::Binary(BinOp::Sub, ..) => match self.shifted_after(at, BinOp::Add) {
                (true, false) => return None,
                (shifted, _) => shifted,
            },
            _ => false,
        };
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
        if shifted_elsewhere {
            notes.push("the fix is unsafe: another use of the difference adds the half itself, and would get it twice".to_string());
        }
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
            fix_is_safe: self.is_pixel(index) && !shifted_elsewhere,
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
                let half = other.is_some_and(|o| self.constant(o) == Some(0.5));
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

    /// What is computed from `v` is used in the image's own pixel space:
    /// compared (against a radius, an extent), measured as a distance or
    /// a vector's length, used to read, sample or write a pixel, stored in
    /// a buffer element at a pixel index, or returned from `from_fn`'s
    /// closure as the pixel.
    fn reaches_pixel_use(&self, v: ValueId) -> bool {
        self.used_downstream(v, |u, x| self.pixel_use(u, x))
    }

    /// A value computed from `v` (16 steps of users at most) is returned
    /// from `from_fn`'s closure as the pixel, or is used as `x` by a `u`
    /// for which `used(u, x)` holds.
    fn used_downstream(&self, v: ValueId, used: impl Fn(ValueId, ValueId) -> bool) -> bool {
        let mut seen = std::collections::HashSet::new();
        let mut stack = vec![(v, 0usize)];
        while let Some((x, depth)) = stack.pop() {
            if depth > 16 || !seen.insert(x) {
                continue;
            }
            if self.returned_from_from_fn(x) {
                return true;
            }
            for &u in &self.facts.users[x] {
                if used(u, x) {
                    return true;
                }
                stack.push((u, depth + 1));
            }
        }
        false
    }

    /// `u` uses `x` in the image's own pixel space itself (see
    /// [`Q::reaches_pixel_use`]).
    fn pixel_use(&self, u: ValueId, x: ValueId) -> bool {
        match self.op(u) {
            Op::Binary(op, ..) => op.is_comparison(),
            Op::Index(_, i) => *i == x,
            Op::Call(_, args) => match self.effect(u) {
                Some(Effect::Distance | Effect::Load | Effect::Store | Effect::Sample) => true,
                Some(Effect::NonNegative) => args
                    .first()
                    .is_some_and(|a| self.f.values[*a].ty.width >= 2),
                _ => false,
            },
            Op::Opaque(parts) => {
                parts.len() == 2 && parts[1] == x && self.per_pixel_place(parts[0])
            }
            _ => false,
        }
    }

    /// `x` is the body's value of a closure passed to `from_fn`: the pixel.
    fn returned_from_from_fn(&self, x: ValueId) -> bool {
        self.facts.users[x].iter().any(|&l| {
            matches!(self.op(l), Op::Lambda(items) if items.last() == Some(&x))
                && self.facts.users[l]
                    .iter()
                    .any(|&c| self.effect(c) == Some(Effect::FromFn))
        })
    }

    /// A store target that is one pixel's place: `buf[i]` with a
    /// subscript computed from a pixel index.
    fn per_pixel_place(&self, target: ValueId) -> bool {
        match self.op(target) {
            Op::Index(_, i) => self.computed_from_pixel_index(*i, 0),
            _ => false,
        }
    }

    fn computed_from_pixel_index(&self, v: ValueId, depth: usize) -> bool {
        if depth > 8 {
            return false;
        }
        if let Fact::Index(i) = &self.facts.facts[v] {
            if self.pixel_or_named(i) {
                return true;
            }
        }
        match self.op(v) {
            Op::Use(x) | Op::Cast(x) | Op::Field(x, _) => {
                self.computed_from_pixel_index(*x, depth + 1)
            }
            Op::Binary(BinOp::Add | BinOp::Mul | BinOp::Sub, a, b) => {
                self.computed_from_pixel_index(*a, depth + 1)
                    || self.computed_from_pixel_index(*b, depth + 1)
            }
            _ => false,
        }
    }

    /// What is computed from `v` reads, writes or samples a pixel, is
    /// stored in a buffer element at a pixel index, or is returned from
    /// `from_fn`'s closure as the pixel: unlike a comparison or a
    /// distance, evidence that the space is an image's.
    fn reaches_pixel_api(&self, v: ValueId) -> bool {
        self.used_downstream(v, |u, x| match self.op(u) {
            Op::Call(..) => matches!(
                self.effect(u),
                Some(Effect::Load | Effect::Store | Effect::Sample)
            ),
            Op::Opaque(parts) => {
                parts.len() == 2 && parts[1] == x && self.per_pixel_place(parts[0])
            }
            _ => false,
        })
    }

    /// The function stores into a buffer element at a subscript computed
    /// from the index `root` (`buf[x] = 255` under a test of the
    /// position): the index addresses a buffer's pixels.
    fn stored_at(&self, root: ValueId) -> bool {
        let key = self.facts.keys[root];
        self.f.values.iter().any(|val| match &val.op {
            Op::Opaque(parts) if parts.len() == 2 => match self.op(parts[0]) {
                Op::Index(_, s) => self.subscript_of(*s, key, 0),
                _ => false,
            },
            _ => false,
        })
    }

    /// The subscript `v` is computed from the value of key `key`.
    fn subscript_of(&self, v: ValueId, key: Key, depth: usize) -> bool {
        if depth > 8 {
            return false;
        }
        if self.facts.keys[v] == key {
            return true;
        }
        match self.op(v) {
            Op::Use(x) | Op::Cast(x) => self.subscript_of(*x, key, depth + 1),
            Op::Binary(BinOp::Add | BinOp::Mul | BinOp::Sub, a, b) => {
                self.subscript_of(*a, key, depth + 1) || self.subscript_of(*b, key, depth + 1)
            }
            _ => false,
        }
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

/// The uses of a pixel position as a corner in one block (`(user,
/// operand)`), and the centered use of another branch.
struct BranchUses {
    block: BlockId,
    sibling: ValueId,
    uses: Vec<(ValueId, ValueId)>,
}

impl Q<'_> {
    /// Uses of one float pixel position without the half offset, in a
    /// branch where another branch adds `+ 0.5` to it before using it as a
    /// position: the code's own convention is pixel centers. The position
    /// is one value with its reads, components and integer shifts
    /// ([`Q::position_family`]).
    fn uncentered_siblings(&self) -> Vec<Finding> {
        let mut out = Vec::new();
        let mut covered = vec![false; self.f.values.len()];
        // One family at a time: `family` marks `members`.
        let mut family = vec![false; self.f.values.len()];
        let mut members: Vec<ValueId> = Vec::new();
        for (v, val) in self.f.values.iter().enumerate() {
            if matches!(val.op, Op::Use(_)) || !val.ty.is_float() || covered[v] {
                continue;
            }
            let Some(index) = self.pixel_position(v) else {
                continue;
            };
            for m in members.drain(..) {
                family[m] = false;
            }
            members = self.position_family(v, &mut family);
            for &m in &members {
                covered[m] = true;
            }
            let family = &family[..];
            let sites: Vec<(ValueId, ValueId)> = members
                .iter()
                .flat_map(|&m| self.facts.users[m].iter().map(move |&u| (u, m)))
                .filter(|&(u, _)| !family[u])
                .collect();
            let centered: Vec<ValueId> = sites
                .iter()
                .filter(|&&(u, w)| self.centers(u, w))
                .map(|&(u, _)| u)
                .collect();
            if centered.is_empty() {
                continue;
            }
            // One finding per block: the uses of one branch, together.
            let mut by_block: Vec<BranchUses> = Vec::new();
            for &(u, w) in &sites {
                if !self.used_as_position(u, w, v, family) {
                    continue;
                }
                let block = self.f.values[u].block;
                if let Some(entry) = by_block.iter_mut().find(|e| e.block == block) {
                    entry.uses.push((u, w));
                    continue;
                }
                let Some(&sibling) = centered
                    .iter()
                    .find(|&&c| self.exclusive(self.f.values[c].block, block))
                else {
                    continue;
                };
                by_block.push(BranchUses {
                    block,
                    sibling,
                    uses: vec![(u, w)],
                });
            }
            for BranchUses { sibling, uses, .. } in by_block {
                let (u, w) = uses[0];
                let name = self.name_of(v, 0).unwrap_or_else(|| self.name(&index));
                let own_span = uses.len() == 1 && matches!(self.op(w), Op::Use(_));
                let read = w != v && matches!(self.op(w), Op::Use(_) | Op::Field(..));
                let primary = match self.built_part(w, v, family) {
                    Some(part) => part,
                    None if read => w,
                    None => u,
                };
                let mut labels = self.labels(&index);
                labels.push(Evidence {
                    span: self.f.values[sibling].span,
                    message: format!("another branch uses `{name}` at the pixel center here"),
                });
                out.push(Finding {
                    rule: "index-as-position",
                    message: format!(
                        "pixel index `{name}` is used as a position without the half-pixel offset its other uses add"
                    ),
                    primary: self.f.values[primary].span,
                    primary_label: "used here as the pixel's corner".to_string(),
                    labels,
                    notes: vec![
                        "the same position is offset by 0.5 to the pixel center in another branch: here it is half a pixel off that convention".to_string(),
                    ],
                    fix: own_span.then(|| FixPlan::AddHalf {
                        target: self.f.values[w].span,
                    }),
                    fix_is_safe: false,
                });
            }
        }
        out
    }

    /// The values that are the pixel position `v` itself: its reads, its
    /// components (`xy.x`), shifts by an integer (`xy.x + f32(i)`, a
    /// neighbour) and vectors built of these (`vec2(xy.x + f32(i), xy.y)`),
    /// marked in `family` (clear on entry) and returned in order.
    fn position_family(&self, v: ValueId, family: &mut [bool]) -> Vec<ValueId> {
        family[v] = true;
        let mut members = vec![v];
        let mut stack = vec![v];
        while let Some(m) = stack.pop() {
            for &u in &self.facts.users[m] {
                if family[u] {
                    continue;
                }
                let member = match self.op(u) {
                    Op::Use(_) | Op::Field(..) => true,
                    // A shift `m + k`, `k + m` or `m - k`; `k - m` is a
                    // reflection, where a half would be subtracted.
                    Op::Binary(op @ (BinOp::Add | BinOp::Sub), a, b)
                        if *op == BinOp::Add || *a == m =>
                    {
                        let other = if *a == m { *b } else { *a };
                        self.f.values[u].ty.is_float()
                            && (self.integer_valued(other, 0)
                                || self
                                    .constant(other)
                                    .is_some_and(|k| k != 0.0 && k.fract() == 0.0))
                    }
                    Op::Construct(parts) => parts.iter().all(|p| family[*p]),
                    Op::Call(_, parts) if self.effect(u) == Some(Effect::VectorNew) => {
                        parts.iter().all(|p| family[*p])
                    }
                    _ => false,
                };
                if member {
                    family[u] = true;
                    members.push(u);
                    stack.push(u);
                }
            }
        }
        members.sort_unstable();
        members
    }

    /// `w` reads a component of a vector the branch builds from the
    /// position (`my_xy.x` of `my_xy = vec2(xy.x + f32(i), xy.y)`): the
    /// part it was built from, where the corner is taken.
    fn built_part(&self, w: ValueId, v: ValueId, family: &[bool]) -> Option<ValueId> {
        let Op::Field(base, component) = self.op(w) else {
            return None;
        };
        let built = crate::analysis::strip_use(self.f, *base);
        if built == v || !family[built] {
            return None;
        }
        let parts = match self.op(built) {
            Op::Construct(parts) => parts,
            Op::Call(_, parts) if self.effect(built) == Some(Effect::VectorNew) => parts,
            _ => return None,
        };
        let at = match component.as_str() {
            "x" | "0" => 0,
            "y" | "1" => 1,
            "z" | "2" => 2,
            "w" | "3" => 3,
            _ => return None,
        };
        parts.get(at).copied()
    }

    /// Blocks `a` and `b` lie on different arms of one decision: neither
    /// reaches the other without passing again the block that decides
    /// between them (their nearest common dominator).
    fn exclusive(&self, a: BlockId, b: BlockId) -> bool {
        let decides = self.common_dominator(a, b);
        !self.reaches(a, b, decides) && !self.reaches(b, a, decides)
    }

    fn common_dominator(&self, a: BlockId, b: BlockId) -> BlockId {
        let idom = &self.facts.idom;
        let mut above_a = vec![a];
        let mut x = a;
        while idom.get(x).is_some_and(|&d| d != x) {
            x = idom[x];
            above_a.push(x);
        }
        let mut y = b;
        loop {
            if above_a.contains(&y) {
                return y;
            }
            match idom.get(y) {
                Some(&d) if d != y => y = d,
                _ => return Function::ENTRY,
            }
        }
    }

    /// `v` is a float pixel position: an index the code proves addresses
    /// pixels, converted to float, perhaps scaled by an integer stride per
    /// component (`vec2<f32>(f32(gid.x * 4u), f32(gid.y))`).
    fn pixel_position(&self, v: ValueId) -> Option<Index> {
        let parts: Vec<ValueId> = match self.op(v) {
            Op::Construct(parts) => parts.clone(),
            Op::Call(_, parts) if self.effect(v) == Some(Effect::VectorNew) => parts.clone(),
            _ => vec![v],
        };
        let mut first = None;
        for p in parts {
            let i = self.strided_pixel_index(p, 0)?;
            first.get_or_insert(i);
        }
        first
    }

    fn strided_pixel_index(&self, v: ValueId, depth: usize) -> Option<Index> {
        if depth > 6 {
            return None;
        }
        match &self.facts.facts[v] {
            Fact::Index(i) if i.offset == Offset::Exact(0.0) && self.pixel_or_named(i) => {
                return Some(i.clone())
            }
            Fact::Tuple(parts) if !parts.is_empty() => {
                let mut first = None;
                for p in parts {
                    match p {
                        Fact::Index(i)
                            if i.offset == Offset::Exact(0.0) && self.pixel_or_named(i) =>
                        {
                            first.get_or_insert(i.clone());
                        }
                        _ => return None,
                    }
                }
                return first;
            }
            _ => {}
        }
        match self.op(v) {
            Op::Cast(x) | Op::Use(x) => self.strided_pixel_index(*x, depth + 1),
            Op::Call(_, args) if self.effect(v) == Some(Effect::Convert) && args.len() == 1 => {
                self.strided_pixel_index(args[0], depth + 1)
            }
            Op::Binary(BinOp::Mul, a, b) => {
                // A literal or a module's integer constant
                // (`PIXELS_PER_THREAD`).
                let stride = |c: ValueId| {
                    self.constant(c)
                        .is_some_and(|k| k >= 1.0 && k.fract() == 0.0)
                        || (matches!(
                            self.op(crate::analysis::strip_use(self.f, c)),
                            Op::Global(_)
                        ) && self.f.values[c].ty.is_int())
                };
                if stride(*b) && !self.f.values[v].ty.is_float() {
                    self.strided_pixel_index(*a, depth + 1)
                } else if stride(*a) && !self.f.values[v].ty.is_float() {
                    self.strided_pixel_index(*b, depth + 1)
                } else {
                    None
                }
            }
            _ => None,
        }
    }

    /// The code proves `i` addresses pixels, or it is named like a pixel
    /// coordinate (the fix is never safe here).
    fn pixel_or_named(&self, i: &Index) -> bool {
        self.is_pixel(i) || names::is_pixel_index_name(&self.name(i))
    }

    /// `u` is `w + 0.5`, used as a float.
    fn centers(&self, u: ValueId, w: ValueId) -> bool {
        let Op::Binary(BinOp::Add, a, b) = self.op(u) else {
            return false;
        };
        let other = if *a == w { *b } else { *a };
        self.constant(other) == Some(0.5) && self.f.values[u].ty.is_float()
    }

    /// `u` uses `w` (a member of the position `v`'s family) as a point of
    /// continuous space: moved by or measured against a value that is not
    /// a pixel index (whose half would cancel) nor a constant offset to a
    /// neighbour, transformed by a non-constant factor, dotted, measured,
    /// or passed to a function of the file.
    fn used_as_position(&self, u: ValueId, w: ValueId, v: ValueId, family: &[bool]) -> bool {
        let plain_other = |o: ValueId| {
            !family[o]
                && !self.const_of(o)
                && self.constant(o).is_none()
                && !self.vector_constant(o)
                && !self.integer_valued(o, 0)
                && self.pixel_position(o).is_none()
                && !self.derived_from(o, v, 0)
                && !self.is_center(o)
                && !matches!(self.facts.facts[o], Fact::Index(_) | Fact::PerExtent { .. })
        };
        match self.op(u) {
            Op::Binary(BinOp::Add | BinOp::Sub | BinOp::Mul, a, b) => {
                let other = if *a == w { *b } else { *a };
                self.f.values[u].ty.is_float()
                    && plain_other(other)
                    && !self.extent_derived(other, &[], 0)
            }
            Op::Call(Callee::Local(_), _) => true,
            Op::Call(_, args) => {
                matches!(self.effect(u), Some(Effect::Dot | Effect::Distance))
                    && args.iter().filter(|&&x| x != w).all(|&x| plain_other(x))
            }
            _ => false,
        }
    }

    /// A library's constant vector (`Vec2::ONE`, `IVec2::X`).
    fn vector_constant(&self, v: ValueId) -> bool {
        match self.op(v) {
            Op::Use(x) => self.vector_constant(*x),
            Op::Global(g) => matches!(
                g.rsplit("::").next(),
                Some("ONE" | "ZERO" | "X" | "Y" | "Z" | "NEG_ONE" | "NEG_X" | "NEG_Y")
            ),
            _ => false,
        }
    }

    /// A float conversion of integers (or a vector of them): another grid
    /// point, whose half would cancel in a difference.
    fn integer_valued(&self, v: ValueId, depth: usize) -> bool {
        if depth > 4 {
            return false;
        }
        match self.op(v) {
            Op::Use(x) => self.integer_valued(*x, depth + 1),
            Op::Cast(x) => !self.f.values[*x].ty.is_float() || self.integer_valued(*x, depth + 1),
            Op::Call(_, args) if self.effect(v) == Some(Effect::Convert) && args.len() == 1 => {
                self.f.values[args[0]].ty.is_int()
            }
            Op::Construct(parts) | Op::Call(_, parts)
                if !parts.is_empty()
                    && (matches!(self.op(v), Op::Construct(_))
                        || self.effect(v) == Some(Effect::VectorNew)) =>
            {
                parts.iter().all(|p| self.integer_valued(*p, depth + 1))
            }
            _ => false,
        }
    }

    /// Control can go from block `from` to block `to` without passing
    /// `barrier` again (the decision between them, on a loop's next turn).
    fn reaches(&self, from: BlockId, to: BlockId, barrier: BlockId) -> bool {
        let mut seen = vec![false; self.f.blocks.len()];
        let mut stack = vec![from];
        while let Some(b) = stack.pop() {
            if b == to {
                return true;
            }
            if seen[b] || (b == barrier && b != from) {
                continue;
            }
            seen[b] = true;
            stack.extend(self.f.blocks[b].terminator.successors());
        }
        false
    }
}

impl Q<'_> {
    /// A pixel position passed, beside the center `E / 2` of the same
    /// extents, to a function of the file that measures the one against
    /// the other (`point - center`) and uses the result in pixel space
    /// (`point_in_ellipse(vec2(x as f32, y as f32), size * 0.5, radii)`).
    fn helper_measures(&self, m: &Module, facts: &ModuleFacts) -> Vec<Finding> {
        let mut out: Vec<Finding> = Vec::new();
        for val in &self.f.values {
            let Op::Call(Callee::Local(g), args) = &val.op else {
                continue;
            };
            let Some(callee) = m.functions.get(*g) else {
                continue;
            };
            for (i, &a) in args.iter().enumerate() {
                let Some(indices) = self.position_indices(a) else {
                    continue;
                };
                for (j, &c) in args.iter().enumerate() {
                    if i == j || !self.center_of_extents(c, &indices, m) {
                        continue;
                    }
                    let q = Q {
                        f: callee,
                        facts: &facts.functions[*g],
                    };
                    let Some(measure) = q.measures_param_against(i, j) else {
                        continue;
                    };
                    let at = crate::analysis::strip_use(self.f, a);
                    let span = self.f.values[at].span;
                    if out.iter().any(|o| o.primary == span) {
                        continue;
                    }
                    let index = &indices[0];
                    let name = self.name_of(at, 0).unwrap_or_else(|| self.name(index));
                    let mut labels: Vec<Evidence> =
                        indices.iter().flat_map(|i| self.labels(i)).collect();
                    labels.push(Evidence {
                        span: self.f.values[crate::analysis::strip_use(self.f, c)].span,
                        message: "an extent's center, in the edge convention (pixel centers are at i + 0.5)".to_string(),
                    });
                    labels.push(Evidence {
                        span: callee.values[measure].span,
                        message: format!(
                            "`{}` measures the position against the center here",
                            callee.name
                        ),
                    });
                    out.push(Finding {
                        rule: "index-as-position",
                        message: format!(
                            "pixel index `{name}` is used as a position without the half-pixel offset"
                        ),
                        primary: span,
                        primary_label: "this is the pixel's corner, not its center".to_string(),
                        labels,
                        notes: vec![
                            "measured from the center at extent / 2, pixel 0 and pixel extent - 1 are not symmetric: the result is off by half a pixel".to_string(),
                        ],
                        fix: Some(FixPlan::AddHalf { target: span }),
                        fix_is_safe: indices.iter().all(|i| self.is_pixel(i)),
                    });
                }
            }
        }
        out
    }

    /// The components of a float pixel position (`vec2(x as f32, y as
    /// f32)`, or one `x as f32`), each an index with its extent.
    fn position_indices(&self, v: ValueId) -> Option<Vec<Index>> {
        let v = crate::analysis::strip_use(self.f, v);
        if !self.f.values[v].ty.is_float() {
            return None;
        }
        let parts: Vec<ValueId> = match self.op(v) {
            Op::Construct(parts) => parts.clone(),
            Op::Call(_, parts) if self.effect(v) == Some(Effect::VectorNew) => parts.clone(),
            _ => vec![v],
        };
        parts
            .iter()
            .map(|&p| match &self.facts.facts[p] {
                Fact::Index(i)
                    if i.float
                        && i.offset == Offset::Exact(0.0)
                        && i.extent.is_some()
                        && self.pixel_or_named(i) =>
                {
                    Some(i.clone())
                }
                _ => None,
            })
            .collect()
    }

    /// `c` is `E / 2` or `E * 0.5` with `E` the vector of the extents
    /// `indices` run over: built here (`vec2(w as f32, h as f32)`), or
    /// returned by a method of the file called on `self` that builds it
    /// from the same fields of `self` (`self.size() * 0.5`).
    fn center_of_extents(&self, c: ValueId, indices: &[Index], m: &Module) -> bool {
        let c = crate::analysis::strip_use(self.f, c);
        let halved = match self.op(c) {
            Op::Binary(BinOp::Div, e, two) if self.constant(*two) == Some(2.0) => *e,
            Op::Binary(BinOp::Mul, a, b) if self.constant(*b) == Some(0.5) => *a,
            Op::Binary(BinOp::Mul, a, b) if self.constant(*a) == Some(0.5) => *b,
            _ => return false,
        };
        let e = crate::analysis::strip_use(self.f, halved);
        let extent_of = |i: &Index| i.extent;
        let built = |op: &Op, is_vector: bool| match op {
            Op::Construct(parts) => Some(parts.clone()),
            Op::Call(_, parts) if is_vector => Some(parts.clone()),
            _ => None,
        };
        if let Some(parts) = built(self.op(e), self.effect(e) == Some(Effect::VectorNew)) {
            return parts.len() == indices.len()
                && parts
                    .iter()
                    .zip(indices)
                    .all(|(p, i)| Some(self.facts.keys[*p]) == extent_of(i));
        }
        let Op::Call(Callee::Method(name), recv) = self.op(e) else {
            return false;
        };
        if recv.len() != 1 || !self.is_self(recv[0]) {
            return false;
        }
        let mut methods = m
            .functions
            .iter()
            .filter(|g| &g.name == name && g.params.first().is_some_and(|p| p.name == "self"));
        let (Some(g), None) = (methods.next(), methods.next()) else {
            return false;
        };
        let mut returned = g.blocks.iter().filter_map(|b| match b.terminator {
            Terminator::Return(Some(r)) => Some(r),
            _ => None,
        });
        let (Some(r), None) = (returned.next(), returned.next()) else {
            return false;
        };
        let r = crate::analysis::strip_use(g, r);
        let is_vector = match &g.values[r].op {
            Op::Call(Callee::Path(p), _) => crate::api::path_effect(p) == Some(Effect::VectorNew),
            _ => false,
        };
        let Some(parts) = built(&g.values[r].op, is_vector) else {
            return false;
        };
        parts.len() == indices.len()
            && parts.iter().zip(indices).all(|(&p, i)| {
                let Some(key) = i.extent else {
                    return false;
                };
                let Some(here) = (0..self.f.values.len()).find(|&v| self.facts.keys[v] == key)
                else {
                    return false;
                };
                match (self_field(self.f, here), self_field(g, p)) {
                    (Some(a), Some(b)) => a == b,
                    _ => false,
                }
            })
    }

    /// The difference `v` (index minus center) gets the half right after
    /// (`x - cx + 0.5`): the pixel's center measured after all.
    fn half_added_after(&self, v: ValueId) -> bool {
        self.shifted_after(v, BinOp::Add) == (true, false)
    }

    /// The reflection `v` (center minus index) loses the half right after
    /// (`cx - x - 0.5`).
    fn half_subtracted_after(&self, v: ValueId) -> bool {
        self.shifted_after(v, BinOp::Sub) == (true, false)
    }

    /// Whether some use of the difference `v` shifts it by `0.5` (`by`),
    /// and whether another use takes the unshifted `v` to a pixel use
    /// (`let c = d + 0.5` beside `d * d < r2` measures `d`, not `c`). The
    /// half is taken into account only when it is on the way to every
    /// measure: `(true, false)`.
    fn shifted_after(&self, v: ValueId, by: BinOp) -> (bool, bool) {
        let mut reads = vec![v];
        let mut i = 0;
        let (mut shifted, mut measured) = (false, false);
        while i < reads.len() && reads.len() < 32 {
            let x = reads[i];
            i += 1;
            measured |= x != v && self.returned_from_from_fn(x);
            for &u in &self.facts.users[x] {
                match *self.op(u) {
                    Op::Use(_) => reads.push(u),
                    Op::Binary(op, a, b)
                        if op == by
                            && (a == x || by == BinOp::Add)
                            && self.constant(if a == x { b } else { a }) == Some(0.5) =>
                    {
                        shifted = true
                    }
                    _ => measured |= self.pixel_use(u, x) || self.reaches_pixel_use(u),
                }
            }
        }
        (shifted, measured)
    }

    /// `v` reads the method's receiver `self`.
    fn is_self(&self, v: ValueId) -> bool {
        matches!(self.op(crate::analysis::strip_use(self.f, v)), Op::Param(0))
            && self.f.params.first().is_some_and(|p| p.name == "self")
    }

    /// Where this function subtracts parameter `center` from parameter
    /// `point` (or measures the distance between them) and uses the
    /// result in pixel space.
    fn measures_param_against(&self, point: usize, center: usize) -> Option<ValueId> {
        let param = |v: ValueId, n: usize| matches!(self.op(crate::analysis::strip_use(self.f, v)), Op::Param(k) if *k == n);
        (0..self.f.values.len()).find(|&v| match self.op(v) {
            Op::Binary(BinOp::Sub, a, b) => {
                let shifted = if param(*a, point) {
                    self.half_added_after(v)
                } else {
                    self.half_subtracted_after(v)
                };
                ((param(*a, point) && param(*b, center)) || (param(*a, center) && param(*b, point)))
                    && !shifted
                    && self.reaches_pixel_use(v)
            }
            Op::Call(_, args) if self.effect(v) == Some(Effect::Distance) && args.len() == 2 => {
                (param(args[0], point) && param(args[1], center))
                    || (param(args[1], point) && param(args[0], center))
            }
            _ => false,
        })
    }
}

/// `self.field` (through conversions): the field's name.
fn self_field(f: &Function, v: ValueId) -> Option<String> {
    let mut v = v;
    for _ in 0..6 {
        match &f.values[v].op {
            Op::Cast(x) | Op::Use(x) => v = *x,
            Op::Field(base, name) => {
                let base = crate::analysis::strip_use(f, *base);
                return (matches!(f.values[base].op, Op::Param(0))
                    && f.params.first().is_some_and(|p| p.name == "self"))
                .then(|| name.clone());
            }
            _ => return None,
        }
    }
    None
}
