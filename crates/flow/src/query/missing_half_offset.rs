//! `missing-half-offset`: an integer pixel index normalized by its extent
//! (or scaled to another grid's pixel) without the half.

use std::collections::{HashMap, HashSet};

use super::{Finding, FixPlan, Q};
use crate::analysis::{strip_use, ModuleFacts};
use crate::api::Effect;
use crate::facts::{Evidence, Fact, Index, Key, Offset, Pixelness};
use crate::ir::*;
use crate::names;

const NOTE_SCALE: &str = "for an extent of 1000: pixel 0 maps to 0.000 and pixel 999 to 0.999; pixel centers should map to 0.0005..0.9995";
const NOTE_RESAMPLE: &str =
    "half-pixel resampling maps output centers to input centers: `(x + 0.5) * in / out - 0.5`";
const NOTE_CELLS: &str = "interpolating between cells puts cell `c`'s center at its first pixel, `c * size`; pixel centers map to cell centers as `(x + 0.5) / size - 0.5`";
const NOTE_CENTERED: &str = "measured from the image's center, pixel 0 and the last pixel are not symmetric: the image is shifted by half a pixel";

/// How a candidate's divisor is known to be its index's extent.
#[derive(Clone, Copy, PartialEq)]
enum Tie {
    /// By value: the index runs over the divisor (or an API says it is an
    /// image dimension).
    Value,
    /// Only the divisor's name says it is an extent.
    Name,
}

struct Candidate {
    index: Index,
    /// The operand that is the index (where the half is added).
    numerator: ValueId,
    divisor: Span,
    divisor_value: Option<ValueId>,
    scaled: bool,
    tie: Tie,
    /// The mapped expression's own part, for a finding whose index is
    /// defined elsewhere.
    mapped: Span,
    message: String,
    note: &'static str,
}

/// `missing-half-offset`: an integer pixel index normalized by its extent
/// (or scaled to another grid's pixel) without the half.
pub fn missing_half_offset(
    m: &Module,
    facts: &ModuleFacts,
    configured: &names::Configured,
) -> Vec<Finding> {
    let mut out = Vec::new();
    for (fid, (f, ff)) in m.functions.iter().zip(&facts.functions).enumerate() {
        let q = Q { f, facts: ff };
        let far_edges = q.far_edges();
        let edge_sums = q.edge_sums();
        let fields = q.field_keys();
        for block in &f.blocks {
            for &v in &block.values {
                if let Some(finding) = q.cell_position(v, m, facts) {
                    out.push(finding);
                    continue;
                }
                let Some(c) = q.normalized(v, &fields).or_else(|| q.centered(v, &fields)) else {
                    continue;
                };
                let index = &c.index;
                if c.tie == Tie::Name && q.extent_left_with_callers(fid, index.root, m, facts) {
                    continue;
                }
                let proven = q.is_pixel(index);
                let named_index = q.any_name(index.root, &names::is_pixel_index_name);
                let named_extent = c
                    .divisor_value
                    .is_some_and(|d| q.any_name(d, &names::is_extent_name));
                let image_side = c
                    .divisor_value
                    .is_some_and(|d| q.any_name(d, &names::is_image_side_name));
                let decide = |named_index: bool, named_extent: bool| match c.tie {
                    Tie::Value => proven || (named_index && named_extent) || image_side,
                    Tie::Name => (proven || named_index) && named_extent,
                };
                let mut pixel = decide(named_index, named_extent);
                // Only a configured name tips it: reported, never fixed safely.
                let mut hinted = false;
                let any_configured =
                    !configured.extents.is_empty() || !configured.pixel_indices.is_empty();
                if !pixel && any_configured {
                    let index_hint = q.any_name(index.root, &|n| {
                        configured.pixel_indices.iter().any(|c| c == n)
                    });
                    let extent_hint = c.divisor_value.is_some_and(|d| {
                        q.any_name(d, &|n| configured.extents.iter().any(|c| c == n))
                    });
                    pixel = decide(named_index || index_hint, named_extent || extent_hint);
                    hinted = pixel;
                }
                if index.offset != Offset::Exact(0.0) || !pixel {
                    continue;
                }
                let root_key = ff.keys[index.root];
                let divisor_key = c.divisor_value.map(|d| ff.keys[d]);
                if q.periodic(v, 0)
                    || q.only_gathered(v, 0)
                    || far_edges.contains(&index.root)
                    || divisor_key.is_some_and(|d| edge_sums.contains(&(root_key, d)))
                    || q.compensated(v, v, 0)
                    || q.strides_past_extent(c.divisor_value)
                {
                    continue;
                }
                if c.scaled && !q.picks_a_pixel(v, 0) || !c.scaled && q.quantized(v, 0) {
                    continue;
                }
                let mut labels = q.labels(index);
                labels.push(Evidence {
                    span: c.divisor,
                    message: if c.scaled {
                        "scaled by a factor over its extent here".to_string()
                    } else {
                        format!(
                            "divided by the extent `{}` here",
                            c.divisor_value
                                .and_then(|d| q.name_of(d, 0))
                                .unwrap_or_else(|| "{text}".to_string())
                        )
                    },
                });
                let root_is_int =
                    f.values[index.root].ty.is_int() || !f.values[index.root].ty.is_float();
                // A WGSL `let p = vec2<f32>(gid.xy)` is its reads: the finding
                // goes on the mapping, the fix on `p`, which other reads share.
                let at = f.values[c.numerator].span;
                let (primary, shared) = if f.values[v].span.contains(at) {
                    (at, false)
                } else {
                    labels.push(Evidence {
                        span: at,
                        message: "the index, converted here".to_string(),
                    });
                    (c.mapped, ff.users[c.numerator].len() > 1)
                };
                out.push(Finding {
                    rule: "missing-half-offset",
                    message: c.message,
                    primary,
                    primary_label: "this index is a pixel's left edge, not its center".to_string(),
                    labels,
                    notes: std::iter::once(if c.scaled {
                        NOTE_RESAMPLE.to_string()
                    } else if c.note == NOTE_SCALE {
                        q.quantified(v).unwrap_or_else(|| NOTE_SCALE.to_string())
                    } else {
                        c.note.to_string()
                    })
                    .chain(hinted.then(|| {
                        "the fix is unsafe: the evidence rests on a name from the configuration's [names]".to_string()
                    }))
                    .collect(),
                    fix: index.float.then_some(FixPlan::AddHalf {
                        target: f.values[c.numerator].span,
                    }),
                    // The divisor is the index's extent by value; a name
                    // alone never makes the fix safe.
                    fix_is_safe: !c.scaled
                        && root_is_int
                        && (proven || (named_index && named_extent))
                        && c.tie == Tie::Value
                        && !shared
                        && !hinted,
                });
            }
        }
    }
    out
}

/// The indices normalized into a periodic quantity (a hue, an angle):
/// there half a pixel changes nothing a user can see.
pub fn periodic_normalizations(m: &Module, facts: &ModuleFacts) -> Vec<Span> {
    let mut out = Vec::new();
    for (f, ff) in m.functions.iter().zip(&facts.functions) {
        let q = Q { f, facts: ff };
        for block in &f.blocks {
            for &v in &block.values {
                if !matches!(f.values[v].op, Op::Binary(..)) {
                    continue;
                }
                if let Fact::Normalized { numerator, .. } = &ff.facts[v] {
                    if q.periodic(v, 0) {
                        out.push(f.values[*numerator].span);
                    }
                }
            }
        }
    }
    out
}

impl Q<'_> {
    /// `v` maps an index by a divisor: as the analysis found it (`x / w`,
    /// `x * (1 / w)`, `x * src / dst`), or an index without an extent of
    /// its own (an invocation id, an enumerate count, an integer
    /// parameter) divided by a divisor only its name calls an extent.
    fn normalized(&self, v: ValueId, fields: &HashMap<(Key, String), Key>) -> Option<Candidate> {
        let f = self.f;
        let message = |name: String, scaled: bool| {
            if scaled {
                format!(
                    "pixel index `{name}` is mapped to another grid without the half-pixel offset"
                )
            } else {
                format!("pixel index `{name}` is normalized without the half-pixel offset")
            }
        };
        if let (
            Op::Binary(..),
            Fact::Normalized {
                index,
                numerator,
                divisor,
                scaled,
            },
        ) = (self.op(v), &self.facts.facts[v])
        {
            return Some(Candidate {
                message: message(self.name(index), *scaled),
                index: index.clone(),
                numerator: *numerator,
                divisor: *divisor,
                divisor_value: self.divisor_of(v),
                scaled: *scaled,
                tie: Tie::Value,
                note: NOTE_SCALE,
                mapped: self.mapped_operand(v),
            });
        }
        // `f32(id.x) * inv_w` with `inv_w = 1.0 / f32(size.x)`.
        if let Op::Binary(BinOp::Mul, a, b) = *self.op(v) {
            for (x, y) in [(a, b), (b, a)] {
                let (Fact::Index(i), Fact::PerExtent { span, .. }) =
                    (&self.facts.facts[x], &self.facts.facts[y])
                else {
                    continue;
                };
                let reciprocal = matches!(self.op(strip_use(f, y)), Op::Binary(BinOp::Div, k, _) if self.constant(*k) == Some(1.0));
                if i.extent.is_some() || !i.float || !reciprocal {
                    continue;
                }
                return Some(Candidate {
                    message: message(self.name(i), false),
                    index: i.clone(),
                    numerator: x,
                    divisor: *span,
                    divisor_value: self.divisor_of(v),
                    scaled: false,
                    tie: Tie::Name,
                    note: NOTE_SCALE,
                    mapped: self.mapped_operand(v),
                });
            }
            return None;
        }
        let Op::Binary(BinOp::Div, n, d) = *self.op(v) else {
            return None;
        };
        if !f.values[v].ty.is_float() || self.const_of(d) {
            return None;
        }
        let divisor = self.through_casts(d);
        // `2.0 * x / w`: a constant factor is no other grid.
        let idx = match self.op(strip_use(f, n)) {
            Op::Binary(BinOp::Mul, a, b) if self.const_of(*a) => *b,
            Op::Binary(BinOp::Mul, a, b) if self.const_of(*b) => *a,
            _ => n,
        };
        let (index, tie) = match &self.facts.facts[idx] {
            Fact::Index(i) if i.extent.is_none() => {
                // A test that bounds the index by another value says it
                // runs over that one, not over this divisor.
                let keys = &self.facts.keys;
                let bounds = self.facts.bounds_at(keys[idx], f.values[v].block);
                if !bounds.is_empty() && !bounds.iter().any(|b| keys[*b] == keys[divisor]) {
                    return None;
                }
                (i.clone(), Tie::Name)
            }
            Fact::Tuple(parts) => (
                self.tuple_over(parts, self.facts.keys[d], fields)?,
                Tie::Value,
            ),
            Fact::Unknown => (self.integer_parameter(idx)?, Tie::Name),
            _ => return None,
        };
        if !index.float {
            return None;
        }
        Some(Candidate {
            message: message(self.name(&index), false),
            index,
            numerator: idx,
            divisor: f.values[d].span,
            divisor_value: Some(divisor),
            scaled: false,
            tie,
            note: NOTE_SCALE,
            mapped: self.mapped_operand(v),
        })
    }

    /// Shadertoy's centered forms `(2.0 * p - res) / res.y` and
    /// `(p - res / 2.0) / res.y`: an index `p` over `res`, centered on the
    /// image and divided by one side.
    fn centered(&self, v: ValueId, fields: &HashMap<(Key, String), Key>) -> Option<Candidate> {
        let f = self.f;
        let Op::Binary(BinOp::Div, n, d) = *self.op(v) else {
            return None;
        };
        let mut side = self.through_casts(d);
        // WGSL's scalar operand of a vector division is a splat.
        if let Op::Construct(parts) = self.op(side) {
            if parts.len() > 1 && parts.iter().all(|p| *p == parts[0]) {
                side = self.through_casts(parts[0]);
            }
        }
        let (base, _) = match self.op(strip_use(f, side)) {
            Op::Field(b, c) if matches!(c.as_str(), "x" | "y" | "0" | "1") => (*b, c.clone()),
            _ => return None,
        };
        let extent = self.facts.keys[base];
        let Op::Binary(BinOp::Sub, a, b) = *self.op(strip_use(f, n)) else {
            return None;
        };
        let idx = match (self.op(strip_use(f, a)), &self.facts.facts[b]) {
            (Op::Binary(BinOp::Mul, k, x), _)
                if self.facts.keys[b] == extent && self.constant(*k) == Some(2.0) =>
            {
                *x
            }
            (Op::Binary(BinOp::Mul, x, k), _)
                if self.facts.keys[b] == extent && self.constant(*k) == Some(2.0) =>
            {
                *x
            }
            (_, Fact::Center { extent: e, .. }) if *e == extent => a,
            _ => return None,
        };
        let index = match &self.facts.facts[idx] {
            Fact::Index(i)
                if i.extent == Some(extent)
                    || (i.extent.is_none()
                        && (self.facts.api_extents.contains(&extent)
                            || self.any_name(base, &names::is_extent_name))) =>
            {
                i.clone()
            }
            Fact::Tuple(parts) => self.tuple_over(parts, extent, fields).or_else(|| {
                let keys = self.component_keys(base)?;
                self.tuple_matching(parts, |i| keys.get(i).copied())
            })?,
            _ => return None,
        };
        if !index.float {
            return None;
        }
        Some(Candidate {
            message: format!(
                "pixel index `{}` is centered on the image without the half-pixel offset",
                self.name(&index)
            ),
            index,
            numerator: idx,
            divisor: f.values[d].span,
            divisor_value: Some(base),
            scaled: false,
            tie: Tie::Value,
            note: NOTE_CENTERED,
            mapped: self.mapped_operand(v),
        })
    }

    /// A vector of float indices whose components run over the components
    /// of the extent `of` (`Vec2::new(x as f32, y as f32)` over `size.x`,
    /// `size.y`), as one index.
    fn tuple_over(
        &self,
        parts: &[Fact],
        of: Key,
        fields: &HashMap<(Key, String), Key>,
    ) -> Option<Index> {
        self.tuple_matching(parts, |i| {
            let axis = ["x", "y", "z"].get(i)?;
            fields.get(&(of, axis.to_string())).copied()
        })
    }

    fn tuple_matching(
        &self,
        parts: &[Fact],
        extent_of: impl Fn(usize) -> Option<Key>,
    ) -> Option<Index> {
        if parts.len() < 2 {
            return None;
        }
        let mut first: Option<Index> = None;
        let mut evidence = Vec::new();
        let mut pixel = Pixelness::Proven;
        for (i, p) in parts.iter().enumerate() {
            let Fact::Index(index) = p else {
                return None;
            };
            if !index.float || index.offset != Offset::Exact(0.0) {
                return None;
            }
            if index.extent.is_none() || index.extent != extent_of(i) {
                return None;
            }
            if !self.is_pixel(index) {
                pixel = Pixelness::Counter;
            }
            evidence.extend(self.labels(index));
            first.get_or_insert(index.clone());
        }
        Some(Index {
            width: parts.len() as u8,
            pixel,
            evidence,
            ..first?
        })
    }

    /// The keys of the components of a vector built in the function.
    fn component_keys(&self, v: ValueId) -> Option<Vec<Key>> {
        match self.op(strip_use(self.f, v)) {
            Op::Construct(parts) => Some(parts.iter().map(|p| self.facts.keys[*p]).collect()),
            Op::Call(_, args) if self.effect(strip_use(self.f, v)) == Some(Effect::VectorNew) => {
                Some(args.iter().map(|p| self.facts.keys[*p]).collect())
            }
            _ => None,
        }
    }

    /// `x as f32` of an integer parameter of a plain function (not a
    /// shader stage, whose integer inputs are vertex attributes): an
    /// index only by its name.
    fn integer_parameter(&self, v: ValueId) -> Option<Index> {
        let Op::Cast(x) = self.op(strip_use(self.f, v)) else {
            return None;
        };
        let p = strip_use(self.f, *x);
        let Op::Param(n) = self.op(p) else {
            return None;
        };
        let param = &self.f.params[*n];
        if self.f.stage.is_some() || !param.ty.is_int() || param.ty.width > 1 {
            return None;
        }
        if !names::is_pixel_index_name(&param.name) {
            return None;
        }
        Some(Index {
            extent: None,
            offset: Offset::Exact(0.0),
            root: p,
            float: self.f.values[v].ty.is_float(),
            width: 1,
            pixel: Pixelness::Counter,
            evidence: vec![Evidence {
                span: param.span,
                message: format!("`{}` is an integer parameter", param.name),
            }],
        })
    }

    /// The divisor of a mapping `v`: `b` of `a / b`, or the denominator of
    /// the scale `v` multiplies by.
    fn divisor_of(&self, v: ValueId) -> Option<ValueId> {
        match *self.op(v) {
            Op::Binary(BinOp::Div, _, b) => Some(self.through_casts(b)),
            Op::Binary(BinOp::Mul, a, b) => [a, b].into_iter().find_map(|x| {
                match (&self.facts.facts[x], self.op(strip_use(self.f, x))) {
                    (Fact::PerExtent { .. }, Op::Binary(BinOp::Div, _, d)) => {
                        Some(self.through_casts(*d))
                    }
                    _ => None,
                }
            }),
            _ => None,
        }
    }

    /// For a mapping of only the index, its extent and constants (`2.0 *
    /// (x / w) - 1.0`), where the first and last pixel land for an extent
    /// of 1000.
    fn quantified(&self, v: ValueId) -> Option<String> {
        let f = self.f;
        let mut scale = match *self.op(v) {
            Op::Binary(BinOp::Div, n, _) => match self.op(strip_use(f, n)) {
                Op::Binary(BinOp::Mul, a, b) => self.constant(*a).or_else(|| self.constant(*b))?,
                _ => 1.0,
            },
            Op::Binary(BinOp::Mul, a, b) => {
                [a, b]
                    .into_iter()
                    .find_map(|x| match self.op(strip_use(f, x)) {
                        Op::Binary(BinOp::Div, k, _) => self.constant(*k),
                        _ => None,
                    })?
            }
            _ => return None,
        };
        let mut offset = 0.0;
        let mut at = v;
        // `u * 2.0 - 1.0`, `1.0 - 2.0 * u`: an affine map of constants.
        for _ in 0..8 {
            let users = &self.facts.users[at];
            let [u] = users else {
                break;
            };
            let other = |a: ValueId, b: ValueId| if a == at { b } else { a };
            // A read of a local is another quantity (`(u * 255.0) as u8`).
            match *self.op(*u) {
                Op::Binary(op, a, b) => {
                    let Some(k) = self.constant(other(a, b)) else {
                        break;
                    };
                    match op {
                        BinOp::Mul => (scale, offset) = (scale * k, offset * k),
                        BinOp::Div if a == at => (scale, offset) = (scale / k, offset / k),
                        BinOp::Add => offset += k,
                        BinOp::Sub if a == at => offset -= k,
                        BinOp::Sub => (scale, offset) = (-scale, k - offset),
                        _ => break,
                    }
                }
                _ => break,
            }
            at = *u;
        }
        let map = |x: f64| x * scale / 1000.0 + offset;
        let trim = |x: f64| {
            let s = format!("{x:.4}");
            let s = s.trim_end_matches('0');
            let s = s.strip_suffix('.').unwrap_or(s);
            if s == "-0" {
                "0".to_string()
            } else {
                s.to_string()
            }
        };
        Some(format!(
            "for an extent of 1000: pixel 0 maps to {:.3} and pixel 999 to {:.3}; pixel centers should map to {}..{}",
            map(0.0) + 0.0,
            map(999.0),
            trim(map(0.5)),
            trim(map(999.5)),
        ))
    }

    /// The operand of the mapping `v` the index is in.
    fn mapped_operand(&self, v: ValueId) -> Span {
        let operand = match *self.op(v) {
            Op::Binary(BinOp::Div, n, _) => n,
            Op::Binary(BinOp::Mul, a, b) => match self.facts.facts[a] {
                Fact::PerExtent { .. } => b,
                _ => a,
            },
            _ => v,
        };
        self.f.values[operand].span
    }

    fn through_casts(&self, mut v: ValueId) -> ValueId {
        for _ in 0..6 {
            match self.op(v) {
                Op::Cast(x) | Op::Use(x) | Op::Unary(UnOp::Deref, x) => v = *x,
                Op::Call(_, args)
                    if !args.is_empty()
                        && matches!(self.effect(v), Some(Effect::Convert | Effect::Unwrap)) =>
                {
                    v = args[0]
                }
                _ => break,
            }
        }
        v
    }

    /// Some name `v` goes by, through reads, conversions and fields
    /// (`params.resolution.x`: `resolution`), passes `test`.
    fn any_name(&self, v: ValueId, test: &dyn Fn(&str) -> bool) -> bool {
        let mut v = v;
        for _ in 0..8 {
            let value = &self.f.values[v];
            if value.name.as_deref().is_some_and(test) {
                return true;
            }
            match &value.op {
                Op::Use(x) | Op::Cast(x) | Op::Unary(UnOp::Deref | UnOp::Ref, x) => v = *x,
                Op::Field(b, name) => {
                    if !(name.len() <= 4 && name.chars().all(|c| "xyzw0123".contains(c)))
                        && test(name)
                    {
                        return true;
                    }
                    v = *b;
                }
                Op::Param(n) => return test(&self.f.params[*n].name),
                Op::Global(g) => return test(g.rsplit("::").next().unwrap_or(g)),
                Op::Call(_, args)
                    if !args.is_empty()
                        && matches!(self.effect(v), Some(Effect::Convert | Effect::Unwrap)) =>
                {
                    v = args[0]
                }
                _ => return false,
            }
        }
        false
    }

    /// `(index key, divisor key)` of every integer sum `x + t` (`t` not a
    /// constant) divided, converted, by that divisor: `x / tex_w` beside
    /// `(x + w) / tex_w` maps a rect's two edges.
    fn edge_sums(&self) -> HashSet<(Key, Key)> {
        let mut out = HashSet::new();
        for val in &self.f.values {
            let Op::Binary(BinOp::Div, n, d) = val.op else {
                continue;
            };
            let mut s = strip_use(self.f, n);
            while let Op::Cast(x) | Op::Use(x) = self.op(s) {
                s = *x;
            }
            let Op::Binary(BinOp::Add, a, b) = *self.op(s) else {
                continue;
            };
            if !self.f.values[s].ty.is_int() || self.const_of(a) || self.const_of(b) {
                continue;
            }
            let dk = self.facts.keys[self.through_casts(d)];
            out.insert((self.facts.keys[a], dk));
            out.insert((self.facts.keys[b], dk));
        }
        out
    }

    /// `(x as f32 / tile as f32).floor()`, `… as i32`: the quotient is
    /// cut to a whole number at once, a tile's index rather than a mapping.
    fn quantized(&self, v: ValueId, depth: usize) -> bool {
        depth < 4
            && self.facts.users[v].iter().any(|&u| match self.op(u) {
                Op::Use(_) => self.quantized(u, depth + 1),
                Op::Cast(_) => self.f.values[u].ty.is_int(),
                _ => matches!(
                    self.effect(u),
                    Some(Effect::Floor | Effect::Ceil | Effect::Trunc | Effect::Round)
                ),
            })
    }

    /// The key of `base.axis` for every field read of the function.
    fn field_keys(&self) -> HashMap<(Key, String), Key> {
        let mut out = HashMap::new();
        for (v, val) in self.f.values.iter().enumerate() {
            if let Op::Field(b, name) = &val.op {
                let axis = match name.as_str() {
                    "0" => "x",
                    "1" => "y",
                    other => other,
                };
                out.insert((self.facts.keys[*b], axis.to_string()), self.facts.keys[v]);
            }
        }
        out
    }
}

impl Q<'_> {
    /// `x as f32 / cell`: a pixel index over its image divided by a size
    /// that is not its extent, and the quotient split into a whole cell and
    /// a fraction (here or in the file's function it is passed to): a
    /// position in a grid of cells, interpolated, in the edge convention.
    fn cell_position(&self, v: ValueId, m: &Module, facts: &ModuleFacts) -> Option<Finding> {
        let f = self.f;
        let Op::Binary(BinOp::Div, n, d) = *self.op(v) else {
            return None;
        };
        if !f.values[v].ty.is_float() || f.values[v].ty.width > 1 {
            return None;
        }
        let Fact::Index(index) = &self.facts.facts[n] else {
            return None;
        };
        let extent = index.extent?;
        let divisor = self.through_casts(d);
        if !index.float
            || index.offset != Offset::Exact(0.0)
            || index.pixel != Pixelness::Proven
            || self.facts.keys[divisor] == extent
            || self.facts.keys[d] == extent
            || self.constant(d).is_some_and(|c| c <= 1.0)
            || matches!(self.facts.facts[d], Fact::PerExtent { .. })
        {
            return None;
        }
        let here = self
            .split_into_cell(v)
            .map(|span| (span, self.cell_hashed(v, m, facts, 0)));
        let (split, hashed) = here.or_else(|| {
            self.passed_to(v).into_iter().find_map(|(callee, param)| {
                let q = Q {
                    f: &m.functions[callee],
                    facts: &facts.functions[callee],
                };
                let p = q.param_value(param)?;
                Some((q.split_into_cell(p)?, q.cell_hashed(p, m, facts, 0)))
            })
        })?;
        // A lattice of procedural noise: where its cells lie, no pixel sees.
        if hashed {
            return None;
        }
        let mut labels = self.labels(index);
        labels.push(Evidence {
            span: f.values[d].span,
            message: "divided by a cell size, not its extent, here".to_string(),
        });
        labels.push(Evidence {
            span: split,
            message: "split into a cell and a weight here".to_string(),
        });
        Some(Finding {
            rule: "missing-half-offset",
            message: format!(
                "pixel index `{}` is mapped to a grid of cells without the half-pixel offset",
                self.name(index)
            ),
            primary: f.values[n].span,
            primary_label: "this index is a pixel's left edge, not its center".to_string(),
            labels,
            notes: vec![NOTE_CELLS.to_string()],
            // `(x + 0.5) / size - 0.5` is negative for the first half cell,
            // which a truncation to a cell does not floor.
            fix: None,
            fix_is_safe: false,
        })
    }

    /// The `(function, parameter)` of each call of the file's functions
    /// that passes `v` (or a read of it).
    fn passed_to(&self, v: ValueId) -> Vec<(FunctionId, usize)> {
        let mut out = Vec::new();
        for a in self.reads_of(v) {
            for &u in &self.facts.users[a] {
                if let Op::Call(Callee::Local(callee), args) = self.op(u) {
                    out.extend(
                        args.iter()
                            .enumerate()
                            .filter(|(_, x)| **x == a)
                            .map(|(i, _)| (*callee, i)),
                    );
                }
            }
        }
        out
    }

    /// `root` reads a parameter to which a caller passes a pixel index over
    /// an extent of the caller's own that the call does not pass: what the
    /// index runs over is known, and a name here is no tie to it.
    fn extent_left_with_callers(
        &self,
        fid: FunctionId,
        root: ValueId,
        m: &Module,
        facts: &ModuleFacts,
    ) -> bool {
        let mut v = root;
        let n = loop {
            match self.op(v) {
                Op::Use(x) | Op::Cast(x) | Op::Field(x, _) => v = *x,
                Op::Param(n) => break *n,
                _ => return false,
            }
        };
        m.functions.iter().zip(&facts.functions).any(|(g, gf)| {
            g.values.iter().any(|val| match &val.op {
                Op::Call(Callee::Local(callee), args) if *callee == fid => {
                    args.get(n).is_some_and(|&a| match &gf.facts[a] {
                        Fact::Index(i) => i
                            .extent
                            .is_some_and(|e| !args.iter().any(|&b| carries(g, gf, b, e, 0))),
                        _ => false,
                    })
                }
                _ => false,
            })
        })
    }

    /// The value of parameter `n`.
    fn param_value(&self, n: usize) -> Option<ValueId> {
        (0..self.f.values.len()).find(|&p| self.f.values[p].op == Op::Param(n))
    }

    /// The whole cell `v` is cut to (`v as i32`, `v.floor() as i32`) is
    /// hashed, here or in the file's functions it is passed to: mixed by
    /// a multiply by a large odd constant, an xor-shift, a hash function
    /// or a sine. Value noise, not a grid of cells.
    fn cell_hashed(&self, v: ValueId, m: &Module, facts: &ModuleFacts, depth: usize) -> bool {
        let mut cells = Vec::new();
        for r in self.reads_of(v) {
            for &u in &self.facts.users[r] {
                let whole = match self.op(u) {
                    Op::Call(_, args)
                        if args.first() == Some(&r)
                            && matches!(self.effect(u), Some(Effect::Floor | Effect::Trunc)) =>
                    {
                        u
                    }
                    _ => r,
                };
                for w in self.reads_of(whole) {
                    cells.extend(self.facts.users[w].iter().copied().filter(|&c| {
                        matches!(self.op(c), Op::Cast(_)) && self.f.values[c].ty.is_int()
                    }));
                }
            }
        }
        cells.sort_unstable();
        cells.dedup();
        cells
            .into_iter()
            .any(|c| self.mixed(c, m, facts, depth, &mut Vec::new()))
    }

    /// An integer derived from `v` reaches a hash (see [`Q::cell_hashed`]).
    /// A wrap (`c & (w - 1)`, `c % w`), a shift or a sum is followed, not
    /// taken for one: the cell is still a cell after it.
    fn mixed(
        &self,
        v: ValueId,
        m: &Module,
        facts: &ModuleFacts,
        depth: usize,
        seen: &mut Vec<ValueId>,
    ) -> bool {
        if depth > 3 || seen.len() > 64 || seen.contains(&v) {
            return false;
        }
        seen.push(v);
        self.facts.users[v].iter().any(|&u| match self.op(u) {
            Op::Binary(BinOp::BitXor, a, b) => {
                let other = if *a == v { *b } else { *a };
                self.xor_shift(v, other) || self.mixed(u, m, facts, depth, seen)
            }
            Op::Binary(BinOp::Mul, a, b) => {
                let other = if *a == v { *b } else { *a };
                self.hash_multiplier(other) || self.mixed(u, m, facts, depth, seen)
            }
            Op::Binary(
                BinOp::Add
                | BinOp::Sub
                | BinOp::Rem
                | BinOp::BitAnd
                | BinOp::BitOr
                | BinOp::Shl
                | BinOp::Shr,
                ..,
            )
            | Op::Use(_)
            | Op::Cast(_)
            | Op::Construct(_)
            | Op::Field(..) => self.mixed(u, m, facts, depth, seen),
            Op::Index(t, i) if *i == v => {
                self.f.reads_permutation(strip_use(self.f, *t))
                    || self.indexes_a_table(u, 0)
                    || self.offset_by_a_read(v)
            }
            Op::Call(Callee::Local(callee), args) => {
                let q = Q {
                    f: &m.functions[*callee],
                    facts: &facts.functions[*callee],
                };
                args.iter().enumerate().any(|(i, a)| {
                    *a == v
                        && q.param_value(i)
                            .is_some_and(|p| q.mixed(p, m, facts, depth + 1, &mut Vec::new()))
                })
            }
            Op::Call(_, args) => match self.effect(u) {
                Some(Effect::Periodic | Effect::Hash) => true,
                Some(Effect::Wrapping(BinOp::Mul))
                    if args.iter().any(|&a| a != v && self.hash_multiplier(a)) =>
                {
                    true
                }
                Some(
                    Effect::Wrapping(_) | Effect::VectorNew | Effect::Convert | Effect::RemEuclid,
                ) => self.mixed(u, m, facts, depth, seen),
                _ => false,
            },
            _ => false,
        })
    }

    /// The value read at `read` (`perm[xi]`) is, after sums, wraps and
    /// casts, a subscript again (`perm[perm[xi] + yi]`): a permutation
    /// table, Perlin's hash.
    fn indexes_a_table(&self, read: ValueId, depth: usize) -> bool {
        depth <= 4
            && self.facts.users[read].iter().any(|&u| match self.op(u) {
                Op::Index(_, i) => *i == read,
                Op::Binary(BinOp::Add | BinOp::Sub | BinOp::BitAnd | BinOp::Rem, ..)
                | Op::Use(_)
                | Op::Cast(_) => self.indexes_a_table(u, depth + 1),
                _ => false,
            })
    }

    /// The subscript `v` is a sum with a table read (the `yi` of
    /// `perm[perm[xi] + yi]`).
    fn offset_by_a_read(&self, v: ValueId) -> bool {
        let read = |x: ValueId| matches!(self.op(strip_use(self.f, x)), Op::Index(..));
        matches!(self.op(strip_use(self.f, v)), Op::Binary(BinOp::Add, a, b) if read(*a) || read(*b))
    }

    /// A multiplier of a multiplicative hash: a large odd integer
    /// constant (`374761393`, `0x9E3779B9`; above 2^53 a constant's parity
    /// is lost in `f64`). A multiple of a power of two packs, not mixes.
    fn hash_multiplier(&self, k: ValueId) -> bool {
        self.constant(k).is_some_and(|k| {
            let k = k.abs();
            k >= 65536.0 && k.fract() == 0.0 && (k >= 9007199254740992.0 || k % 2.0 == 1.0)
        })
    }

    /// `h ^ (h >> 13)`, `(h << 5) ^ h`: `x` xored with a shift of itself.
    fn xor_shift(&self, x: ValueId, other: ValueId) -> bool {
        let shift_of = |s: ValueId, base: ValueId| {
            matches!(
                self.op(strip_use(self.f, s)),
                Op::Binary(BinOp::Shl | BinOp::Shr, a, _)
                    if strip_use(self.f, *a) == strip_use(self.f, base)
            ) || matches!(
                self.effect(strip_use(self.f, s)),
                Some(Effect::Wrapping(BinOp::Shl | BinOp::Shr))
            ) && matches!(
                self.op(strip_use(self.f, s)),
                Op::Call(_, args) if args.first().is_some_and(|a| strip_use(self.f, *a) == strip_use(self.f, base))
            )
        };
        shift_of(other, x) || shift_of(x, other)
    }

    /// `v` and the reads of it.
    fn reads_of(&self, v: ValueId) -> Vec<ValueId> {
        let mut out = vec![v];
        let mut i = 0;
        while i < out.len() && out.len() < 64 {
            let x = out[i];
            out.extend(
                self.facts.users[x]
                    .iter()
                    .filter(|&&u| matches!(self.op(u), Op::Use(_))),
            );
            i += 1;
        }
        out
    }

    /// `v` is both cut to an integer (`v as usize`, `v.floor() as i32`)
    /// and reduced to its fraction (`v - v.floor()`, `v.fract()`): where
    /// the fraction is taken.
    fn split_into_cell(&self, v: ValueId) -> Option<Span> {
        let reads = self.reads_of(v);
        let is_v = |x: ValueId| reads.contains(&x);
        let to_int = |x: ValueId| {
            self.facts.users[x]
                .iter()
                .any(|&u| matches!(self.op(u), Op::Cast(_)) && self.f.values[u].ty.is_int())
        };
        let whole = |x: ValueId| {
            let x = strip_use(self.f, x);
            match self.op(x) {
                Op::Call(_, args) => {
                    matches!(self.effect(x), Some(Effect::Floor | Effect::Trunc))
                        && args.first().is_some_and(|a| is_v(*a))
                }
                Op::Cast(i) => {
                    self.f.values[x].ty.is_float()
                        && self.f.values[*i].ty.is_int()
                        && matches!(self.op(strip_use(self.f, *i)), Op::Cast(y) if is_v(*y))
                }
                _ => false,
            }
        };
        let mut cut = false;
        let mut fraction = None;
        for &r in &reads {
            for &u in &self.facts.users[r] {
                match self.op(u) {
                    Op::Cast(_) if self.f.values[u].ty.is_int() => cut = true,
                    Op::Call(_, args) if args.first() == Some(&r) => match self.effect(u) {
                        Some(Effect::Floor | Effect::Trunc) => {
                            cut |= self.reads_of(u).into_iter().any(to_int)
                        }
                        Some(Effect::FractFloor | Effect::FractTrunc) => {
                            fraction.get_or_insert(self.f.values[u].span);
                        }
                        _ => {}
                    },
                    Op::Binary(BinOp::Sub, a, b) if *a == r && whole(*b) => {
                        fraction.get_or_insert(self.f.values[u].span);
                    }
                    _ => {}
                }
            }
        }
        fraction.filter(|_| cut)
    }

    /// Every use of `v` is the coordinate of a `textureGather*`: a corner
    /// on purpose, where the gather's 2×2 footprint is centred.
    fn only_gathered(&self, v: ValueId, depth: usize) -> bool {
        if depth > 4 || self.facts.users[v].is_empty() {
            return false;
        }
        self.facts.users[v].iter().all(|&u| match self.op(u) {
            Op::Use(_) => self.only_gathered(u, depth + 1),
            Op::Call(Callee::Path(p), _) => p.starts_with("textureGather"),
            _ => false,
        })
    }
}

/// The argument `b` of a call in `g` is the extent `e`, or a struct, tuple
/// or vector built from it (`Size { w, h }`, `(w, h)`, `UVec2::new(w, h)`):
/// the callee gets the extent as a field.
fn carries(
    g: &Function,
    gf: &crate::analysis::FunctionFacts,
    b: ValueId,
    e: Key,
    depth: usize,
) -> bool {
    if gf.keys[b] == e {
        return true;
    }
    if depth > 3 {
        return false;
    }
    let b = strip_use(g, b);
    let parts = match &g.values[b].op {
        Op::Construct(parts) => parts,
        Op::Unary(UnOp::Ref, x) => return carries(g, gf, *x, e, depth + 1),
        Op::Call(Callee::Path(p), parts)
            if crate::api::path_effect(p) == Some(Effect::VectorNew) =>
        {
            parts
        }
        _ => return false,
    };
    parts.iter().any(|&p| carries(g, gf, p, e, depth + 1))
}
