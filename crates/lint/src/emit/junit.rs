//! `junit`: a JUnit XML test report, for CI systems that show test results
//! (GitLab's `artifacts: reports: junit:`, Jenkins, Azure Pipelines, ...).
//!
//! ```xml
//! <testsuites name="halfpixel" tests="3" failures="1" errors="1">
//!   <testsuite name="src/main.rs" tests="1" failures="1" errors="0" skipped="0">
//!     <testcase name="missing-half-offset at 3:17" classname="src/main.rs" file="src/main.rs" line="3">
//!       <failure type="missing-half-offset" message="pixel index ...">src/main.rs:3:17: warning[missing-half-offset] ...</failure>
//!     </testcase>
//!   </testsuite>
//!   <testsuite name="src/clean.rs" tests="1" ...><testcase name="src/clean.rs" classname="src/clean.rs" file="src/clean.rs"/></testsuite>
//! </testsuites>
//! ```
//!
//! One `testsuite` per file. A finding is a testcase with a `failure`; a
//! problem (parse error) or an input error a testcase with an `error`; a
//! file without either one passing testcase. Text is escaped for XML 1.0:
//! markup characters become entities, line breaks in attributes character
//! references, and characters XML cannot hold at all become U+FFFD.

use std::io::{self, Write};

use super::{clamp_span, display_path, FileOutput, InputError, PARSE_ERROR};

fn is_xml_char(c: char) -> bool {
    matches!(c, '\t' | '\n' | '\r' | '\u{20}'..='\u{D7FF}' | '\u{E000}'..='\u{FFFD}' | '\u{10000}'..)
}

/// Escapes text for element content (`attribute: false`) or a
/// double-quoted attribute value.
pub(crate) fn escape(s: &str, attribute: bool) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' if attribute => out.push_str("&quot;"),
            '\'' if attribute => out.push_str("&apos;"),
            '\n' if attribute => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            '\t' if attribute => out.push_str("&#9;"),
            c if !is_xml_char(c) => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    out
}

struct Case {
    name: String,
    line: Option<usize>,
    /// `failure` or `error`, its type, message and body.
    outcome: Option<(&'static str, String, String, String)>,
}

struct Suite {
    path: String,
    cases: Vec<Case>,
}

pub(super) fn emit(
    files: &[FileOutput],
    errors: &[InputError],
    out: &mut dyn Write,
) -> io::Result<()> {
    let mut suites = Vec::new();
    for e in errors {
        let path = display_path(&e.path);
        suites.push(Suite {
            cases: vec![Case {
                name: e.kind.id().to_string(),
                line: None,
                outcome: Some((
                    "error",
                    e.kind.id().to_string(),
                    e.message.clone(),
                    format!("{path}: error[{}] {}", e.kind.id(), e.message),
                )),
            }],
            path,
        });
    }
    for f in files {
        let path = display_path(&f.source.path);
        let mut cases = Vec::new();
        for p in &f.report.problems {
            let lc = p
                .span
                .map(|s| f.source.line_col(clamp_span(f.source, s).start));
            let at = lc.map_or(String::new(), |lc| format!(" at {}:{}", lc.line, lc.column));
            let place = lc.map_or(path.clone(), |lc| {
                format!("{path}:{}:{}", lc.line, lc.column)
            });
            cases.push(Case {
                name: format!("{PARSE_ERROR}{at}"),
                line: lc.map(|lc| lc.line),
                outcome: Some((
                    "error",
                    PARSE_ERROR.to_string(),
                    p.message.clone(),
                    format!("{place}: error[{PARSE_ERROR}] {}", p.message),
                )),
            });
        }
        for d in &f.report.diagnostics {
            let lc = f
                .source
                .line_col(clamp_span(f.source, d.primary.span).start);
            let mut body = format!(
                "{path}:{}:{}: {}[{}] {}",
                lc.line,
                lc.column,
                d.level.name(),
                d.rule,
                d.message
            );
            for n in &d.notes {
                body.push_str("\nnote: ");
                body.push_str(n);
            }
            if let Some(fix) = &d.fix {
                body.push_str("\nhelp: ");
                body.push_str(&fix.message);
            }
            cases.push(Case {
                name: format!("{} at {}:{}", d.rule, lc.line, lc.column),
                line: Some(lc.line),
                outcome: Some(("failure", d.rule.to_string(), d.message.clone(), body)),
            });
        }
        if cases.is_empty() {
            cases.push(Case {
                name: path.clone(),
                line: None,
                outcome: None,
            });
        }
        suites.push(Suite { path, cases });
    }

    let count = |kind: &str, cases: &[Case]| {
        cases
            .iter()
            .filter(|c| c.outcome.as_ref().is_some_and(|o| o.0 == kind))
            .count()
    };
    let all: Vec<&Case> = suites.iter().flat_map(|s| &s.cases).collect();
    let total_failures = all
        .iter()
        .filter(|c| c.outcome.as_ref().is_some_and(|o| o.0 == "failure"))
        .count();
    let total_errors = all
        .iter()
        .filter(|c| c.outcome.as_ref().is_some_and(|o| o.0 == "error"))
        .count();

    writeln!(out, r#"<?xml version="1.0" encoding="UTF-8"?>"#)?;
    writeln!(
        out,
        r#"<testsuites name="halfpixel" tests="{}" failures="{total_failures}" errors="{total_errors}">"#,
        all.len()
    )?;
    for s in &suites {
        let path = escape(&s.path, true);
        writeln!(
            out,
            r#"  <testsuite name="{path}" tests="{}" failures="{}" errors="{}" skipped="0">"#,
            s.cases.len(),
            count("failure", &s.cases),
            count("error", &s.cases)
        )?;
        for c in &s.cases {
            let line = c.line.map_or(String::new(), |l| format!(r#" line="{l}""#));
            let open = format!(
                r#"    <testcase name="{}" classname="{path}" file="{path}"{line}"#,
                escape(&c.name, true)
            );
            match &c.outcome {
                None => writeln!(out, "{open}/>")?,
                Some((kind, ty, message, body)) => {
                    writeln!(out, "{open}>")?;
                    writeln!(
                        out,
                        r#"      <{kind} type="{}" message="{}">{}</{kind}>"#,
                        escape(ty, true),
                        escape(message, true),
                        escape(body, false)
                    )?;
                    writeln!(out, "    </testcase>")?;
                }
            }
        }
        writeln!(out, "  </testsuite>")?;
    }
    writeln!(out, "</testsuites>")
}
