use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Applicability, Diagnostic, Edit, Fix, Level};
use crate::model::evidence::{words, Analysis, Index};
use crate::model::{BinOp, ExprId, ExprKind, Origin};

pub const RULE: Rule = Rule {
    id: "integer-division-before-cast",
    level: Level::Warning,
    fix: FixAvailability::Safe,
    docs: include_str!("../../../../rules/integer-division-before-cast/README.md"),
    check,
};

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    for f in ctx.functions() {
        let a = ctx.analysis(f);
        let remainders = std::cell::OnceCell::new();
        for cast in f.ids() {
            let ExprKind::Cast(inner) = a.kind(cast) else {
                continue;
            };
            if !f.exprs[cast].ty.is_float() {
                continue;
            }
            let div = a.unparen(*inner);
            let ExprKind::Binary(BinOp::Div, num, den) = a.kind(div) else {
                continue;
            };
            let (num, den) = (*num, *den);
            // Rust and WGSL have no mixed arithmetic: an integer numerator
            // (or an integer quotient) means an integer division.
            if !(f.exprs[num].ty.is_int() || f.exprs[div].ty.is_int())
                || f.exprs[den].ty.is_float()
                || f.exprs[num].ty.is_float()
            {
                continue;
            }
            let Some(index) = a.index(num).or_else(|| behind_reference(&a, num)) else {
                continue;
            };
            let (den_inner, minus_one) = a.split_minus_one(den);
            let Some(extent) = a.extent(den_inner) else {
                continue;
            };
            if !a.extent_matches(&index, &extent)
                || !plain_axis_index(&a, &index)
                || remainders
                    .get_or_init(|| remainder_keys(&a))
                    .contains(&(a.key(num), a.key(den)))
            {
                continue;
            }
            out.push(diagnostic(
                &a, cast, *inner, div, num, den, &index, minus_one,
            ));
        }
    }
}

/// `*r` with `r = &x` (or `r` itself an index): the index a dereference
/// reads. The fix keeps the `*` (it rewrites the operands' text whole).
fn behind_reference(a: &Analysis, num: ExprId) -> Option<Index> {
    let ExprKind::Deref(r) = a.kind(a.unparen(num)) else {
        return None;
    };
    let mut r = a.unparen(*r);
    if let ExprKind::Var(b) = a.kind(r) {
        if let Some(init) = a.let_init(*b) {
            r = a.unparen(init);
        }
    }
    match a.kind(r) {
        ExprKind::Ref(x) => a.index(*x),
        _ => a.index(r),
    }
}

/// The `(n, w)` of every `n % w` in the function. `n / w` beside `n % w`
/// splits a linear index into a row and a column (`gid.x / width`,
/// `gid.x % width`): that integer division is deliberate.
fn remainder_keys(a: &Analysis) -> std::collections::HashSet<(String, String)> {
    a.f.ids()
        .filter_map(|id| match a.kind(id) {
            ExprKind::Binary(BinOp::Rem, l, r) => Some((a.key(*l), a.key(*r))),
            _ => None,
        })
        .collect()
}

/// A linear index (`i` over a flat buffer, divided by `width` to get a row)
/// is a deliberate integer division. Only an index that runs over the very
/// extent it is divided by, or one whose name says it is a coordinate along
/// an axis, counts.
fn plain_axis_index(a: &Analysis, index: &Index) -> bool {
    if index.extent.is_some() {
        // `extent_matches` already compared the loop bound with the divisor.
        return true;
    }
    let Some(b) = a.index_binding(index.expr) else {
        return false;
    };
    let binding = a.binding(b);
    if matches!(
        binding.origin,
        Origin::Builtin(_) | Origin::PixelCoord { .. } | Origin::FromFn { .. }
    ) {
        return true;
    }
    let ws = words(&binding.name);
    !ws.iter().any(|w| {
        matches!(
            w.as_str(),
            "i" | "j" | "k" | "n" | "idx" | "index" | "offset" | "linear" | "flat"
        )
    })
}

#[allow(clippy::too_many_arguments)]
fn diagnostic(
    a: &Analysis,
    cast: ExprId,
    inner: ExprId,
    div: ExprId,
    num: ExprId,
    den: ExprId,
    index: &Index,
    minus_one: Option<ExprId>,
) -> Diagnostic {
    let num_text = a.text(num);
    let den_text = a.text(den);
    let message = format!(
        "`{num_text} / {den_text}` is an integer division, truncated before the conversion to float"
    );
    let mut d = Diagnostic::new(RULE.id, RULE.level, message, a.span(cast))
        .with_primary_label("the quotient is truncated to an integer first")
        .with_label(index.evidence.span, index.evidence.message.clone())
        .with_label(a.span(den), format!("`{den_text}` is an integer extent"));
    let parameter = a.is_parameter_index(index);
    let note = if minus_one.is_some() {
        format!(
            "for every pixel but the last, `{num_text} / {den_text}` is 0; the mapping collapses to a single value"
        )
    } else if parameter {
        format!(
            "if `{num_text}` is a pixel of an image `{den_text}` wide, it is less than `{den_text}`, so `{num_text} / {den_text}` is 0"
        )
    } else {
        format!(
            "for every pixel `{num_text}` is less than `{den_text}`, so `{num_text} / {den_text}` is 0"
        )
    };
    d = d.with_note(note);
    // A parameter is not bounded by the extent here: its quotient may be
    // meant (a room or screen index), so the fix is not certain.
    let applicability = if parameter {
        Applicability::Unsafe
    } else {
        Applicability::Safe
    };
    if let Some(edits) = fix_edits(a, cast, inner, div, num, den) {
        d = d.with_fix(Fix {
            message: "convert both operands before dividing".into(),
            applicability,
            edits,
        });
    }
    d
}

/// Replaces `(x / w) as f32` with `x as f32 / w as f32` (and `f32::from(x / w)`
/// with `f32::from(x) / f32::from(w)`): the conversion's own text around its
/// operand is reused for both operands.
fn fix_edits(
    a: &Analysis,
    cast: ExprId,
    inner: ExprId,
    div: ExprId,
    num: ExprId,
    den: ExprId,
) -> Option<Vec<Edit>> {
    let src = &a.src.text;
    let cs = a.span(cast);
    let is = a.span(inner);
    if is.start < cs.start || is.end > cs.end {
        return None;
    }
    let prefix = &src[cs.start..is.start];
    let suffix = &src[is.end..cs.end];
    // Only plain conversions: `… as T`, `T::from(…)`, `T(…)`.
    let is_as = prefix.is_empty() && suffix.trim_start().starts_with("as ");
    let is_call = prefix.ends_with('(') && suffix == ")";
    let is_method = prefix.is_empty() && suffix.starts_with('.') && suffix.ends_with("()");
    if !(is_as || is_call || is_method) {
        return None;
    }
    // Parentheses between the conversion and the division (`((x / w)) as f32`)
    // are fine; anything else is not a plain `(x / w)`.
    if a.unparen(inner) != div {
        return None;
    }
    let operand = |id: ExprId| -> String {
        let id = if is_call { a.unparen(id) } else { id };
        let text = a.text(id);
        if (is_as || is_method) && !a.is_atom(id) {
            format!("{prefix}({text}){suffix}")
        } else {
            format!("{prefix}{text}{suffix}")
        }
    };
    let mut replacement = format!("{} / {}", operand(num), operand(den));
    if needs_parens(a, cast) {
        replacement = format!("({replacement})");
    }
    Some(vec![Edit {
        span: cs,
        replacement,
    }])
}

/// Whether `a / b` in place of the conversion `cast` would bind differently.
fn needs_parens(a: &Analysis, cast: ExprId) -> bool {
    let Some(p) = a.f.parent(cast) else {
        return false;
    };
    match a.kind(p) {
        ExprKind::Paren(_) | ExprKind::Other(_) | ExprKind::Call(..) | ExprKind::Closure(..) => {
            false
        }
        ExprKind::Method(recv, _, _) => *recv == cast,
        ExprKind::Binary(BinOp::Add | BinOp::Sub | BinOp::Mul, ..) => false,
        ExprKind::Binary(BinOp::Div, l, _) => *l != cast,
        ExprKind::Assign(_, _, r) => *r != cast,
        _ => true,
    }
}
