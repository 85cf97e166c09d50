//! Where a value is used as a pixel index (`get_pixel`, `textureLoad`,
//! subscripts), normalized coordinates, and fragment positions.

use super::*;

/// Functions and methods whose integer arguments are pixel indices. The
/// second field says whether the access is bounds-checked (returns an
/// `Option` or clips), which counts as a clamp.
pub(super) const PIXEL_ACCESSORS: &[(&str, bool)] = &[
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

    pub(super) fn index_uses_at(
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

    pub(super) fn norm_coord_at(&self, id: ExprId, depth: usize) -> Option<NormCoord> {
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
