//! Questions both texel rules ask (`unclamped-texel-index`,
//! `round-to-pixel`): is a factor a coordinate in [0, 1] or an extent
//! converted to float, and where does an integer end up as a pixel index.

use super::Q;
use crate::analysis::strip_use;
use crate::api::Effect;
use crate::facts::{Evidence, Fact};
use crate::ir::*;
use crate::names;

/// What a factor of a scaled coordinate is.
pub(crate) enum Coordinate {
    /// It can be exactly 1.0 (the evidence says why it is in [0, 1]).
    ReachesOne(Evidence),
    /// It stays below 1.0: wrapped (`fract`, `% 1.0`), clamped below 1, a
    /// random sample in [0, 1), or a fragment varying read as is
    /// (interpolated at pixel centers).
    BelowOne,
}

/// A place an integer reaches as a pixel index.
pub(crate) struct Site {
    /// The subscript, or the pixel read or write.
    pub(crate) at: ValueId,
    /// Clamped, wrapped or tested against a bound on the way.
    pub(crate) bounded: bool,
}

impl Q<'_> {
    /// `w as f32`, `f32(dims.x)`, `size.as_vec2()`: an integer extent
    /// converted to float, and not `w - 1` (corner-aligned) or a constant.
    /// The extent value before the conversion.
    pub(crate) fn scaled_extent(&self, e: ValueId) -> Option<ValueId> {
        let e = strip_use(self.f, e);
        let x = match self.op(e) {
            Op::Cast(x) => *x,
            Op::Call(Callee::Method(_), args) if self.effect(e) == Some(Effect::Convert) => {
                *args.first()?
            }
            _ => return None,
        };
        if self.f.values[x].ty.is_float() || self.const_of(x) {
            return None;
        }
        let inner = strip_use(self.f, x);
        if matches!(self.op(inner), Op::Binary(..)) {
            return None;
        }
        let key = self.facts.keys[x];
        let named = self.own_name(x).is_some_and(|n| names::is_extent_name(&n));
        (self.facts.api_extents.contains(&key) || named).then_some(x)
    }

    /// Is `u` a coordinate in [0, 1], and can it reach 1.0?
    pub(crate) fn unit_coordinate(&self, u: ValueId, depth: usize) -> Option<Coordinate> {
        if depth > 8 {
            return None;
        }
        let u = strip_use(self.f, u);
        if matches!(
            self.facts.facts[u],
            Fact::Index(_) | Fact::Normalized { .. }
        ) || self.const_of(u)
        {
            return None;
        }
        let reaches = || {
            Some(Coordinate::ReachesOne(Evidence {
                span: self.f.values[u].span,
                message: "`{text}` is a texture coordinate in [0, 1]".to_string(),
            }))
        };
        let named = || {
            self.own_name(u)
                .is_some_and(|n| names::is_unit_coordinate_name(&n))
        };
        if let Fact::Random { hi, .. } = self.facts.facts[u] {
            if hi <= 1.0 {
                return Some(Coordinate::BelowOne);
            }
        }
        if self.facts.interval_at(u, self.f.values[u].block).hi < 1.0 {
            return Some(Coordinate::BelowOne);
        }
        let found = match self.op(u) {
            Op::Param(n) => {
                let p = &self.f.params[*n];
                if p.builtin.is_some() {
                    return None;
                }
                if self.f.stage == Some(Stage::Fragment) {
                    return Some(Coordinate::BelowOne);
                }
                None
            }
            Op::Field(_, comp) if matches!(comp.as_str(), "u" | "v") => return reaches(),
            Op::Field(base, comp) if matches!(comp.as_str(), "x" | "y" | "xy" | "0" | "1") => {
                self.unit_coordinate(*base, depth + 1)
            }
            Op::Index(base, i) if self.const_of(*i) => self.unit_coordinate(*base, depth + 1),
            // `vec2<f32>(in.uv.x, 1.0 - in.uv.y)`: below 1.0 when every
            // component is.
            Op::Construct(parts) => self.components(parts, depth),
            Op::Call(_, parts) if self.effect(u) == Some(Effect::VectorNew) => {
                self.components(parts, depth)
            }
            Op::Binary(BinOp::Rem, ..) => return Some(Coordinate::BelowOne),
            // `1.0 - v`: flipped, still in [0, 1] (and still open at 1.0
            // when `v` is a varying).
            Op::Binary(BinOp::Sub, one, v) if self.constant(*one) == Some(1.0) => {
                self.unit_coordinate(*v, depth + 1)
            }
            Op::Call(_, args) => match self.effect(u) {
                Some(Effect::FractTrunc | Effect::FractFloor | Effect::RemEuclid) => {
                    return Some(Coordinate::BelowOne)
                }
                Some(Effect::Clamp | Effect::Min) => {
                    let hi = self.constant(*args.last()?);
                    match hi {
                        Some(h) if h < 1.0 => return Some(Coordinate::BelowOne),
                        _ => match self.unit_coordinate(args[0], depth + 1) {
                            Some(c) => Some(c),
                            // `clamp(u, 0.0, 1.0)`: in [0, 1] by the code.
                            None if hi == Some(1.0) => return reaches(),
                            None => None,
                        },
                    }
                }
                Some(Effect::Max | Effect::Abs) => self.unit_coordinate(args[0], depth + 1),
                _ => None,
            },
            _ => None,
        };
        match found {
            Some(c) => Some(c),
            None if named() && !self.f.values[u].ty.is_int() => reaches(),
            None => None,
        }
    }

    pub(crate) fn components(&self, parts: &[ValueId], depth: usize) -> Option<Coordinate> {
        let mut all_below = !parts.is_empty();
        for &p in parts {
            match self.unit_coordinate(p, depth + 1) {
                Some(Coordinate::ReachesOne(e)) => return Some(Coordinate::ReachesOne(e)),
                Some(Coordinate::BelowOne) => {}
                None => all_below = false,
            }
        }
        all_below.then_some(Coordinate::BelowOne)
    }

    /// A branch dominating `block` keeps the coordinate below 1.0
    /// (`if u >= 1.0 { return }`, `if u < 1.0 { … }`,
    /// `(0.0..1.0).contains(&u)`).
    pub(crate) fn tested_below_one(&self, u: ValueId, block: BlockId) -> bool {
        let mut keys = vec![self.facts.keys[u]];
        let mut v = strip_use(self.f, u);
        // Through a component read: a test of `uv.x` bounds `uv.x` only.
        if let Op::Call(_, args) = self.op(v) {
            if matches!(self.effect(v), Some(Effect::Clamp | Effect::Min)) {
                v = args[0];
                keys.push(self.facts.keys[v]);
            }
        }
        keys.iter().any(|k| {
            self.facts
                .bounds_at(*k, block)
                .into_iter()
                .any(|b| self.constant(b).is_some_and(|c| c <= 1.0))
        })
    }

    /// Every place the integer `v` reaches as a pixel index (a subscript,
    /// `get_pixel`, `textureLoad`), through integer arithmetic
    /// (`y * w + x`), vector components and constructors, conversions and
    /// clamps. A reassignment (a phi) ends the walk: it may be a clamp.
    pub(crate) fn index_sites(&self, v: ValueId) -> Vec<Site> {
        let mut out = Vec::new();
        self.sites_from(v, false, &mut Vec::new(), &mut out);
        out
    }

    fn sites_from(&self, v: ValueId, bounded: bool, path: &mut Vec<ValueId>, out: &mut Vec<Site>) {
        if path.len() > 10 {
            return;
        }
        path.push(v);
        for &u in &self.facts.users[v] {
            match self.op(u) {
                Op::Use(_) | Op::Field(..) | Op::Construct(_) => {
                    self.sites_from(u, bounded, path, out)
                }
                Op::Cast(_) if !self.f.values[u].ty.is_float() => {
                    self.sites_from(u, bounded, path, out)
                }
                Op::Binary(BinOp::Rem, a, _) if *a == v => self.sites_from(u, true, path, out),
                Op::Binary(BinOp::Add | BinOp::Sub | BinOp::Mul, ..)
                    if !self.f.values[u].ty.is_float() =>
                {
                    self.sites_from(u, bounded, path, out)
                }
                Op::Index(_, i) if *i == v => out.push(self.site(u, bounded, path)),
                Op::Call(callee, args) => match self.effect(u) {
                    Some(Effect::Min | Effect::Clamp | Effect::RemEuclid) => {
                        self.sites_from(u, true, path, out)
                    }
                    Some(Effect::Max | Effect::Unwrap | Effect::Convert | Effect::VectorNew) => {
                        self.sites_from(u, bounded, path, out)
                    }
                    Some(Effect::Load | Effect::Store) => {
                        let coords = if matches!(callee, Callee::Method(_)) {
                            &args[1.min(args.len())..args.len().min(3)]
                        } else {
                            &args[1.min(args.len())..args.len().min(2)]
                        };
                        if coords.contains(&v) {
                            out.push(self.site(u, bounded, path));
                        }
                    }
                    _ => {}
                },
                _ => {}
            }
        }
        path.pop();
    }

    /// A use at `at`, bounded too when a dominating branch tested a value
    /// on the way against a bound (`if x < w`, `if any(p >= dims) { return; }`).
    fn site(&self, at: ValueId, bounded: bool, path: &[ValueId]) -> Site {
        let block = self.f.values[at].block;
        let tested = path.iter().any(|&p| {
            self.facts
                .bounds_at(self.facts.keys[p], block)
                .into_iter()
                .any(|b| !self.const_of(b))
        });
        Site {
            at,
            bounded: bounded || tested,
        }
    }

    /// The label of a pixel index use at `site`.
    pub(crate) fn site_label(&self, site: ValueId) -> Evidence {
        let by = match self.op(site) {
            Op::Call(Callee::Method(m), _) => Some(m.clone()),
            Op::Call(Callee::Path(p), _) => p.rsplit("::").next().map(str::to_string),
            _ => None,
        };
        Evidence {
            span: self.f.values[site].span,
            message: match by {
                Some(name) => format!("used as a pixel index by `{name}` here"),
                None => "used as a pixel index here".to_string(),
            },
        }
    }

    /// Where the extent `extent` reads in its float conversion `factor`
    /// (`self.width` in `self.width as f32`); the conversion itself when
    /// the extent is a WGSL `let`, whose value is its initializer.
    pub(crate) fn extent_span(&self, extent: ValueId, factor: ValueId) -> Span {
        let (e, f) = (self.f.values[extent].span, self.f.values[factor].span);
        if f.contains(e) {
            e
        } else {
            f
        }
    }

    /// The evidence that `u` (read at `at`) is a coordinate, labelled where
    /// the product reads it.
    pub(crate) fn read_at(&self, mut e: Evidence, at: ValueId) -> Evidence {
        e.span = self.f.values[at].span;
        e
    }

    /// The value a read stands for, through phis that only merge it with
    /// reads on paths control never takes.
    pub(crate) fn origin(&self, mut v: ValueId) -> ValueId {
        for _ in 0..8 {
            v = strip_use(self.f, v);
            let Op::Phi(ins) = self.op(v) else {
                return v;
            };
            let mut defined = ins
                .iter()
                .map(|(_, x)| *x)
                .filter(|x| *x != v && !matches!(self.op(*x), Op::Undef));
            match (defined.next(), defined.next()) {
                (Some(x), None) => v = x,
                _ => return v,
            }
        }
        v
    }

    /// The name a value goes by: its local's, a field's, a parameter's or
    /// a global's last segment.
    pub(crate) fn own_name(&self, v: ValueId) -> Option<String> {
        let v = strip_use(self.f, v);
        if let Some(n) = &self.f.values[v].name {
            return Some(n.rsplit('.').next().unwrap_or(n).to_string());
        }
        match self.op(v) {
            Op::Field(_, n) => Some(n.clone()),
            Op::Param(n) => Some(self.f.params[*n].name.clone()),
            Op::Global(g) => g.rsplit("::").next().map(str::to_string),
            _ => None,
        }
    }

    /// The last segment of the global `v` reads (`TILE_SIZE` of
    /// `crate::TILE_SIZE`).
    pub(crate) fn global_name(&self, v: ValueId) -> Option<String> {
        match self.op(strip_use(self.f, v)) {
            Op::Global(g) => Some(g.rsplit("::").next().unwrap_or(g).to_string()),
            _ => None,
        }
    }
}
