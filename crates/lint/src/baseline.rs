//! Fingerprints and baselines: which findings are new.
//!
//! A finding's fingerprint is `<16 hex digits>:<n>`: a 64-bit FNV-1a hash of
//! the rule id, the path (as shown, `/`-separated, without a leading `./`),
//! the flagged text and the signature of the enclosing function, both with
//! whitespace removed, and `n`, the 1-based occurrence of that hash in the
//! file. It carries no line number, so it survives edits elsewhere in the
//! file, reformatting and moved code; it changes when the flagged code, the
//! function's signature, the path or the rule changes. SARIF's
//! `partialFingerprints`, GitLab's `fingerprint` and baseline files use it.
//!
//! The enclosing function is found in the text, language-neutrally: the
//! nearest line at or above the finding that starts a `fn` (after
//! attributes such as `@fragment` and qualifiers such as `pub`, `const`,
//! `async`, `unsafe`, `extern "C"`) and is indented less than the finding's
//! line (or is the finding's own line, before it). Its signature runs from
//! `fn` to the first `{` or `;` outside brackets.
//!
//! A baseline file (`--write-baseline`, `--baseline`) is a JSON document:
//! `{"version": 1, "tool": "halfpixel", "findings": [{"fingerprint", "rule",
//! "path", "line", "message"}]}`. Only `fingerprint` is used for matching;
//! the rest is there for people reading the file.

use std::collections::{HashMap, HashSet};
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::diagnostic::Diagnostic;
use crate::driver::{CheckRun, Outcome};
use crate::source::SourceFile;

/// The version of the baseline file format.
pub const BASELINE_VERSION: u32 = 1;

/// 64-bit FNV-1a over the parts, separated: stable across platforms and
/// Rust versions.
pub fn fnv1a(parts: &[&str]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for (i, p) in parts.iter().enumerate() {
        if i > 0 {
            h ^= 0xff;
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        for b in p.bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    h
}

/// The path as it enters a fingerprint.
pub fn fingerprint_path(path: &Path) -> String {
    let s = path.to_string_lossy().replace('\\', "/");
    let mut s = s.as_str();
    while let Some(rest) = s.strip_prefix("./") {
        s = rest;
    }
    s.to_string()
}

/// Code with whitespace removed and trailing commas before a closing
/// bracket dropped, so rustfmt's rewrapping does not change it.
pub fn normalize(code: &str) -> String {
    let mut out = String::with_capacity(code.len());
    for c in code.chars().filter(|c| !c.is_whitespace()) {
        if matches!(c, ')' | ']' | '}' | '>') && out.ends_with(',') {
            out.pop();
        }
        out.push(c);
    }
    out
}

fn indentation(line: &str) -> usize {
    line.len() - line.trim_start().len()
}

/// The rest of a trimmed line after its `fn` keyword, when the line starts
/// a function.
fn after_fn_keyword(line: &str) -> Option<usize> {
    let trimmed_at = indentation(line);
    let mut rest = &line[trimmed_at..];
    loop {
        rest = rest.trim_start();
        if let Some(r) = rest.strip_prefix('@') {
            // A WGSL attribute: `@fragment`, `@compute @workgroup_size(8, 8)`.
            let name_end = r
                .find(|c: char| !(c.is_alphanumeric() || c == '_'))
                .unwrap_or(r.len());
            let mut r = &r[name_end..];
            if r.trim_start().starts_with('(') {
                let close = r.find(')')?;
                r = &r[close + 1..];
            }
            rest = r;
            continue;
        }
        if let Some(r) = rest.strip_prefix("pub(") {
            rest = &r[r.find(')')? + 1..];
            continue;
        }
        if let Some(r) = rest.strip_prefix("extern") {
            let r = r.trim_start();
            rest = match r.strip_prefix('"') {
                Some(abi) => &abi[abi.find('"')? + 1..],
                None => r,
            };
            continue;
        }
        let word_end = rest
            .find(|c: char| !(c.is_alphanumeric() || c == '_'))
            .unwrap_or(rest.len());
        match &rest[..word_end] {
            "pub" | "const" | "async" | "unsafe" | "default" | "safe" => {
                rest = &rest[word_end..];
            }
            "fn" => return Some(line.len() - rest.len()),
            _ => return None,
        }
    }
}

/// The normalized signature of the function enclosing `offset`, or `""`
/// at the top level.
pub fn enclosing_signature(source: &SourceFile, offset: usize) -> String {
    let offset = offset.min(source.text.len());
    let line = source.line_index(offset);
    let own = source.line_text(line);
    let own_indent = indentation(own);
    for k in (0..=line).rev() {
        let text = source.line_text(k);
        if k < line && (text.trim().is_empty() || indentation(text) >= own_indent) {
            continue;
        }
        let Some(fn_at) = after_fn_keyword(text) else {
            continue;
        };
        let start = source.line_start(k) + fn_at;
        if start > offset {
            continue;
        }
        return normalize(signature_text(&source.text[start..]));
    }
    String::new()
}

/// From `fn` to the first `{` or `;` outside brackets (at most 4 KiB).
fn signature_text(from_fn: &str) -> &str {
    let mut depth = 0i32;
    for (i, c) in from_fn.char_indices() {
        if i > 4096 {
            return &from_fn[..i];
        }
        match c {
            '(' | '[' | '<' => depth += 1,
            ')' | ']' => depth -= 1,
            // `->` is not a closing bracket.
            '>' if !from_fn[..i].ends_with('-') => depth -= 1,
            '{' | ';' if depth <= 0 => return &from_fn[..i],
            _ => {}
        }
    }
    from_fn
}

/// The fingerprint of each diagnostic of one file, in order.
pub fn fingerprints(source: &SourceFile, diagnostics: &[Diagnostic]) -> Vec<String> {
    let path = fingerprint_path(&source.path);
    let mut seen: HashMap<u64, usize> = HashMap::new();
    diagnostics
        .iter()
        .map(|d| {
            let span = crate::emit::clamp_span(source, d.primary.span);
            let code = normalize(source.slice(span));
            let signature = enclosing_signature(source, span.start);
            let hash = fnv1a(&[d.rule, &path, &code, &signature]);
            let n = seen.entry(hash).or_insert(0);
            *n += 1;
            format!("{hash:016x}:{n}")
        })
        .collect()
}

/// One recorded finding of a baseline file.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Eq)]
pub struct BaselineEntry {
    pub fingerprint: String,
    #[serde(default)]
    pub rule: String,
    #[serde(default)]
    pub path: String,
    #[serde(default)]
    pub line: usize,
    #[serde(default)]
    pub message: String,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct BaselineFile {
    version: u32,
    #[serde(default)]
    tool: String,
    findings: Vec<BaselineEntry>,
}

/// The findings of a baseline file.
#[derive(Clone, Debug, Default)]
pub struct Baseline {
    pub entries: Vec<BaselineEntry>,
    fingerprints: HashSet<String>,
}

impl Baseline {
    /// Every finding of a run.
    pub fn from_run(run: &CheckRun) -> Baseline {
        let mut entries = Vec::new();
        for f in &run.files {
            if let Outcome::Linted { source, report, .. } = &f.outcome {
                let fps = fingerprints(source, &report.diagnostics);
                for (d, fp) in report.diagnostics.iter().zip(fps) {
                    let span = crate::emit::clamp_span(source, d.primary.span);
                    entries.push(BaselineEntry {
                        fingerprint: fp,
                        rule: d.rule.to_string(),
                        path: fingerprint_path(&source.path),
                        line: source.line_col(span.start).line,
                        message: d.message.clone(),
                    });
                }
            }
        }
        entries.sort_by(|a, b| {
            (&a.path, a.line, &a.rule, &a.fingerprint).cmp(&(
                &b.path,
                b.line,
                &b.rule,
                &b.fingerprint,
            ))
        });
        Baseline::from_entries(entries)
    }

    fn from_entries(entries: Vec<BaselineEntry>) -> Baseline {
        let fingerprints = entries.iter().map(|e| e.fingerprint.clone()).collect();
        Baseline {
            entries,
            fingerprints,
        }
    }

    /// Parses a baseline file's text; the error names what is wrong.
    pub fn parse(text: &str) -> Result<Baseline, String> {
        let file: BaselineFile = serde_json::from_str(text).map_err(|e| e.to_string())?;
        if file.version != BASELINE_VERSION {
            return Err(format!(
                "unsupported baseline version {} (this halfpixel writes version {BASELINE_VERSION})",
                file.version
            ));
        }
        Ok(Baseline::from_entries(file.findings))
    }

    /// Reads a baseline file.
    pub fn read(path: &Path) -> Result<Baseline, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {}", path.display(), e))?;
        Baseline::parse(&text).map_err(|e| format!("{}: not a baseline file: {e}", path.display()))
    }

    /// The baseline file's text.
    pub fn to_json(&self) -> String {
        let file = BaselineFile {
            version: BASELINE_VERSION,
            tool: "halfpixel".to_string(),
            findings: self.entries.clone(),
        };
        let mut s = serde_json::to_string_pretty(&file).unwrap_or_default();
        s.push('\n');
        s
    }

    /// Writes the baseline file (atomically).
    pub fn write(&self, path: &Path) -> std::io::Result<()> {
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        let mut tmp = tempfile::NamedTempFile::new_in(dir)?;
        std::io::Write::write_all(&mut tmp, self.to_json().as_bytes())?;
        tmp.persist(path).map_err(|e| e.error)?;
        Ok(())
    }

    pub fn contains(&self, fingerprint: &str) -> bool {
        self.fingerprints.contains(fingerprint)
    }

    pub fn len(&self) -> usize {
        self.entries.len()
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }
}

/// Keeps, in every linted file of the run, only the findings `keep`
/// accepts (given the file, the finding and its fingerprint). Problems
/// (parse errors) are kept: they say what was not checked.
pub fn retain_findings(
    run: &mut CheckRun,
    mut keep: impl FnMut(&SourceFile, &Diagnostic, &str) -> bool,
) {
    for f in &mut run.files {
        if let Outcome::Linted { source, report, .. } = &mut f.outcome {
            if report.diagnostics.is_empty() {
                continue;
            }
            let fps = fingerprints(source, &report.diagnostics);
            let mut i = 0;
            report.diagnostics.retain(|d| {
                let k = keep(source, d, &fps[i]);
                i += 1;
                k
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::Language;

    #[test]
    fn signature_of_nested_and_attributed_functions() {
        let text = "pub(crate) async fn outer(\n    w: u32,\n) -> f32 {\n    fn inner(x: u32) -> u32 {\n        x + 1\n    }\n    let a = 1;\n}\n@compute @workgroup_size(8, 8)\nfn cs(@builtin(global_invocation_id) id: vec3<u32>) {\n    let b = 2;\n}\nconst C: u32 = 3;\n";
        let s = SourceFile::new("a.rs", Language::Rust, text);
        let at = |needle: &str| text.find(needle).unwrap();
        assert_eq!(enclosing_signature(&s, at("x + 1")), "fninner(x:u32)->u32");
        assert_eq!(enclosing_signature(&s, at("let a")), "fnouter(w:u32)->f32");
        assert_eq!(
            enclosing_signature(&s, at("let b")),
            "fncs(@builtin(global_invocation_id)id:vec3<u32>)"
        );
        assert_eq!(enclosing_signature(&s, at("C: u32")), "");
    }

    #[test]
    fn one_line_function_and_normalization() {
        let text = "fn f(h: u32) { let v = y as f32 / h as f32; }\n";
        let s = SourceFile::new("a.rs", Language::Rust, text);
        assert_eq!(
            enclosing_signature(&s, text.find("y as").unwrap()),
            "fnf(h:u32)"
        );
        assert_eq!(normalize("f(\n    a,\n    b,\n)"), "f(a,b)");
    }

    #[test]
    fn baseline_round_trips_and_rejects_other_versions() {
        let b = Baseline::from_entries(vec![BaselineEntry {
            fingerprint: "00ff:1".into(),
            rule: "r".into(),
            path: "a.rs".into(),
            line: 3,
            message: "m".into(),
        }]);
        let back = Baseline::parse(&b.to_json()).unwrap();
        assert!(back.contains("00ff:1"));
        assert!(!back.contains("00ff:2"));
        let err = Baseline::parse(r#"{"version": 9, "findings": []}"#).unwrap_err();
        assert!(err.contains("version 9"), "{err}");
        assert!(Baseline::parse(r#"{"version": 1, "finding": []}"#).is_err());
    }
}
