use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Applicability, Diagnostic, Fix, Level};
use crate::model::evidence::{apply_chain, Analysis, Mapping};

pub const RULE: Rule = Rule {
    id: "missing-half-offset",
    level: Level::Warning,
    fix: FixAvailability::Sometimes,
    docs: include_str!("../../../../rules/missing-half-offset/README.md"),
    check,
};

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    let periodic = halfpixel_flow::query::periodic_normalizations(ctx.flow, ctx.facts);
    let is_periodic = |d: &Diagnostic| {
        periodic
            .iter()
            .any(|s| s.start == d.primary.span.start && s.end == d.primary.span.end)
    };
    for f in ctx.functions() {
        let a = ctx.analysis(f);
        let edges = std::cell::OnceCell::new();
        for root in a.product_roots() {
            let Some(m) = a.mapping(root, &|a, n| a.index(n)) else {
                continue;
            };
            if m.minus_one.is_some()
                || a.is_edge_pair(&m, edges.get_or_init(|| a.edge_pairs()))
                || a.unknown_additive_term(root).is_some()
                || a.strides_past_extent(&m.extent)
            {
                continue;
            }
            let d = diagnostic(&a, &m);
            if !is_periodic(&d) {
                out.push(d);
            }
        }
    }
    let findings = halfpixel_flow::query::missing_half_offset(ctx.flow, ctx.facts);
    super::flow::extend_uncovered(out, RULE.id, RULE.level, findings, ctx.source);
}

fn diagnostic(a: &Analysis, m: &Mapping) -> Diagnostic {
    let index_text = a.text(a.strip(m.index.expr));
    let extent_text = a.text(m.extent.expr);
    let resample = !m.other_extents.is_empty();
    let message = if resample {
        format!(
            "pixel index `{index_text}` is mapped to another grid without the half-pixel offset"
        )
    } else {
        format!("pixel index `{index_text}` is normalized without the half-pixel offset")
    };
    let mut d = Diagnostic::new(RULE.id, RULE.level, message, a.span(m.index_factor))
        .with_primary_label("this index is a pixel's left edge, not its center")
        .with_label(m.index.evidence.span, m.index.evidence.message.clone())
        .with_label(
            a.span(m.extent_factor),
            format!("divided by the extent `{extent_text}` here"),
        );
    if let Some(note) = quantify(a, m, extent_text) {
        d = d.with_note(note);
    } else if resample {
        d = d.with_note(
            "half-pixel resampling maps output centers to input centers: `(x + 0.5) * in / out - 0.5`".to_string(),
        );
    }
    // A bare parameter may be a rect corner mapped beside its far corner in
    // a caller: the fix is not certain.
    let applicability = if resample || a.is_parameter_index(&m.index) {
        Applicability::Unsafe
    } else {
        Applicability::Safe
    };
    d.with_fix(Fix {
        message: "add the half-pixel offset".into(),
        applicability,
        edits: super::wrap_plus_half(a.span(m.index_factor)),
    })
}

/// For a mapping of only the index, the extent and literals, the values at
/// the first and last pixel for an extent of 1000.
fn quantify(a: &Analysis, m: &Mapping, extent_text: &str) -> Option<String> {
    let factors = a.factors(m.root);
    let mut scale = 1.0;
    for &n in &factors.num {
        if n != m.index_factor {
            scale *= a.literal(n)?;
        }
    }
    for &d in &factors.den {
        if d != m.extent_factor {
            scale /= a.literal(d)?;
        }
    }
    let chain = a.literal_chain(m.root);
    let w = 1000.0;
    let extent = if m.index.width > 1 {
        "an extent of 1000".to_string()
    } else {
        format!("`{extent_text} = 1000`")
    };
    let at = |x: f64| apply_chain(x * scale / w, &chain);
    Some(format!(
        "for {extent}: pixel 0 maps to {:.3} and pixel 999 to {:.3}; pixel centers should map to {}..{}",
        at(0.0),
        at(999.0),
        super::trim_number(at(0.5)),
        super::trim_number(at(999.5)),
    ))
}
