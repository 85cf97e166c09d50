//! A pixel index normalized by its extent, and the context that says it
//! is an edge, a graph plot or a grid of corners instead.

use super::*;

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
    pub(super) fn grid_plausible(&self, index: &Index, extent: &Extent) -> bool {
        if extent.axis != Axis::Any || index.width > 1 {
            return true;
        }
        let stripped = self.strip(index.expr);
        let text = self.text(stripped);
        self.is_pixel_index_named(text, self.span(stripped))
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
            // `x + 1`, or a rect's far corner `x + sprite.w` (a size).
            if !self.is_literal(*r, 1.0) && self.extent(*r).is_none() {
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

    /// Does the function use `extent + 1` as a row stride of a subscript
    /// (`heights[j * (size + 1) + i]`)? Then its grid has `extent + 1`
    /// points a row: vertices or pixel corners, which `0` and `extent` both
    /// address.
    pub fn strides_past_extent(&self, extent: &Extent) -> bool {
        let strides = &self.facts().strides;
        // `dims.x + 1u` strides a grid of `dims`.
        strides.contains(&extent.key)
            || strides.iter().any(|k| {
                k.strip_prefix(extent.key.as_str())
                    .is_some_and(|c| c.starts_with('.'))
            })
    }

    /// `E` when `id` is `(E + 1) * …` inside a subscript.
    pub(super) fn row_stride(&self, id: ExprId) -> Option<String> {
        let ExprKind::Binary(BinOp::Mul, l, r) = self.kind(id) else {
            return None;
        };
        let e = [*l, *r]
            .into_iter()
            .find_map(|factor| match self.kind(self.strip(factor)) {
                ExprKind::Binary(BinOp::Add, e, one) if self.is_literal(*one, 1.0) => Some(*e),
                _ => None,
            })?;
        let mut at = id;
        while let Some(p) = self.f.parent(at) {
            match self.kind(p) {
                ExprKind::Index(_, i) if *i == at => return Some(self.key(e)),
                ExprKind::Binary(..) | ExprKind::Paren(_) | ExprKind::Cast(_) => at = p,
                _ => return None,
            }
        }
        None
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
