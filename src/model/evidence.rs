//! Evidence shared by the rules: is this value an integer pixel index, is
//! that one its extent, what does a product of factors consist of, and is
//! there an unknown term that could already carry the half-pixel offset.
//!
//! Every answer comes with the spans and words a diagnostic shows as its
//! evidence. When the evidence is missing the answer is `None`: rules stay
//! silent.

use super::{BinOp, Binding, BindingId, Builtin, ExprId, ExprKind, Function, Origin};
use crate::diagnostic::Label;
use crate::source::{SourceFile, Span};

/// The axis a value belongs to, when its name or component says so.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    X,
    Y,
    Any,
}

impl Axis {
    pub fn compatible(self, other: Axis) -> bool {
        self == Axis::Any || other == Axis::Any || self == other
    }
}

/// Evidence that an expression is an integer pixel index.
#[derive(Clone, Debug)]
pub struct Index {
    /// The expression that is the index (after looking through lets).
    pub expr: ExprId,
    pub axis: Axis,
    /// The extent the index runs over, when the source says (a loop bound).
    pub extent: Option<ExprId>,
    /// Why we believe it is a pixel index.
    pub evidence: Label,
    /// Vector indices (`gid.xy`, `Vec2::new(x as f32, y as f32)`) have a width > 1.
    pub width: u8,
}

/// Evidence that an expression is a pixel extent (a width, height, size).
#[derive(Clone, Debug)]
pub struct Extent {
    pub expr: ExprId,
    pub axis: Axis,
    /// The normalized text, used to compare extents.
    pub key: String,
}

/// One function, with the source text its spans point into.
#[derive(Clone, Copy)]
pub struct Analysis<'a> {
    pub f: &'a Function,
    pub src: &'a SourceFile,
}

const MAX_DEPTH: usize = 8;

impl<'a> Analysis<'a> {
    pub fn new(f: &'a Function, src: &'a SourceFile) -> Self {
        Analysis { f, src }
    }

    /// The language of the function (not of the file: WGSL may be embedded
    /// in Rust), for fixes whose spelling differs.
    pub fn language(&self) -> crate::source::Language {
        self.f.language
    }

    pub fn text(&self, id: ExprId) -> &'a str {
        self.src.slice(self.f.exprs[id].span)
    }

    pub fn span(&self, id: ExprId) -> Span {
        self.f.exprs[id].span
    }

    pub fn kind(&self, id: ExprId) -> &'a ExprKind {
        &self.f.exprs[id].kind
    }

    pub fn binding(&self, id: BindingId) -> &'a Binding {
        &self.f.bindings[id]
    }

    /// Expressions that can stand where a parenthesized expression stood
    /// (operands a fix can write without adding parentheses).
    pub fn is_atom(&self, id: ExprId) -> bool {
        matches!(
            self.kind(id),
            ExprKind::Var(_)
                | ExprKind::Name(_)
                | ExprKind::Field(..)
                | ExprKind::Method(..)
                | ExprKind::Call(..)
                | ExprKind::Index(..)
                | ExprKind::Paren(_)
                | ExprKind::Lit { .. }
        )
    }

    /// Looks through parentheses.
    pub fn unparen(&self, mut id: ExprId) -> ExprId {
        while let ExprKind::Paren(inner) = self.kind(id) {
            id = *inner;
        }
        id
    }

    /// Looks through parentheses and numeric conversions.
    pub fn strip(&self, mut id: ExprId) -> ExprId {
        loop {
            match self.kind(id) {
                ExprKind::Paren(inner) | ExprKind::Cast(inner) => id = *inner,
                _ => return id,
            }
        }
    }

    /// The value a `let` binding was initialized with, when it is never
    /// reassigned.
    pub fn let_init(&self, b: BindingId) -> Option<ExprId> {
        let binding = self.binding(b);
        match binding.origin {
            Origin::Let { init: Some(init) } if !binding.mutated => Some(init),
            _ => None,
        }
    }

    /// Looks through parentheses, conversions and immutable `let`s.
    pub fn resolve(&self, id: ExprId) -> ExprId {
        let mut id = self.strip(id);
        for _ in 0..MAX_DEPTH {
            match self.kind(id) {
                ExprKind::Var(b) => match self.let_init(*b) {
                    Some(init) => id = self.strip(init),
                    None => return id,
                },
                _ => return id,
            }
        }
        id
    }

    pub fn literal(&self, id: ExprId) -> Option<f64> {
        match self.kind(self.unparen(id)) {
            ExprKind::Lit { value, .. } => Some(*value),
            ExprKind::Neg(inner) => self.literal(*inner).map(|v| -v),
            ExprKind::Cast(inner) => self.literal(*inner),
            ExprKind::Call(name, args) if is_splat(name) && args.len() == 1 => {
                self.literal(args[0])
            }
            _ => None,
        }
    }

    pub fn is_literal(&self, id: ExprId, value: f64) -> bool {
        self.literal(id) == Some(value)
    }

    // ------------------------------------------------------------ indices

    /// Is `id` (through parentheses, int→float conversions and lets) a bare
    /// integer pixel index?
    pub fn index(&self, id: ExprId) -> Option<Index> {
        self.index_at(id, 0)
    }

    fn index_at(&self, id: ExprId, depth: usize) -> Option<Index> {
        if depth > MAX_DEPTH {
            return None;
        }
        let e = &self.f.exprs[id];
        match &e.kind {
            ExprKind::Paren(inner) => self.index_at(*inner, depth + 1),
            ExprKind::Cast(inner) => {
                // Only integer → float conversions keep an index an index.
                let from = self.f.exprs[*inner].ty;
                if from.is_float() {
                    return None;
                }
                self.index_at(*inner, depth + 1)
            }
            ExprKind::Var(b) => self.binding_index(*b, id, depth),
            ExprKind::Field(base, comp) => {
                let axis = component_axis(comp)?;
                let base_index = self.index_at(*base, depth + 1)?;
                if base_index.width < 2 {
                    return None;
                }
                Some(Index {
                    expr: id,
                    axis,
                    extent: None,
                    evidence: base_index.evidence,
                    width: comp.len() as u8,
                })
            }
            ExprKind::Call(name, args)
                if is_vector_constructor(name) && (2..=3).contains(&args.len()) =>
            {
                let x = self.index_at(args[0], depth + 1)?;
                let y = self.index_at(args[1], depth + 1)?;
                if !x.axis.compatible(Axis::X)
                    || !y.axis.compatible(Axis::Y)
                    || x.width != 1
                    || y.width != 1
                {
                    return None;
                }
                Some(Index {
                    expr: id,
                    axis: Axis::Any,
                    extent: None,
                    evidence: x.evidence,
                    width: 2,
                })
            }
            // `workgroup_id.xy * 8u + local_invocation_id.xy`: a global
            // invocation index built by hand.
            ExprKind::Binary(BinOp::Add, l, r) if e.ty.is_int() => {
                let local = self.index_at(*r, depth + 1)?;
                let group = match self.kind(self.unparen(*l)) {
                    ExprKind::Binary(BinOp::Mul, g, n) if self.literal(*n).is_some() => *g,
                    ExprKind::Binary(BinOp::Mul, n, g) if self.literal(*n).is_some() => *g,
                    _ => return None,
                };
                let group = self.index_at(group, depth + 1)?;
                let is_invocation = |i: &Index| {
                    self.index_binding(i.expr).is_some_and(|b| {
                        self.binding(b).origin == Origin::Builtin(Builtin::InvocationId)
                    })
                };
                if !is_invocation(&local) || !is_invocation(&group) || local.width != group.width {
                    return None;
                }
                Some(Index { expr: id, ..local })
            }
            _ => None,
        }
    }

    fn binding_index(&self, b: BindingId, use_site: ExprId, depth: usize) -> Option<Index> {
        let binding = self.binding(b);
        let name = &binding.name;
        match &binding.origin {
            Origin::RangeIndex { range } => {
                if binding.mutated {
                    return None;
                }
                let ExprKind::Range {
                    start,
                    end: Some(end),
                    inclusive,
                } = self.kind(*range)
                else {
                    return None;
                };
                if let Some(start) = start {
                    // `(-r..=r)` and `(a..b)` with a non-literal start are
                    // offsets or sub-ranges, not pixel indices of the extent.
                    if self.literal(*start).is_none_or(|v| v < 0.0) {
                        return None;
                    }
                }
                let extent = if *inclusive {
                    // `0..=w - 1` covers the pixels; `0..=w` the w + 1 edges.
                    match self.kind(self.unparen(*end)) {
                        ExprKind::Binary(BinOp::Sub, e, one) if self.is_literal(*one, 1.0) => *e,
                        _ => return None,
                    }
                } else {
                    *end
                };
                Some(Index {
                    expr: use_site,
                    axis: name_axis(name),
                    extent: Some(extent),
                    evidence: Label {
                        span: self.span(*range),
                        message: format!("`{name}` iterates over `{}` here", self.text(*range)),
                    },
                    width: 1,
                })
            }
            Origin::Enumerate { iterable } => {
                // `for (i, p) in pixels.iter().enumerate()` counts a flat
                // buffer (`i / width` is a row); only a coordinate-named
                // index (`x`, `col`, `py`) is a pixel index of one axis.
                if binding.mutated
                    || name_axis(name) == Axis::Any
                    || matches!(name.as_str(), "i" | "j")
                {
                    return None;
                }
                Some(Index {
                    expr: use_site,
                    axis: name_axis(name),
                    extent: None,
                    evidence: Label {
                        span: binding.span,
                        message: format!(
                            "`{name}` counts the items of `{}` here",
                            self.text(*iterable)
                        ),
                    },
                    width: 1,
                })
            }
            Origin::PixelCoord { image, axis } => {
                if binding.mutated {
                    return None;
                }
                Some(Index {
                    expr: use_site,
                    axis: if *axis == 0 { Axis::X } else { Axis::Y },
                    extent: None,
                    evidence: Label {
                        span: binding.span,
                        message: format!(
                            "`{name}` is the pixel {} coordinate from `{}.enumerate_pixels()`",
                            if *axis == 0 { "x" } else { "y" },
                            self.text(*image)
                        ),
                    },
                    width: 1,
                })
            }
            Origin::FromFn { extent, axis } => {
                if binding.mutated {
                    return None;
                }
                Some(Index {
                    expr: use_site,
                    axis: if *axis == 0 { Axis::X } else { Axis::Y },
                    extent: Some(*extent),
                    evidence: Label {
                        span: binding.span,
                        message: format!(
                            "`{name}` is a pixel {} coordinate over `0..{}` from `from_fn`",
                            if *axis == 0 { "x" } else { "y" },
                            self.text(*extent)
                        ),
                    },
                    width: 1,
                })
            }
            Origin::Builtin(Builtin::InvocationId) => Some(Index {
                expr: use_site,
                axis: Axis::Any,
                extent: None,
                evidence: Label {
                    span: binding.span,
                    message: format!("`{name}` is the invocation id, an integer index"),
                },
                width: binding.ty.width.max(2),
            }),
            Origin::Param => {
                if binding.mutated || !binding.ty.is_int() {
                    return None;
                }
                let pixelish = if binding.ty.width > 1 {
                    is_pixel_vector_name(name)
                } else {
                    is_pixel_index_name(name)
                };
                if !pixelish {
                    return None;
                }
                Some(Index {
                    expr: use_site,
                    axis: name_axis(name),
                    extent: None,
                    evidence: Label {
                        span: binding.span,
                        message: format!("`{name}` is an integer pixel coordinate parameter"),
                    },
                    width: binding.ty.width.max(1),
                })
            }
            Origin::Let { init: Some(init) } if !binding.mutated => {
                // `let x = i % width;` — a column from a linear index.
                let init_r = self.unparen(*init);
                if let ExprKind::Binary(BinOp::Rem, l, m) = self.kind(init_r) {
                    let ty = self.f.exprs[init_r].ty;
                    if ty.is_int() && ty.width > 1 {
                        // `let c = gid.xy % dims;` — a pixel wrapped into a tile.
                        let wrapped = self.index_at(*l, depth + 1)?;
                        let ext = self.extent(*m)?;
                        return (wrapped.width == ty.width).then(|| Index {
                            expr: use_site,
                            axis: Axis::Any,
                            extent: Some(ext.expr),
                            evidence: Label {
                                span: self.span(init_r),
                                message: format!(
                                    "`{name}` is a pixel index wrapped into `{}` here",
                                    self.text(*m)
                                ),
                            },
                            width: ty.width,
                        });
                    }
                    if ty.is_int() {
                        if let Some(ext) = self.extent(*m) {
                            return Some(Index {
                                expr: use_site,
                                axis: Axis::X,
                                extent: Some(ext.expr),
                                evidence: Label {
                                    span: self.span(init_r),
                                    message: format!(
                                        "`{name}` is a column of a row-major index here"
                                    ),
                                },
                                width: 1,
                            });
                        }
                    }
                }
                let mut index = self.index_at(*init, depth + 1)?;
                index.expr = use_site;
                if index.axis == Axis::Any {
                    index.axis = name_axis(name);
                }
                Some(index)
            }
            _ => None,
        }
    }

    // ------------------------------------------------------------ extents

    /// Is `id` a pixel extent: a width, height, size or dimensions?
    pub fn extent(&self, id: ExprId) -> Option<Extent> {
        self.extent_at(id, 0)
    }

    fn extent_at(&self, id: ExprId, depth: usize) -> Option<Extent> {
        if depth > MAX_DEPTH {
            return None;
        }
        let stripped = self.strip(id);
        let key = self.key(stripped);
        let make = |axis| {
            Some(Extent {
                expr: stripped,
                axis,
                key: key.clone(),
            })
        };
        match self.kind(stripped) {
            ExprKind::Var(b) => {
                let binding = self.binding(b.to_owned());
                if let Some(axis) = extent_name_axis(&binding.name) {
                    return make(axis);
                }
                // `let fw = width as f32;`: the same extent as `width`.
                let init = self.let_init(*b)?;
                let inner = self.extent_at(init, depth + 1)?;
                Some(Extent {
                    expr: stripped,
                    axis: inner.axis,
                    key: inner.key,
                })
            }
            ExprKind::Name(n) => make(extent_name_axis(last_segment(n))?),
            ExprKind::Field(base, member) => {
                if let Some(axis) = extent_name_axis(member) {
                    return make(axis);
                }
                // `size.x`, `dims.0`, `textureDimensions(t).y`
                let axis = component_axis(member)?;
                self.extent_at(*base, depth + 1)?;
                make(axis)
            }
            ExprKind::Method(_, name, args) if args.is_empty() => make(extent_name_axis(name)?),
            ExprKind::Call(name, _) if name == "textureDimensions" => make(Axis::Any),
            ExprKind::Call(name, args) if is_vector_constructor(name) && args.len() >= 2 => {
                let x = self.extent_at(args[0], depth + 1)?;
                let y = self.extent_at(args[1], depth + 1)?;
                (x.axis.compatible(Axis::X) && y.axis.compatible(Axis::Y)).then_some(())?;
                make(Axis::Any)
            }
            ExprKind::Index(base, i) => {
                let axis = match self.literal(*i)? {
                    0.0 => Axis::X,
                    1.0 => Axis::Y,
                    _ => return None,
                };
                self.extent_at(*base, depth + 1)?;
                make(axis)
            }
            _ => None,
        }
    }

    /// The text of an expression with whitespace, parentheses and
    /// conversions removed: `(width as f32)` and `width` share a key.
    pub fn key(&self, id: ExprId) -> String {
        let id = self.strip(id);
        let text = self.text(id);
        let mut key: String = text.chars().filter(|c| !c.is_whitespace()).collect();
        if let ExprKind::Var(b) = self.kind(id) {
            key = self.binding(*b).name.clone();
        }
        key
    }

    /// Does `den` divide `index` by the extent `index` runs over?
    pub fn extent_matches(&self, index: &Index, den: &Extent) -> bool {
        if !index.axis.compatible(den.axis) {
            return false;
        }
        match index.extent {
            Some(bound) => {
                let bound_key = self.key(bound);
                if bound_key == den.key {
                    return true;
                }
                // `for x in 0..self.width` divided by `width`: both extents.
                match self.extent(bound) {
                    Some(b) => b.axis.compatible(den.axis) && same_last_word(&b.key, &den.key),
                    None => false,
                }
            }
            None => true,
        }
    }

    // ------------------------------------------------------------ products

    /// The outermost expression of the product/quotient chain containing `id`.
    pub fn product_root(&self, mut id: ExprId) -> ExprId {
        while let Some(p) = self.f.parent(id) {
            match self.kind(p) {
                ExprKind::Paren(_) => id = p,
                ExprKind::Binary(BinOp::Mul | BinOp::Div, ..) if self.same_shape_float(p) => id = p,
                _ => break,
            }
        }
        id
    }

    /// Every outermost float product/quotient chain of the function, once.
    pub fn product_roots(&self) -> Vec<ExprId> {
        let mut roots: Vec<ExprId> = self
            .f
            .ids()
            .filter(|&id| {
                matches!(self.kind(id), ExprKind::Binary(BinOp::Mul | BinOp::Div, ..))
                    && !self.f.exprs[id].ty.is_int()
            })
            .map(|id| self.product_root(id))
            .collect();
        roots.sort_unstable();
        roots.dedup();
        roots
    }

    fn same_shape_float(&self, id: ExprId) -> bool {
        !self.f.exprs[id].ty.is_int()
    }

    /// Flattens a product/quotient into numerator and denominator factors,
    /// looking through parentheses and immutable `let`s that hold products
    /// (`let inv_w = 1.0 / w;`). Each factor's sign of exponent is kept.
    pub fn factors(&self, id: ExprId) -> Factors {
        let mut out = Factors::default();
        self.collect_factors(id, false, 0, &mut out);
        out
    }

    fn collect_factors(&self, id: ExprId, inverted: bool, depth: usize, out: &mut Factors) {
        let inner = self.unparen(id);
        match self.kind(inner) {
            ExprKind::Binary(BinOp::Mul, l, r)
                if depth < MAX_DEPTH && !self.f.exprs[inner].ty.is_int() =>
            {
                self.collect_factors(*l, inverted, depth + 1, out);
                self.collect_factors(*r, inverted, depth + 1, out);
            }
            ExprKind::Binary(BinOp::Div, l, r)
                if depth < MAX_DEPTH && !self.f.exprs[inner].ty.is_int() =>
            {
                self.collect_factors(*l, inverted, depth + 1, out);
                self.collect_factors(*r, !inverted, depth + 1, out);
            }
            ExprKind::Var(b) if depth < MAX_DEPTH => match self.let_init(*b) {
                Some(init) if self.is_product(init) => {
                    out.through_lets = true;
                    self.collect_factors(init, inverted, depth + 1, out)
                }
                _ => out.push(id, inverted),
            },
            _ => out.push(id, inverted),
        }
    }

    fn is_product(&self, id: ExprId) -> bool {
        let id = self.unparen(id);
        matches!(self.kind(id), ExprKind::Binary(BinOp::Mul | BinOp::Div, ..))
            && !self.f.exprs[id].ty.is_int()
    }

    // ------------------------------------------------------------ context

    /// Walks up from `root` through what keeps a normalized coordinate a
    /// normalized coordinate: parentheses, negation, and `+`, `-`, `*`, `/`
    /// with literals. Returns the first enclosing `+`/`-` whose other operand
    /// is not a literal (a term that may already carry the half), following
    /// the uses of a `let` that holds the value.
    pub fn unknown_additive_term(&self, root: ExprId) -> Option<ExprId> {
        self.unknown_term_at(root, 0, None)
    }

    /// `via`: the `let` binding whose use `id` is; a term computed from
    /// that same binding (`sx - sx.floor()`, a bilinear weight) is not an
    /// offset that could carry the half.
    fn unknown_term_at(
        &self,
        mut id: ExprId,
        depth: usize,
        via: Option<BindingId>,
    ) -> Option<ExprId> {
        loop {
            let p = self.f.parent(id)?;
            match self.kind(p) {
                // Once converted to an integer it is an index; what is added
                // to it then is index arithmetic (`y * w + x`), not an offset.
                ExprKind::Cast(_) if self.f.exprs[p].ty.is_int() => return None,
                ExprKind::Paren(_) | ExprKind::Neg(_) | ExprKind::Cast(_) => id = p,
                ExprKind::Binary(BinOp::Add | BinOp::Sub, l, r) => {
                    let other = if *l == id { *r } else { *l };
                    let from_itself = via.is_some_and(|b| self.mentions(other, b));
                    if self.literal(other).is_none() && !from_itself {
                        return Some(other);
                    }
                    id = p;
                }
                ExprKind::Binary(BinOp::Mul | BinOp::Div, _, _) => id = p,
                ExprKind::Method(recv, name, _)
                    if *recv == id
                        && matches!(name.as_str(), "floor" | "clamp" | "min" | "max") =>
                {
                    id = p
                }
                _ => {
                    // Bound to a `let`: look at how the binding is used.
                    if depth < 2 {
                        if let Some(b) = self.let_bound_to(id) {
                            for u in self.f.uses(b) {
                                if let Some(t) = self.unknown_term_at(u, depth + 1, Some(b)) {
                                    return Some(t);
                                }
                            }
                        }
                    }
                    return None;
                }
            }
        }
    }

    /// Does the expression `id` read the binding `b` anywhere inside?
    pub fn mentions(&self, id: ExprId, b: BindingId) -> bool {
        self.reads_any(id, |v, _| v == b)
    }

    /// Does the code test the sign of `b` or compare it with a literal near
    /// zero (`b < 0.0`, `b.x >= 0`, `b.is_sign_negative()`,
    /// `(0.0..w).contains(&b)`)? Then it has a branch for negative values.
    pub fn sign_tested(&self, b: BindingId) -> bool {
        self.tests_of(b).any(|(at, p)| match self.kind(p) {
            ExprKind::Method(recv, name, _) if *recv == at => {
                matches!(
                    name.as_str(),
                    "is_sign_negative" | "is_sign_positive" | "signum"
                )
            }
            ExprKind::Method(recv, name, args) if name == "contains" && args.contains(&at) => {
                matches!(self.kind(self.unparen(*recv)), ExprKind::Range { .. })
            }
            // A bound near zero: `x < 0.0`, `px < 0.5`, `x >= 1.0`.
            ExprKind::Binary(op, l, r) if op.is_comparison() => {
                let other = if *l == at { *r } else { *l };
                self.literal(other).is_some_and(|v| v.abs() <= 1.0)
            }
            _ => false,
        })
    }

    /// Every use of `b` (through fields, parentheses and conversions) with
    /// the expression it is an operand of: `(b.x, b.x < 0.0)`.
    pub fn tests_of(&self, b: BindingId) -> impl Iterator<Item = (ExprId, ExprId)> + '_ {
        self.f.uses(b).filter_map(|u| {
            let mut at = u;
            while let Some(p) = self.f.parent(at) {
                match self.kind(p) {
                    ExprKind::Field(..) | ExprKind::Paren(_) | ExprKind::Cast(_) => at = p,
                    _ => break,
                }
            }
            Some((at, self.f.parent(at)?))
        })
    }

    /// Does the expression `id` read a binding for which `pred(binding, use)` holds?
    pub fn reads_any(&self, id: ExprId, pred: impl Fn(BindingId, ExprId) -> bool) -> bool {
        let mut stack = vec![id];
        while let Some(e) = stack.pop() {
            if let ExprKind::Var(b) = self.kind(e) {
                if pred(*b, e) {
                    return true;
                }
            }
            stack.extend(self.f.children(e));
        }
        false
    }

    /// The binding whose `let` initializer is exactly `id`.
    pub fn let_bound_to(&self, id: ExprId) -> Option<BindingId> {
        self.f.bindings.iter().position(|b| {
            matches!(b.origin, Origin::Let { init: Some(init) } if init == id) && !b.mutated
        })
    }

    /// The chain of literal operations applied to `root` on the way up, for
    /// quantifying the error: `2.0 * (x / w) - 1.0` → [Mul 2, Sub 1].
    pub fn literal_chain(&self, root: ExprId) -> Vec<(BinOp, f64, bool)> {
        let mut chain = Vec::new();
        let mut id = root;
        while let Some(p) = self.f.parent(id) {
            match self.kind(p) {
                ExprKind::Paren(_) => {}
                ExprKind::Neg(_) => chain.push((BinOp::Mul, -1.0, false)),
                ExprKind::Binary(
                    op @ (BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div),
                    l,
                    r,
                ) => {
                    let (other, value_on_left) = if *l == id { (*r, false) } else { (*l, true) };
                    match self.literal(other) {
                        Some(v) => chain.push((*op, v, value_on_left)),
                        None => break,
                    }
                }
                _ => break,
            }
            id = p;
        }
        chain
    }
}

/// The factors of a product, each with whether it divides.
#[derive(Clone, Debug, Default)]
pub struct Factors {
    pub num: Vec<ExprId>,
    pub den: Vec<ExprId>,
    /// Some factor came from a `let` (the fix must not edit through it).
    pub through_lets: bool,
}

impl Factors {
    fn push(&mut self, id: ExprId, inverted: bool) {
        if inverted {
            self.den.push(id)
        } else {
            self.num.push(id)
        }
    }
}

pub fn apply_chain(mut v: f64, chain: &[(BinOp, f64, bool)]) -> f64 {
    for &(op, c, c_on_left) in chain {
        v = match (op, c_on_left) {
            (BinOp::Add, _) => v + c,
            (BinOp::Sub, false) => v - c,
            (BinOp::Sub, true) => c - v,
            (BinOp::Mul, _) => v * c,
            (BinOp::Div, false) => v / c,
            (BinOp::Div, true) => c / v,
            _ => v,
        };
    }
    v
}

fn last_segment(name: &str) -> &str {
    name.rsplit("::").next().unwrap_or(name)
}

fn is_splat(name: &str) -> bool {
    name.ends_with("splat")
}

/// A two-component point: a pair or a vector constructor of two.
fn is_point(name: &str, args: &[ExprId]) -> bool {
    args.len() == 2 && (name == "(tuple)" || is_vector_constructor(name))
}

/// A function or method that rounds, clamps or converts a value rather than
/// evaluating a function of it (`floor`, `min`, `as_uvec2`, `try_into`).
pub fn is_conversion_fn(name: &str) -> bool {
    let last = name.rsplit("::").next().unwrap_or(name);
    matches!(
        last,
        "floor"
            | "ceil"
            | "round"
            | "trunc"
            | "min"
            | "max"
            | "clamp"
            | "abs"
            | "into"
            | "from"
            | "try_from"
            | "try_into"
            | "unwrap"
            | "expect"
            | "clone"
    ) || last.starts_with("as_")
        || last.starts_with("to_")
}

pub fn is_vector_constructor(name: &str) -> bool {
    let last = last_segment(name);
    matches!(
        name,
        "vec2"
            | "vec3"
            | "vec4"
            | "dvec2"
            | "dvec3"
            | "uvec2"
            | "ivec2"
            | "Vec2::new"
            | "Vec3::new"
            | "DVec2::new"
            | "DVec3::new"
            | "UVec2::new"
            | "IVec2::new"
    ) || (last == "new" && (name.starts_with("Vec") || name.starts_with("DVec")))
}

/// `x`/`0` → X, `y`/`1` → Y, `xy` → Any.
pub fn component_axis(comp: &str) -> Option<Axis> {
    match comp {
        "x" | "0" | "r" => Some(Axis::X),
        "y" | "1" | "g" => Some(Axis::Y),
        "xy" => Some(Axis::Any),
        _ => None,
    }
}

/// Splits `image_width`, `imageWidth`, `IMAGE_WIDTH` into lowercase words.
pub fn words(name: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut prev_lower = false;
    for c in name.trim_start_matches("r#").chars() {
        if c == '_' || !c.is_alphanumeric() {
            if !cur.is_empty() {
                out.push(std::mem::take(&mut cur));
            }
            prev_lower = false;
            continue;
        }
        if c.is_uppercase() && prev_lower && !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
        prev_lower = c.is_lowercase() || c.is_ascii_digit();
        cur.extend(c.to_lowercase());
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// Words that say "this is a pixel extent", and the axis they name.
fn extent_word_axis(word: &str) -> Option<Axis> {
    match word {
        // `nwidth`/`nheight`: image's `resize(image, nwidth, nheight, …)`.
        "width" | "w" | "nx" | "xres" | "nwidth" => Some(Axis::X),
        "height" | "h" | "ny" | "yres" | "nheight" => Some(Axis::Y),
        "size" | "dims" | "dimensions" | "dim" | "resolution" | "res" | "extent" => Some(Axis::Any),
        _ => None,
    }
}

/// Prefix words that make a width or size something other than the extent
/// of a pixel grid being indexed (a tile's width, a glyph's size, a brush).
const NOT_GRID: &[&str] = &[
    "tile",
    "cell",
    "block",
    "chunk",
    "char",
    "glyph",
    "font",
    "line",
    "stroke",
    "border",
    "brush",
    "kernel",
    "cursor",
    "icon",
    "button",
    "item",
    "step",
    "stride",
    "pixel",
    "texel",
    "sample",
    "samples",
    "batch",
    "group",
    "workgroup",
    "wg",
    "buffer",
    "bytes",
    "byte",
    "row",
    "col",
    "column",
    "page",
    "word",
    "bit",
    "bits",
    "vec",
    "vector",
    "half",
    "max",
    "min",
    "sprite",
    "box",
    "rect",
    "radius",
    "filter",
    "blur",
    "window",
    "patch",
    "quad",
    "bin",
    "bucket",
    "key",
    "hash",
    "table",
    "list",
    "array",
    "slice",
    "len",
    "num",
    "count",
    "total",
    "padding",
    "pad",
    "margin",
    "gap",
    "spacing",
    "offset",
    "thickness",
    "point",
    "dot",
    "marker",
    "arrow",
    "tab",
    "scroll",
    "bar",
    "handle",
    "knob",
    "wave",
    "shadow",
    "outline",
    "mesh",
    "atlas",
    "inner",
    "outer",
    "world",
    "unit",
    "block",
    "cluster",
    "probe",
    "light",
    "shape",
    "node",
    "region",
    "mip",
];

/// The axis of a name that says it is a pixel extent: `width`, `w`,
/// `image_width`, `screen_size`, `dims`, `nx`; `None` otherwise.
pub fn extent_name_axis(name: &str) -> Option<Axis> {
    let mut ws = words(name);
    // `width_out`, `height_src`: the grid named after the extent.
    if ws.len() > 1 && matches!(ws[ws.len() - 1].as_str(), "out" | "in" | "src" | "dst") {
        ws.pop();
    }
    let last = ws.last()?;
    let axis = extent_word_axis(last)?;
    if ws[..ws.len() - 1]
        .iter()
        .any(|w| NOT_GRID.contains(&w.as_str()))
    {
        return None;
    }
    // A lone `w`/`h` is an extent; `new_w`, `scaled_h` too; but `xw`-style
    // fragments are not words.
    Some(axis)
}

/// The axis a variable's name suggests (`x`, `px`, `col` → X).
pub fn name_axis(name: &str) -> Axis {
    let ws = words(name);
    match ws.last().map(|s| s.as_str()) {
        Some(
            "x" | "px" | "ix" | "i" | "col" | "column" | "u" | "tx" | "sx" | "dx" | "cx" | "gx",
        ) => Axis::X,
        Some("y" | "py" | "iy" | "j" | "row" | "v" | "ty" | "sy" | "dy" | "cy" | "gy") => Axis::Y,
        _ => Axis::Any,
    }
}

/// Integer parameter names that are pixel coordinates.
pub fn is_pixel_index_name(name: &str) -> bool {
    let ws = words(name);
    let Some(last) = ws.last() else { return false };
    matches!(
        last.as_str(),
        "x" | "y"
            | "px"
            | "py"
            | "ix"
            | "iy"
            | "col"
            | "row"
            | "column"
            | "i"
            | "j"
            | "tx"
            | "ty"
            | "xi"
            | "yi"
    ) && !ws.iter().any(|w| {
        NOT_GRID.contains(&w.as_str())
            && w != "pixel"
            && w != "texel"
            && w != "col"
            && w != "row"
            && w != "column"
    })
}

/// Integer vector parameter names that are pixel coordinates.
pub fn is_pixel_vector_name(name: &str) -> bool {
    let ws = words(name);
    ws.iter().any(|w| {
        matches!(
            w.as_str(),
            "pixel"
                | "texel"
                | "coord"
                | "coords"
                | "pos"
                | "position"
                | "xy"
                | "p"
                | "id"
                | "gid"
                | "idx"
                | "index"
        )
    })
}

fn same_last_word(a: &str, b: &str) -> bool {
    let wa = words(a.rsplit(['.', ':']).next().unwrap_or(a));
    let wb = words(b.rsplit(['.', ':']).next().unwrap_or(b));
    match (wa.last(), wb.last()) {
        (Some(x), Some(y)) => x == y || extent_word_axis(x) == extent_word_axis(y),
        _ => false,
    }
}

/// A pixel index normalized by its extent: the product `root` has `index`
/// among its numerator factors and `extent` (or `extent - 1`) among its
/// denominator factors.
#[derive(Clone, Debug)]
pub struct Mapping {
    pub root: ExprId,
    /// The numerator factor that holds the index (`x as f32`, `(x + rand())`).
    pub index_factor: ExprId,
    pub index: Index,
    /// The denominator factor (`w as f32`, `(w - 1) as f32`).
    pub extent_factor: ExprId,
    pub extent: Extent,
    /// The `E - 1` inside the denominator factor, for corner-aligned mappings.
    pub minus_one: Option<ExprId>,
    /// Numerator factors that are other extents: a resampling between grids.
    pub other_extents: Vec<ExprId>,
    pub through_lets: bool,
}

impl<'a> Analysis<'a> {
    /// Finds a normalization of a pixel index in the product `root`.
    /// `index_factor` decides which numerator factors count as the index.
    pub fn mapping(
        &self,
        root: ExprId,
        index_factor: &dyn Fn(&Self, ExprId) -> Option<Index>,
    ) -> Option<Mapping> {
        let factors = self.factors(root);
        let mut found = None;
        for &n in &factors.num {
            if let Some(index) = index_factor(self, n) {
                if found.is_some() {
                    return None;
                }
                found = Some((n, index));
            }
        }
        let (index_factor, index) = found?;
        let mut matched = None;
        for &d in &factors.den {
            let (inner, minus_one) = self.split_minus_one(d);
            if let Some(extent) = self.extent(inner) {
                if self.extent_matches(&index, &extent) && self.grid_plausible(&index, &extent) {
                    matched = Some((d, extent, minus_one));
                    break;
                }
            }
        }
        let (extent_factor, extent, minus_one) = matched?;
        let other_extents = factors
            .num
            .iter()
            .copied()
            .filter(|&n| n != index_factor && self.extent(n).is_some())
            .collect();
        Some(Mapping {
            root,
            index_factor,
            index,
            extent_factor,
            extent,
            minus_one,
            other_extents,
            through_lets: factors.through_lets,
        })
    }

    /// `(w - 1) as f32` → (`w`, Some(`w - 1`)); `w as f32` → (`w`, None);
    /// `height` with `let height = img.height() - 1;` → (`img.height()`,
    /// Some(`img.height() - 1`)).
    pub fn split_minus_one(&self, d: ExprId) -> (ExprId, Option<ExprId>) {
        let inner = self.strip(d);
        match self.kind(inner) {
            ExprKind::Binary(BinOp::Sub, e, one) if self.is_literal(*one, 1.0) => (*e, Some(inner)),
            ExprKind::Var(b) => match self.let_init(*b).map(|i| self.strip(i)) {
                Some(init) => match self.kind(init) {
                    ExprKind::Binary(BinOp::Sub, e, one) if self.is_literal(*one, 1.0) => {
                        (*e, Some(init))
                    }
                    _ => (d, None),
                },
                None => (d, None),
            },
            _ => (d, None),
        }
    }

    /// Generic extents (`size`, `dims`) need an index that is plainly a pixel
    /// coordinate, so that `i / size` over a lookup table stays silent.
    fn grid_plausible(&self, index: &Index, extent: &Extent) -> bool {
        if extent.axis != Axis::Any || index.width > 1 {
            return true;
        }
        let text = self.text(self.strip(index.expr));
        is_pixel_index_name(text)
            && !matches!(words(text).last().map(|s| s.as_str()), Some("i" | "j"))
    }

    /// Every `(b, extent)` such that the function normalizes `b + 1` (or a
    /// rect's far corner `b + w`) by `extent`: with it, `b / extent` and
    /// `(b + 1) / extent` map the two edges of a cell, not its center. Computed once per function.
    pub fn edge_pairs(&self) -> std::collections::HashSet<(BindingId, String)> {
        let mut out = std::collections::HashSet::new();
        for id in self.f.ids() {
            let ExprKind::Binary(BinOp::Add, l, r) = self.kind(id) else {
                continue;
            };
            let ExprKind::Var(b) = self.kind(self.strip(*l)) else {
                continue;
            };
            // `x + 1`, or a rect's far corner `x + sprite.w`.
            if !self.is_literal(*r, 1.0) && (self.literal(*r).is_some() || self.index(*r).is_some())
            {
                continue;
            }
            let root = self.product_root(self.through_conversions(id));
            for d in self.factors(root).den {
                if let Some(e) = self.extent(self.split_minus_one(d).0) {
                    out.insert((*b, e.key));
                }
            }
        }
        out
    }

    /// True when the function also normalizes `index + 1` by the same
    /// extent (see [`Analysis::edge_pairs`]).
    pub fn is_edge_pair(
        &self,
        m: &Mapping,
        edges: &std::collections::HashSet<(BindingId, String)>,
    ) -> bool {
        self.index_binding(m.index.expr)
            .is_some_and(|b| edges.contains(&(b, m.extent.key.clone())))
    }

    /// Walks up from `id` through parentheses and conversions.
    pub fn through_conversions(&self, mut id: ExprId) -> ExprId {
        while let Some(p) = self.f.parent(id) {
            match self.kind(p) {
                ExprKind::Paren(_) | ExprKind::Cast(_) => id = p,
                _ => break,
            }
        }
        id
    }

    /// Does the value of `root` become, through a function evaluated at it,
    /// a subscript of a grid that the index `index` also subscripts? `let t
    /// = x / (W - 1); let y = f(t); plot[row(y)][x] = '*'`: the loop plots
    /// the graph of `f`, and the samples of a graph include both ends. An
    /// image's `put_pixel(x, row(y), …)` is a subscript too. The row must
    /// not read another pixel index: `src[(y + dy) * w + x]` is a lookup.
    pub fn plots_graph(&self, root: ExprId, index: BindingId) -> bool {
        let mut stack = vec![(root, false, 0)];
        let mut seen = std::collections::HashSet::new();
        while let Some((mut id, mut evaluated, hops)) = stack.pop() {
            while let Some(p) = self.f.parent(id) {
                match self.kind(p) {
                    ExprKind::Paren(_) | ExprKind::Cast(_) | ExprKind::Neg(_) => {}
                    ExprKind::Binary(op, ..) if !op.is_comparison() && *op != BinOp::Other => {}
                    // A point of the graph: `[x as f32, f(t)]`, `Vec2::new(x, f(t))`.
                    ExprKind::Call(name, args) if is_point(name, args) => {
                        let other = if args[0] == id { args[1] } else { args[0] };
                        if evaluated
                            && self.mentions(other, index)
                            && !self.names_another_index(id, index)
                        {
                            return true;
                        }
                    }
                    ExprKind::Other(elems) if elems.len() == 2 && self.text(p).starts_with('[') => {
                        let other = if elems[0] == id { elems[1] } else { elems[0] };
                        if evaluated
                            && self.mentions(other, index)
                            && !self.names_another_index(id, index)
                        {
                            return true;
                        }
                        break;
                    }
                    ExprKind::Call(name, _) => {
                        evaluated |= !is_vector_constructor(name) && !is_conversion_fn(name)
                    }
                    ExprKind::Method(_, name, args)
                        if args.contains(&id)
                            && matches!(
                                name.as_str(),
                                "put_pixel" | "get_pixel_mut" | "blend_pixel" | "set_pixel"
                            ) =>
                    {
                        // `put_pixel(x, row, colour)`: the value is one
                        // coordinate, the index the other.
                        let other = match args.as_slice() {
                            [a0, a1, ..] if *a0 == id => Some(*a1),
                            [a0, a1, ..] if *a1 == id => Some(*a0),
                            _ => None,
                        };
                        if evaluated
                            && other.is_some_and(|o| self.mentions(o, index))
                            && !self.names_another_index(id, index)
                        {
                            return true;
                        }
                        break;
                    }
                    ExprKind::Method(_, name, _) => evaluated |= !is_conversion_fn(name),
                    ExprKind::Index(_, i) if *i == id => {
                        // `plot[row][x]`, `buf[row * w + x]`; not a read
                        // displaced from another row, `src[(y + dy) * w + x]`.
                        if evaluated
                            && self.subscripts(p).any(|s| self.mentions(s, index))
                            && !self.names_another_index(id, index)
                        {
                            return true;
                        }
                        // `samples[(t * n) as usize]`: a data series read at
                        // `t` is a function of it.
                        if self.mentions(id, index) {
                            break;
                        }
                        evaluated = true;
                    }
                    _ => break,
                }
                id = p;
            }
            if hops < MAX_DEPTH {
                if let Some(b) = self.let_bound_to(id) {
                    for u in self.f.uses(b) {
                        if seen.insert(u) {
                            stack.push((u, evaluated, hops + 1));
                        }
                    }
                }
            }
        }
        false
    }

    /// Does `id` read a pixel index other than `index` (`y` in `(y + dy) * w + x`)?
    fn names_another_index(&self, id: ExprId, index: BindingId) -> bool {
        self.reads_any(id, |b, e| b != index && self.index(e).is_some())
    }

    /// Every subscript of the chain `grid[a][b]…` that `id` is a part of.
    fn subscripts(&self, mut id: ExprId) -> impl Iterator<Item = ExprId> + '_ {
        while let Some(p) = self.f.parent(id) {
            match self.kind(p) {
                ExprKind::Index(base, _) if *base == id => id = p,
                _ => break,
            }
        }
        std::iter::successors(Some(id), move |&e| match self.kind(e) {
            ExprKind::Index(base, _) => Some(*base),
            _ => None,
        })
        .filter_map(move |e| match self.kind(e) {
            ExprKind::Index(_, i) => Some(*i),
            _ => None,
        })
    }

    /// Does the function use `extent + 1` as a row stride
    /// (`heights[j * (size + 1) + i]`)? Then its grid has `extent + 1`
    /// points a row: vertices or pixel corners, which `0` and `extent` both
    /// address.
    pub fn strides_past_extent(&self, extent: &Extent) -> bool {
        self.f.ids().any(|id| match self.kind(id) {
            ExprKind::Binary(BinOp::Mul, l, r) => [*l, *r].iter().any(|&factor| {
                matches!(self.kind(self.strip(factor)), ExprKind::Binary(BinOp::Add, e, one)
                if self.is_literal(*one, 1.0) && {
                    // `dims.x + 1u` strides a grid of `dims`.
                    let k = self.key(*e);
                    k == extent.key
                        || k.strip_prefix(extent.key.as_str()).is_some_and(|c| c.starts_with('.'))
                })
            }),
            _ => false,
        })
    }

    /// Is the only evidence for this index that it is an integer parameter
    /// named like a coordinate? Nothing bounds it by the extent then.
    pub fn is_parameter_index(&self, index: &Index) -> bool {
        self.index_binding(index.expr)
            .is_some_and(|b| self.binding(b).origin == Origin::Param)
    }

    /// The binding an index expression reads, looking through conversions.
    pub fn index_binding(&self, id: ExprId) -> Option<BindingId> {
        match self.kind(self.strip(id)) {
            ExprKind::Var(b) => Some(*b),
            ExprKind::Field(base, _) => self.index_binding(*base),
            _ => None,
        }
    }
}

// ====================================================================
// Helpers for `corner-aligned-extent` and `corner-centered-jitter`
// (added by the owner of those rules; nothing above depends on them).
// ====================================================================

/// A random sample in a known interval: `rand()` in `[0, 1)`,
/// `rng.gen_range(-0.5..0.5)`.
#[derive(Clone, Copy, Debug)]
pub struct RandomSample {
    pub expr: ExprId,
    pub lo: f64,
    pub hi: f64,
    /// The literal range argument (`-0.5..0.5`) of a ranged call.
    pub range: Option<ExprId>,
}

impl RandomSample {
    pub fn mean(&self) -> f64 {
        (self.lo + self.hi) / 2.0
    }
}

/// One term of a flattened sum, with its sign.
#[derive(Clone, Copy, Debug)]
pub struct Term {
    pub expr: ExprId,
    pub sign: f64,
    /// The `let` binding this term was reached through, if any.
    pub via: Option<BindingId>,
}

impl<'a> Analysis<'a> {
    /// `extent_matches` and the plausibility check of `mapping()`: is
    /// `extent` the extent the pixel index `index` runs over?
    pub fn extent_fits_index(&self, index: &Index, extent: &Extent) -> bool {
        self.extent_matches(index, extent) && self.grid_plausible(index, extent)
    }

    /// Is `id` a uniform random float in a literal interval? Recognizes
    /// `rand()`, `random_double()`, `fastrand::f32()`, `rand::random::<f32>()`,
    /// `rng.gen::<f32>()`, `rng.random()`, `rng.f32()`,
    /// `rng.gen_range(a..b)`, `random_double_range(a, b)`.
    pub fn random_sample(&self, id: ExprId) -> Option<RandomSample> {
        let id = self.unparen(id);
        if self.f.exprs[id].ty.is_int() {
            return None;
        }
        let unit = Some(RandomSample {
            expr: id,
            lo: 0.0,
            hi: 1.0,
            range: None,
        });
        match self.kind(id) {
            ExprKind::Call(name, args) => {
                let last = last_segment(name);
                if args.is_empty() {
                    let unit_fn = matches!(
                        last,
                        "rand"
                            | "random"
                            | "random_double"
                            | "random_float"
                            | "random_f32"
                            | "random_f64"
                            | "rand_f32"
                            | "rand_f64"
                            | "randf"
                            | "frand"
                            | "drand48"
                            | "random_unit"
                    ) || matches!(name.as_str(), "fastrand::f32" | "fastrand::f64");
                    return if unit_fn { unit } else { None };
                }
                if args.len() == 2
                    && matches!(
                        last,
                        "random_double_range"
                            | "random_range"
                            | "rand_range"
                            | "random_f32_range"
                            | "random_float_range"
                    )
                {
                    let lo = self.literal(args[0])?;
                    let hi = self.literal(args[1])?;
                    return Some(RandomSample {
                        expr: id,
                        lo,
                        hi,
                        range: None,
                    });
                }
                None
            }
            ExprKind::Method(recv, name, args) => match (name.as_str(), args.len()) {
                (
                    "gen" | "r#gen" | "random" | "next_f32" | "next_f64" | "gen_f32" | "gen_f64",
                    0,
                ) => unit,
                ("f32" | "f64", 0) => {
                    let t = self.text(*recv).to_ascii_lowercase();
                    (t.contains("rng") || t.contains("rand")).then_some(unit?)
                }
                ("gen_range" | "random_range", 1) => {
                    let ExprKind::Range {
                        start: Some(s),
                        end: Some(e),
                        ..
                    } = self.kind(self.unparen(args[0]))
                    else {
                        return None;
                    };
                    Some(RandomSample {
                        expr: id,
                        lo: self.literal(*s)?,
                        hi: self.literal(*e)?,
                        range: Some(self.unparen(args[0])),
                    })
                }
                ("gen_range" | "random_range", 2) => Some(RandomSample {
                    expr: id,
                    lo: self.literal(args[0])?,
                    hi: self.literal(args[1])?,
                    range: None,
                }),
                _ => None,
            },
            _ => None,
        }
    }

    /// Flattens a (non-integer) sum into signed terms, through parentheses,
    /// negation and immutable `let`s that hold sums. Literal terms are kept
    /// whole (`-0.5` is one term).
    pub fn additive_terms(&self, id: ExprId) -> Vec<Term> {
        let mut out = Vec::new();
        self.collect_terms(id, 1.0, None, 0, &mut out);
        out
    }

    fn collect_terms(
        &self,
        id: ExprId,
        sign: f64,
        via: Option<BindingId>,
        depth: usize,
        out: &mut Vec<Term>,
    ) {
        let inner = self.unparen(id);
        if depth < MAX_DEPTH && self.literal(inner).is_none() {
            match self.kind(inner) {
                ExprKind::Binary(op @ (BinOp::Add | BinOp::Sub), l, r)
                    if !self.f.exprs[inner].ty.is_int() =>
                {
                    self.collect_terms(*l, sign, via, depth + 1, out);
                    let rs = if *op == BinOp::Sub { -sign } else { sign };
                    self.collect_terms(*r, rs, via, depth + 1, out);
                    return;
                }
                ExprKind::Neg(e) => {
                    self.collect_terms(*e, -sign, via, depth + 1, out);
                    return;
                }
                ExprKind::Var(b) => {
                    if let Some(init) = self.let_init(*b) {
                        let init_inner = self.unparen(init);
                        if matches!(
                            self.kind(init_inner),
                            ExprKind::Binary(BinOp::Add | BinOp::Sub, ..)
                        ) && !self.f.exprs[init_inner].ty.is_int()
                        {
                            self.collect_terms(init, sign, Some(*b), depth + 1, out);
                            return;
                        }
                    }
                }
                _ => {}
            }
        }
        out.push(Term {
            expr: id,
            sign,
            via,
        });
    }
}

// ====================================================================
// Helpers for the rules `round-to-pixel`, `unclamped-texel-index` and
// `truncating-coordinate-cast`. Nothing above depends on them.
// ====================================================================

/// Functions and methods whose integer arguments are pixel indices. The
/// second field says whether the access is bounds-checked (returns an
/// `Option` or clips), which counts as a clamp.
const PIXEL_ACCESSORS: &[(&str, bool)] = &[
    ("get_pixel", false),
    ("get_pixel_mut", false),
    ("put_pixel", false),
    ("unsafe_get_pixel", false),
    ("unsafe_put_pixel", false),
    ("pixel", false),
    ("pixel_mut", false),
    ("set_pixel", false),
    ("blend_pixel", false),
    ("textureLoad", false),
    ("textureStore", false),
    ("get", true),
    ("get_mut", true),
    ("get_pixel_checked", true),
    ("get_pixel_mut_checked", true),
];

/// Where an integer value ends up used as a pixel index.
#[derive(Clone, Debug)]
pub struct IndexUse {
    /// The indexing expression or accessor call.
    pub site: ExprId,
    pub label: Label,
    /// Clamped on the way (`.min(w - 1)`, `.clamp(..)`, `% w`, a checked
    /// accessor) or guarded by a comparison of a binding that holds it.
    pub clamped: bool,
}

/// What a factor of a product says about a normalized coordinate.
#[derive(Clone, Debug)]
pub enum NormCoord {
    /// A texture coordinate in `[0, 1]` (`u`, `uv.x`, `rec.u`, `in.tex_coords.y`).
    Normalized(Label),
    /// Wrapped or clamped below 1 beforehand (`u.fract()`, `u % 1.0`,
    /// `u.clamp(0.0, 0.999)`): it never reaches 1.0.
    Wrapped,
}

impl<'a> Analysis<'a> {
    /// Every place the integer value `id` reaches as a pixel index, walking
    /// up through conversions, integer arithmetic (`y * w + x`), vector
    /// constructors, clamps and immutable `let`s (two levels).
    pub fn index_uses(&self, id: ExprId) -> Vec<IndexUse> {
        let mut out = Vec::new();
        self.index_uses_at(id, false, 0, &mut out);
        out
    }

    fn index_uses_at(
        &self,
        mut id: ExprId,
        mut clamped: bool,
        depth: usize,
        out: &mut Vec<IndexUse>,
    ) {
        loop {
            if let Some(b) = self.let_bound_to(id) {
                if depth >= 3 {
                    return;
                }
                let guarded = self.is_compared(b);
                for u in self.f.uses(b).collect::<Vec<_>>() {
                    self.index_uses_at(u, clamped || guarded, depth + 1, out);
                }
                return;
            }
            let Some(p) = self.f.parent(id) else {
                return;
            };
            match self.kind(p) {
                ExprKind::Paren(_) => {}
                ExprKind::Cast(_) => {
                    if self.f.exprs[p].ty.is_float() {
                        return;
                    }
                }
                ExprKind::Method(recv, name, args) if *recv == id => match name.as_str() {
                    "min" | "clamp" | "rem_euclid" | "wrapping_rem" => clamped = true,
                    "max" | "try_into" | "into" | "unwrap" | "expect" | "saturating_sub" => {}
                    _ => return,
                },
                ExprKind::Method(_, name, args) if args.contains(&id) => {
                    match PIXEL_ACCESSORS.iter().find(|(n, _)| n == name) {
                        Some((_, checked)) => {
                            out.push(IndexUse {
                                site: p,
                                label: Label {
                                    span: self.span(p),
                                    message: format!("used as a pixel index by `{name}` here"),
                                },
                                clamped: clamped || *checked,
                            });
                            return;
                        }
                        None if matches!(name.as_str(), "min" | "clamp") => clamped = true,
                        None => return,
                    }
                }
                ExprKind::Call(name, args) if args.contains(&id) => {
                    let last = last_segment(name);
                    if let Some((_, checked)) = PIXEL_ACCESSORS.iter().find(|(n, _)| *n == last) {
                        out.push(IndexUse {
                            site: p,
                            label: Label {
                                span: self.span(p),
                                message: format!("used as a pixel index by `{last}` here"),
                            },
                            clamped: clamped || *checked,
                        });
                        return;
                    }
                    if matches!(last, "min" | "clamp") {
                        clamped = true;
                    } else if !(is_vector_constructor(name)
                        || name == "(tuple)"
                        || matches!(
                            last,
                            "vec2" | "vec3" | "uvec2" | "ivec2" | "vec2i" | "vec2u"
                        ))
                    {
                        return;
                    }
                }
                ExprKind::Binary(op, l, _) => match op {
                    BinOp::Rem if *l == id => clamped = true,
                    BinOp::Add | BinOp::Sub | BinOp::Mul if !self.f.exprs[p].ty.is_float() => {}
                    _ => return,
                },
                // `p.x` of an integer vector index `p`
                ExprKind::Field(_, comp)
                    if matches!(comp.as_str(), "x" | "y" | "z" | "0" | "1") => {}
                ExprKind::Index(_, idx) if *idx == id => {
                    out.push(IndexUse {
                        site: p,
                        label: Label {
                            span: self.span(p),
                            message: "used as a pixel index here".into(),
                        },
                        clamped,
                    });
                    return;
                }
                _ => return,
            }
            id = p;
        }
    }

    /// Is the binding an operand of a comparison (`if tx >= w`), or clamped
    /// by a later assignment?
    pub fn is_compared(&self, b: BindingId) -> bool {
        self.f.uses(b).any(|u| {
            let up = self.through_conversions(u);
            match self.f.parent(up).map(|p| self.kind(p)) {
                Some(ExprKind::Binary(op, _, _)) => op.is_comparison(),
                Some(ExprKind::Assign(..)) => true,
                _ => false,
            }
        })
    }

    /// Is `id` a texture coordinate in `[0, 1]`?
    pub fn norm_coord(&self, id: ExprId) -> Option<NormCoord> {
        self.norm_coord_at(id, 0)
    }

    fn norm_coord_at(&self, id: ExprId, depth: usize) -> Option<NormCoord> {
        if depth > MAX_DEPTH {
            return None;
        }
        let id = self.strip(id);
        let label = |what: &str| {
            Some(NormCoord::Normalized(Label {
                span: self.span(id),
                message: format!("`{}` is a {what} in [0, 1]", self.text(id)),
            }))
        };
        match self.kind(id) {
            ExprKind::Var(b) => {
                let binding = self.binding(*b);
                if let Some(init) = self.let_init(*b) {
                    if let Some(found) = self.norm_coord_at(init, depth + 1) {
                        return Some(found);
                    }
                }
                if self.f.exprs[id].ty.is_int() {
                    return None;
                }
                is_norm_name(&binding.name)
                    .then(|| label("normalized texture coordinate"))
                    .flatten()
            }
            ExprKind::Field(base, comp) => {
                if matches!(comp.as_str(), "u" | "v") {
                    return label("texture coordinate");
                }
                component_axis(comp)?;
                let base = self.strip(*base);
                let base_name = match self.kind(base) {
                    ExprKind::Var(b) => self.binding(*b).name.clone(),
                    ExprKind::Field(_, n) => n.clone(),
                    ExprKind::Name(n) => n.clone(),
                    _ => return None,
                };
                if let ExprKind::Var(b) = self.kind(base) {
                    if let Some(init) = self.let_init(*b) {
                        if let Some(NormCoord::Wrapped) = self.norm_coord_at(init, depth + 1) {
                            return Some(NormCoord::Wrapped);
                        }
                    }
                }
                is_uv_name(&base_name)
                    .then(|| label("texture coordinate"))
                    .flatten()
            }
            ExprKind::Method(recv, name, args) => match (name.as_str(), args.as_slice()) {
                ("fract", []) => Some(NormCoord::Wrapped),
                ("rem_euclid", [_]) => Some(NormCoord::Wrapped),
                ("clamp", [_, hi]) | ("min", [hi]) => match self.literal(*hi) {
                    Some(v) if v < 1.0 => Some(NormCoord::Wrapped),
                    _ => self.norm_coord_at(*recv, depth + 1),
                },
                ("max", [_]) | ("abs", []) => self.norm_coord_at(*recv, depth + 1),
                _ => None,
            },
            ExprKind::Call(name, args) => match (last_segment(name), args.as_slice()) {
                ("fract", [_]) => Some(NormCoord::Wrapped),
                ("clamp", [x, _, hi]) | ("min", [x, hi]) => match self.literal(*hi) {
                    Some(v) if v < 1.0 => Some(NormCoord::Wrapped),
                    _ => self.norm_coord_at(*x, depth + 1),
                },
                ("saturate", [x]) => self.norm_coord_at(*x, depth + 1),
                _ => None,
            },
            ExprKind::Binary(BinOp::Rem, _, _) => Some(NormCoord::Wrapped),
            // `uv[0]`, `tex_coords[1]`
            ExprKind::Index(base, i) if matches!(self.literal(*i), Some(v) if v == 0.0 || v == 1.0) =>
            {
                let base = self.strip(*base);
                let name = match self.kind(base) {
                    ExprKind::Var(b) => self.binding(*b).name.clone(),
                    ExprKind::Field(_, n) => n.clone(),
                    _ => return None,
                };
                is_uv_name(&name)
                    .then(|| label("texture coordinate"))
                    .flatten()
            }
            // `1.0 - v`: the flipped coordinate is still in [0, 1].
            ExprKind::Binary(BinOp::Sub, one, v) if self.is_literal(*one, 1.0) => {
                self.norm_coord_at(*v, depth + 1)
            }
            _ => None,
        }
    }

    /// Does the value come from a fragment `@builtin(position)` (through
    /// fields, swizzles and lets)? Returns the binding.
    pub fn frag_position(&self, id: ExprId) -> Option<BindingId> {
        let mut id = self.strip(id);
        for _ in 0..MAX_DEPTH {
            match self.kind(id) {
                ExprKind::Field(base, _) => id = self.strip(*base),
                ExprKind::Var(b) => {
                    if self.binding(*b).origin == Origin::Builtin(Builtin::FragPosition) {
                        return Some(*b);
                    }
                    id = self.strip(self.let_init(*b)?);
                }
                _ => return None,
            }
        }
        None
    }
}

/// Names of normalized texture coordinates: `u`, `v`, `uv`, `tex_u`, `s`, `t`.
pub fn is_norm_name(name: &str) -> bool {
    let ws = words(name);
    matches!(
        ws.last().map(|s| s.as_str()),
        Some("u" | "v" | "uv" | "tu" | "tv" | "s" | "t" | "texcoord")
    )
}

/// Names of tile/cell/chunk sizes: `TILE_SIZE`, `cell_size`, `chunk_width`,
/// `grid_spacing`, `self.tile_w`.
pub fn is_tile_size_name(name: &str) -> bool {
    let ws = words(name);
    let Some(last) = ws.last() else { return false };
    let tileish = |w: &String| {
        matches!(
            w.as_str(),
            "tile" | "cell" | "chunk" | "grid" | "voxel" | "sector" | "block" | "region"
        )
    };
    let sizeish = matches!(
        last.as_str(),
        "size"
            | "width"
            | "height"
            | "w"
            | "h"
            | "dim"
            | "side"
            | "extent"
            | "spacing"
            | "pitch"
            | "len"
            | "length"
    );
    (sizeish && ws[..ws.len() - 1].iter().any(tileish)) || (ws.len() == 1 && tileish(last))
}

/// Names of texture-coordinate vectors: `uv`, `tex_coords`, `texcoord`, `st`.
pub fn is_uv_name(name: &str) -> bool {
    let ws = words(name);
    ws.iter().any(|w| {
        matches!(
            w.as_str(),
            "uv" | "uvs" | "texcoord" | "texcoords" | "st" | "tc"
        )
    }) || (ws.iter().any(|w| w == "tex" || w == "texture")
        && ws.iter().any(|w| w == "coord" || w == "coords"))
}
