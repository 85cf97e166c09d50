//! Findings of the dataflow queries (`halfpixel_flow::query`) as
//! diagnostics, and their fix plans spelled in the file's language.

use halfpixel_flow::query::{Finding, FixPlan};

use crate::diagnostic::{Applicability, Diagnostic, Edit, Fix, Level};
use crate::source::{SourceFile, Span};

fn span(s: halfpixel_flow::ir::Span) -> Span {
    Span::new(s.start, s.end)
}

/// The edits of a fix plan. Both languages spell these plans the same way
/// today; the text around a target decides the parentheses.
pub fn spell(plan: &FixPlan) -> (String, Vec<Edit>) {
    match plan {
        FixPlan::AddHalf { target } => (
            "add the half-pixel offset".to_string(),
            super::wrap_plus_half(span(*target)),
        ),
        FixPlan::MoveCenterToIntegerCenters { extents } => (
            "move the center to (extent - 1) / 2, where integer pixel centers put it".to_string(),
            extents
                .iter()
                .flat_map(|e| {
                    let e = span(*e);
                    [
                        Edit {
                            span: Span::new(e.start, e.start),
                            replacement: "(".into(),
                        },
                        Edit {
                            span: Span::new(e.end, e.end),
                            replacement: " - 1.0)".into(),
                        },
                    ]
                })
                .collect(),
        ),
    }
}

pub fn diagnostic(
    rule: &'static str,
    level: Level,
    finding: &Finding,
    source: &SourceFile,
) -> Diagnostic {
    let mut d = Diagnostic::new(rule, level, finding.message.clone(), span(finding.primary))
        .with_primary_label(finding.primary_label.clone());
    for l in &finding.labels {
        if span(l.span) != span(finding.primary) {
            let s = span(l.span);
            let text = source.text.get(s.start..s.end).unwrap_or("");
            d = d.with_label(s, l.message.replace("{text}", text));
        }
    }
    for n in &finding.notes {
        d = d.with_note(n.clone());
    }
    if let Some(plan) = &finding.fix {
        let (message, edits) = spell(plan);
        d = d.with_fix(Fix {
            message,
            applicability: if finding.fix_is_safe {
                Applicability::Safe
            } else {
                Applicability::Unsafe
            },
            edits,
        });
    }
    d
}

/// Adds the findings no diagnostic of the same rule already covers (the
/// tree rules and the dataflow queries agree on most sites).
pub fn extend_uncovered(
    out: &mut Vec<Diagnostic>,
    rule: &'static str,
    level: Level,
    findings: Vec<Finding>,
    source: &SourceFile,
) {
    for finding in findings {
        let p = span(finding.primary);
        let covered = out.iter().any(|d| {
            d.rule == rule
                && d.primary.span.start < p.end.max(p.start + 1)
                && p.start < d.primary.span.end.max(d.primary.span.start + 1)
        });
        if !covered {
            out.push(diagnostic(rule, level, &finding, source));
        }
    }
}
