use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Applicability, Diagnostic, Edit, Fix, Level};
use crate::model::evidence::{
    apply_chain, is_vector_constructor, words, Analysis, Axis, Extent, Index,
};
use crate::model::{BinOp, ExprId, ExprKind};
use std::collections::HashSet;

pub const RULE: Rule = Rule {
    id: "corner-aligned-extent",
    level: Level::Warning,
    fix: FixAvailability::Unsafe,
    docs: include_str!("../../../../rules/corner-aligned-extent/README.md"),
    check,
};

/// The numerator factor holding the pixel index.
struct IndexFactor {
    factor: ExprId,
    index: Index,
    /// The factor is the bare index (no `+ 0.5`, no jitter): the fix adds `+ 0.5`.
    bare: bool,
}

/// A denominator factor that is `extent - 1`.
struct MinusOne {
    factor: ExprId,
    extent: Extent,
    /// The edits that turn `extent - 1` into `extent`.
    edits: Vec<Edit>,
}

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    for f in ctx.functions() {
        let a = ctx.analysis(f);
        let mut roots = HashSet::new();
        let mut seen = HashSet::new();
        for id in f.ids() {
            if !matches!(a.kind(id), ExprKind::Binary(BinOp::Mul | BinOp::Div, ..))
                || f.exprs[id].ty.is_int()
            {
                continue;
            }
            let root = a.product_root(id);
            if !roots.insert(root) {
                continue;
            }
            if let Some((key, d)) = find(&a, root) {
                // A mapping reached through a `let` of a product is found
                // again at every use of that `let`: report it once.
                if seen.insert(key) {
                    out.push(d);
                }
            }
        }
    }
}

fn find(a: &Analysis, root: ExprId) -> Option<((ExprId, ExprId), Diagnostic)> {
    let factors = a.factors(root);
    let mut found = None;
    for &n in &factors.num {
        if let Some(ix) = index_factor(a, n) {
            if found.is_some() {
                return None;
            }
            found = Some(ix);
        }
    }
    let ix = found?;
    let m1 = factors
        .den
        .iter()
        .find_map(|&d| minus_one(a, d, &ix.index))?;
    // `x * (src_w - 1) / (dst_w - 1)` is the deliberate align-corners
    // resampling mode; any other extent in the numerator is a mapping
    // between grids this rule does not judge.
    let other_extent = factors.num.iter().any(|&n| {
        n != ix.factor && (a.extent(n).is_some() || a.extent(a.split_minus_one(n).0).is_some())
    });
    if other_extent {
        return None;
    }
    if a.index_binding(ix.index.expr)
        .is_some_and(|b| a.plots_graph(root, b))
    {
        return None;
    }
    Some(((ix.factor, m1.factor), diagnostic(a, root, &ix, &m1)))
}

/// `x as f32`, `(x as f32 + rand())`, `(x as f32 + 0.5)`, `fx` with
/// `let fx = x as f32 + jitter;`: one pixel index plus literals and random
/// samples, nothing else.
fn index_factor(a: &Analysis, n: ExprId) -> Option<IndexFactor> {
    if let Some(index) = a.index(n) {
        return Some(IndexFactor {
            factor: n,
            index,
            bare: true,
        });
    }
    let terms = a.additive_terms(n);
    if terms.len() < 2 {
        return None;
    }
    let mut index = None;
    for t in &terms {
        if let Some(i) = a.index(t.expr) {
            if index.is_some() || t.sign < 0.0 {
                return None;
            }
            index = Some(i);
        } else if a.literal(t.expr).is_none() && !is_random(a, t.expr, 0) {
            return None;
        }
    }
    Some(IndexFactor {
        factor: n,
        index: index?,
        bare: false,
    })
}

/// A random sample, directly, through a `let`, or a component of a vector of them.
fn is_random(a: &Analysis, id: ExprId, depth: usize) -> bool {
    if depth > 4 {
        return false;
    }
    if a.random_sample(id).is_some() {
        return true;
    }
    let s = a.unparen(id);
    match a.kind(s) {
        ExprKind::Var(b) => a
            .let_init(*b)
            .is_some_and(|init| is_jitter(a, init, depth + 1)),
        ExprKind::Field(base, comp) | ExprKind::Method(base, comp, _)
            if matches!(comp.as_str(), "x" | "y" | "z") =>
        {
            let base = a.resolve(*base);
            match a.kind(base) {
                ExprKind::Call(name, args) if is_vector_constructor(name) => {
                    let k = match comp.as_str() {
                        "x" => 0,
                        "y" => 1,
                        _ => 2,
                    };
                    args.get(k).is_some_and(|&arg| is_jitter(a, arg, depth + 1))
                }
                _ => false,
            }
        }
        _ => false,
    }
}

/// A sum of random samples and literals (at least one sample).
fn is_jitter(a: &Analysis, id: ExprId, depth: usize) -> bool {
    let terms = a.additive_terms(id);
    let mut any = false;
    for t in &terms {
        if is_random(a, t.expr, depth + 1) {
            any = true;
        } else if a.literal(t.expr).is_none() {
            return false;
        }
    }
    any
}

/// Is the denominator factor `d` the index's extent minus one?
fn minus_one(a: &Analysis, d: ExprId, index: &Index) -> Option<MinusOne> {
    let s = a.strip(d);
    if let ExprKind::Call(name, args) = a.kind(s) {
        if is_vector_constructor(name) && (2..=3).contains(&args.len()) && index.width > 1 {
            let mut edits = Vec::new();
            let mut first = None;
            for &arg in args {
                let m = minus_one(a, arg, index)?;
                edits.extend(m.edits);
                first.get_or_insert(m.extent);
            }
            return Some(MinusOne {
                factor: d,
                extent: first?,
                edits,
            });
        }
    }
    let (e, edits) = match a.kind(s) {
        ExprKind::Binary(BinOp::Sub, e, one) if is_one(a, *one) => {
            (*e, vec![drop_minus_one(a, s, *e)])
        }
        ExprKind::Var(b) => {
            // `let wm1 = w - 1;` … `x / wm1 as f32`: replace the use, not the let.
            let declared = a.unparen(a.let_init(*b)?);
            let init = a.strip(declared);
            let ExprKind::Binary(BinOp::Sub, e, one) = a.kind(init) else {
                return None;
            };
            if !is_one(a, *one) {
                return None;
            }
            // `let wm1 = (w - 1) as f32;`: the use needs the conversion too.
            let edits = if a.is_atom(*e) && declared == init {
                vec![Edit {
                    span: a.span(s),
                    replacement: a.text(*e).to_string(),
                }]
            } else {
                Vec::new()
            };
            (*e, edits)
        }
        _ => return None,
    };
    let extent = a.extent(e)?;
    if !a.extent_fits_index(index, &extent) || !generic_extent_plausible(a, index, &extent) {
        return None;
    }
    Some(MinusOne {
        factor: d,
        extent,
        edits,
    })
}

/// A generic extent (`size`, `dims`, `res`) divides a scalar index only when
/// the index is plainly a pixel coordinate (`x`, `py`, `col`), not a counter
/// `i` over a lookup table.
fn generic_extent_plausible(a: &Analysis, index: &Index, extent: &Extent) -> bool {
    if extent.axis != Axis::Any || index.width > 1 {
        return true;
    }
    let stripped = a.strip(index.expr);
    let text = a.text(stripped);
    a.is_pixel_index_named(text, a.span(stripped))
        && !matches!(words(text).last().map(|s| s.as_str()), Some("i" | "j"))
}

fn is_one(a: &Analysis, id: ExprId) -> bool {
    if a.is_literal(id, 1.0) {
        return true;
    }
    match a.kind(a.unparen(id)) {
        ExprKind::Name(n) => n.ends_with("::ONE"),
        // WGSL `vec2<u32>(1u)`, `vec2(1u, 1u)`, glam `UVec2::splat(1)`.
        ExprKind::Call(name, args) if is_vector_constructor(name) && !args.is_empty() => {
            args.iter().all(|&x| a.is_literal(x, 1.0))
        }
        _ => false,
    }
}

/// Replaces `E - 1` by `E`, dropping the parentheses around it where the
/// result reads cleanly (`(w - 1) as f32` → `w as f32`).
fn drop_minus_one(a: &Analysis, sub: ExprId, e: ExprId) -> Edit {
    let text = a.text(e).to_string();
    if let Some(p) = a.f.parent(sub) {
        if matches!(a.kind(p), ExprKind::Paren(_)) {
            let clean = a.is_atom(e)
                || (matches!(a.kind(e), ExprKind::Cast(_))
                    && a.f.parent(p).is_some_and(|gp| {
                        matches!(a.kind(gp), ExprKind::Binary(BinOp::Mul | BinOp::Div, ..))
                    }));
            if clean {
                return Edit {
                    span: a.span(p),
                    replacement: text,
                };
            }
        }
    }
    Edit {
        span: a.span(sub),
        replacement: text,
    }
}

fn diagnostic(a: &Analysis, root: ExprId, ix: &IndexFactor, m1: &MinusOne) -> Diagnostic {
    let index_text = a.text(a.strip(ix.index.expr));
    let extent_text = a.text(m1.extent.expr);
    let message = if ix.index.width > 1 {
        format!("pixel position `{index_text}` is divided by its extent minus one")
    } else {
        format!(
            "pixel index `{index_text}` is divided by `{extent_text} - 1` instead of `{extent_text}`"
        )
    };
    let ext_label = if ix.index.width > 1 {
        "the extent minus one maps the first and last pixel centers to the edges".to_string()
    } else {
        format!("`{extent_text} - 1` maps the first and last pixel centers to the edges")
    };
    // A divisor reached through a `let` (`let inv_w = 1.0 / (w - 1) as f32;`)
    // is shown as evidence; the finding sits on the mapping itself.
    let den_span = a.span(m1.factor);
    let inline = a.span(root).contains(den_span);
    let mut d = if inline {
        Diagnostic::new(RULE.id, RULE.level, message, den_span).with_primary_label(ext_label)
    } else {
        Diagnostic::new(RULE.id, RULE.level, message, a.span(root))
            .with_primary_label("the pixel index is normalized here")
            .with_label(den_span, ext_label)
    };
    d = d.with_label(ix.index.evidence.span, ix.index.evidence.message.clone());
    if inline && (ix.factor != ix.index.expr || !ix.bare) {
        d = d.with_label(a.span(ix.factor), "the pixel index is normalized here");
    }
    d = d.with_note(quantify(a, root, ix, m1, extent_text));
    if m1.edits.is_empty() {
        return d;
    }
    // `NumCast::from(x).unwrap()` converts to a type the source does not
    // name: `+ 0.5` may not type-check there.
    if ix.bare && !a.f.exprs[ix.factor].ty.is_float() {
        return d;
    }
    let mut edits = m1.edits.clone();
    if ix.bare {
        edits.extend(super::wrap_plus_half(a.span(ix.factor)));
    }
    let message = if ix.bare {
        format!("divide the pixel center `({index_text} + 0.5)` by `{extent_text}`")
    } else {
        format!("divide by `{extent_text}`")
    };
    d.with_fix(Fix {
        message,
        applicability: Applicability::Unsafe,
        edits,
    })
}

/// For a mapping of only the index, the extent and literals: where the
/// first and last pixels land for an extent of 1000.
fn quantify(a: &Analysis, root: ExprId, ix: &IndexFactor, m1: &MinusOne, ext: &str) -> String {
    let ext = if ix.index.width > 1 { "extent" } else { ext };
    let tail =
        format!("the image is stretched by `{ext} / ({ext} - 1)` and `{ext} = 1` divides by zero");
    let factors = a.factors(root);
    let mut scale = 1.0;
    for &n in &factors.num {
        if n != ix.factor {
            match a.literal(n) {
                Some(v) => scale *= v,
                None => return tail,
            }
        }
    }
    for &d in &factors.den {
        if d != m1.factor {
            match a.literal(d) {
                Some(v) => scale /= v,
                None => return tail,
            }
        }
    }
    if !ix.bare {
        return tail;
    }
    let chain = a.literal_chain(root);
    let at = |x: f64, w: f64| apply_chain(x * scale / w, &chain);
    format!(
        "for `{ext} = 1000`: pixel 0 maps to {:.3} and pixel 999 to {:.3}, where pixel centers should map to {}..{}; {tail}",
        at(0.0, 999.0),
        at(999.0, 999.0),
        super::trim_number(at(0.5, 1000.0)),
        super::trim_number(at(999.5, 1000.0)),
    )
}
