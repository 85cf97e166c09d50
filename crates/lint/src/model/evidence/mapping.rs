//! The context of a pixel index divided by an extent: `extent - 1`, a
//! graph plot, a grid of corners.

use super::*;

impl<'a> Analysis<'a> {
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

    /// The binding an index expression reads, looking through conversions.
    pub fn index_binding(&self, id: ExprId) -> Option<BindingId> {
        match self.kind(self.strip(id)) {
            ExprKind::Var(b) => Some(*b),
            ExprKind::Field(base, _) => self.index_binding(*base),
            _ => None,
        }
    }
}
