use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Applicability, Diagnostic, Edit, Fix, Level};
use crate::model::evidence::{words, Analysis};
use crate::model::{BinOp, ExprId, ExprKind, Ty};
use crate::source::{Language, Span};

pub const RULE: Rule = Rule {
    id: "signed-remainder-wrap",
    level: Level::Warning,
    fix: FixAvailability::Safe,
    docs: include_str!("../../../../rules/signed-remainder-wrap/README.md"),
    check,
};

/// Why the dividend can be negative, and where that shows.
struct Negative {
    span: Span,
    message: String,
}

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    for f in ctx.functions() {
        let a = ctx.analysis(f);
        let zero_tests = std::cell::OnceCell::new();
        for id in f.ids() {
            let (dividend, modulus, assign) = match a.kind(id) {
                ExprKind::Binary(BinOp::Rem, l, r) => (*l, *r, false),
                ExprKind::Assign(BinOp::Rem, l, r) => (*l, *r, true),
                _ => continue,
            };
            let Some(ty) = dividend_type(&a, dividend) else {
                continue;
            };
            let float = ty.is_float();
            let Some(modulus_text) = modulus_evidence(&a, modulus, float) else {
                continue;
            };
            if !assign && (is_divisibility_test(&a, id) || is_inside_euclid_idiom(&a, id, modulus))
            {
                continue;
            }
            let Some(neg) = negative_evidence(&a, dividend, modulus, float, assign) else {
                continue;
            };
            if guarded_against_negative(&a, dividend, zero_tests.get_or_init(|| zero_tested(&a)))
                || result_sign_tested(&a, id)
            {
                continue;
            }
            out.push(diagnostic(
                &a,
                a.language(),
                id,
                dividend,
                modulus,
                assign,
                ty,
                &modulus_text,
                neg,
            ));
        }
    }
    let findings = halfpixel_flow::query::signed_remainder_wrap(ctx.flow, ctx.facts);
    super::flow::extend_uncovered(out, RULE.id, RULE.level, findings, ctx.source);
}

/// The dividend's type when it is signed or float. Rust has no mixed
/// arithmetic, so one signed term makes the whole sum signed (the front end
/// guesses unsuffixed integer literals as unsigned, so they do not count).
fn dividend_type(a: &Analysis, dividend: ExprId) -> Option<Ty> {
    let ty = a.f.exprs[dividend].ty;
    if ty.is_float() || ty.is_signed_int() {
        return Some(ty);
    }
    let mut ts = Vec::new();
    terms(a, dividend, false, &mut ts, 0);
    ts.iter()
        .map(|&(t, _)| (t, a.f.exprs[t].ty))
        .find(|&(t, tty)| tty.is_signed_int() && a.literal(t).is_none())
        .map(|(_, tty)| Ty {
            scalar: tty.scalar,
            width: ty.width.max(tty.width),
        })
}

const SIZE_WORDS: &[&str] = &[
    "width",
    "w",
    "height",
    "h",
    "size",
    "dim",
    "dims",
    "dimensions",
    "extent",
    "resolution",
    "cols",
    "rows",
    "nx",
    "ny",
];

/// Things a coordinate is wrapped around: a grid, a tile map, a chunk.
const GRID_WORDS: &[&str] = &[
    "tile", "tiles", "chunk", "map", "grid", "world", "atlas", "texture", "tex", "image", "img",
    "screen", "canvas", "board", "level", "frame", "sheet",
];

/// The modulus is a pixel extent, or a tile map's or chunk's size.
fn modulus_evidence(a: &Analysis, m: ExprId, float: bool) -> Option<String> {
    let s = a.strip(m);
    if let Some(v) = a.literal(s) {
        // Integer literals are parity checks and patterns (`% 2`, `% 7`);
        // `% 1.0` is a float texture wrap.
        return (float && v == 1.0).then(|| a.text(m).to_string());
    }
    if float {
        return None;
    }
    if a.extent(s).is_some() {
        return Some(a.text(m).to_string());
    }
    let name = match a.kind(s) {
        ExprKind::Var(b) => a.binding(*b).name.clone(),
        ExprKind::Name(n) => n.rsplit("::").next().unwrap_or(n).to_string(),
        ExprKind::Field(_, n) => n.clone(),
        ExprKind::Method(_, n, args) if args.is_empty() => n.clone(),
        _ => return None,
    };
    let ws = words(&name);
    let last = ws.last()?.as_str();
    let gridish = ws.iter().any(|w| GRID_WORDS.contains(&w.as_str()));
    if (SIZE_WORDS.contains(&last) && gridish) || (ws.len() == 1 && (last == "chunk")) {
        return Some(a.text(m).to_string());
    }
    None
}

/// `(x - x0) % spacing == 0`: the sign of the remainder does not matter.
fn is_divisibility_test(a: &Analysis, id: ExprId) -> bool {
    let up = a.through_conversions(id);
    match a.f.parent(up).map(|p| a.kind(p)) {
        Some(ExprKind::Binary(BinOp::Eq | BinOp::Ne, l, r)) => {
            let other = if *l == up { *r } else { *l };
            a.is_literal(other, 0.0)
        }
        _ => false,
    }
}

/// `((x % w) + w) % w`: the hand-written Euclidean remainder.
fn is_inside_euclid_idiom(a: &Analysis, id: ExprId, m: ExprId) -> bool {
    let key = a.key(m);
    let up = a.through_conversions(id);
    let Some(p) = a.f.parent(up) else {
        return false;
    };
    let ExprKind::Binary(BinOp::Add, l, r) = a.kind(p) else {
        return false;
    };
    let other = if *l == up { *r } else { *l };
    if a.key(other) != key {
        return false;
    }
    let p = a.through_conversions(p);
    matches!(a.f.parent(p).map(|q| a.kind(q)), Some(ExprKind::Binary(BinOp::Rem, l, _)) if a.unparen(*l) == a.unparen(p) || *l == p)
}

/// The terms of a sum, each with whether it is subtracted.
fn terms(a: &Analysis, id: ExprId, negated: bool, out: &mut Vec<(ExprId, bool)>, depth: usize) {
    let id = a.unparen(id);
    match a.kind(id) {
        ExprKind::Binary(BinOp::Add, l, r) if depth < 8 => {
            terms(a, *l, negated, out, depth + 1);
            terms(a, *r, negated, out, depth + 1);
        }
        ExprKind::Binary(BinOp::Sub, l, r) if depth < 8 => {
            terms(a, *l, negated, out, depth + 1);
            terms(a, *r, !negated, out, depth + 1);
        }
        ExprKind::Neg(inner) if depth < 8 => terms(a, *inner, !negated, out, depth + 1),
        _ => out.push((id, negated)),
    }
}

fn negative_evidence(
    a: &Analysis,
    dividend: ExprId,
    modulus: ExprId,
    float: bool,
    assign: bool,
) -> Option<Negative> {
    // `let nx = x + dx; nx % width`: look at what the binding holds.
    let dividend = match a.kind(a.unparen(dividend)) {
        ExprKind::Var(b) if !assign => a.let_init(*b).unwrap_or(dividend),
        _ => dividend,
    };
    let mut ts = Vec::new();
    terms(a, dividend, false, &mut ts, 0);
    let key = a.key(modulus);
    // `(x + w - 1) % w`: the extent is added first so the sum stays positive.
    if ts.iter().any(|&(t, neg)| !neg && a.key(t) == key) {
        return None;
    }
    if float && !mentions_coordinate(a, dividend) {
        return None;
    }
    if ts.len() > 1 {
        for &(t, neg) in &ts {
            let lit = a.literal(t);
            if neg && lit.is_none_or(|v| v > 0.0) {
                return Some(Negative {
                    span: a.span(t),
                    message: format!("`{}` is subtracted here", a.text(t)),
                });
            }
            if !neg && lit.is_some_and(|v| v < 0.0) {
                return Some(Negative {
                    span: a.span(t),
                    message: format!("`{}` is a negative offset", a.text(t)),
                });
            }
        }
        if !float {
            for &(t, neg) in &ts {
                if !neg && a.literal(t).is_none() && a.f.exprs[t].ty.is_signed_int() {
                    if let Some(name) = var_name(a, t) {
                        if is_offset_name(&name) {
                            return Some(Negative {
                                span: a.span(t),
                                message: format!("`{name}` is a signed offset"),
                            });
                        }
                    }
                }
            }
        }
        return None;
    }
    let (t, neg) = ts[0];
    if neg {
        return Some(Negative {
            span: a.span(t),
            message: format!("`-{}` is negated here", a.text(t)),
        });
    }
    if float {
        return None;
    }
    // A bare signed coordinate: a tile or world coordinate that can be
    // left of or above the origin.
    let name = var_name(a, t)?;
    if !is_coordinate_name(&name) {
        return None;
    }
    let _ = assign;
    let span = match a.kind(a.strip(t)) {
        ExprKind::Var(b) => a.binding(*b).span,
        _ => a.span(t),
    };
    Some(Negative {
        span,
        message: format!("`{name}` is a signed coordinate"),
    })
}

/// `while tx < 0 { tx += w }` or `if x + dx >= 0`: the function compares the
/// dividend (or one of its terms) with zero, so it handles negatives itself.
fn guarded_against_negative(
    a: &Analysis,
    dividend: ExprId,
    zero_tested: &std::collections::HashSet<String>,
) -> bool {
    let mut ts = Vec::new();
    terms(a, dividend, false, &mut ts, 0);
    ts.iter()
        .filter(|&&(t, _)| a.literal(t).is_none())
        .map(|&(t, _)| a.key(t))
        .chain(std::iter::once(a.key(dividend)))
        .any(|k| zero_tested.contains(&k))
}

/// The keys of every value the function compares with zero (`<`, `<=`,
/// `>`, `>=`), once per function.
fn zero_tested(a: &Analysis) -> std::collections::HashSet<String> {
    let mut out = std::collections::HashSet::new();
    for id in a.f.ids() {
        if let ExprKind::Binary(BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge, l, r) = a.kind(id) {
            if a.is_literal(*r, 0.0) {
                out.insert(a.key(*l));
            }
            if a.is_literal(*l, 0.0) {
                out.insert(a.key(*r));
            }
        }
    }
    out
}

/// `let mut r = x % w; if r < 0 { r += w; }`: the negative remainder is
/// corrected by hand.
fn result_sign_tested(a: &Analysis, rem: ExprId) -> bool {
    let up = a.through_conversions(rem);
    a.lets_initialized_with(up)
        .iter()
        .any(|&b| a.sign_tested(b))
}

fn var_name(a: &Analysis, id: ExprId) -> Option<String> {
    match a.kind(a.strip(id)) {
        ExprKind::Var(b) => Some(a.binding(*b).name.clone()),
        ExprKind::Field(_, n) => Some(n.clone()),
        _ => None,
    }
}

fn is_offset_name(name: &str) -> bool {
    let ws = words(name);
    ws.iter().any(|w| {
        matches!(
            w.as_str(),
            "dx" | "dy"
                | "dz"
                | "d"
                | "delta"
                | "offset"
                | "off"
                | "shift"
                | "scroll"
                | "step"
                | "dir"
                | "direction"
                | "vel"
                | "velocity"
                | "move"
                | "ox"
                | "oy"
                | "kx"
                | "ky"
        )
    })
}

fn is_coordinate_name(name: &str) -> bool {
    let ws = words(name);
    let Some(last) = ws.last() else {
        return false;
    };
    matches!(
        last.as_str(),
        "x" | "y" | "z" | "px" | "py" | "ix" | "iy" | "tx" | "ty" | "col" | "row" | "column"
    )
}

fn mentions_coordinate(a: &Analysis, id: ExprId) -> bool {
    let mut stack = vec![id];
    while let Some(e) = stack.pop() {
        if let Some(name) = var_name(a, e) {
            let ws = words(&name);
            if ws.iter().any(|w| {
                matches!(
                    w.as_str(),
                    "u" | "v" | "uv" | "s" | "t" | "x" | "y" | "tex" | "texcoord" | "coord"
                )
            }) {
                return true;
            }
        }
        stack.extend(a.f.children(e));
    }
    false
}

#[allow(clippy::too_many_arguments)]
fn diagnostic(
    a: &Analysis,
    lang: Language,
    id: ExprId,
    dividend: ExprId,
    modulus: ExprId,
    assign: bool,
    ty: Ty,
    modulus_text: &str,
    neg: Negative,
) -> Diagnostic {
    let dividend_text = a.text(dividend);
    let message = format!(
        "`%` keeps the sign of `{dividend_text}`, which can be negative, so it does not wrap it into `0..{modulus_text}`"
    );
    let example = if ty.is_float() {
        "`-0.25 % 1.0` is -0.25, not 0.75".to_string()
    } else {
        format!("`-1 % {modulus_text}` is -1, not `{modulus_text} - 1`")
    };
    let mut d = Diagnostic::new(RULE.id, RULE.level, message, a.span(id))
        .with_primary_label("the remainder is negative for a negative dividend")
        .with_label(neg.span, neg.message)
        .with_label(
            a.span(modulus),
            format!("wrapped around `{modulus_text}` here"),
        )
        .with_note(format!(
            "{example}; a wrapped coordinate needs the Euclidean remainder"
        ));
    if let Some(fix) = fix(a, lang, id, dividend, modulus, assign, ty) {
        d = d.with_fix(fix);
    }
    d
}

fn fix(
    a: &Analysis,
    lang: Language,
    id: ExprId,
    dividend: ExprId,
    modulus: ExprId,
    assign: bool,
    ty: Ty,
) -> Option<Fix> {
    let mty = a.f.exprs[modulus].ty;
    // glam's `IVec2::rem_euclid` takes a vector: `v % 4` has no direct twin.
    if ty.width > 1 && mty.width != ty.width {
        return None;
    }
    let dtext = a.text(dividend);
    let mtext = a.text(a.unparen(modulus));
    let atomic = |e: ExprId| {
        matches!(
            a.kind(e),
            ExprKind::Var(_)
                | ExprKind::Name(_)
                | ExprKind::Field(..)
                | ExprKind::Method(..)
                | ExprKind::Call(..)
                | ExprKind::Paren(_)
                | ExprKind::Index(..)
        )
    };
    let replacement = match lang {
        Language::Rust => {
            let recv = if atomic(dividend) {
                dtext.to_string()
            } else {
                format!("({dtext})")
            };
            let call = format!("{recv}.rem_euclid({mtext})");
            if assign {
                format!("{dtext} = {call}")
            } else {
                call
            }
        }
        Language::Wgsl => {
            // WGSL conversions are calls (`i32(x)`): they need no parentheses.
            let wgsl_atomic = |e: ExprId| {
                atomic(e) || matches!(a.kind(e), ExprKind::Cast(_) | ExprKind::Lit { .. })
            };
            let d = if wgsl_atomic(dividend) {
                dtext.to_string()
            } else {
                format!("({dtext})")
            };
            let m = if wgsl_atomic(a.unparen(modulus)) {
                mtext.to_string()
            } else {
                format!("({mtext})")
            };
            let value = if ty.is_float() && a.literal(modulus) == Some(1.0) {
                format!("fract({})", a.text(a.unparen(dividend)))
            } else {
                format!("(({d} % {m}) + {m}) % {m}")
            };
            // Inside an operator the sum needs parentheses; as a `let`'s
            // value or a call's argument it does not.
            let nested = a.f.parent(id).is_some_and(|p| {
                matches!(
                    a.kind(p),
                    ExprKind::Binary(..)
                        | ExprKind::Neg(_)
                        | ExprKind::Field(..)
                        | ExprKind::Index(..)
                        | ExprKind::Method(..)
                )
            });
            if assign {
                format!("{dtext} = {value}")
            } else if (ty.is_float() && a.literal(modulus) == Some(1.0)) || !nested {
                value
            } else {
                format!("({value})")
            }
        }
    };
    Some(Fix {
        message: "use the Euclidean remainder".into(),
        applicability: Applicability::Safe,
        edits: vec![Edit {
            span: a.span(id),
            replacement,
        }],
    })
}
