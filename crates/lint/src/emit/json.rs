//! `json`: one versioned document per run. The schema is documented in
//! `docs/json-schema.md`; bump [`SCHEMA_VERSION`] on any incompatible change
//! (adding fields is compatible).

use std::io::{self, Write};

use serde::Serialize;

use super::{
    applicability_name, clamp_span, display_path, FileOutput, InputError, Summary, PARSE_ERROR,
};
use crate::diagnostic::Label;
use crate::source::{SourceFile, Span};

pub const SCHEMA_VERSION: u32 = 1;

#[derive(Serialize)]
struct Document<'a> {
    version: u32,
    tool: Tool,
    files: Vec<JsonFile<'a>>,
    diagnostics: Vec<JsonDiagnostic<'a>>,
    problems: Vec<JsonProblem<'a>>,
    summary: JsonSummary,
}

#[derive(Serialize)]
struct Tool {
    name: &'static str,
    version: &'static str,
}

#[derive(Serialize)]
struct JsonFile<'a> {
    path: String,
    language: &'a str,
    analysed: bool,
}

#[derive(Serialize)]
struct Position {
    line: usize,
    column: usize,
}

#[derive(Serialize)]
struct Range {
    byte_start: usize,
    byte_end: usize,
    start: Position,
    end: Position,
}

#[derive(Serialize)]
struct JsonLabel<'a> {
    message: &'a str,
    range: Range,
}

#[derive(Serialize)]
struct JsonEdit<'a> {
    range: Range,
    replacement: &'a str,
}

#[derive(Serialize)]
struct JsonFix<'a> {
    message: &'a str,
    applicability: &'static str,
    edits: Vec<JsonEdit<'a>>,
}

#[derive(Serialize)]
struct JsonDiagnostic<'a> {
    rule: &'a str,
    level: &'static str,
    message: &'a str,
    path: String,
    primary: JsonLabel<'a>,
    labels: Vec<JsonLabel<'a>>,
    notes: &'a [String],
    fix: Option<JsonFix<'a>>,
}

#[derive(Serialize)]
struct JsonProblem<'a> {
    kind: &'static str,
    message: &'a str,
    path: String,
    range: Option<Range>,
}

#[derive(Serialize)]
struct JsonSummary {
    diagnostics: usize,
    fixable: usize,
    unsafe_fixable: usize,
    problems: usize,
}

fn range(source: &SourceFile, span: Span) -> Range {
    let span = clamp_span(source, span);
    let start = source.line_col(span.start);
    let end = source.line_col(span.end);
    Range {
        byte_start: span.start,
        byte_end: span.end,
        start: Position {
            line: start.line,
            column: start.column,
        },
        end: Position {
            line: end.line,
            column: end.column,
        },
    }
}

fn label<'a>(source: &SourceFile, l: &'a Label) -> JsonLabel<'a> {
    JsonLabel {
        message: &l.message,
        range: range(source, l.span),
    }
}

pub(super) fn emit(
    files: &[FileOutput],
    errors: &[InputError],
    out: &mut dyn Write,
) -> io::Result<()> {
    let summary = Summary::new(files, errors);
    let mut doc = Document {
        version: SCHEMA_VERSION,
        tool: Tool {
            name: "halfpixel",
            version: env!("CARGO_PKG_VERSION"),
        },
        files: Vec::new(),
        diagnostics: Vec::new(),
        problems: Vec::new(),
        summary: JsonSummary {
            diagnostics: summary.findings,
            fixable: summary.fixable,
            unsafe_fixable: summary.unsafe_fixable,
            problems: summary.errors,
        },
    };
    for e in errors {
        doc.problems.push(JsonProblem {
            kind: e.kind.id(),
            message: &e.message,
            path: display_path(&e.path),
            range: None,
        });
    }
    for f in files {
        let path = display_path(&f.source.path);
        doc.files.push(JsonFile {
            path: path.clone(),
            language: f.source.language.name(),
            analysed: f.report.analysed,
        });
        for p in &f.report.problems {
            doc.problems.push(JsonProblem {
                kind: PARSE_ERROR,
                message: &p.message,
                path: path.clone(),
                range: p.span.map(|s| range(f.source, s)),
            });
        }
        for d in &f.report.diagnostics {
            doc.diagnostics.push(JsonDiagnostic {
                rule: d.rule,
                level: d.level.name(),
                message: &d.message,
                path: path.clone(),
                primary: label(f.source, &d.primary),
                labels: d.secondary.iter().map(|l| label(f.source, l)).collect(),
                notes: &d.notes,
                fix: d.fix.as_ref().map(|fix| JsonFix {
                    message: &fix.message,
                    applicability: applicability_name(fix.applicability),
                    edits: fix
                        .edits
                        .iter()
                        .map(|e| JsonEdit {
                            range: range(f.source, e.span),
                            replacement: &e.replacement,
                        })
                        .collect(),
                }),
            });
        }
    }
    serde_json::to_writer_pretty(&mut *out, &doc).map_err(io::Error::other)?;
    writeln!(out)
}
