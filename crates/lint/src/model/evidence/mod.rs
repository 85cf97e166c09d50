//! Evidence shared by the rules: is this value an integer pixel index, is
//! that one its extent, what does a product of factors consist of, and is
//! there an unknown term that could already carry the half-pixel offset.
//!
//! Every answer comes with the spans and words a diagnostic shows as its
//! evidence. When the evidence is missing the answer is `None`: rules stay
//! silent.

mod mapping;
mod names;
mod random;
mod tables;

pub use names::*;
pub use random::{RandomSample, Term};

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

/// The names a project's configuration gives for extents and pixel
/// indices ([`crate::NameHints`]), and the spans of what they classified:
/// the pipeline gives a finding whose labels cover such a span no safe fix.
#[derive(Debug, Default)]
pub struct Hints {
    pub names: crate::NameHints,
    used: std::cell::RefCell<Vec<Span>>,
}

impl Hints {
    pub fn new(names: crate::NameHints) -> Self {
        Hints {
            names,
            used: Default::default(),
        }
    }

    /// The spans of the expressions and bindings a configured name
    /// classified, since the last call.
    pub fn take_used(&self) -> Vec<Span> {
        self.used.take()
    }

    fn hit(&self, list: &[String], name: &str, span: Span) -> bool {
        let hit = !name.is_empty() && list.iter().any(|n| n == name);
        if hit {
            self.used.borrow_mut().push(span);
        }
        hit
    }
}

/// One function, with the source text its spans point into.
pub struct Analysis<'a> {
    pub f: &'a Function,
    pub src: &'a SourceFile,
    /// The project's configured names, if any.
    hints: Option<&'a Hints>,
    /// Facts about the whole function, computed on first use.
    facts: std::cell::OnceCell<Facts>,
    /// Indexes of the function's structure, each built on first use.
    tables: tables::Tables,
}

/// What one pass over a function finds, for questions rules ask per
/// candidate (answering them by a scan each time is quadratic).
#[derive(Default)]
struct Facts {
    /// Bindings whose sign the code tests (see [`Analysis::sign_tested`]).
    /// With the start of the earliest such test.
    sign_tested: std::collections::HashMap<BindingId, usize>,
    /// Keys `E` of every `(E + 1)` row stride inside a subscript.
    strides: std::collections::HashSet<String>,
}

const MAX_DEPTH: usize = 8;

impl<'a> Analysis<'a> {
    pub fn new(f: &'a Function, src: &'a SourceFile) -> Self {
        Analysis {
            f,
            src,
            hints: None,
            facts: std::cell::OnceCell::new(),
            tables: tables::Tables::default(),
        }
    }

    /// [`Analysis::new`], with the project's configured names.
    pub fn with_hints(f: &'a Function, src: &'a SourceFile, hints: &'a Hints) -> Self {
        Analysis {
            hints: Some(hints),
            ..Analysis::new(f, src)
        }
    }

    /// A configured extent name (recorded as used at `span`).
    fn hinted_extent(&self, name: &str, span: Span) -> bool {
        self.hints
            .is_some_and(|h| h.hit(&h.names.extents, name, span))
    }

    /// A name that says pixel index (`x`, `col`), built in or configured
    /// (recorded as used at `span`).
    pub fn is_pixel_index_named(&self, name: &str, span: Span) -> bool {
        is_pixel_index_name(name) || self.hinted_index(name, span)
    }

    /// A configured pixel-index name (recorded as used at `span`).
    fn hinted_index(&self, name: &str, span: Span) -> bool {
        self.hints
            .is_some_and(|h| h.hit(&h.names.pixel_indices, name, span))
    }

    fn facts(&self) -> &Facts {
        self.facts.get_or_init(|| {
            let mut facts = Facts::default();
            for id in self.f.ids() {
                if let Some(b) = self.sign_test(id) {
                    let at = self.span(id).start;
                    let first = facts.sign_tested.entry(b).or_insert(at);
                    *first = (*first).min(at);
                }
                if let Some(key) = self.row_stride(id) {
                    facts.strides.insert(key);
                }
            }
            facts
        })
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
                } || self.hinted_index(name, binding.span);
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
                if self.hinted_extent(&binding.name, self.span(stripped)) {
                    return make(Axis::Any);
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
            ExprKind::Name(n) => match extent_name_axis(last_segment(n)) {
                Some(axis) => make(axis),
                None if self.hinted_extent(last_segment(n), self.span(stripped)) => make(Axis::Any),
                None => None,
            },
            ExprKind::Field(base, member) => {
                if let Some(axis) = extent_name_axis(member) {
                    return make(axis);
                }
                if self.hinted_extent(member, self.span(stripped)) {
                    return make(Axis::Any);
                }
                // `size.x`, `dims.0`, `textureDimensions(t).y`
                let axis = component_axis(member)?;
                self.extent_at(*base, depth + 1)?;
                make(axis)
            }
            ExprKind::Method(_, name, args) if args.is_empty() => match extent_name_axis(name) {
                Some(axis) => make(axis),
                None if self.hinted_extent(name, self.span(stripped)) => make(Axis::Any),
                None => None,
            },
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
    pub fn product_root(&self, id: ExprId) -> ExprId {
        match self.tables.product_roots(self) {
            Some(roots) => roots[id],
            None => self.climb_product(id),
        }
    }

    /// [`Analysis::product_root`] by walking up.
    pub(super) fn climb_product(&self, mut id: ExprId) -> ExprId {
        while let Some(p) = self.f.parent(id) {
            if !self.continues_product(p) {
                break;
            }
            id = p;
        }
        id
    }

    /// Does the chain of a product go on through its parent `p`?
    pub(super) fn continues_product(&self, p: ExprId) -> bool {
        match self.kind(p) {
            ExprKind::Paren(_) => true,
            ExprKind::Binary(BinOp::Mul | BinOp::Div, ..) => self.same_shape_float(p),
            _ => false,
        }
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
    fn unknown_term_at(&self, id: ExprId, depth: usize, via: Option<BindingId>) -> Option<ExprId> {
        // The walk's state is only the expression it stands on: every
        // expression it passes has the answer it ends with. Remembering
        // them keeps the uses of a long chain from walking it again each.
        let key = |id| (id, depth, via);
        let mut passed = Vec::new();
        let mut id = id;
        let found = loop {
            if let Some(&known) = self.tables.unknown_terms.borrow().get(&key(id)) {
                break known;
            }
            passed.push(id);
            match self.unknown_term_step(id, depth, via) {
                Ok(up) => id = up,
                Err(found) => break found,
            }
        };
        self.tables
            .unknown_terms
            .borrow_mut()
            .extend(passed.into_iter().map(|id| (key(id), found)));
        found
    }

    /// One step of [`Analysis::unknown_term_at`]: `Ok` with the parent to go
    /// on from, or `Err` with the answer.
    fn unknown_term_step(
        &self,
        id: ExprId,
        depth: usize,
        via: Option<BindingId>,
    ) -> Result<ExprId, Option<ExprId>> {
        let p = self.f.parent(id).ok_or(None)?;
        match self.kind(p) {
            // Once converted to an integer it is an index; what is added
            // to it then is index arithmetic (`y * w + x`), not an offset.
            ExprKind::Cast(_) if self.f.exprs[p].ty.is_int() => Err(None),
            ExprKind::Paren(_) | ExprKind::Neg(_) | ExprKind::Cast(_) => Ok(p),
            ExprKind::Binary(BinOp::Add | BinOp::Sub, l, r) => {
                let other = if *l == id { *r } else { *l };
                let from_itself = via.is_some_and(|b| self.mentions(other, b));
                if self.literal(other).is_none() && !from_itself {
                    return Err(Some(other));
                }
                Ok(p)
            }
            ExprKind::Binary(BinOp::Mul | BinOp::Div, _, _) => Ok(p),
            ExprKind::Method(recv, name, _)
                if *recv == id && matches!(name.as_str(), "floor" | "clamp" | "min" | "max") =>
            {
                Ok(p)
            }
            _ => {
                // Bound to a `let`: look at how the binding is used.
                if depth < 2 {
                    if let Some(b) = self.let_bound_to(id) {
                        for u in self.f.uses(b) {
                            if let Some(t) = self.unknown_term_at(u, depth + 1, Some(b)) {
                                return Err(Some(t));
                            }
                        }
                    }
                }
                Err(None)
            }
        }
    }

    /// Does the expression `id` read the binding `b` anywhere inside?
    pub fn mentions(&self, id: ExprId, b: BindingId) -> bool {
        match self.tables.tree(self.f) {
            Some(tree) => tree.reads(id, b),
            None => self.reads_any(id, |v, _| v == b),
        }
    }

    /// Does the code test the sign of `b` or compare it with a bound near
    /// zero (`b < 0.0`, `b.x >= 0`, `b.is_sign_negative()`,
    /// `(0.0..w).contains(&b)`)? Then it has a branch for negative values.
    pub fn sign_tested(&self, b: BindingId) -> bool {
        self.facts().sign_tested.contains_key(&b)
    }

    /// The binding whose sign the expression `id` tests, if it is such a test.
    fn sign_test(&self, id: ExprId) -> Option<BindingId> {
        match self.kind(id) {
            ExprKind::Method(recv, name, args)
                if args.is_empty()
                    && matches!(name.as_str(), "is_sign_negative" | "is_sign_positive") =>
            {
                self.tested_binding(*recv)
            }
            // A range that admits no negative values.
            ExprKind::Method(..) => {
                let (range, value) = self.range_contains(id)?;
                match self.kind(range) {
                    ExprKind::Range {
                        start: Some(lo), ..
                    } if self.literal(*lo).is_some_and(|v| v >= 0.0) => self.tested_binding(value),
                    _ => None,
                }
            }
            _ => {
                let (_, value, c) = self.literal_comparison(id)?;
                (c.abs() <= 1.0).then(|| self.tested_binding(value))?
            }
        }
    }

    /// `(lo..hi).contains(&v)`: the range and `v`.
    fn range_contains(&self, id: ExprId) -> Option<(ExprId, ExprId)> {
        match self.kind(id) {
            ExprKind::Method(recv, name, args) if name == "contains" && args.len() == 1 => {
                let range = self.unparen(*recv);
                let value = match self.kind(self.unparen(args[0])) {
                    ExprKind::Ref(v) => *v,
                    _ => args[0],
                };
                matches!(self.kind(range), ExprKind::Range { .. }).then_some((range, value))
            }
            _ => None,
        }
    }

    /// An ordering comparison with a literal, written as `value op c`
    /// (`1.0 <= u` is `u >= 1.0`).
    fn literal_comparison(&self, id: ExprId) -> Option<(BinOp, ExprId, f64)> {
        let ExprKind::Binary(op @ (BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge), l, r) =
            self.kind(id)
        else {
            return None;
        };
        if let Some(c) = self.literal(*r) {
            return Some((*op, *l, c));
        }
        let mirrored = match op {
            BinOp::Lt => BinOp::Gt,
            BinOp::Le => BinOp::Ge,
            BinOp::Gt => BinOp::Lt,
            _ => BinOp::Le,
        };
        Some((mirrored, *r, self.literal(*l)?))
    }

    /// [`Self::key`], but a local is known by its declaration, not its
    /// name: a test of one `u` says nothing of another `u`.
    pub fn identity_key(&self, id: ExprId) -> String {
        match self.kind(self.strip(id)) {
            ExprKind::Var(b) => format!("#{b}"),
            _ => self.key(id),
        }
    }

    /// `b`, `b.x`, `&b`, `b as f64`: the binding a test reads.
    pub fn tested_binding(&self, id: ExprId) -> Option<BindingId> {
        match self.kind(id) {
            ExprKind::Var(b) => Some(*b),
            ExprKind::Field(e, _) | ExprKind::Paren(e) | ExprKind::Cast(e) => {
                self.tested_binding(*e)
            }
            _ => None,
        }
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
        self.lets_initialized_with(id)
            .iter()
            .copied()
            .find(|&b| !self.binding(b).mutated)
    }

    /// Every `let` binding (reassigned or not) whose initializer is `id`,
    /// in declaration order.
    pub fn lets_initialized_with(&self, id: ExprId) -> &[BindingId] {
        self.tables
            .lets_by_init(self.f)
            .get(&id)
            .map_or(&[], Vec::as_slice)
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
