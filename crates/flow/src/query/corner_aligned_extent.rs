//! `corner-aligned-extent`: a pixel index divided by its extent minus one,
//! and the inverse, a normalized coordinate scaled by `extent - 1` and
//! turned back into a texel.

use std::collections::HashSet;

use super::{Finding, FixPlan, MinusOne, MinusOneEdit, Q};
use crate::analysis::{strip_use, ModuleFacts};
use crate::api::Effect;
use crate::facts::{Evidence, Fact, Index, Key, Offset};
use crate::ir::*;
use crate::names;

/// At most four decimals, no trailing zeros, never `-0`.
fn trim_number(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0');
    let s = s.strip_suffix('.').unwrap_or(s);
    if s == "-0" {
        "0".into()
    } else {
        s.into()
    }
}

/// `corner-aligned-extent`: `x / (w - 1)` puts the first and last pixel
/// centers on the edges; `(u * (w - 1)).round()` does the same backwards.
pub fn corner_aligned_extent(m: &Module, facts: &ModuleFacts) -> Vec<Finding> {
    let mut out = Vec::new();
    for (f, ff) in m.functions.iter().zip(&facts.functions) {
        let q = Q { f, facts: ff };
        // A mapping reached through a `let` is found again at every use.
        let mut seen = HashSet::new();
        let mut marks = Marks::new(f.values.len());
        for block in &f.blocks {
            for &v in &block.values {
                if let Some((key, finding)) = q.corner_aligned(v, &mut marks) {
                    if seen.insert(key) {
                        out.push(finding);
                    }
                }
                if let Some(finding) = q.inverse_corner_aligned(v) {
                    out.push(finding);
                }
            }
        }
    }
    out
}

/// A set of a function's values, emptied in constant time: the values
/// [`Q::plots_graph`] reaches from each candidate, without a hash set
/// allocated and hashed per candidate.
struct Marks {
    /// Per value, the generation that last marked it.
    stamp: Vec<u32>,
    generation: u32,
    /// The marked values, in marking order.
    list: Vec<ValueId>,
}

impl Marks {
    fn new(values: usize) -> Self {
        Marks {
            stamp: vec![0; values],
            generation: 0,
            list: Vec::new(),
        }
    }

    fn clear(&mut self) {
        self.generation += 1;
        self.list.clear();
    }

    /// Marks `v`; whether it was not marked yet.
    fn insert(&mut self, v: ValueId) -> bool {
        if self.stamp[v] == self.generation {
            return false;
        }
        self.stamp[v] = self.generation;
        self.list.push(v);
        true
    }

    fn contains(&self, v: ValueId) -> bool {
        self.stamp[v] == self.generation
    }
}

/// The numerator factor that holds the pixel index.
struct IndexFactor {
    value: ValueId,
    /// One index, or one per component of a vector built of them.
    components: Vec<Index>,
    /// No offset or jitter: the fix adds the half.
    bare: bool,
}

impl Q<'_> {
    fn corner_aligned(
        &self,
        root: ValueId,
        marks: &mut Marks,
    ) -> Option<((ValueId, ValueId), Finding)> {
        if !matches!(self.op(root), Op::Binary(BinOp::Mul | BinOp::Div, ..))
            || self.f.values[root].ty.is_int()
            || self.facts.users[root]
                .iter()
                .any(|&u| matches!(self.op(u), Op::Binary(BinOp::Mul | BinOp::Div, ..)))
        {
            return None;
        }
        let (mut num, mut den) = (Vec::new(), Vec::new());
        self.factors(root, true, &mut num, &mut den, 0);
        let block = self.f.values[root].block;
        let mut found = None;
        for &n in &num {
            if let Some(ix) = self.index_factor(n, block) {
                if found.is_some() {
                    return None;
                }
                found = Some(ix);
            }
        }
        let ix = found?;
        // `x * (src_w - 1) / (dst_w - 1)`: align-corners resampling, chosen
        // on purpose; another extent or index makes a mapping between grids
        // this rule does not judge.
        if num
            .iter()
            .any(|&n| n != ix.value && self.extent_like(n, block))
        {
            return None;
        }
        let mut hit = None;
        for &d in &den {
            match self.minus_ones(d, &ix) {
                Some(m1) if hit.is_none() => hit = Some((d, m1)),
                Some(_) => return None,
                None if !self.const_of(d) => return None,
                None => {}
            }
        }
        let (d, minus_ones) = hit?;
        let x = ix.components[0].root;
        if self.plots_graph(root, self.facts.keys[x], marks) {
            return None;
        }
        Some((
            (ix.value, d),
            self.corner_finding(root, d, &ix, &minus_ones),
        ))
    }

    /// An extent or an index, or one minus one: a factor that makes a
    /// product a mapping between grids.
    fn extent_like(&self, n: ValueId, block: BlockId) -> bool {
        let key = self.facts.keys[n];
        self.minus_one(n).is_some()
            || self.facts.api_extents.contains(&key)
            || self.proven_extent(key)
            || matches!(
                self.facts.fact_at(self.f, n, block),
                Fact::Index(_) | Fact::Tuple(_)
            )
            || self
                .extent_names(n)
                .iter()
                .any(|name| names::is_extent_name(name))
    }

    /// The factors of a product, through the `let`s of products it reads.
    fn factors(
        &self,
        v: ValueId,
        numerator: bool,
        num: &mut Vec<ValueId>,
        den: &mut Vec<ValueId>,
        depth: usize,
    ) {
        if depth < 12 && !self.f.values[v].ty.is_int() {
            match self.op(v) {
                Op::Binary(BinOp::Mul, a, b) => {
                    self.factors(*a, numerator, num, den, depth + 1);
                    self.factors(*b, numerator, num, den, depth + 1);
                    return;
                }
                Op::Binary(BinOp::Div, a, b) => {
                    self.factors(*a, numerator, num, den, depth + 1);
                    self.factors(*b, !numerator, num, den, depth + 1);
                    return;
                }
                Op::Use(_)
                    if matches!(
                        self.op(strip_use(self.f, v)),
                        Op::Binary(BinOp::Mul | BinOp::Div, ..)
                    ) =>
                {
                    self.factors(strip_use(self.f, v), numerator, num, den, depth + 1);
                    return;
                }
                _ => {}
            }
        }
        if numerator {
            num.push(v)
        } else {
            den.push(v)
        }
    }

    /// `x as f32`, `x as f32 + 0.5`, `NumCast::from(y).unwrap()`,
    /// `Vec2::new(x as f32, y as f32)`, `vec2<f32>(gid.xy)`.
    fn index_factor(&self, n: ValueId, block: BlockId) -> Option<IndexFactor> {
        let float = |i: &Index| i.float || self.converted(n, 0);
        let offset_ok = |i: &Index| matches!(i.offset, Offset::Exact(_) | Offset::Random { .. });
        match self.facts.fact_at(self.f, n, block) {
            Fact::Index(i) if float(&i) && offset_ok(&i) => Some(IndexFactor {
                value: n,
                bare: i.offset == Offset::Exact(0.0),
                components: vec![i],
            }),
            Fact::Tuple(parts) if (2..=3).contains(&parts.len()) => {
                let mut components = Vec::new();
                for p in parts {
                    match p {
                        Fact::Index(i) if i.float => components.push(i),
                        _ => return None,
                    }
                }
                Some(IndexFactor {
                    value: n,
                    bare: components.iter().all(|i| i.offset == Offset::Exact(0.0)),
                    components,
                })
            }
            Fact::Unknown => self
                .tiled_invocation(n)
                .map(|i| IndexFactor {
                    value: n,
                    bare: true,
                    components: vec![i],
                })
                .or_else(|| self.jittered(n, block))
                .or_else(|| {
                    self.named_parameter_index(n)
                        .filter(|i| i.float)
                        .map(|i| IndexFactor {
                            value: n,
                            bare: true,
                            components: vec![i],
                        })
                }),
            _ => None,
        }
    }

    /// `i as f64 + random_double()`: an index plus a value computed from
    /// nothing (a call without arguments: a sample, a constant).
    fn jittered(&self, n: ValueId, block: BlockId) -> Option<IndexFactor> {
        let Op::Binary(BinOp::Add, a, b) = self.op(strip_use(self.f, n)) else {
            return None;
        };
        for (i, other) in [(*a, *b), (*b, *a)] {
            let nullary = match self.op(strip_use(self.f, other)) {
                Op::Call(Callee::Dynamic, args) => args.len() == 1,
                Op::Call(_, args) => args.is_empty(),
                _ => false,
            };
            if let (Fact::Index(index), true) = (self.facts.fact_at(self.f, i, block), nullary) {
                if index.float {
                    return Some(IndexFactor {
                        value: n,
                        bare: false,
                        components: vec![index],
                    });
                }
            }
        }
        None
    }

    /// A float conversion of an integer pixel index that the conversion's
    /// type does not name (`NumCast::from(y).unwrap()`).
    fn converted(&self, v: ValueId, depth: usize) -> bool {
        if depth > 6 || self.f.values[v].ty.is_int() {
            return false;
        }
        match self.op(v) {
            Op::Use(x) => self.converted(*x, depth + 1),
            Op::Call(_, args) if !args.is_empty() => match self.effect(v) {
                Some(Effect::Convert) => !self.f.values[args[0]].ty.is_float(),
                Some(Effect::Unwrap) => self.converted(args[0], depth + 1),
                _ => false,
            },
            _ => false,
        }
    }

    /// `vec2<f32>(wid.xy * 8u + lid.xy)`: a global invocation id computed
    /// from the workgroup's and the local one.
    fn tiled_invocation(&self, n: ValueId) -> Option<Index> {
        let Op::Cast(x) = self.op(n) else {
            return None;
        };
        if !self.f.values[n].ty.is_float() {
            return None;
        }
        let x = strip_use(self.f, *x);
        let Op::Binary(BinOp::Add, a, b) = self.op(x) else {
            return None;
        };
        let invocation = |v: ValueId| match &self.facts.facts[v] {
            Fact::Index(i) if self.is_pixel(i) => Some(i.clone()),
            _ => None,
        };
        for (tile, local) in [(*a, *b), (*b, *a)] {
            let Op::Binary(BinOp::Mul, t, k) = self.op(strip_use(self.f, tile)) else {
                continue;
            };
            let (t, k) = (*t, *k);
            let scaled = (invocation(t).is_some() && self.const_of(k))
                || (invocation(k).is_some() && self.const_of(t));
            if let (true, Some(i)) = (scaled, invocation(local)) {
                return Some(Index {
                    extent: None,
                    offset: Offset::Exact(0.0),
                    root: x,
                    float: true,
                    width: self.f.values[n].ty.width.max(1),
                    ..i
                });
            }
        }
        None
    }

    /// The divisor factor `d` is the extent of the index minus one: one
    /// per component for a vector built of them.
    fn minus_ones(&self, d: ValueId, ix: &IndexFactor) -> Option<Vec<MinusOne>> {
        let block = self.f.values[d].block;
        if let Some(m1) = self.minus_one(d) {
            let i = &ix.components[0];
            return (ix.components.len() == 1 && self.extent_of(i, m1.extent, block))
                .then(|| vec![m1]);
        }
        let parts = match self.op(strip_use(self.f, d)) {
            Op::Call(_, args) if self.effect(strip_use(self.f, d)) == Some(Effect::VectorNew) => {
                args.clone()
            }
            Op::Construct(parts) => parts.clone(),
            _ => return None,
        };
        if parts.len() != ix.components.len() {
            return None;
        }
        let mut out = Vec::new();
        for (p, i) in parts.iter().zip(&ix.components) {
            let m1 = self.minus_one(*p)?;
            if !self.extent_of(i, m1.extent, block) {
                return None;
            }
            out.push(m1);
        }
        Some(out)
    }

    /// `e` is the extent index `i` runs over, and the code (or, for an
    /// undecided counter, the names) says both are a pixel's.
    fn extent_of(&self, i: &Index, e: ValueId, block: BlockId) -> bool {
        let key = self.facts.keys[e];
        let names = self.extent_names(e);
        let image_named = names.iter().any(|n| names::is_image_extent_name(n));
        let axis_named = names.iter().any(|n| names::is_axis_extent_name(n));
        let index_name = self.name(i);
        let pixel_named =
            names::is_pixel_index_name(&index_name) && !names::is_counter_name(&index_name);
        let extent = match i.extent {
            Some(k) => Some(k),
            None => match self.facts.fact_at(self.f, i.root, block) {
                Fact::Index(j) => j.extent,
                _ => None,
            },
        };
        match extent {
            Some(k) if k == key => {
                if self.is_pixel(i) && !self.wrapped(i) {
                    self.proven_extent(key) || image_named
                } else {
                    // A counter of a slice's items (`functions.iter().enumerate()`)
                    // is no pixel, whatever the slice's length is called.
                    !self.enumerated(i) && (axis_named || (image_named && pixel_named))
                }
            }
            Some(_) => false,
            None if self.facts.api_extents.contains(&key) => {
                self.is_pixel(i) || (pixel_named && image_named)
            }
            None => {
                let parameter = matches!(self.op(i.root), Op::Param(_));
                (self.is_pixel(i) && image_named) || (parameter && pixel_named && axis_named)
            }
        }
    }

    /// The index counts the items of an `enumerate()`.
    fn enumerated(&self, i: &Index) -> bool {
        let Op::Field(t, _) = self.op(strip_use(self.f, i.root)) else {
            return false;
        };
        let Op::Next(it) = self.op(strip_use(self.f, *t)) else {
            return false;
        };
        let it = strip_use(self.f, *it);
        self.effect(it) == Some(Effect::Iter(crate::api::Iter::Enumerate))
    }

    /// `i % n`: the extent is what it was wrapped into, which says nothing
    /// of pixels.
    fn wrapped(&self, i: &Index) -> bool {
        matches!(self.op(i.root), Op::Binary(BinOp::Rem | BinOp::BitAnd, ..))
    }

    /// The normalized value `root` is the argument of a function whose
    /// value, beside the index itself, picks a point of a grid or a curve
    /// (`plot[row(f(t))][x]`, `put_pixel(x, f(t), …)`, `[x, f(t)]`): the
    /// loop draws the graph of that function, and a graph's samples
    /// include both ends.
    fn plots_graph(&self, root: ValueId, x: Key, tainted: &mut Marks) -> bool {
        tainted.clear();
        tainted.insert(root);
        let mut stack = vec![root];
        while let Some(v) = stack.pop() {
            if tainted.list.len() > 400 {
                break;
            }
            for &u in &self.facts.users[v] {
                if tainted.insert(u) {
                    stack.push(u);
                }
            }
        }
        let tainted = &*tainted;
        tainted.list.iter().any(|&t| {
            let coords: Vec<ValueId> = match self.op(t) {
                Op::Index(..) => self.subscripts(t),
                Op::Construct(parts) if (2..=4).contains(&parts.len()) => parts.clone(),
                Op::Call(callee, args)
                    if matches!(self.effect(t), Some(Effect::Load | Effect::Store)) =>
                {
                    let from = 1.min(args.len());
                    let to = if matches!(callee, Callee::Method(_)) {
                        3
                    } else {
                        2
                    };
                    args[from..args.len().min(to)].to_vec()
                }
                _ => return false,
            };
            let (mut saw_taint, mut saw_x, mut saw_other) = (false, false, false);
            let mut stack: Vec<(ValueId, usize)> = coords.iter().map(|c| (*c, 0)).collect();
            while let Some((c, depth)) = stack.pop() {
                if c == root {
                    saw_taint = true;
                    continue;
                }
                if tainted.contains(c) {
                    saw_taint = true;
                } else if matches!(self.op(c), Op::Binary(BinOp::Div, ..)) {
                    // `x / w` beside `f(t)`: two mappings, no point of a graph.
                    saw_other = true;
                    continue;
                } else if let Fact::Index(i) = &self.facts.facts[c] {
                    if self.facts.keys[i.root] == x || self.facts.keys[c] == x {
                        saw_x = true;
                    } else {
                        saw_other = true;
                    }
                    continue;
                }
                if depth < 8 {
                    stack.extend(self.op(c).operands().map(|o| (o, depth + 1)));
                }
            }
            saw_taint && saw_x && !saw_other
        })
    }

    /// Every subscript of the chain `a[i][j]` that `v` is part of.
    fn subscripts(&self, v: ValueId) -> Vec<ValueId> {
        let mut out = Vec::new();
        let mut top = v;
        for _ in 0..4 {
            match self.facts.users[top]
                .iter()
                .find(|&&u| matches!(self.op(u), Op::Index(b, _) if *b == top))
            {
                Some(&u) => top = u,
                None => break,
            }
        }
        let mut cur = top;
        for _ in 0..6 {
            match self.op(cur) {
                Op::Index(b, i) => {
                    out.push(*i);
                    cur = *b;
                }
                _ => break,
            }
        }
        out
    }

    fn corner_finding(
        &self,
        root: ValueId,
        d: ValueId,
        ix: &IndexFactor,
        minus_ones: &[MinusOne],
    ) -> Finding {
        let index = &ix.components[0];
        let vector = ix.components.len() > 1 || index.width > 1;
        let name = self
            .name_of(ix.value, 0)
            .unwrap_or_else(|| self.name(index));
        let extent_name = self.extent_name(minus_ones[0].extent);
        let message = match &extent_name {
            Some(e) if !vector => format!(
                "pixel index `{}` is divided by `{e} - 1` instead of `{e}`",
                self.name(index)
            ),
            _ if vector => {
                format!("pixel position `{name}` is divided by its extent minus one")
            }
            _ => format!(
                "pixel index `{}` is divided by its extent minus one",
                self.name(index)
            ),
        };
        let fix_extent = extent_name.clone().unwrap_or_else(|| "extent".to_string());
        let e = if vector {
            "extent".to_string()
        } else {
            fix_extent.clone()
        };
        let den_label = if vector {
            "the extent minus one maps the first and last pixel centers to the edges".to_string()
        } else {
            format!("`{e} - 1` maps the first and last pixel centers to the edges")
        };
        let root_span = self.f.values[root].span;
        let den_span = self.f.values[d].span;
        let inline = root_span.contains(den_span);
        let (primary, primary_label) = if inline {
            (den_span, den_label.clone())
        } else {
            (root_span, "the pixel index is normalized here".to_string())
        };
        let mut labels = Vec::new();
        if !inline {
            labels.push(Evidence {
                span: den_span,
                message: den_label,
            });
        }
        for i in &ix.components {
            labels.extend(self.labels(i));
        }
        let factor_span = self.f.values[ix.value].span;
        if inline && (factor_span != self.f.values[index.root].span || !ix.bare) {
            labels.push(Evidence {
                span: factor_span,
                message: "the pixel index is normalized here".to_string(),
            });
        }
        let tail =
            format!("the image is stretched by `{e} / ({e} - 1)` and `{e} = 1` divides by zero");
        let note = match self.quantify(root, ix, d) {
            Some((first, last, lo, hi)) => format!(
                "for `{e} = 1000`: pixel 0 maps to {first:.3} and pixel 999 to {last:.3}, where pixel centers should map to {}..{}; {tail}",
                trim_number(lo),
                trim_number(hi)
            ),
            None => tail,
        };
        // `NumCast::from(x).unwrap()` converts to a type the source does
        // not name: `+ 0.5` may not type-check there.
        let typed = !ix.bare || self.f.values[ix.value].ty.is_float();
        let edits: Option<Vec<MinusOneEdit>> = minus_ones.iter().map(|m| m.edit).collect();
        let fix = match edits {
            Some(edits) if typed => Some(FixPlan::DropMinusOne {
                edits,
                center: ix.bare.then_some(factor_span),
                index: if vector {
                    name.clone()
                } else {
                    self.name(index)
                },
                extent: fix_extent,
            }),
            _ => None,
        };
        Finding {
            rule: "corner-aligned-extent",
            message,
            primary,
            primary_label,
            labels,
            notes: vec![note],
            fix,
            fix_is_safe: false,
        }
    }

    /// `width`, `dims.x`, `params.resolution.y`: an extent as the code
    /// names it.
    fn extent_name(&self, v: ValueId) -> Option<String> {
        let mut v = v;
        for _ in 0..4 {
            match self.op(v) {
                Op::Cast(x) | Op::Use(x) if self.f.values[v].name.is_none() => v = *x,
                _ => break,
            }
        }
        self.name_of(v, 0).or_else(|| {
            let mut fields = Vec::new();
            let mut b = v;
            for _ in 0..4 {
                match self.op(b) {
                    Op::Field(base, f) => {
                        fields.push(f.clone());
                        b = *base;
                    }
                    Op::Global(g) => {
                        fields.push(g.rsplit("::").next().unwrap_or(g).to_string());
                        fields.reverse();
                        return Some(fields.join("."));
                    }
                    // `img.height()`.
                    Op::Call(Callee::Method(m), args) if args.len() == 1 => {
                        fields.push(format!("{}.{m}()", self.name_of(args[0], 0)?));
                        fields.reverse();
                        return Some(fields.join("."));
                    }
                    _ => return None,
                }
            }
            None
        })
    }

    /// For a bare index times constants over `E - 1`, then constants added
    /// or multiplied: where pixels 0 and 999 land for `E = 1000`, and
    /// where their centers should.
    fn quantify(
        &self,
        root: ValueId,
        ix: &IndexFactor,
        d: ValueId,
    ) -> Option<(f64, f64, f64, f64)> {
        if !ix.bare {
            return None;
        }
        let (mut num, mut den) = (Vec::new(), Vec::new());
        self.factors(root, true, &mut num, &mut den, 0);
        let mut scale = 1.0;
        for n in num.into_iter().filter(|n| *n != ix.value) {
            scale *= self.constant(n)?;
        }
        for n in den.into_iter().filter(|n| *n != d) {
            scale /= self.constant(n)?;
        }
        // `2.0 * x / (w - 1) - 1.0`, `1.0 - 2.0 * (y / (h - 1))`.
        let mut chain = Vec::new();
        let mut v = root;
        for _ in 0..4 {
            let [u] = self.facts.users[v][..] else {
                break;
            };
            match self.op(u) {
                Op::Binary(op @ (BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div), a, b) => {
                    let (c, on_left) = if *a == v { (*b, false) } else { (*a, true) };
                    chain.push((*op, self.constant(c)?, on_left));
                }
                _ => break,
            }
            v = u;
        }
        let at = |x: f64, w: f64| {
            chain
                .iter()
                .fold(x * scale / w, |v, &(op, c, on_left)| match (op, on_left) {
                    (BinOp::Add, _) => v + c,
                    (BinOp::Sub, false) => v - c,
                    (BinOp::Sub, true) => c - v,
                    (BinOp::Mul, _) => v * c,
                    (BinOp::Div, false) => v / c,
                    _ => c / v,
                })
        };
        Some((
            at(0.0, 999.0),
            at(999.0, 999.0),
            at(0.5, 1000.0),
            at(999.5, 1000.0),
        ))
    }

    /// `(u * (w - 1) as f32).round() as usize`: a normalized coordinate
    /// scaled by the extent minus one and turned into a texel.
    fn inverse_corner_aligned(&self, v: ValueId) -> Option<Finding> {
        let Op::Binary(BinOp::Mul, a, b) = self.op(v) else {
            return None;
        };
        if !self.f.values[v].ty.is_float() || !self.to_texel(v, 0) {
            return None;
        }
        for (p, d) in [(*a, *b), (*b, *a)] {
            let Some(m1) = self.minus_one(d) else {
                continue;
            };
            let key = self.facts.keys[m1.extent];
            let names = self.extent_names(m1.extent);
            let axis_named = names.iter().any(|n| names::is_axis_extent_name(n));
            let image_named = names.iter().any(|n| names::is_image_extent_name(n));
            let api = self.facts.api_extents.contains(&key);
            let mut labels = Vec::new();
            let normalized = match &self.facts.facts[p] {
                Fact::Normalized { index, divisor, .. }
                    if (self.is_pixel(index) || self.named_pixel(index, None))
                        && (api || axis_named || self.proven_extent(key))
                        && self.picks_a_texel(v, 0) =>
                {
                    labels.extend(self.labels(index));
                    labels.push(Evidence {
                        span: *divisor,
                        message: "normalized by an extent here".to_string(),
                    });
                    true
                }
                _ => false,
            };
            let sampled = !normalized && (api || image_named) && {
                let at = self.sampled_at(self.facts.keys[p]);
                if let Some(s) = at {
                    labels.push(Evidence {
                        span: s,
                        message: "the same coordinate samples a texture here".to_string(),
                    });
                }
                at.is_some()
            };
            if !normalized && !sampled {
                continue;
            }
            let name = self
                .name_of(p, 0)
                .unwrap_or_else(|| "coordinate".to_string());
            labels.push(Evidence {
                span: self.f.values[p].span,
                message: "a coordinate normalized to 0..1".to_string(),
            });
            return Some(Finding {
                rule: "corner-aligned-extent",
                message: format!(
                    "normalized coordinate `{name}` is scaled by its extent minus one to pick a texel"
                ),
                primary: self.f.values[d].span,
                primary_label: format!(
                    "`{}` puts the first and last texel centers on the edges",
                    super::text_of(self.f.values[d].span)
                ),
                labels,
                notes: vec![
                    "the first and last texels get half the share of the others; the texel under `u` is `floor(u * extent)`, clamped to `extent - 1`".to_string(),
                ],
                fix: None,
                fix_is_safe: false,
            });
        }
        None
    }

    /// The value, rounded or not, becomes an integer.
    fn to_texel(&self, v: ValueId, depth: usize) -> bool {
        if depth > 4 {
            return false;
        }
        self.facts.users[v].iter().any(|&u| match self.op(u) {
            Op::Cast(_) => self.f.values[u].ty.is_int() || self.to_texel(u, depth + 1),
            Op::Use(_) => self.to_texel(u, depth + 1),
            Op::Call(..) => match self.effect(u) {
                Some(Effect::Round | Effect::Floor | Effect::Trunc) => self.to_texel(u, depth + 1),
                Some(Effect::Convert) => self.f.values[u].ty.is_int(),
                _ => false,
            },
            _ => false,
        })
    }

    /// The value, rounded or truncated, subscripts a buffer or reads a
    /// pixel.
    fn picks_a_texel(&self, v: ValueId, depth: usize) -> bool {
        if depth > 6 {
            return false;
        }
        self.facts.users[v].iter().any(|&u| match self.op(u) {
            Op::Index(_, i) if *i == v => !self.f.values[v].ty.is_float(),
            Op::Cast(_) | Op::Use(_) | Op::Construct(_) => self.picks_a_texel(u, depth + 1),
            Op::Call(..) => match self.effect(u) {
                Some(
                    Effect::Round
                    | Effect::Floor
                    | Effect::Trunc
                    | Effect::Min
                    | Effect::Clamp
                    | Effect::Convert
                    | Effect::Unwrap,
                ) => self.picks_a_texel(u, depth + 1),
                Some(Effect::Load) => true,
                _ => false,
            },
            _ => false,
        })
    }

    /// Where a value with this key is the coordinate of a texture sample.
    fn sampled_at(&self, key: Key) -> Option<Span> {
        self.f
            .values
            .iter()
            .enumerate()
            .find_map(|(v, val)| match &val.op {
                Op::Call(_, args) if self.effect(v) == Some(Effect::Sample) => args
                    .get(2)
                    .filter(|c| self.facts.keys[**c] == key)
                    .map(|_| val.span),
                _ => None,
            })
    }
}
