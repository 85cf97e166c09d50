//! Findings of the dataflow queries (`halfpixel_flow::query`) as
//! diagnostics, and their fix plans spelled in the file's language.

use halfpixel_flow::query::{Finding, FixPlan, MinusOneEdit};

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
        // A value with no text (a merge of branches): no place to wrap.
        FixPlan::AddHalf { target } if target.end <= target.start => None,
        FixPlan::AddHalf { target } => Some((
            "add the half-pixel offset".to_string(),
            plus_half(&source.text, span(*target)),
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
        FixPlan::DropOffset { parts } => Some((
            "use an offset in `[0, 1)`, which is centered on the pixel".to_string(),
            parts
                .iter()
                .map(|(sum, keep)| drop_term(source, *sum, *keep))
                .collect::<Option<_>>()?,
        )),
        FixPlan::DropSecondHalf { sum, half } => {
            // The other operand: the text on the far side of the `+`.
            let keep = if half.end == sum.end {
                let head = source.text.get(sum.start..half.start)?;
                let plus = head.rfind('+')?;
                // `c += 0.5`: dropping the term leaves `c;`, so no fix.
                if head[plus + 1..].starts_with('=') {
                    return None;
                }
                halfpixel_flow::ir::Span::new(sum.start, sum.start + head[..plus].trim_end().len())
            } else if half.start == sum.start {
                let tail = source.text.get(half.end..sum.end)?;
                let plus = tail.find('+')?;
                let rest = &tail[plus + 1..];
                halfpixel_flow::ir::Span::new(sum.end - rest.trim_start().len(), sum.end)
            } else {
                return None;
            };
            // `c = c + 0.5`, `let c = c + 0.5`: dropping the term leaves
            // a self-assignment (`clippy::self_assignment` denies it), so
            // no fix.
            let before = source.text.get(..sum.start)?.trim_end();
            if let Some(lhs) = before.strip_suffix('=') {
                if !lhs.ends_with(['=', '<', '>', '!']) {
                    let target = lhs
                        .rsplit([';', '{', '}', '\n'])
                        .next()
                        .unwrap_or("")
                        .trim();
                    let target = ["let ", "var ", "mut "]
                        .iter()
                        .fold(target, |t, p| t.strip_prefix(p).unwrap_or(t).trim_start());
                    let target = match target.split_once(':') {
                        Some((name, ty)) if !ty.starts_with(':') => name.trim_end(),
                        _ => target,
                    };
                    if target == text(keep).trim() {
                        return None;
                    }
                }
            }
            Some((
                "remove the second offset".to_string(),
                vec![drop_term(source, *sum, keep)?],
            ))
        }
        FixPlan::UnitRange { range, inclusive } => Some((
            "use an offset in `[0, 1)`, which is centered on the pixel".to_string(),
            vec![Edit {
                span: span(*range),
                replacement: if *inclusive { "0.0..=1.0" } else { "0.0..1.0" }.into(),
            }],
        )),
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
        FixPlan::Floor { .. }
        | FixPlan::TruncToFloor { .. }
        | FixPlan::RemEuclid { .. }
        | FixPlan::FractToRemEuclid { .. }
        | FixPlan::SplitToFloor { .. } => spell_sign(plan, source, language),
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
        FixPlan::DropMinusOne {
            edits,
            center,
            index,
            extent,
        } => {
            let mut out = Vec::new();
            for e in edits {
                out.push(match e {
                    MinusOneEdit::Sub(s) => {
                        let e = left_of_minus(text(*s));
                        drop_minus_one(&source.text, span(*s), e)
                    }
                    MinusOneEdit::Read { read, extent } => Edit {
                        span: span(*read),
                        replacement: text(*extent).to_string(),
                    },
                });
            }
            let message = match center {
                Some(c) => {
                    out.extend(plus_half(&source.text, span(*c)));
                    format!("divide the pixel center `({index} + 0.5)` by `{extent}`")
                }
                None => format!("divide by `{extent}`"),
            };
            Some((message, out))
        }
        FixPlan::DivideInFloat {
            conversion,
            quotient,
        } => Some((
            "convert both operands before dividing".to_string(),
            vec![divide_in_float(
                &source.text,
                span(*conversion),
                span(*quotient),
            )?],
        )),
    }
}

/// `s + 0.5` in parentheses: the ones already written right around `s`
/// (`(x as f32)`, a call's `f(x as f32)`) take the `+ 0.5` inside them
/// (`(x as f32 + 0.5)`), or new ones are written (`(x as f32 + 0.5)`):
/// never `((x as f32 + 0.5))`.
fn plus_half(text: &str, s: Span) -> Vec<Edit> {
    let before = text[..s.start].trim_end();
    let after = text[s.end..].trim_start();
    if before.ends_with('(') && after.starts_with(')') {
        return vec![Edit {
            span: Span::new(s.end, s.end),
            replacement: " + 0.5".into(),
        }];
    }
    super::wrap_plus_half(s)
}

/// `E` of the text `E - 1`.
fn left_of_minus(text: &str) -> &str {
    let mut depth = 0i32;
    let mut at = None;
    for (i, c) in text.char_indices() {
        match c {
            '(' | '[' | '<' => depth += 1,
            ')' | ']' | '>' => depth -= 1,
            '-' if depth == 0 => at = Some(i),
            _ => {}
        }
    }
    at.map_or(text, |i| text[..i].trim_end())
}

/// `E - 1` → `E`, and the grouping parentheses around it go too where `E`
/// stands alone (`(w - 1) as f32` → `w as f32`) or is a cast that is a
/// factor (`x / (w as f32 - 1.0)` → `x / w as f32`). A call's parentheses
/// (`f32(dims.x - 1u)`) stay.
fn drop_minus_one(text: &str, at: Span, extent: &str) -> Edit {
    let before = text[..at.start].trim_end();
    let after = text[at.end..].trim_start();
    if before.ends_with('(') && after.starts_with(')') {
        let outside = before[..before.len() - 1].trim_end();
        let call = outside
            .chars()
            .last()
            .is_some_and(|c| c.is_alphanumeric() || matches!(c, '_' | '>' | ']' | ')'));
        let cast = extent.contains(" as ");
        let factor = outside.ends_with(['*', '/'])
            || text[at.end..].trim_start()[1..]
                .trim_start()
                .starts_with(['*', '/']);
        if !call && (is_atom(extent) || (cast && factor)) {
            let open = text[..at.start].rfind('(').unwrap_or(at.start);
            let close = at.end + text[at.end..].find(')').map_or(0, |i| i + 1);
            return Edit {
                span: Span::new(open, close),
                replacement: extent.to_string(),
            };
        }
    }
    Edit {
        span: at,
        replacement: extent.to_string(),
    }
}

/// The span widened over the grouping parentheses right around it (not a
/// call's), and over the closing parentheses its text leaves open.
fn grouped(text: &str, s: Span) -> Span {
    let mut g = s;
    let open = |t: &str| t.matches('(').count() as isize - t.matches(')').count() as isize;
    while open(&text[g.start..g.end]) > 0 {
        let after = text[g.end..].trim_start();
        if !after.starts_with(')') {
            break;
        }
        g.end = text.len() - after.len() + 1;
    }
    loop {
        let before = text[..g.start].trim_end();
        let after = text[g.end..].trim_start();
        if !(before.ends_with('(') && after.starts_with(')')) {
            break;
        }
        let call = before[..before.len() - 1]
            .trim_end()
            .chars()
            .last()
            .is_some_and(|c| c.is_alphanumeric() || matches!(c, '_' | '>'));
        if call {
            break;
        }
        g = Span::new(before.len() - 1, text.len() - after.len() + 1);
    }
    g
}

/// `(a)` → `a`, as often as it is wrapped whole.
fn unwrapped(mut t: &str) -> &str {
    loop {
        t = t.trim();
        let Some(inner) = t.strip_prefix('(').and_then(|x| x.strip_suffix(')')) else {
            return t;
        };
        // `(a) / (b)` is not wrapped whole.
        let mut depth = 0i32;
        let whole = inner.chars().all(|c| {
            match c {
                '(' => depth += 1,
                ')' => depth -= 1,
                _ => {}
            }
            depth >= 0
        });
        if !whole {
            return t;
        }
        t = inner;
    }
}

/// `a / b` split at its last top-level `/`.
fn split_quotient(t: &str) -> Option<(&str, &str)> {
    let mut depth = 0i32;
    let mut at = None;
    for (i, c) in t.char_indices() {
        match c {
            '(' | '[' | '<' => depth += 1,
            ')' | ']' | '>' => depth -= 1,
            '/' if depth == 0 => at = Some(i),
            _ => {}
        }
    }
    let i = at?;
    Some((t[..i].trim(), t[i + 1..].trim()))
}

/// `(x / w) as f32` → `x as f32 / w as f32`, `f32::from(x / w)` →
/// `f32::from(x) / f32::from(w)`: the conversion as written, around each
/// operand; parentheses where an operand or the new quotient would bind
/// differently.
fn divide_in_float(text: &str, conversion: Span, quotient: Span) -> Option<Edit> {
    let g = grouped(text, quotient);
    let whole = Span::new(conversion.start.min(g.start), conversion.end.max(g.end));
    let prefix = &text[whole.start..g.start];
    let suffix = &text[g.end..whole.end];
    let is_as = prefix.is_empty() && suffix.trim_start().starts_with("as ");
    let is_call = prefix.ends_with('(') && suffix == ")";
    let is_method = prefix.is_empty() && suffix.starts_with('.') && suffix.ends_with("()");
    if !(is_as || is_call || is_method) {
        return None;
    }
    let (num, den) = split_quotient(unwrapped(&text[g.start..g.end]))?;
    let operand = |t: &str| {
        if is_call {
            format!("{prefix}{}{suffix}", unwrapped(t))
        } else if is_atom(t) {
            format!("{prefix}{t}{suffix}")
        } else {
            format!("{prefix}({}){suffix}", unwrapped(t))
        }
    };
    let mut replacement = format!("{} / {}", operand(num), operand(den));
    let before = text[..whole.start].trim_end();
    let after = text[whole.end..].trim_start();
    let tight = before.ends_with(['/', '%', '!', '&'])
        || after.starts_with(['.', '['])
        || after.starts_with("as ");
    if tight {
        replacement = format!("({replacement})");
    }
    Some(Edit {
        span: whole,
        replacement,
    })
}

/// A path, field, call or literal: text that binds tighter than any
/// operator around it.
fn is_atom(text: &str) -> bool {
    !text.is_empty() && bracket_depth_of_atom(text).is_some()
}

/// The bracket depth at the end of `text` when every character outside
/// brackets is part of a name, path or field (`_`, `.`, `:`); `None` at
/// the first one that is not.
fn bracket_depth_of_atom(text: &str) -> Option<i32> {
    let mut depth = 0i32;
    for c in text.chars() {
        match c {
            '(' | '[' | '<' => depth += 1,
            ')' | ']' | '>' => depth -= 1,
            c if depth == 0 && !(c.is_alphanumeric() || matches!(c, '_' | '.' | ':')) => {
                return None
            }
            _ => {}
        }
    }
    Some(depth)
}

/// `{text:S:E}` → the source text of the byte range `S..E`;
/// `{operand:S:E}` → the same with its grouping parentheses;
/// `{inner:S:E}` → the argument of the conversion there (`dims` of
/// `vec2<f32>(dims)`).
pub(crate) fn fill_texts(message: &str, source: &SourceFile) -> String {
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
                "operand" => {
                    let g = grouped(&source.text, Span::new(s, e));
                    source.text.get(g.start..g.end)?
                }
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

/// The edit that turns the sum `sum` into its operand `keep`: the other
/// term and its operator go, and so do the sum's own parentheses when
/// `keep` stands alone (`(rand() - 0.5)` → `rand()`, `(cx + 0.5) / w` →
/// `cx / w`); a call's parentheses stay.
fn drop_term(
    source: &SourceFile,
    sum: halfpixel_flow::ir::Span,
    keep: halfpixel_flow::ir::Span,
) -> Option<Edit> {
    let keep_text = source.text.get(keep.start..keep.end)?;
    let before = source.text.get(..sum.start)?.trim_end();
    let after = source.text.get(sum.end..)?.trim_start();
    let grouped = before.ends_with('(')
        && after.starts_with(')')
        && !before[..before.len() - 1]
            .trim_end()
            .ends_with(|c: char| c.is_alphanumeric() || matches!(c, '_' | '>' | ']' | ')'));
    Some(if grouped && is_operand_alone(keep_text) {
        Edit {
            span: Span::new(before.len() - 1, source.text.len() - after.len() + 1),
            replacement: keep_text.to_string(),
        }
    } else if keep.start == sum.start {
        // `x + rand() - 0.5`: only the other term goes.
        Edit {
            span: Span::new(keep.end, sum.end),
            replacement: String::new(),
        }
    } else if keep.end == sum.end {
        Edit {
            span: Span::new(sum.start, keep.start),
            replacement: String::new(),
        }
    } else {
        Edit {
            span: span(sum),
            replacement: keep_text.to_string(),
        }
    })
}

/// A name, a path, a field or a call (`rand::random::<f32>()`,
/// `hash2(p ^ k)`): nothing outside its brackets binds looser than it.
fn is_operand_alone(text: &str) -> bool {
    !text.is_empty() && bracket_depth_of_atom(text) == Some(0)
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
        // `f32::floor` and its kin are std's: in a `no_std` crate such a
        // fix may not build.
        let std_only = language == Language::Rust
            && source.no_std
            && edits.iter().any(|e| {
                ["floor", "round", "fract", "trunc", "ceil"]
                    .iter()
                    .any(|m| e.replacement.contains(m))
            });
        if std_only {
            d = d.with_note(
                "the crate is `no_std`: the float method this fix calls is std's (use `libm` there)"
                    .to_string(),
            );
        }
        d = d.with_fix(Fix {
            message,
            applicability: if finding.fix_is_safe && !std_only {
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
    // The bytes the rule's primary spans cover (an empty span covers the
    // byte after it), as disjoint ranges by start: a finding is covered
    // when its span (at least one byte) meets one of them.
    let widened = |s: Span| (s.start, s.end.max(s.start + 1));
    let mut covered: std::collections::BTreeMap<usize, usize> = Default::default();
    let cover = |covered: &mut std::collections::BTreeMap<usize, usize>, s: Span| {
        let (mut start, mut end) = widened(s);
        // Merge every range that meets or touches it.
        while let Some((&a, &b)) = covered.range(..=end).next_back() {
            if b < start {
                break;
            }
            covered.remove(&a);
            start = start.min(a);
            end = end.max(b);
        }
        covered.insert(start, end);
    };
    for d in out.iter().filter(|d| d.rule == rule) {
        cover(&mut covered, d.primary.span);
    }
    for finding in findings {
        let p = span(finding.primary);
        let (start, end) = widened(p);
        let hit = covered
            .range(..end)
            .next_back()
            .is_some_and(|(_, &b)| start < b);
        if !hit {
            out.push(diagnostic_in(rule, level, &finding, source, language_at(p)));
            cover(&mut covered, p);
        }
    }
}

/// The plans of the sign-aware queries; parentheses are decided here, from
/// the text around each target.
fn spell_sign(
    plan: &FixPlan,
    source: &SourceFile,
    language: Language,
) -> Option<(String, Vec<Edit>)> {
    let text = |s: halfpixel_flow::ir::Span| source.text.get(s.start..s.end).unwrap_or("");
    let rust = language == Language::Rust;
    let edit = |start: usize, end: usize, replacement: String| Edit {
        span: Span::new(start, end),
        replacement,
    };
    match plan {
        FixPlan::Floor { operand } => {
            let operand = &if rust {
                with_parens(&source.text, *operand)
            } else {
                *operand
            };
            let o = text(*operand);
            let edits = if !rust {
                vec![
                    edit(operand.start, operand.start, "floor(".into()),
                    edit(operand.end, operand.end, ")".into()),
                ]
            } else if is_postfix_operand(o) {
                vec![edit(operand.end, operand.end, ".floor()".into())]
            } else {
                vec![edit(operand.start, operand.end, format!("({o}).floor()"))]
            };
            Some(("floor before the conversion".to_string(), edits))
        }
        FixPlan::TruncToFloor { call, arg } => {
            // `libm::truncf(x)` → `libm::floorf(x)`; `x.trunc()` → `x.floor()`.
            let tail = source.text.get(arg.end..call.end).unwrap_or("");
            let method = tail.trim_start_matches([')', ' ']).starts_with('.');
            let (start, end) = if method {
                (arg.end, call.end)
            } else {
                (call.start, arg.start)
            };
            let piece = source.text.get(start..end).unwrap_or("");
            Some((
                "floor instead of truncating".to_string(),
                vec![edit(start, end, piece.replacen("trunc", "floor", 1))],
            ))
        }
        FixPlan::RemEuclid { whole, unit, .. } => {
            // From the text at the site: in WGSL a `let` operand's span is
            // its definition.
            let (d, m, compound) = split_remainder(text(*whole))?;
            let value = if rust {
                let recv = if is_postfix_operand(d) {
                    d.to_string()
                } else {
                    format!("({d})")
                };
                format!("{recv}.rem_euclid({})", strip_parens(m))
            } else if *unit {
                format!("fract({})", strip_parens(d))
            } else {
                let p = |t: &str| {
                    if is_postfix_operand(t) {
                        t.to_string()
                    } else {
                        format!("({t})")
                    }
                };
                let sum = format!("(({} % {m2}) + {m2}) % {m2}", p(d), m2 = p(m));
                if compound || stands_alone(&source.text, *whole) {
                    sum
                } else {
                    format!("({sum})")
                }
            };
            let replacement = if compound {
                format!("{d} = {value}")
            } else {
                value
            };
            Some((
                "use the Euclidean remainder".to_string(),
                vec![edit(whole.start, whole.end, replacement)],
            ))
        }
        FixPlan::FractToRemEuclid { call, arg } => {
            let tail = source.text.get(arg.end..call.end).unwrap_or("");
            let edits = if tail.trim_start_matches([')', ' ']).starts_with('.') {
                let dot = arg.end + tail.find('.').unwrap_or(0);
                vec![edit(dot, call.end, ".rem_euclid(1.0)".into())]
            } else {
                let a = text(*arg);
                let recv = if is_postfix_operand(a) {
                    a.to_string()
                } else {
                    format!("({a})")
                };
                vec![edit(
                    call.start,
                    call.end,
                    format!("{recv}.rem_euclid(1.0)"),
                )]
            };
            Some(("use the Euclidean remainder".to_string(), edits))
        }
        FixPlan::SplitToFloor { floors, fracts } => {
            let mut edits = Vec::new();
            for plan in floors {
                edits.extend(spell_sign(plan, source, language)?.1);
            }
            for (call, arg) in fracts {
                let a = text(*arg);
                let recv = if is_postfix_operand(a) {
                    a.to_string()
                } else {
                    format!("({a})")
                };
                let weight = format!("{a} - {recv}.floor()");
                edits.push(edit(
                    call.start,
                    call.end,
                    if stands_alone(&source.text, *call) {
                        weight
                    } else {
                        format!("({weight})")
                    },
                ));
            }
            Some((
                "floor the coordinate before the cast and take `x - x.floor()` as the weight"
                    .to_string(),
                edits,
            ))
        }
        _ => None,
    }
}

/// `a % m` (or `a %= m`) split at its outermost `%`: `(a, m, compound)`.
fn split_remainder(text: &str) -> Option<(&str, &str, bool)> {
    let mut depth = 0i32;
    let mut at = None;
    for (i, c) in text.char_indices() {
        match c {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            '%' if depth == 0 => at = Some(i),
            _ => {}
        }
    }
    let at = at?;
    let (d, rest) = (&text[..at], &text[at + 1..]);
    let compound = rest.starts_with('=');
    let m = if compound { &rest[1..] } else { rest };
    Some((d.trim(), m.trim(), compound))
}

/// The span with the parentheses written around it (`(a - b) as i32`:
/// the operand is `a - b`).
fn with_parens(text: &str, s: halfpixel_flow::ir::Span) -> halfpixel_flow::ir::Span {
    let before = text[..s.start].trim_end();
    let after = text[s.end..].trim_start();
    if before.ends_with('(') && after.starts_with(')') {
        let start = before.len() - 1;
        let end = text.len() - after.len() + 1;
        halfpixel_flow::ir::Span::new(start, end)
    } else {
        s
    }
}

/// `x`, `a.b(c + d)`, `(a - b)`, `f(x)[i]`, `1.0`: an operand a postfix
/// call (`.floor()`) or `%` binds to without parentheses.
fn is_postfix_operand(text: &str) -> bool {
    let t = text.trim();
    if t.is_empty() || t.starts_with(['-', '!', '*', '&', '|']) {
        return false;
    }
    let mut depth = 0i32;
    for c in t.chars() {
        match c {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            _ if depth == 0
                && !(c.is_alphanumeric() || matches!(c, '_' | '.' | ':' | '<' | '>')) =>
            {
                return false
            }
            // `a < b` has spaces; `vec2<i32>(x)` does not.
            _ => {}
        }
    }
    depth == 0
}

fn strip_parens(text: &str) -> &str {
    let t = text.trim();
    match t.strip_prefix('(').and_then(|r| r.strip_suffix(')')) {
        Some(inner) if is_postfix_operand(&format!("({inner})")) => inner,
        _ => t,
    }
}

/// `let x = a % m;`, `f(a % m)`: the expression needs no parentheses of its
/// own there.
fn stands_alone(text: &str, whole: halfpixel_flow::ir::Span) -> bool {
    let before = text[..whole.start].trim_end();
    let after = text[whole.end..].trim_start();
    let opens = before.ends_with(['(', ',', '{'])
        || (before.ends_with('=') && !["==", "<=", ">=", "!="].iter().any(|s| before.ends_with(s)));
    opens && after.starts_with([';', ')', ',', '}'])
}
