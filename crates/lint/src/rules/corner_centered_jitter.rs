use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Applicability, Diagnostic, Edit, Fix, Level};
use crate::model::evidence::{is_vector_constructor, Analysis, Index, Term};
use crate::model::{BinOp, BindingId, ExprId, ExprKind};
use crate::source::Span;
use std::collections::HashSet;

pub const RULE: Rule = Rule {
    id: "corner-centered-jitter",
    level: Level::Warning,
    fix: FixAvailability::Safe,
    docs: include_str!("../../../../rules/corner-centered-jitter/README.md"),
    check,
};

const MAX_DEPTH: usize = 4;

/// A random offset: its mean, where it is written, and how to make its
/// mean 0.5 (the pixel center).
#[derive(Clone, Debug)]
struct Jitter {
    mean: f64,
    span: Span,
    edits: Option<Vec<Edit>>,
    /// `let`s the offset was reached through (the fix edits them).
    via: Vec<BindingId>,
}

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    for f in ctx.functions() {
        let a = ctx.analysis(f);
        let mut seen = HashSet::new();
        for id in f.ids() {
            if !is_chain_root(&a, id) {
                continue;
            }
            if let Some(d) = find(&a, id) {
                if seen.insert(d.primary.span) {
                    out.push(d);
                }
            }
        }
    }
    let findings = halfpixel_flow::query::corner_centered_jitter(ctx.flow, ctx.facts);
    super::flow::extend_uncovered(out, RULE.id, RULE.level, findings, ctx.source);
}

fn is_sum(a: &Analysis, id: ExprId) -> bool {
    matches!(a.kind(id), ExprKind::Binary(BinOp::Add | BinOp::Sub, ..))
        && !a.f.exprs[id].ty.is_int()
}

/// The outermost `+`/`-` of a sum (parentheses do not end a sum).
fn is_chain_root(a: &Analysis, id: ExprId) -> bool {
    if !is_sum(a, id) {
        return false;
    }
    let mut up = id;
    while let Some(p) = a.f.parent(up) {
        match a.kind(p) {
            ExprKind::Paren(_) | ExprKind::Neg(_) => up = p,
            _ => return !is_sum(a, p),
        }
    }
    true
}

fn find(a: &Analysis, root: ExprId) -> Option<Diagnostic> {
    let terms = a.additive_terms(root);
    let mut index: Option<(Index, ExprId)> = None;
    let mut rest = Vec::new();
    for t in &terms {
        if let Some(i) = a.index(t.expr) {
            if index.is_some() || t.sign < 0.0 {
                return None;
            }
            index = Some((i, t.expr));
        } else {
            rest.push(*t);
        }
    }
    let (index, index_term) = index?;
    let jitter = chain_jitter(a, &rest, 0)?;
    if jitter.mean.abs() > 1e-9 {
        return None;
    }
    let (extent_factor, extent_text) = normalized(a, root, &index, 0)?;
    Some(diagnostic(
        a,
        &index,
        index_term,
        &jitter,
        extent_factor,
        extent_text,
    ))
}

/// Where the sum `value` is divided by the index's extent, with no unknown
/// additive term after it (that term could carry the half): directly, or
/// through a `let` holding the sum.
fn normalized<'a>(
    a: &Analysis<'a>,
    value: ExprId,
    index: &Index,
    depth: usize,
) -> Option<(ExprId, &'a str)> {
    let up = a.through_conversions(value);
    if let Some(p) = a.f.parent(up) {
        if matches!(a.kind(p), ExprKind::Binary(BinOp::Mul | BinOp::Div, ..))
            && !a.f.exprs[p].ty.is_int()
        {
            let root = a.product_root(p);
            let factors = a.factors(root);
            if factors
                .num
                .iter()
                .filter(|&&n| a.extent(n).is_some())
                .count()
                > 0
            {
                // a resampling between grids: another rule's business
                return None;
            }
            for &d in &factors.den {
                let (inner, minus_one) = a.split_minus_one(d);
                if minus_one.is_some() {
                    continue;
                }
                if let Some(ext) = a.extent(inner) {
                    if a.extent_fits_index(index, &ext) && a.unknown_additive_term(root).is_none() {
                        return Some((d, a.text(ext.expr)));
                    }
                }
            }
            return None;
        }
    }
    if depth < 2 {
        if let Some(b) = a.let_bound_to(value) {
            for u in a.f.uses(b) {
                if let Some(found) = normalized(a, u, index, depth + 1) {
                    return Some(found);
                }
            }
        }
    }
    None
}

/// The jitter of a list of terms: exactly one random offset (added, not
/// subtracted) plus literals, nothing else.
fn chain_jitter(a: &Analysis, terms: &[Term], depth: usize) -> Option<Jitter> {
    if depth > MAX_DEPTH {
        return None;
    }
    let mut random: Option<Jitter> = None;
    let mut random_via = None;
    let mut literals = Vec::new();
    for t in terms {
        if let Some(v) = a.literal(t.expr) {
            literals.push((t, v * t.sign));
            continue;
        }
        let j = random_offset(a, t.expr, depth + 1)?;
        if random.is_some() || t.sign < 0.0 {
            return None;
        }
        let mut j = j;
        j.via.extend(t.via);
        random_via = t.via;
        random = Some(j);
    }
    let mut j = random?;
    let sum: f64 = literals.iter().map(|(_, v)| v).sum();
    let raw_mean = j.mean;
    j.mean += sum;
    if literals.is_empty() {
        return Some(j);
    }
    // The fix: drop a lone `- 0.5` that moves a `[0, 1)` sample onto the corner.
    let edits = match literals.as_slice() {
        [(t, v)] if (*v + 0.5).abs() < 1e-9 && (raw_mean - 0.5).abs() < 1e-9 => {
            remove_term(a, t.expr).map(|e| vec![e])
        }
        _ => None,
    };
    let lit = literals[0].0;
    let span = Span::new(
        j.span.start.min(a.span(lit.expr).start),
        j.span.end.max(a.span(lit.expr).end),
    );
    // A span across a `let` boundary is not one expression: keep the sample's.
    let span = if lit.via == random_via { span } else { j.span };
    if let Some(v) = lit.via {
        j.via.push(v);
    }
    j.edits = edits;
    j.span = span;
    Some(j)
}

/// A random offset term: a sample in a literal interval, a `let` holding a
/// jitter, a vector of jitters, or a component of one.
fn random_offset(a: &Analysis, id: ExprId, depth: usize) -> Option<Jitter> {
    if depth > MAX_DEPTH {
        return None;
    }
    if let Some(s) = a.random_sample(id) {
        let edits = match s.range {
            Some(r) if (s.lo + 0.5).abs() < 1e-9 && (s.hi - 0.5).abs() < 1e-9 => {
                let inclusive = matches!(
                    a.kind(r),
                    ExprKind::Range {
                        inclusive: true,
                        ..
                    }
                );
                Some(vec![Edit {
                    span: a.span(r),
                    replacement: if inclusive { "0.0..=1.0" } else { "0.0..1.0" }.into(),
                }])
            }
            _ => None,
        };
        return Some(Jitter {
            mean: s.mean(),
            span: a.span(s.expr),
            edits,
            via: Vec::new(),
        });
    }
    if let Some(s) = shader_random(a, id) {
        return Some(Jitter {
            mean: 0.5,
            span: a.span(s),
            edits: None,
            via: Vec::new(),
        });
    }
    let s = a.unparen(id);
    match a.kind(s) {
        ExprKind::Var(b) => {
            let init = a.let_init(*b)?;
            let mut j = random_offset(a, init, depth + 1)?;
            j.via.push(*b);
            Some(j)
        }
        ExprKind::Binary(BinOp::Add | BinOp::Sub, ..) => {
            chain_jitter(a, &a.additive_terms(s), depth + 1)
        }
        ExprKind::Call(name, args)
            if is_vector_constructor(name) && (2..=3).contains(&args.len()) =>
        {
            // `Vec2::new(rand() - 0.5, rand() - 0.5)`: every component jitters alike.
            let mut mean = None;
            let mut edits = Some(Vec::new());
            let mut via = Vec::new();
            for &arg in args {
                if a.literal(arg) == Some(0.0) && mean.is_some() {
                    continue; // `Vec3::new(rx, ry, 0.0)`
                }
                let j = chain_jitter(a, &a.additive_terms(arg), depth + 1)?;
                match mean {
                    None => mean = Some(j.mean),
                    Some(m) if (m - j.mean).abs() < 1e-9 => {}
                    Some(_) => return None,
                }
                match (&mut edits, j.edits) {
                    (Some(all), Some(e)) => all.extend(e),
                    _ => edits = None,
                }
                via.extend(j.via);
            }
            Some(Jitter {
                mean: mean?,
                span: a.span(s),
                edits,
                via,
            })
        }
        ExprKind::Field(base, comp) | ExprKind::Method(base, comp, _)
            if matches!(comp.as_str(), "x" | "y" | "z") =>
        {
            let k = match comp.as_str() {
                "x" => 0,
                "y" => 1,
                _ => 2,
            };
            let mut via = Vec::new();
            let mut base = a.unparen(*base);
            while let ExprKind::Var(b) = a.kind(base) {
                via.push(*b);
                base = a.unparen(a.let_init(*b)?);
            }
            let ExprKind::Call(name, args) = a.kind(base) else {
                return None;
            };
            if !is_vector_constructor(name) {
                return None;
            }
            let arg = *args.get(k)?;
            let mut j = chain_jitter(a, &a.additive_terms(arg), depth + 1)?;
            j.via.extend(via);
            Some(j)
        }
        _ => None,
    }
}

/// A shader's uniform random helper, which takes its state or a seed:
/// `rand(&state)`, `random_float(&seed)`, `rand_f32(&rng)`, `hash2(p)`,
/// `hash22(p)`. Only calls whose float type the front end knows (WGSL's
/// validator), and not samplers of other distributions (`random_in_unit_disk`,
/// `rand_normal`, `random_range`).
fn shader_random(a: &Analysis, id: ExprId) -> Option<ExprId> {
    let id = a.unparen(id);
    let ExprKind::Call(name, args) = a.kind(id) else {
        return None;
    };
    if args.is_empty() || !a.f.exprs[id].ty.is_float() || is_vector_constructor(name) {
        return None;
    }
    let name = name
        .rsplit("::")
        .next()
        .unwrap_or(name)
        .to_ascii_lowercase();
    let hash = name.strip_prefix("hash").is_some_and(|rest| {
        rest.chars()
            .all(|c| c.is_ascii_digit() || c == 'd' || c == 'f')
    });
    // `rand`, `rand2`, `randf`, `rand01`, `random_f32`, `pcg_f32`,
    // `xorshift_f32`, `next_float`: a uniform sample by its name.
    let head_len = name
        .find(|c: char| !c.is_ascii_alphabetic())
        .unwrap_or(name.len());
    let (head, rest) = name.split_at(head_len);
    let uniform_head = matches!(
        head,
        "rand" | "random" | "rnd" | "frand" | "randf" | "pcg" | "xorshift" | "rng"
    );
    let tail_ok =
        rest.is_empty() || rest.starts_with('_') || rest.chars().all(|c| c.is_ascii_digit());
    let random = ((uniform_head && tail_ok)
        || matches!(
            name.as_str(),
            "next_float" | "uniform_float" | "rand_float" | "rng_next" | "hash_f32"
        ))
        && !name.split('_').any(|w| {
            matches!(
                w,
                "in" | "on"
                    | "unit"
                    | "sphere"
                    | "disk"
                    | "disc"
                    | "hemisphere"
                    | "dir"
                    | "direction"
                    | "normal"
                    | "gauss"
                    | "gaussian"
                    | "cosine"
                    | "range"
                    | "int"
                    | "uint"
                    | "u32"
                    | "i32"
                    | "bool"
                    | "signed"
            )
        });
    (hash || random).then_some(id)
}

/// The edit that deletes the literal term `lit` with its operator.
fn remove_term(a: &Analysis, lit: ExprId) -> Option<Edit> {
    let p = a.f.parent(lit)?;
    let ExprKind::Binary(op, l, r) = a.kind(p) else {
        return None;
    };
    let (l, r) = (*l, *r);
    if r == lit {
        // `… - 0.5`: keep the left operand.
        let keep = a.unparen(l);
        // `(rand() - 0.5)` → `rand()`: the parentheses become useless.
        if let Some(gp) = a.f.parent(p) {
            if matches!(a.kind(gp), ExprKind::Paren(_))
                && matches!(
                    a.kind(keep),
                    ExprKind::Call(..) | ExprKind::Method(..) | ExprKind::Var(_)
                )
                && l == keep
            {
                return Some(Edit {
                    span: a.span(gp),
                    replacement: a.text(keep).to_string(),
                });
            }
        }
        return Some(Edit {
            span: Span::new(a.span(l).end, a.span(p).end),
            replacement: String::new(),
        });
    }
    if *op == BinOp::Add && l == lit {
        // `-0.5 + rand()`: keep the right operand.
        if let Some(gp) = a.f.parent(p) {
            if matches!(a.kind(gp), ExprKind::Paren(_))
                && matches!(
                    a.kind(r),
                    ExprKind::Call(..) | ExprKind::Method(..) | ExprKind::Var(_)
                )
            {
                return Some(Edit {
                    span: a.span(gp),
                    replacement: a.text(r).to_string(),
                });
            }
        }
        return Some(Edit {
            span: Span::new(a.span(p).start, a.span(r).start),
            replacement: String::new(),
        });
    }
    None
}

fn diagnostic(
    a: &Analysis,
    index: &Index,
    index_term: ExprId,
    j: &Jitter,
    extent_factor: ExprId,
    extent_text: &str,
) -> Diagnostic {
    let index_text = a.text(a.strip(index.expr));
    let message = format!(
        "random offset in `[-0.5, 0.5)` centers the samples of pixel `{index_text}` on its corner"
    );
    let mut d = Diagnostic::new(RULE.id, RULE.level, message, j.span)
        .with_primary_label("this offset has mean 0, not 0.5")
        .with_label(index.evidence.span, index.evidence.message.clone())
        .with_label(
            a.span(index_term),
            "added to the pixel index here, which has no center offset",
        )
        .with_label(
            a.span(extent_factor),
            format!("then divided by the extent `{extent_text}` here"),
        )
        .with_note(format!(
            "samples of pixel `{index_text}` cover `[{index_text} - 0.5, {index_text} + 0.5)` instead of `[{index_text}, {index_text} + 1)`: the image is shifted by half a pixel; `{index_text} + rand()` with `rand()` in `[0, 1)` is already centered"
        ));
    if let Some(edits) = &j.edits {
        if !edits.is_empty() {
            // A `let` used elsewhere too would change there as well.
            let shared = j.via.iter().any(|&b| a.f.uses(b).count() > 1);
            d = d.with_fix(Fix {
                message: "use an offset in `[0, 1)`, which is centered on the pixel".into(),
                applicability: if shared {
                    Applicability::Unsafe
                } else {
                    Applicability::Safe
                },
                edits: edits.clone(),
            });
        }
    }
    d
}
