use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Applicability, Diagnostic, Edit, Fix, Label, Level};
use crate::model::evidence::{words, Analysis, IndexUse, NormCoord};
use crate::model::{BinOp, ExprId, ExprKind};
use crate::source::{Language, Span};

pub const RULE: Rule = Rule {
    id: "round-to-pixel",
    level: Level::Warning,
    fix: FixAvailability::Safe,
    docs: include_str!("../../../../rules/round-to-pixel/README.md"),
    check,
};

/// How the coordinate is rounded.
enum Form {
    /// `p.round()` or `round(p)`; the span of the word `round`.
    Round(Span),
    /// `(p + 0.5) as usize` / `(p + 0.5).floor()`: the `+ 0.5` to remove.
    PlusHalf { add: ExprId, coord: ExprId },
}

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    for f in ctx.functions() {
        let a = ctx.analysis(f);
        for id in f.ids() {
            let Some((form, coord)) = rounding(&a, id) else {
                continue;
            };
            let Some(evidence) = pixel_coordinate(&a, coord) else {
                continue;
            };
            let uses = a.index_uses(id);
            let Some(used) = uses.first() else {
                continue;
            };
            out.push(diagnostic(&a, id, form, coord, evidence, used));
        }
    }
}

/// Is `id` a rounding of a float value? Returns the form and the value.
fn rounding(a: &Analysis, id: ExprId) -> Option<(Form, ExprId)> {
    match a.kind(id) {
        ExprKind::Method(recv, name, args) if args.is_empty() => {
            let recv = *recv;
            match name.as_str() {
                "round" => {
                    let text = a.text(id);
                    let recv_end = a.span(recv).end - a.span(id).start;
                    let at = text[recv_end..].find("round")? + recv_end;
                    let start = a.span(id).start + at;
                    Some((Form::Round(Span::new(start, start + 5)), recv))
                }
                "floor" => {
                    let (add, coord) = plus_half(a, recv)?;
                    Some((Form::PlusHalf { add, coord }, coord))
                }
                _ => None,
            }
        }
        ExprKind::Call(name, args) if args.len() == 1 => {
            let last = name.rsplit("::").next().unwrap_or(name);
            match last {
                "round" => {
                    let text = a.text(id);
                    let at = text.find("round")?;
                    let start = a.span(id).start + at;
                    Some((Form::Round(Span::new(start, start + 5)), args[0]))
                }
                "floor" => {
                    let (add, coord) = plus_half(a, args[0])?;
                    Some((Form::PlusHalf { add, coord }, coord))
                }
                _ => None,
            }
        }
        ExprKind::Cast(inner) if a.f.exprs[id].ty.is_int() && !a.f.exprs[*inner].ty.is_int() => {
            let (add, coord) = plus_half(a, *inner)?;
            Some((Form::PlusHalf { add, coord }, coord))
        }
        _ => None,
    }
}

/// `(p + 0.5)` or `(0.5 + p)` → (the addition, `p`).
fn plus_half(a: &Analysis, id: ExprId) -> Option<(ExprId, ExprId)> {
    let add = a.unparen(id);
    match a.kind(add) {
        ExprKind::Binary(BinOp::Add, l, r) if a.is_literal(*r, 0.5) => Some((add, *l)),
        ExprKind::Binary(BinOp::Add, l, r) if a.is_literal(*l, 0.5) => Some((add, *r)),
        _ => None,
    }
}

/// Evidence that `coord` is a continuous pixel-space coordinate: a texture
/// coordinate scaled by an extent, a pixel index scaled onto another grid,
/// or a fragment position.
fn pixel_coordinate(a: &Analysis, coord: ExprId) -> Option<Vec<Label>> {
    if let Some(b) = a.frag_position(coord) {
        let binding = a.binding(b);
        return Some(vec![Label {
            span: binding.span,
            message: format!(
                "`{}` is the fragment position, a continuous pixel coordinate",
                binding.name
            ),
        }]);
    }
    let coord = a.unparen(coord);
    if !matches!(a.kind(coord), ExprKind::Binary(BinOp::Mul | BinOp::Div, ..))
        && !matches!(a.kind(coord), ExprKind::Var(_))
    {
        return None;
    }
    if a.f.exprs[coord].ty.is_int() {
        return None;
    }
    let factors = a.factors(coord);
    if factors.num.len() + factors.den.len() < 2 {
        return None;
    }
    let mut num_extents = Vec::new();
    let mut den_extents = Vec::new();
    let mut index = None;
    let mut norm = None;
    let mut scale = None;
    let mut unknown = 0;
    for &n in &factors.num {
        let (inner, minus_one) = a.split_minus_one(n);
        if let Some(e) = a.extent(inner) {
            if minus_one.is_some() {
                // corner-aligned sampling: another rule's business
                return None;
            }
            num_extents.push((n, e));
        } else if let Some(i) = a.index(n).or_else(|| centered_index(a, n)) {
            if index.is_some() {
                return None;
            }
            index = Some((n, i));
        } else if let Some(c) = a.norm_coord(n) {
            norm = Some((n, c));
        } else if is_scale(a, n) {
            scale = Some(n);
        } else if a.literal(n).is_none() {
            unknown += 1;
        }
    }
    for &d in &factors.den {
        let (inner, minus_one) = a.split_minus_one(d);
        if let Some(e) = a.extent(inner) {
            if minus_one.is_some() {
                return None;
            }
            den_extents.push((d, e));
        } else if is_scale(a, d) {
            scale = Some(d);
        } else if a.literal(d).is_none() {
            unknown += 1;
        }
    }
    if unknown > 0 {
        return None;
    }
    // Vertices at `0..=extent` (a row stride of `extent + 1`): the nearest
    // vertex is the rounded position.
    if num_extents.iter().any(|(_, e)| a.strides_past_extent(e)) {
        return None;
    }
    // `u * width`: a texture coordinate scaled to pixels.
    if let (Some((n, NormCoord::Normalized(label))), [(e, _)], [], None) = (
        &norm,
        num_extents.as_slice(),
        den_extents.as_slice(),
        &index,
    ) {
        let _ = n;
        return Some(vec![
            label.clone(),
            Label {
                span: a.span(*e),
                message: format!("scaled to pixels by `{}` here", a.text(*e)),
            },
        ]);
    }
    // `x * src_w / dst_w` or `x * scale`: a pixel index mapped onto another grid.
    if let Some((n, i)) = &index {
        if norm.is_some() {
            return None;
        }
        let resample = num_extents.len() == 1 && den_extents.len() == 1 && scale.is_none();
        let scaled = num_extents.is_empty() && den_extents.is_empty() && scale.is_some();
        if resample || scaled {
            let by = if resample {
                format!(
                    "mapped onto another grid by `{}` / `{}`",
                    a.text(num_extents[0].0),
                    a.text(den_extents[0].0)
                )
            } else {
                format!("mapped onto another grid by `{}`", a.text(scale.unwrap()))
            };
            return Some(vec![
                i.evidence.clone(),
                Label {
                    span: a.span(*n),
                    message: by,
                },
            ]);
        }
    }
    None
}

/// `(x as f32 + 0.5)`: a pixel index moved to its center.
fn centered_index(a: &Analysis, id: ExprId) -> Option<crate::model::evidence::Index> {
    let (_, inner) = plus_half(a, id)?;
    a.index(inner)
}

/// A factor named like a scale between two grids (`scale`, `scale_x`,
/// `inv_scale`, `ratio`, `x_ratio`), not a zoom of a size.
fn is_scale(a: &Analysis, id: ExprId) -> bool {
    let id = a.strip(id);
    let name = match a.kind(id) {
        ExprKind::Var(b) => a.binding(*b).name.clone(),
        ExprKind::Name(n) => n.clone(),
        ExprKind::Field(base, comp) if matches!(comp.as_str(), "x" | "y" | "0" | "1") => {
            match a.kind(a.strip(*base)) {
                ExprKind::Var(b) => a.binding(*b).name.clone(),
                ExprKind::Field(_, n) => n.clone(),
                _ => return false,
            }
        }
        ExprKind::Field(_, n) => n.clone(),
        _ => return false,
    };
    let ws = words(&name);
    ws.iter().any(|w| matches!(w.as_str(), "scale" | "ratio"))
        && !ws.iter().any(|w| {
            matches!(
                w.as_str(),
                "dpi" | "ui" | "font" | "text" | "zoom" | "window" | "display" | "factor"
            )
        })
}

fn diagnostic(
    a: &Analysis,
    id: ExprId,
    form: Form,
    coord: ExprId,
    evidence: Vec<Label>,
    used: &IndexUse,
) -> Diagnostic {
    let coord_text = a.text(a.unparen(coord));
    let (message, primary, note, fix) = match form {
        Form::Round(word) => (
            format!("pixel coordinate `{coord_text}` is rounded to a pixel index"),
            "`round` picks the neighbouring pixel for the right half of every pixel",
            "pixel `i` covers `[i, i + 1)`: a coordinate of 3.7 lies in pixel 3, but rounds to 4; use `floor()`",
            Fix {
                message: "use `floor()`".into(),
                applicability: Applicability::Safe,
                edits: vec![Edit {
                    span: word,
                    replacement: "floor".into(),
                }],
            },
        ),
        Form::PlusHalf { add, coord } => {
            let signed_cast = a.f.exprs[id].ty.is_signed_int();
            let keep = a.text(coord).to_string();
            let mut edits = vec![Edit {
                span: a.span(add),
                replacement: keep.clone(),
            }];
            let paren = a
                .f
                .parent(add)
                .filter(|&p| matches!(a.kind(p), ExprKind::Paren(_)));
            let atomic = matches!(
                a.kind(coord),
                ExprKind::Var(_)
                    | ExprKind::Field(..)
                    | ExprKind::Method(..)
                    | ExprKind::Call(..)
                    | ExprKind::Index(..)
            );
            if let (Some(p), true, false) = (paren, atomic, signed_cast) {
                // `(fx + 0.5) as usize` → `fx as usize`
                edits[0].span = a.span(p);
            }
            if signed_cast && a.language() == Language::Rust {
                // `(p + 0.5) as i32` → `(p).floor() as i32`: truncation is
                // not floor below zero.
                let paren = a.f.parent(add).filter(|&p| matches!(a.kind(p), ExprKind::Paren(_)));
                match paren {
                    Some(p) => edits.push(Edit {
                        span: Span::new(a.span(p).end, a.span(p).end),
                        replacement: ".floor()".into(),
                    }),
                    None => edits[0].replacement = format!("({keep}).floor()"),
                }
            } else if signed_cast {
                edits[0].replacement = format!("floor({keep})");
            }
            (
                format!("pixel coordinate `{coord_text}` is rounded to a pixel index with `+ 0.5`"),
                "adding 0.5 before truncating rounds to the nearest pixel edge",
                "pixel `i` covers `[i, i + 1)`: a coordinate of 3.7 lies in pixel 3, but `3.7 + 0.5` truncates to 4; drop the `+ 0.5`",
                Fix {
                    message: "drop the `+ 0.5`".into(),
                    applicability: Applicability::Safe,
                    edits,
                },
            )
        }
    };
    let mut d =
        Diagnostic::new(RULE.id, RULE.level, message, a.span(id)).with_primary_label(primary);
    for label in evidence {
        d = d.with_label(label.span, label.message);
    }
    d.with_label(used.label.span, used.label.message.clone())
        .with_note(note)
        .with_fix(fix)
}
