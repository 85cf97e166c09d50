//! Findings of the dataflow queries (`halfpixel_flow::query`) as
//! diagnostics, and their fix plans spelled in the file's language.

use halfpixel_flow::query::{Finding, FixPlan};

use crate::diagnostic::{Applicability, Diagnostic, Edit, Fix, Level};
use crate::source::{Language, SourceFile, Span};

fn span(s: halfpixel_flow::ir::Span) -> Span {
    Span::new(s.start, s.end)
}

/// The edits of a fix plan, in the file's language; `None` when the plan
/// cannot be spelled there.
pub fn spell(
    plan: &FixPlan,
    source: &SourceFile,
    language: Language,
) -> Option<(String, Vec<Edit>)> {
    let text = |s: halfpixel_flow::ir::Span| source.text.get(s.start..s.end).unwrap_or("");
    let insert = |at: usize, what: String| Edit {
        span: Span::new(at, at),
        replacement: what,
    };
    match plan {
        FixPlan::AddHalf { target } => Some((
            "add the half-pixel offset".to_string(),
            super::wrap_plus_half(span(*target)),
        )),
        FixPlan::MoveCenterToIntegerCenters { extents } => Some((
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
        )),
        FixPlan::RoundToFloor { call, after } => {
            let from = after.unwrap_or(call.start).clamp(call.start, call.end);
            let at = from + source.text.get(from..call.end)?.find("round")?;
            Some((
                "use `floor()`".to_string(),
                vec![Edit {
                    span: Span::new(at, at + "round".len()),
                    replacement: "floor".into(),
                }],
            ))
        }
        FixPlan::DropHalf { sum, keep, signed } => {
            let keep_text = text(*keep);
            // The sum's own parentheses, not a call's: `(p + 0.5) as usize`.
            let before = source.text.get(..sum.start)?.trim_end();
            let after = source.text.get(sum.end..)?.trim_start();
            let grouped = before.ends_with('(')
                && after.starts_with(')')
                && !before[..before.len() - 1]
                    .trim_end()
                    .ends_with(|c: char| c.is_alphanumeric() || matches!(c, '_' | '>' | ']' | ')'));
            let open = before.len() - 1;
            let close = source.text.len() - after.len() + 1;
            let atomic = keep_text
                .chars()
                .all(|c| c.is_alphanumeric() || matches!(c, '_' | '.' | '(' | ')' | '[' | ']'));
            let edits = match (language, signed) {
                (Language::Rust, true) if grouped => vec![
                    Edit {
                        span: span(*sum),
                        replacement: keep_text.to_string(),
                    },
                    insert(close, ".floor()".into()),
                ],
                (Language::Rust, true) => vec![Edit {
                    span: span(*sum),
                    replacement: format!("({keep_text}).floor()"),
                }],
                (Language::Wgsl, true) => vec![Edit {
                    span: span(*sum),
                    replacement: format!("floor({keep_text})"),
                }],
                (_, false) if grouped && atomic && language == Language::Rust => vec![Edit {
                    span: Span::new(open, close),
                    replacement: keep_text.to_string(),
                }],
                (_, false) => vec![Edit {
                    span: span(*sum),
                    replacement: keep_text.to_string(),
                }],
            };
            Some(("drop the `+ 0.5`".to_string(), edits))
        }
        FixPlan::ClampToLast {
            target,
            extent,
            scaled_extent,
            declared,
            method,
        } => {
            let extent_text = if scaled_extent.contains(*extent) {
                text(*extent)
            } else {
                // `vec2<f32>(dims)`: the conversion's argument.
                let t = text(*scaled_extent);
                t.split_once('(')?.1.strip_suffix(')')?.trim()
            };
            let edits = match language {
                Language::Rust if *method => {
                    vec![insert(
                        target.end,
                        format!(".min({} - 1)", atom(extent_text)),
                    )]
                }
                Language::Rust => {
                    let ty = text(*target).rsplit(" as ").next()?.trim();
                    if ty.is_empty() || !ty.chars().all(|c| c.is_ascii_alphanumeric()) {
                        return None;
                    }
                    let declared_as_ty = declared.is_some_and(|d| {
                        let after = source.text.get(d.end..).unwrap_or("").trim_start();
                        after.strip_prefix(':').is_some_and(|t| {
                            t.trim_start().strip_prefix(ty).is_some_and(|rest| {
                                !rest.starts_with(|c: char| c.is_alphanumeric() || c == '_')
                            })
                        })
                    });
                    let bound = if declared_as_ty {
                        format!("{extent_text} - 1")
                    } else {
                        format!("{} as {ty} - 1", atom(extent_text))
                    };
                    vec![
                        insert(target.start, "(".into()),
                        insert(target.end, format!(").min({bound})")),
                    ]
                }
                Language::Wgsl => {
                    let ctor = text(*target).split('(').next()?.trim();
                    if ctor.is_empty() {
                        return None;
                    }
                    vec![
                        insert(target.start, "min(".into()),
                        insert(target.end, format!(", {ctor}({extent_text}) - 1)")),
                    ]
                }
            };
            Some((format!("clamp to `{extent_text} - 1`"), edits))
        }
    }
}

/// `{text:S:E}` → the source text of the byte range `S..E`;
/// `{inner:S:E}` → the argument of the conversion there (`dims` of
/// `vec2<f32>(dims)`).
fn fill_texts(message: &str, source: &SourceFile) -> String {
    let mut out = String::new();
    let mut rest = message;
    while let Some(at) = rest.find('{') {
        out.push_str(&rest[..at]);
        let tail = &rest[at + 1..];
        let filled = tail.find('}').and_then(|end| {
            let mut parts = tail[..end].split(':');
            let kind = parts.next()?;
            let s = parts.next()?.parse::<usize>().ok()?;
            let e = parts.next()?.parse::<usize>().ok()?;
            let text = source.text.get(s..e)?;
            let text = match kind {
                "text" => text,
                "inner" => text
                    .split_once('(')
                    .and_then(|(_, t)| t.strip_suffix(')'))
                    .map_or(text, str::trim),
                _ => return None,
            };
            Some((text, end))
        });
        match filled {
            Some((text, end)) => {
                out.push_str(text);
                rest = &tail[end + 1..];
            }
            None => {
                out.push('{');
                rest = tail;
            }
        }
    }
    out.push_str(rest);
    out
}

/// `text`, parenthesized unless it is a name, a field or a call.
fn atom(text: &str) -> String {
    if text
        .chars()
        .all(|c| c.is_alphanumeric() || matches!(c, '_' | '.' | '(' | ')'))
    {
        text.to_string()
    } else {
        format!("({text})")
    }
}

/// A finding as a diagnostic, its fix spelled in `language` (WGSL
/// embedded in a Rust file is spelled as WGSL).
pub fn diagnostic_in(
    rule: &'static str,
    level: Level,
    finding: &Finding,
    source: &SourceFile,
    language: Language,
) -> Diagnostic {
    let primary = span(finding.primary);
    let primary_text = source.text.get(primary.start..primary.end).unwrap_or("");
    let mut d = Diagnostic::new(
        rule,
        level,
        fill_texts(&finding.message, source).replace("{primary}", primary_text),
        primary,
    )
    .with_primary_label(
        fill_texts(&finding.primary_label, source).replace("{primary}", primary_text),
    );
    for l in &finding.labels {
        if span(l.span) != span(finding.primary) {
            let s = span(l.span);
            let text = source.text.get(s.start..s.end).unwrap_or("");
            d = d.with_label(s, fill_texts(&l.message, source).replace("{text}", text));
        }
    }
    for n in &finding.notes {
        d = d.with_note(fill_texts(n, source));
    }
    if let Some((message, edits)) = finding
        .fix
        .as_ref()
        .and_then(|p| spell(p, source, language))
    {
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
    extend_uncovered_in(out, rule, level, findings, source, &|_| source.language);
}

/// [`extend_uncovered`], spelling each fix in the language of the code at
/// its finding's primary span.
pub fn extend_uncovered_in(
    out: &mut Vec<Diagnostic>,
    rule: &'static str,
    level: Level,
    findings: Vec<Finding>,
    source: &SourceFile,
    language_at: &dyn Fn(Span) -> Language,
) {
    for finding in findings {
        let p = span(finding.primary);
        let covered = out.iter().any(|d| {
            d.rule == rule
                && d.primary.span.start < p.end.max(p.start + 1)
                && p.start < d.primary.span.end.max(d.primary.span.start + 1)
        });
        if !covered {
            out.push(diagnostic_in(rule, level, &finding, source, language_at(p)));
        }
    }
}
