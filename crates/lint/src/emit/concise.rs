//! `concise`: one line per finding, for editors and grep.
//!
//! ```text
//! src/main.rs:3:17: warning[missing-half-offset] pixel index normalized without the half-pixel offset
//! src/broken.rs:7:1: error[parse-error] expected `;`
//! src/bad.rs:1:1: error[invalid-utf8] stream did not contain valid UTF-8
//! ```
//!
//! Line and column are 1-based; the column counts characters. A problem
//! without a position, and an input error, points at `1:1`. Findings of one
//! file come after its problems, in position order.

use std::io::{self, Write};

use super::{clamp_span, display_path, FileOutput, InputError, PARSE_ERROR};

pub(super) fn emit(
    files: &[FileOutput],
    errors: &[InputError],
    out: &mut dyn Write,
) -> io::Result<()> {
    for e in errors {
        writeln!(
            out,
            "{}:1:1: error[{}] {}",
            display_path(&e.path),
            e.kind.id(),
            one_line(&e.message)
        )?;
    }
    for f in files {
        let path = display_path(&f.source.path);
        for p in &f.report.problems {
            let pos = p
                .span
                .map(|s| f.source.line_col(clamp_span(f.source, s).start))
                .map_or((1, 1), |lc| (lc.line, lc.column));
            writeln!(
                out,
                "{path}:{}:{}: error[{PARSE_ERROR}] {}",
                pos.0,
                pos.1,
                one_line(&p.message)
            )?;
        }
        for d in &f.report.diagnostics {
            let lc = f
                .source
                .line_col(clamp_span(f.source, d.primary.span).start);
            writeln!(
                out,
                "{path}:{}:{}: {}[{}] {}",
                lc.line,
                lc.column,
                d.level.name(),
                d.rule,
                one_line(&d.message)
            )?;
        }
    }
    Ok(())
}

/// One finding's line, with its newline.
pub fn render_one(f: &FileOutput, d: &crate::diagnostic::Diagnostic) -> String {
    let lc = f
        .source
        .line_col(clamp_span(f.source, d.primary.span).start);
    format!(
        "{}:{}:{}: {}[{}] {}\n",
        display_path(&f.source.path),
        lc.line,
        lc.column,
        d.level.name(),
        d.rule,
        one_line(&d.message)
    )
}

/// Keeps the one-line-per-finding promise for multi-line messages.
fn one_line(s: &str) -> String {
    if s.contains(['\n', '\r']) {
        s.split(['\n', '\r'])
            .map(str::trim)
            .filter(|l| !l.is_empty())
            .collect::<Vec<_>>()
            .join(" ")
    } else {
        s.to_string()
    }
}
