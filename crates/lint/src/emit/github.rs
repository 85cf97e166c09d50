//! `github`: GitHub Actions workflow commands, which the runner turns into
//! annotations on the pull request's diff.
//!
//! ```text
//! ::warning file=src/main.rs,line=3,endLine=3,col=17,endColumn=36,title=missing-half-offset::pixel index normalized without the half-pixel offset
//! ::error file=src/broken.rs,line=2,endLine=2,col=13,endColumn=14,title=parse-error::expected an expression
//! ```
//!
//! `::error` for findings at level error, problems (parse errors) and input
//! errors; `::warning` otherwise. Lines and columns are 1-based; columns
//! count characters and `endColumn` is the column just past the span, as
//! in SARIF. Notes follow the message on lines of their own. Values are
//! escaped the way the runner unescapes them (and `@actions/core` escapes
//! them): in the message `%`, `\r` and `\n`; in properties also `:` and `,`.

use std::io::{self, Write};

use super::{clamp_span, display_path, FileOutput, InputError, PARSE_ERROR};
use crate::diagnostic::Level;
use crate::source::{SourceFile, Span};

pub(crate) fn escape_data(s: &str) -> String {
    s.replace('%', "%25")
        .replace('\r', "%0D")
        .replace('\n', "%0A")
}

pub(crate) fn escape_property(s: &str) -> String {
    escape_data(s).replace(':', "%3A").replace(',', "%2C")
}

fn command(
    out: &mut dyn Write,
    kind: &str,
    properties: &[(&str, String)],
    message: &str,
) -> io::Result<()> {
    let props: Vec<String> = properties
        .iter()
        .map(|(k, v)| format!("{k}={}", escape_property(v)))
        .collect();
    writeln!(
        out,
        "::{kind} {}::{}",
        props.join(","),
        escape_data(message)
    )
}

fn position(
    source: &SourceFile,
    span: Span,
    path: &str,
    title: &str,
) -> Vec<(&'static str, String)> {
    let span = clamp_span(source, span);
    let start = source.line_col(span.start);
    let end = source.line_col(span.end);
    vec![
        ("file", path.to_string()),
        ("line", start.line.to_string()),
        ("endLine", end.line.to_string()),
        ("col", start.column.to_string()),
        ("endColumn", end.column.to_string()),
        ("title", title.to_string()),
    ]
}

pub(super) fn emit(
    files: &[FileOutput],
    errors: &[InputError],
    out: &mut dyn Write,
) -> io::Result<()> {
    for e in errors {
        let props = [
            ("file", display_path(&e.path)),
            ("title", e.kind.id().to_string()),
        ];
        command(out, "error", &props, &e.message)?;
    }
    for f in files {
        let path = display_path(&f.source.path);
        for p in &f.report.problems {
            let props = match p.span {
                Some(span) => position(f.source, span, &path, PARSE_ERROR),
                None => vec![("file", path.clone()), ("title", PARSE_ERROR.to_string())],
            };
            command(out, "error", &props, &p.message)?;
        }
        for d in &f.report.diagnostics {
            let kind = match d.level {
                Level::Warning => "warning",
                Level::Error => "error",
            };
            let mut message = d.message.clone();
            for n in &d.notes {
                message.push_str("\nnote: ");
                message.push_str(n);
            }
            if let Some(fix) = &d.fix {
                message.push_str("\nhelp: ");
                message.push_str(&fix.message);
            }
            let props = position(f.source, d.primary.span, &path, d.rule);
            command(out, kind, &props, &message)?;
        }
    }
    Ok(())
}
