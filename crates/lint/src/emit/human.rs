//! `human`: rustc-style diagnostics rendered by codespan-reporting.
//!
//! ```text
//! warning[missing-half-offset]: pixel index normalized without the half-pixel offset
//!   --> src/main.rs:3:13
//!   |
//! 2 |     for x in 0..w {
//!   |              ---- `x` iterates over `0..w` here
//! 3 |         let u = x as f32 / w as f32;
//!   |                 ^^^^^^^^^^^^^^^^^^^ maps pixel corners, not centers
//!   |
//!   = note: for `w = 1000`: pixel 0 maps to 0.000 and pixel 999 to 0.999
//!
//! help: add the half-pixel offset: `(x as f32 + 0.5) / w as f32`
//!   --> src/main.rs:3:13
//!   |
//! 3 |         let u = (x as f32 + 0.5) / w as f32;
//!   |                 ^^^^^^^^^^^^^^^^^^^^^^^^^^^
//! ```
//!
//! The `help:` block shows the fix's message, the fixed code inline when it
//! is one short line, and the fixed line(s) of the file (rendered from the
//! text with the fix applied, so the line numbers are those after the fix).
//! An unsafe fix says so in a note. Problems (parse errors) and input errors
//! are rendered as errors naming the path, line and column.

use std::io::{self, Write};

use codespan_reporting::diagnostic::{Diagnostic as CsDiagnostic, Label, Severity};
use codespan_reporting::files::{Error as FilesError, SimpleFile};
use codespan_reporting::term::termcolor::{Ansi, NoColor, WriteColor};
use codespan_reporting::term::{self, Chars, Config};

use super::{
    clamp_span, display_path, fixed_snippet, FileOutput, InputError, Summary, PARSE_ERROR,
};
use crate::diagnostic::{Applicability, Diagnostic, Level};

pub(super) fn emit(
    files: &[FileOutput],
    errors: &[InputError],
    color: bool,
    out: &mut dyn Write,
) -> io::Result<()> {
    if color {
        let mut w = Ansi::new(out);
        render(files, errors, &mut w)
    } else {
        let mut w = NoColor::new(out);
        render(files, errors, &mut w)
    }
}

fn config() -> Config {
    Config {
        chars: Chars::ascii(),
        ..Config::default()
    }
}

fn severity(level: Level) -> Severity {
    match level {
        Level::Warning => Severity::Warning,
        Level::Error => Severity::Error,
    }
}

fn io_err(e: FilesError) -> io::Error {
    match e {
        FilesError::Io(e) => e,
        other => io::Error::other(other.to_string()),
    }
}

fn render<W: WriteColor>(files: &[FileOutput], errors: &[InputError], w: &mut W) -> io::Result<()> {
    let config = config();
    for e in errors {
        let d = CsDiagnostic::<()>::error()
            .with_code(e.kind.id())
            .with_message(format!("{}: {}", display_path(&e.path), e.message));
        let empty = SimpleFile::new(display_path(&e.path), String::new());
        term::emit_to_write_style(w, &config, &empty, &d).map_err(io_err)?;
    }
    for f in files {
        let file = SimpleFile::new(display_path(&f.source.path), f.source.text.as_str());
        for p in &f.report.problems {
            let mut d = CsDiagnostic::error()
                .with_code(PARSE_ERROR)
                .with_message(&p.message);
            match p.span {
                Some(span) => {
                    let span = clamp_span(f.source, span);
                    d = d.with_label(Label::primary((), span.start..span.end));
                }
                None => {
                    d = d.with_message(format!("{}: {}", display_path(&f.source.path), p.message));
                }
            }
            term::emit_to_write_style(w, &config, &file, &d).map_err(io_err)?;
        }
        for diag in &f.report.diagnostics {
            render_diagnostic(f, &file, diag, &config, w)?;
        }
    }
    let summary = Summary::new(files, errors);
    if !summary.is_clean() {
        writeln!(w, "{summary}")?;
    }
    Ok(())
}

/// One finding as `human` renders it (its snippet and its `help:` block),
/// for formats that carry a rendered copy (cargo's `rendered`).
pub fn render_one(f: &FileOutput, diag: &Diagnostic, color: bool) -> io::Result<String> {
    let file = SimpleFile::new(display_path(&f.source.path), f.source.text.as_str());
    let mut buf = Vec::new();
    if color {
        render_diagnostic(f, &file, diag, &config(), &mut Ansi::new(&mut buf))?;
    } else {
        render_diagnostic(f, &file, diag, &config(), &mut NoColor::new(&mut buf))?;
    }
    Ok(String::from_utf8_lossy(&buf).into_owned())
}

fn render_diagnostic<W: WriteColor>(
    f: &FileOutput,
    file: &SimpleFile<String, &str>,
    diag: &Diagnostic,
    config: &Config,
    w: &mut W,
) -> io::Result<()> {
    let primary = clamp_span(f.source, diag.primary.span);
    let mut labels =
        vec![Label::primary((), primary.start..primary.end).with_message(&diag.primary.message)];
    for l in &diag.secondary {
        let s = clamp_span(f.source, l.span);
        labels.push(Label::secondary((), s.start..s.end).with_message(&l.message));
    }
    let d = CsDiagnostic::new(severity(diag.level))
        .with_code(diag.rule)
        .with_message(&diag.message)
        .with_labels(labels)
        .with_notes(diag.notes.iter().map(|n| format!("note: {n}")).collect());
    term::emit_to_write_style(w, config, file, &d).map_err(io_err)?;

    let Some(fix) = &diag.fix else {
        return Ok(());
    };
    let applied = crate::fix::apply_fix(&f.source.text, fix);
    let mut message = fix.message.clone();
    if let Some(code) = applied
        .as_ref()
        .and_then(|(fixed, _)| fixed_snippet(f.source, diag, fixed))
    {
        message = format!("{message}: `{code}`");
    }
    let mut help = CsDiagnostic::help().with_message(message);
    if fix.applicability == Applicability::Unsafe {
        help = help.with_note(
            "note: this fix may change behaviour: it is applied only with `--fix --unsafe-fixes`",
        );
    }
    // A fix that only deletes has nothing to underline in the fixed text.
    let only_deletes = fix.edits.iter().all(|e| e.replacement.is_empty());
    match applied {
        Some((fixed, spans)) if !spans.is_empty() && !only_deletes => {
            let fixed_file = SimpleFile::new(file.name().clone(), fixed.as_str());
            // Underline the changed code in the fixed text: replacements on
            // one line are merged into one underline.
            let mut merged: Vec<(usize, usize)> = Vec::new();
            for s in &spans {
                match merged.last_mut() {
                    Some(last) if !fixed[last.1..s.start].contains('\n') => last.1 = s.end,
                    _ => merged.push((s.start, s.end)),
                }
            }
            let labels = merged
                .into_iter()
                .map(|(start, end)| Label::primary((), start..end))
                .collect();
            let help = help.with_labels(labels);
            term::emit_to_write_style(w, config, &fixed_file, &help).map_err(io_err)?;
        }
        _ => {
            term::emit_to_write_style(w, config, file, &help).map_err(io_err)?;
        }
    }
    Ok(())
}
