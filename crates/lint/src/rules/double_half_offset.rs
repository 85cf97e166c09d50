use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Applicability, Diagnostic, Edit, Fix, Label, Level};
use crate::model::evidence::{is_vector_constructor, Analysis};
use crate::model::{BinOp, Builtin, ExprId, ExprKind, Origin};
use crate::source::Span;

pub const RULE: Rule = Rule {
    id: "double-half-offset",
    level: Level::Warning,
    fix: FixAvailability::Safe,
    docs: include_str!("../../../../rules/double-half-offset/README.md"),
    check,
};

const MAX_DEPTH: usize = 8;

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    for f in ctx.functions() {
        let a = ctx.analysis(f);
        let twins = std::cell::OnceCell::new();
        for id in f.ids() {
            let ExprKind::Binary(BinOp::Add, l, r) = a.kind(id) else {
                continue;
            };
            let (base, half) = if is_half(&a, *r) {
                (*l, *r)
            } else if is_half(&a, *l) {
                (*r, *l)
            } else {
                continue;
            };
            let (evidence, via_base) = match carries_half(&a, base, 0) {
                Some(e) => (e, false),
                None => match base_carries_half(&a, id, base) {
                    Some(e) => (e, true),
                    None => continue,
                },
            };
            if twins
                .get_or_init(|| minus_half_keys(&a))
                .contains(&twin_key(&a, base))
                || gathers_at(&a, id)
            {
                continue;
            }
            out.push(diagnostic(&a, id, base, half, evidence, via_base));
        }
    }
}

/// `0.5`, `Vec2::splat(0.5)`, `vec2(0.5, 0.5)`, `Vec2::new(0.5, 0.5)`.
fn is_half(a: &Analysis, id: ExprId) -> bool {
    if a.literal(id) == Some(0.5) {
        return true;
    }
    match a.kind(a.unparen(id)) {
        ExprKind::Call(name, args) if is_vector_constructor(name) && !args.is_empty() => {
            args.iter().all(|&x| a.literal(x) == Some(0.5))
        }
        _ => false,
    }
}

/// Is `id` already at pixel centers: a fragment position (or its x/y
/// components), or an integer index that already got `+ 0.5`?
fn carries_half(a: &Analysis, id: ExprId, depth: usize) -> Option<Label> {
    if depth > MAX_DEPTH {
        return None;
    }
    let id = a.unparen(id);
    match a.kind(id) {
        ExprKind::Cast(inner) => {
            // A conversion to an integer drops the half.
            if !a.f.exprs[id].ty.is_float() || a.f.exprs[*inner].ty.is_int() {
                return None;
            }
            carries_half(a, *inner, depth + 1)
        }
        ExprKind::Var(b) => {
            let binding = a.binding(*b);
            match binding.origin {
                Origin::Builtin(Builtin::FragPosition) => Some(Label {
                    span: binding.span,
                    message: format!(
                        "`{}` is the fragment position, already at pixel centers",
                        binding.name
                    ),
                }),
                _ => carries_half(a, a.let_init(*b)?, depth + 1),
            }
        }
        ExprKind::Field(base, comp) if matches!(comp.as_str(), "x" | "y" | "xy") => {
            carries_half(a, *base, depth + 1)
        }
        // glam's swizzle methods: `frag_coord.xy()`.
        ExprKind::Method(base, name, args) if args.is_empty() && name == "xy" => {
            carries_half(a, *base, depth + 1)
        }
        ExprKind::Binary(op @ (BinOp::Add | BinOp::Sub), l, r) => {
            if *op == BinOp::Add {
                for (x, h) in [(*l, *r), (*r, *l)] {
                    if is_half(a, h) && a.index(x).is_some() {
                        return Some(Label {
                            span: a.span(id),
                            message: format!("`{}` already is the pixel center", a.text(id)),
                        });
                    }
                }
            }
            // Whole-pixel steps keep a center a center.
            let whole = |x: ExprId| a.literal(x).is_some_and(|v| v.fract() == 0.0);
            if whole(*r) {
                carries_half(a, *l, depth + 1)
            } else if *op == BinOp::Add && whole(*l) {
                carries_half(a, *r, depth + 1)
            } else {
                None
            }
        }
        ExprKind::Call(name, args) if is_vector_constructor(name) && args.len() >= 2 => {
            let first = carries_half(a, args[0], depth + 1)?;
            for &arg in &args[1..2] {
                carries_half(a, arg, depth + 1)?;
            }
            Some(first)
        }
        _ => None,
    }
}

/// RTIOW v4's camera with v3's loop: `pixel00_loc` already holds half a
/// pixel delta, and `(i as f64 + 0.5) * pixel_delta_u` adds another.
fn base_carries_half(a: &Analysis, add: ExprId, base: ExprId) -> Option<Label> {
    a.index(base)?;
    let up = a.through_conversions(add);
    let p = a.f.parent(up)?;
    if !matches!(a.kind(p), ExprKind::Binary(BinOp::Mul, ..)) {
        return None;
    }
    let product = a.product_root(up);
    // The sum the scaled index is part of.
    let mut sum = a.through_conversions(product);
    while let Some(q) = a.f.parent(sum) {
        match a.kind(q) {
            ExprKind::Binary(BinOp::Add | BinOp::Sub, ..) | ExprKind::Paren(_) => sum = q,
            _ => break,
        }
    }
    let mut terms = Vec::new();
    sum_terms(a, sum, &mut terms, 0);
    for t in terms {
        if a.unparen(t) == a.unparen(product) {
            continue;
        }
        let ExprKind::Var(b) = a.kind(a.unparen(t)) else {
            continue;
        };
        let Some(init) = a.let_init(*b) else {
            continue;
        };
        let mut inner = Vec::new();
        sum_terms(a, init, &mut inner, 0);
        if inner.iter().any(|&it| is_half_scaled(a, it)) {
            let name = &a.binding(*b).name;
            return Some(Label {
                span: a.span(init),
                message: format!("`{name}` already includes half a pixel here"),
            });
        }
    }
    None
}

fn sum_terms(a: &Analysis, id: ExprId, out: &mut Vec<ExprId>, depth: usize) {
    let id = a.unparen(id);
    match a.kind(id) {
        ExprKind::Binary(BinOp::Add | BinOp::Sub, l, r) if depth < MAX_DEPTH => {
            sum_terms(a, *l, out, depth + 1);
            sum_terms(a, *r, out, depth + 1);
        }
        _ => out.push(id),
    }
}

/// `0.5 * (du + dv)`, `(du + dv) * 0.5`, `(du + dv) / 2.0`.
fn is_half_scaled(a: &Analysis, id: ExprId) -> bool {
    match a.kind(a.unparen(id)) {
        ExprKind::Binary(BinOp::Mul, l, r) => is_half(a, *l) || is_half(a, *r),
        ExprKind::Binary(BinOp::Div, _, r) => a.literal(*r) == Some(2.0),
        _ => false,
    }
}

/// `textureGather(…, (center + 0.5) / dims)`: a gather reads the 2×2
/// texels around a corner, so the corner is the point.
fn gathers_at(a: &Analysis, add: ExprId) -> bool {
    let mut id = add;
    while let Some(p) = a.f.parent(id) {
        match a.kind(p) {
            ExprKind::Paren(_)
            | ExprKind::Cast(_)
            | ExprKind::Binary(BinOp::Mul | BinOp::Div, ..) => id = p,
            ExprKind::Call(name, _) => return name.starts_with("textureGather"),
            _ => return false,
        }
    }
    false
}

/// The keys of every `c` in a `c - 0.5` of the function: `c - 0.5` next to
/// `c + 0.5` are the two edges of the pixel around its center, not a
/// second offset.
fn minus_half_keys(a: &Analysis) -> std::collections::HashSet<String> {
    a.f.ids()
        .filter_map(|id| match a.kind(id) {
            ExprKind::Binary(BinOp::Sub, l, r) if is_half(a, *r) => Some(twin_key(a, *l)),
            _ => None,
        })
        .collect()
}

/// What `c` is, for telling twins apart: a shadowing `c` is another value.
fn twin_key(a: &Analysis, id: ExprId) -> String {
    a.identity_key(id)
}

fn diagnostic(
    a: &Analysis,
    add: ExprId,
    base: ExprId,
    half: ExprId,
    evidence: Label,
    via_base: bool,
) -> Diagnostic {
    let base_text = a.text(base);
    let message = if via_base {
        format!(
            "`{}` gets a half-pixel offset on top of a base that already holds one",
            a.text(add)
        )
    } else {
        format!(
            "`{base_text}` is already at pixel centers; adding 0.5 again moves it to a pixel corner"
        )
    };
    let (bs, hs) = (a.span(base), a.span(half));
    let mut edit = Edit {
        span: if hs.start >= bs.end {
            Span::new(bs.end, hs.end)
        } else {
            Span::new(hs.start, bs.start)
        },
        replacement: String::new(),
    };
    // `(cx + 0.5) / w` becomes `cx / w`, not `(cx) / w`.
    if let Some(p) = a.f.parent(add) {
        let atomic = matches!(
            a.kind(base),
            ExprKind::Var(_)
                | ExprKind::Name(_)
                | ExprKind::Field(..)
                | ExprKind::Method(..)
                | ExprKind::Call(..)
                | ExprKind::Paren(_)
        );
        if atomic && matches!(a.kind(p), ExprKind::Paren(_)) {
            edit = Edit {
                span: a.span(p),
                replacement: base_text.to_string(),
            };
        }
    }
    Diagnostic::new(RULE.id, RULE.level, message, a.span(add))
        .with_primary_label("the second half-pixel offset")
        .with_label(evidence.span, evidence.message)
        .with_note(
            "pixel `i` has its center at `i + 0.5`; `i + 1.0` is the corner it shares with pixel `i + 1`, so every sample lands between four pixels",
        )
        .with_fix(Fix {
            message: "remove the second offset".into(),
            applicability: Applicability::Safe,
            edits: vec![edit],
        })
}
