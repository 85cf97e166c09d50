use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Applicability, Diagnostic, Edit, Fix, Label, Level};
use crate::model::evidence::{Analysis, Extent, IndexUse, NormCoord};
use crate::model::{BinOp, ExprId, ExprKind, Origin, Stage};
use crate::source::{Language, Span};

pub const RULE: Rule = Rule {
    id: "unclamped-texel-index",
    level: Level::Warning,
    fix: FixAvailability::Unsafe,
    docs: include_str!("../../../../rules/unclamped-texel-index/README.md"),
    check,
};

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    for f in ctx.functions() {
        let a = ctx.analysis(f);
        for id in f.ids() {
            let ExprKind::Cast(inner) = a.kind(id) else {
                continue;
            };
            if !f.exprs[id].ty.is_int() || f.exprs[*inner].ty.is_int() {
                continue;
            }
            let Some(found) = scaled_coordinate(&a, *inner) else {
                continue;
            };
            if f.stage == Some(Stage::Fragment) && is_stage_input(&a, found.coord_factor, 0) {
                // interpolated at pixel centers: never exactly 1.0
                continue;
            }
            let uses = a.index_uses(id);
            let Some(used) = uses.iter().find(|u| !u.clamped) else {
                continue;
            };
            out.push(diagnostic(&a, id, &found, used));
        }
    }
}

struct Scaled {
    /// The extent factor (`w as f32`).
    extent_factor: ExprId,
    extent: Extent,
    coord: Label,
    coord_factor: ExprId,
}

/// `u * w`, `(u * w).floor()`, `floor(u * w)`: a texture coordinate in
/// `[0, 1]` scaled by a pixel extent, and nothing else.
fn scaled_coordinate(a: &Analysis, id: ExprId) -> Option<Scaled> {
    let mut id = a.unparen(id);
    match a.kind(id) {
        ExprKind::Method(recv, name, args) if name == "floor" && args.is_empty() => {
            id = a.unparen(*recv)
        }
        ExprKind::Call(name, args) if name == "floor" && args.len() == 1 => id = a.unparen(args[0]),
        _ => {}
    }
    if !matches!(a.kind(id), ExprKind::Binary(BinOp::Mul, ..)) || a.f.exprs[id].ty.is_int() {
        return None;
    }
    let factors = a.factors(id);
    if !factors.den.is_empty() || factors.num.len() != 2 {
        return None;
    }
    let mut extent = None;
    let mut coord = None;
    for &n in &factors.num {
        let (inner, minus_one) = a.split_minus_one(n);
        if let Some(e) = a.extent(inner) {
            if minus_one.is_some() || extent.is_some() {
                return None;
            }
            extent = Some((n, e));
        } else if a.index(n).is_some() {
            return None;
        } else {
            match a.norm_coord(n)? {
                NormCoord::Normalized(label) => coord = Some((n, label)),
                NormCoord::Wrapped => return None,
            }
        }
    }
    let (extent_factor, extent) = extent?;
    let (coord_factor, coord) = coord?;
    // A grid of `extent + 1` vertices a row: `extent` is its last one.
    if a.strides_past_extent(&extent) {
        return None;
    }
    // `if !(0.0..1.0).contains(&u) { return None; }`, `if u >= 1.0 { … }`.
    if a.tested_below_one(coord_factor) {
        return None;
    }
    Some(Scaled {
        extent_factor,
        extent,
        coord,
        coord_factor,
    })
}

fn diagnostic(a: &Analysis, id: ExprId, s: &Scaled, used: &IndexUse) -> Diagnostic {
    let extent_text = a.text(s.extent.expr);
    let cast_text = a.text(id);
    let message = format!("texel index `{cast_text}` is not clamped to `{extent_text} - 1`");
    let mut d = Diagnostic::new(RULE.id, RULE.level, message, a.span(id))
        .with_primary_label(format!("equals `{extent_text}` when the coordinate is 1.0"))
        .with_label(s.coord.span, s.coord.message.clone())
        .with_label(
            a.span(s.extent_factor),
            format!("scaled by the extent `{extent_text}` here"),
        )
        .with_label(used.label.span, used.label.message.clone())
        .with_note(format!(
            "for `{extent_text} = 1000`: a coordinate of 1.0 gives index 1000, one past the last pixel 999; clamp it to `{extent_text} - 1` (point sampling is `floor(u * w)` clamped to `w - 1`)"
        ));
    if let Some(fix) = fix(a, id, s) {
        d = d.with_fix(fix);
    }
    d
}

/// `(u * w as f32) as usize` → `((u * w as f32) as usize).min(w as usize - 1)`;
/// WGSL `u32(x)` → `min(u32(x), u32(w) - 1u)`.
fn fix(a: &Analysis, id: ExprId, s: &Scaled) -> Option<Fix> {
    let span = a.span(id);
    let text = a.text(id);
    let extent_text = a.text(s.extent.expr);
    let edits = match a.language() {
        Language::Rust if !text.contains(" as ") => {
            // `v.as_uvec2()`: clamp the vector against an integer extent vector.
            if !a.f.exprs[s.extent.expr].ty.is_int() {
                return None;
            }
            vec![Edit {
                span: Span::new(span.end, span.end),
                replacement: format!(".min({} - 1)", paren_if_needed(extent_text)),
            }]
        }
        Language::Rust => {
            let target = text.rsplit(" as ").next()?.trim();
            if !target.chars().all(|c| c.is_ascii_alphanumeric()) || !text.contains(" as ") {
                return None;
            }
            let bound = if declared_as(a, s.extent.expr, target) {
                format!("{extent_text} - 1")
            } else {
                format!("{} as {target} - 1", paren_if_needed(extent_text))
            };
            vec![
                Edit {
                    span: Span::new(span.start, span.start),
                    replacement: "(".into(),
                },
                Edit {
                    span: Span::new(span.end, span.end),
                    replacement: format!(").min({bound})"),
                },
            ]
        }
        _ => {
            let ctor = text.split('(').next()?.trim();
            if ctor.is_empty() {
                return None;
            }
            vec![
                Edit {
                    span: Span::new(span.start, span.start),
                    replacement: "min(".into(),
                },
                Edit {
                    span: Span::new(span.end, span.end),
                    replacement: format!(", {ctor}({extent_text}) - 1)"),
                },
            ]
        }
    };
    Some(Fix {
        message: format!("clamp to `{extent_text} - 1`"),
        applicability: Applicability::Unsafe,
        edits,
    })
}

fn paren_if_needed(text: &str) -> String {
    if text
        .chars()
        .all(|c| c.is_alphanumeric() || matches!(c, '_' | '.' | '(' | ')'))
    {
        text.to_string()
    } else {
        format!("({text})")
    }
}

/// Is the extent a binding declared with the cast's target type
/// (`width: usize`)? Then `.min(width - 1)` needs no conversion.
fn declared_as(a: &Analysis, extent: ExprId, target: &str) -> bool {
    let ExprKind::Var(b) = a.kind(extent) else {
        return false;
    };
    let binding = a.binding(*b);
    if !binding.annotated {
        return false;
    }
    let rest = &a.src.text[binding.span.end.min(a.src.text.len())..];
    let rest = rest.trim_start().strip_prefix(':').map(str::trim_start);
    rest.is_some_and(|r| {
        r.strip_prefix(target)
            .is_some_and(|after| !after.starts_with(|c: char| c.is_alphanumeric() || c == '_'))
    })
}

/// A fragment-stage input read as is (`in.uv`, `@location(0) uv`, through
/// swizzles, plain copies and the flip `1.0 - v`, which keeps an open
/// interval open).
fn is_stage_input(a: &Analysis, id: ExprId, depth: usize) -> bool {
    if depth > 8 {
        return false;
    }
    match a.kind(a.strip(id)) {
        ExprKind::Field(base, _) => is_stage_input(a, *base, depth + 1),
        ExprKind::Binary(BinOp::Sub, one, v) if a.is_literal(*one, 1.0) => {
            is_stage_input(a, *v, depth + 1)
        }
        ExprKind::Var(b) => match a.binding(*b).origin {
            Origin::Param => true,
            Origin::Let { .. } => a
                .let_init(*b)
                .is_some_and(|init| is_stage_input(a, init, depth + 1)),
            _ => false,
        },
        _ => false,
    }
}
