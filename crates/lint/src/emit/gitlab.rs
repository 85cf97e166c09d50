//! `gitlab`: a GitLab Code Quality report (a JSON array of Code Climate
//! issues), for `artifacts: reports: codequality:`.
//!
//! Each finding is `{type, check_name, description, categories, severity,
//! fingerprint, location: {path, lines: {begin, end}}, engine_name}`.
//! `severity` is `minor` for warnings, `major` for errors and `critical`
//! for problems (parse errors) and input errors, which kept code from being
//! checked. `fingerprint` is the finding's fingerprint
//! ([`crate::baseline`]), the one SARIF and baselines use, so GitLab
//! matches findings across pipelines by it; problems get a hash of the id,
//! path and message. `location.path` is the path as given: run from the
//! repository's root.

use std::collections::HashMap;
use std::io::{self, Write};

use serde_json::{json, Value};

use super::{clamp_span, display_path, FileOutput, InputError, PARSE_ERROR};
use crate::baseline::{fingerprint_path, fingerprints, fnv1a};
use crate::diagnostic::Level;

fn issue(
    check: &str,
    description: &str,
    severity: &str,
    fingerprint: String,
    path: &str,
    lines: (usize, usize),
) -> Value {
    json!({
        "type": "issue",
        "check_name": check,
        "description": description,
        "categories": ["Bug Risk"],
        "severity": severity,
        "fingerprint": fingerprint,
        "location": {
            "path": path,
            "lines": { "begin": lines.0, "end": lines.1 },
        },
        "engine_name": "halfpixel",
    })
}

pub(super) fn emit(
    files: &[FileOutput],
    errors: &[InputError],
    out: &mut dyn Write,
) -> io::Result<()> {
    let mut issues = Vec::new();
    let mut problem_seen: HashMap<u64, usize> = HashMap::new();
    let mut problem_fingerprint = |id: &str, path: &str, message: &str| {
        let hash = fnv1a(&[id, path, message]);
        let n = problem_seen.entry(hash).or_insert(0);
        *n += 1;
        format!("{hash:016x}:{n}")
    };
    for e in errors {
        let path = display_path(&e.path);
        let fp = problem_fingerprint(e.kind.id(), &fingerprint_path(&e.path), &e.message);
        issues.push(issue(
            e.kind.id(),
            &e.message,
            "critical",
            fp,
            &path,
            (1, 1),
        ));
    }
    for f in files {
        let path = display_path(&f.source.path);
        for p in &f.report.problems {
            let lines = p.span.map_or((1, 1), |s| {
                let s = clamp_span(f.source, s);
                (
                    f.source.line_col(s.start).line,
                    f.source.line_col(s.end).line,
                )
            });
            let fp =
                problem_fingerprint(PARSE_ERROR, &fingerprint_path(&f.source.path), &p.message);
            issues.push(issue(PARSE_ERROR, &p.message, "critical", fp, &path, lines));
        }
        let fps = fingerprints(f.source, &f.report.diagnostics);
        for (d, fp) in f.report.diagnostics.iter().zip(fps) {
            let s = clamp_span(f.source, d.primary.span);
            let lines = (
                f.source.line_col(s.start).line,
                f.source.line_col(s.end).line,
            );
            let severity = match d.level {
                Level::Warning => "minor",
                Level::Error => "major",
            };
            issues.push(issue(d.rule, &d.message, severity, fp, &path, lines));
        }
    }
    serde_json::to_writer_pretty(&mut *out, &issues).map_err(io::Error::other)?;
    writeln!(out)
}
