//! `sarif`: SARIF 2.1.0, one run per invocation.
//!
//! - `runs[0].tool.driver`: name `halfpixel`, the crate version, and `rules`:
//!   every rule of [`rules::all`] plus the `unused-suppression` and
//!   `invalid-suppression` pseudo-rules
//!   (and, should a diagnostic carry an id outside both, a minimal descriptor
//!   for it, so that every result has a `ruleIndex`). `notifications` holds
//!   the descriptors of the problem ids (`parse-error`, `unreadable-file`,
//!   `invalid-utf8`, `internal-error`).
//! - `columnKind` is `utf16CodeUnits`: `startColumn`/`endColumn` (1-based,
//!   end exclusive), `charOffset` and `charLength` all count UTF-16 code
//!   units, as most SARIF viewers expect.
//! - `artifactLocation.uri` is the path as given, relative paths made
//!   relative to `%SRCROOT%` (`uriBaseId`), percent-encoded; absolute paths
//!   become `file://` URIs.
//! - `tool.driver.informationUri` is the project's home page; each rule has
//!   a `helpUri`, the web page of its documentation.
//! - Each result has `partialFingerprints.primaryLocationLineHash`: the
//!   finding's fingerprint (`<16 hex digits>:<n>`, see [`crate::baseline`]),
//!   the value baselines and GitLab reports use. It carries no line number,
//!   so it survives moved code and edits elsewhere in the file.
//! - Problems and input errors become `invocations[0].toolExecutionNotifications`
//!   with level `error`; `executionSuccessful` is false when there is any,
//!   since part of the input then went unanalysed.

use std::collections::HashMap;
use std::io::{self, Write};
use std::path::Path;

use serde_json::{json, Value};

use super::{
    applicability_name, clamp_span, help_uri, FileOutput, InputError, InputErrorKind, HOMEPAGE,
    PARSE_ERROR,
};
use crate::baseline::fingerprints;
use crate::diagnostic::Level;
use crate::rules::{self, UNUSED_SUPPRESSION};
use crate::source::{SourceFile, Span};

const SCHEMA: &str =
    "https://docs.oasis-open.org/sarif/sarif/v2.1.0/errata01/os/schemas/sarif-schema-2.1.0.json";

/// UTF-16 positions within one source file.
struct Utf16Index<'a> {
    source: &'a SourceFile,
    /// UTF-16 offset of the start of each line.
    line_starts: Vec<usize>,
}

impl<'a> Utf16Index<'a> {
    fn new(source: &'a SourceFile) -> Self {
        let mut line_starts = Vec::with_capacity(source.line_count());
        let mut acc = 0;
        for i in 0..source.line_count() {
            line_starts.push(acc);
            let start = source.line_start(i);
            let end = if i + 1 < source.line_count() {
                source.line_start(i + 1)
            } else {
                source.text.len()
            };
            acc += source.text[start..end].encode_utf16().count();
        }
        Utf16Index {
            source,
            line_starts,
        }
    }

    /// (1-based line, 1-based UTF-16 column, 0-based UTF-16 offset).
    fn position(&self, offset: usize) -> (usize, usize, usize) {
        let line = self.source.line_index(offset);
        let start = self.source.line_start(line);
        let col = self.source.text[start..offset].encode_utf16().count();
        (line + 1, col + 1, self.line_starts[line] + col)
    }

    fn region(&self, span: Span) -> Value {
        let span = clamp_span(self.source, span);
        let (start_line, start_column, start_offset) = self.position(span.start);
        let (end_line, end_column, end_offset) = self.position(span.end);
        json!({
            "startLine": start_line,
            "startColumn": start_column,
            "endLine": end_line,
            "endColumn": end_column,
            "charOffset": start_offset,
            "charLength": end_offset - start_offset,
        })
    }
}

/// A URI reference for a path: relative paths against `%SRCROOT%`.
fn artifact_location(path: &Path) -> Value {
    let s = path.to_string_lossy().replace('\\', "/");
    if path.is_absolute() || s.starts_with('/') {
        let s = if s.starts_with('/') {
            s
        } else {
            format!("/{s}")
        };
        json!({ "uri": format!("file://{}", percent_encode(&s)) })
    } else {
        let s = s.trim_start_matches("./");
        json!({ "uri": percent_encode(s), "uriBaseId": "%SRCROOT%" })
    }
}

fn percent_encode(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

fn level(level: Level) -> &'static str {
    match level {
        Level::Warning => "warning",
        Level::Error => "error",
    }
}

/// `missing-half-offset` -> `MissingHalfOffset`.
fn pascal_case(id: &str) -> String {
    id.split(['-', '_'])
        .map(|w| {
            let mut c = w.chars();
            match c.next() {
                Some(f) => f.to_uppercase().chain(c).collect::<String>(),
                None => String::new(),
            }
        })
        .collect()
}

/// The body of a `## title` section of a rule's markdown docs.
fn section<'d>(docs: &'d str, title: &str) -> Option<&'d str> {
    let mut start = None;
    let mut offset = 0;
    for line in docs.split_inclusive('\n') {
        let heading = line.trim_start_matches('#');
        let is_heading = line.starts_with('#') && heading.starts_with(' ');
        if let Some(s) = start {
            if is_heading {
                return Some(docs[s..offset].trim()).filter(|t| !t.is_empty());
            }
        } else if is_heading && heading.trim().eq_ignore_ascii_case(title) {
            start = Some(offset + line.len());
        }
        offset += line.len();
    }
    start.map(|s| docs[s..].trim()).filter(|t| !t.is_empty())
}

fn full_description(summary: &str, docs: &str) -> String {
    let parts: Vec<&str> = ["What it does", "Why is this bad?"]
        .iter()
        .filter_map(|t| section(docs, t))
        .collect();
    if parts.is_empty() {
        summary.to_string()
    } else {
        parts.join("\n\n")
    }
}

struct RuleTable {
    descriptors: Vec<Value>,
    index: HashMap<String, usize>,
}

impl RuleTable {
    fn new() -> Self {
        let mut t = RuleTable {
            descriptors: Vec::new(),
            index: HashMap::new(),
        };
        for rule in rules::all()
            .iter()
            .chain([&crate::suppress::INVALID_SUPPRESSION_RULE])
        {
            let summary = rule.summary();
            let short = if summary.is_empty() { rule.id } else { summary };
            t.push(
                rule.id,
                json!({
                    "id": rule.id,
                    "name": pascal_case(rule.id),
                    "shortDescription": { "text": short },
                    "fullDescription": { "text": full_description(short, rule.docs) },
                    "help": { "text": rule.docs, "markdown": rule.docs },
                    "helpUri": help_uri(rule.id),
                    "defaultConfiguration": { "level": level(rule.level) },
                    "properties": { "fix": rule.fix.name() },
                }),
            );
        }
        if !t.index.contains_key(UNUSED_SUPPRESSION) {
            let text = "A `// halfpixel: allow(rule-id)` comment that silences nothing.";
            let help = "A suppression comment that silences nothing hides nothing today and \
                        will hide a real finding tomorrow. Remove it, or fix the rule id it names.";
            t.push(
                UNUSED_SUPPRESSION,
                json!({
                    "id": UNUSED_SUPPRESSION,
                    "name": pascal_case(UNUSED_SUPPRESSION),
                    "shortDescription": { "text": text },
                    "fullDescription": { "text": help },
                    "help": { "text": help, "markdown": help },
                    "helpUri": help_uri(UNUSED_SUPPRESSION),
                    "defaultConfiguration": { "level": "warning" },
                    "properties": { "fix": "none" },
                }),
            );
        }
        t
    }

    fn push(&mut self, id: &str, descriptor: Value) {
        self.index.insert(id.to_string(), self.descriptors.len());
        self.descriptors.push(descriptor);
    }

    /// The index of a rule, adding a minimal descriptor for an unknown id.
    fn index_of(&mut self, id: &str) -> usize {
        if let Some(&i) = self.index.get(id) {
            return i;
        }
        self.push(
            id,
            json!({
                "id": id,
                "name": pascal_case(id),
                "shortDescription": { "text": id },
                "defaultConfiguration": { "level": "warning" },
            }),
        );
        self.descriptors.len() - 1
    }
}

fn notification_ids() -> Vec<(&'static str, &'static str)> {
    let mut v = vec![(
        PARSE_ERROR,
        "a file, or part of it, could not be parsed and was not analysed",
    )];
    v.extend(
        InputErrorKind::all()
            .iter()
            .map(|k| (k.id(), k.description())),
    );
    v
}

pub(super) fn emit(
    files: &[FileOutput],
    errors: &[InputError],
    out: &mut dyn Write,
) -> io::Result<()> {
    let mut rules = RuleTable::new();
    let notification_ids = notification_ids();
    let notification_index = |id: &str| notification_ids.iter().position(|(n, _)| *n == id);
    let notify = |id: &str, message: &str, location: Option<Value>| {
        let mut n = json!({
            "descriptor": { "id": id, "index": notification_index(id) },
            "level": "error",
            "message": { "text": message },
        });
        if let Some(l) = location {
            n["locations"] = json!([{ "physicalLocation": l }]);
        }
        n
    };

    let mut results = Vec::new();
    let mut notifications = Vec::new();
    let mut artifacts = Vec::new();

    for e in errors {
        notifications.push(notify(
            e.kind.id(),
            &format!("{}: {}", e.path.display(), e.message),
            Some(json!({ "artifactLocation": artifact_location(&e.path) })),
        ));
    }

    for f in files {
        let report = f.report;
        if report.diagnostics.is_empty() && report.problems.is_empty() {
            continue;
        }
        let index = Utf16Index::new(f.source);
        let artifact_index = artifacts.len();
        let mut location = artifact_location(&f.source.path);
        artifacts.push(json!({
            "location": location.clone(),
            "sourceLanguage": f.source.language.name(),
        }));
        location["index"] = json!(artifact_index);
        let physical = |span: Span| {
            json!({
                "artifactLocation": location.clone(),
                "region": index.region(span),
            })
        };

        for p in &report.problems {
            let loc = match p.span {
                Some(s) => physical(s),
                None => json!({ "artifactLocation": location.clone() }),
            };
            notifications.push(notify(PARSE_ERROR, &p.message, Some(loc)));
        }

        let fingerprints = fingerprints(f.source, &report.diagnostics);
        for (d, fingerprint) in report.diagnostics.iter().zip(fingerprints) {
            let primary = clamp_span(f.source, d.primary.span);

            let mut primary_location = json!({ "physicalLocation": physical(primary) });
            primary_location["physicalLocation"]["region"]["snippet"] =
                json!({ "text": f.source.slice(primary) });
            if !d.primary.message.is_empty() {
                primary_location["message"] = json!({ "text": d.primary.message });
            }
            let mut result = json!({
                "ruleId": d.rule,
                "ruleIndex": rules.index_of(d.rule),
                "level": level(d.level),
                "message": { "text": message_text(d) },
                "locations": [primary_location],
                "partialFingerprints": {
                    "primaryLocationLineHash": fingerprint,
                },
            });
            if !d.secondary.is_empty() {
                result["relatedLocations"] = d
                    .secondary
                    .iter()
                    .enumerate()
                    .map(|(i, l)| {
                        json!({
                            "id": i + 1,
                            "physicalLocation": physical(l.span),
                            "message": { "text": if l.message.is_empty() { "related" } else { &l.message } },
                        })
                    })
                    .collect();
            }
            if let Some(fix) = &d.fix {
                let mut edits: Vec<_> = fix.edits.iter().collect();
                edits.sort_by_key(|e| (e.span.start, e.span.end));
                result["fixes"] = json!([{
                    "description": { "text": fix.message },
                    "artifactChanges": [{
                        "artifactLocation": location.clone(),
                        "replacements": edits.iter().map(|e| json!({
                            "deletedRegion": index.region(e.span),
                            "insertedContent": { "text": e.replacement },
                        })).collect::<Vec<_>>(),
                    }],
                    "properties": { "applicability": applicability_name(fix.applicability) },
                }]);
            }
            results.push(result);
        }
    }

    let successful = notifications.is_empty();
    let log = json!({
        "$schema": SCHEMA,
        "version": "2.1.0",
        "runs": [{
            "tool": {
                "driver": {
                    "name": "halfpixel",
                    "version": env!("CARGO_PKG_VERSION"),
                    "semanticVersion": env!("CARGO_PKG_VERSION"),
                    "informationUri": HOMEPAGE,
                    "rules": rules.descriptors,
                    "notifications": notification_ids.iter().map(|(id, text)| json!({
                        "id": id,
                        "name": pascal_case(id),
                        "shortDescription": { "text": text },
                        "defaultConfiguration": { "level": "error" },
                    })).collect::<Vec<_>>(),
                }
            },
            "invocations": [{
                "executionSuccessful": successful,
                "toolExecutionNotifications": notifications,
            }],
            "originalUriBaseIds": {
                "%SRCROOT%": { "description": { "text": "the directory halfpixel was run in" } }
            },
            "artifacts": artifacts,
            "columnKind": "utf16CodeUnits",
            "results": results,
        }],
    });
    serde_json::to_writer_pretty(&mut *out, &log).map_err(io::Error::other)?;
    writeln!(out)
}

/// The result message: the diagnostic's message, then its notes.
fn message_text(d: &crate::diagnostic::Diagnostic) -> String {
    let mut s = d.message.clone();
    for n in &d.notes {
        s.push_str("\nnote: ");
        s.push_str(n);
    }
    s
}
