//! The rule corpus: `rules/<id>/bad_*.{rs,wgsl}` with `//~ <id>` on each
//! offending line, `bad_*.fixed.{rs,wgsl}` with the result of the fixes,
//! `bad_*.{rs,wgsl}.stderr` with the human output for the file, and
//! `good_*.{rs,wgsl}` look-alikes that must stay silent.
//!
//! Per case the outcome is Validated, or one or more of:
//! - Missing: an annotated line is not reported by its rule,
//! - Noisy: a line without annotation is reported,
//! - Wrong: an annotated line is reported, but by another rule,
//! - Fix: the fixes do not converge, do not re-parse, differ from the
//!   `.fixed` file, or leave the rule still reporting,
//! - Snapshot: what `halfpixel check --format human --color never` prints
//!   for the bad file alone (labels, notes, `help:` blocks and the closing
//!   count; the file named by its path under the repository root, such as
//!   `rules/round-to-pixel/bad_raster.rs`) differs from its `.stderr` file,
//!   shown as a unified diff, or the `.stderr` file is missing. A `.stderr`
//!   file without a bad case beside it fails too.
//!
//! Every failing case is listed before the test fails.
//! `HALFPIXEL_BLESS=1 cargo test --test corpus` rewrites the `.fixed` and
//! `.stderr` files and removes stale `.stderr` files.
//! `HALFPIXEL_RULE=<rule-id> cargo test --test corpus -- --nocapture` still
//! checks everything but prints only the cases of rules whose id contains
//! the filter.

use halfpixel::emit::{self, ColorChoice, FileOutput, Format};
use halfpixel::fix::{fix_source, FixOptions};
use halfpixel::rules;
use halfpixel::source::{Language, SourceFile};
use halfpixel::{FileReport, RuleFilter};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The first line of a bad file that asks for unsafe fixes too.
const UNSAFE_MARKER: &str = "// halfpixel-test: unsafe-fixes";
const MIN_FORMS: usize = 6;
const MIN_LOOKALIKES: usize = 6;

struct Case {
    rule: String,
    path: PathBuf,
    language: Language,
    bad: bool,
}

fn cases() -> Vec<Case> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("rules");
    let mut out = Vec::new();
    for dir in std::fs::read_dir(&root).expect("rules/ exists") {
        let dir = dir.unwrap().path();
        if !dir.is_dir() {
            continue;
        }
        let rule = dir.file_name().unwrap().to_string_lossy().into_owned();
        let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        files.sort();
        for path in files {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            let language = match Language::from_path(&path) {
                Some(l) => l,
                // A folder is a crate: its files are linted together.
                None if path.is_dir() => Language::Rust,
                None => continue,
            };
            if name.contains(".fixed.") {
                continue;
            }
            let bad = name.starts_with("bad_");
            if !bad && !name.starts_with("good_") {
                continue;
            }
            out.push(Case {
                rule: rule.clone(),
                path,
                language,
                bad,
            });
        }
    }
    out.sort_by(|a, b| a.path.cmp(&b.path));
    out
}

/// `(line, rule)` pairs from `//~ rule-a rule-b` annotations (1-based lines).
fn annotations(text: &str) -> BTreeSet<(usize, String)> {
    let mut out = BTreeSet::new();
    for (i, line) in text.lines().enumerate() {
        if let Some(pos) = line.find("//~") {
            for id in line[pos + 3..].split(|c: char| c.is_whitespace() || c == ',') {
                if !id.is_empty() {
                    out.insert((i + 1, id.to_string()));
                }
            }
        }
    }
    out
}

fn fixed_path(path: &Path) -> PathBuf {
    let ext = path.extension().unwrap().to_string_lossy().into_owned();
    let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
    path.with_file_name(format!("{stem}.fixed.{ext}"))
}

/// Checks one case; returns its failures.
fn check_case(case: &Case, bless: bool) -> Vec<String> {
    if case.path.is_dir() {
        return check_crate_case(case, bless);
    }
    let text = std::fs::read_to_string(&case.path).unwrap();
    let source = SourceFile::new(&case.path, case.language, text.clone());
    let filter = RuleFilter::default();
    let report = halfpixel::lint(&source, &filter);
    let mut failures = compare(&text, &source, &report);
    if case.bad {
        if annotations(&text).iter().all(|(_, r)| r != &case.rule) {
            failures.push(format!(
                "Corpus: a bad file of {} has no `//~ {}` line",
                case.rule, case.rule
            ));
        }
        failures.extend(check_fix(case, &source, &report));
        failures.extend(check_snapshot(case, &[(source, report)], bless));
    }
    if bless {
        bless_fixed(case, &source_of(case));
    }
    failures
}

fn source_of(case: &Case) -> SourceFile {
    let text = std::fs::read_to_string(&case.path).unwrap();
    SourceFile::new(&case.path, case.language, text)
}

/// A crate case, a folder of Rust files linted together as `halfpixel
/// check <folder>` does: each file's annotations, and for a bad case one
/// snapshot of the files' output.
fn check_crate_case(case: &Case, bless: bool) -> Vec<String> {
    let opts = halfpixel::driver::CheckOptions::default();
    // Named from the repository root, as a user in it would, so messages
    // that name the other files of the crate are the same on every machine.
    let folder = PathBuf::from(relative(&case.path));
    let run = halfpixel::driver::check_paths(std::slice::from_ref(&folder), &opts)
        .expect("the case's folder is linted");
    let mut failures = Vec::new();
    let mut annotated = false;
    let mut shown = Vec::new();
    let mut files: Vec<_> = run.files.iter().collect();
    files.sort_by(|a, b| a.path.cmp(&b.path));
    for f in files {
        let name = f.path.strip_prefix(&folder).unwrap_or(&f.path).display();
        let report = match &f.outcome {
            halfpixel::driver::Outcome::Linted { report, .. } => report,
            halfpixel::driver::Outcome::Failed(e) => {
                failures.push(format!("{name}: could not lint: {}", e.message));
                continue;
            }
        };
        let text = std::fs::read_to_string(&f.path).unwrap();
        annotated |= annotations(&text).iter().any(|(_, r)| r == &case.rule);
        let source = SourceFile::new(&f.path, Language::Rust, text.clone());
        failures.extend(
            compare(&text, &source, report)
                .into_iter()
                .map(|m| format!("{name}: {m}")),
        );
        if !report.diagnostics.is_empty() {
            shown.push((source, report.clone()));
        }
    }
    if case.bad {
        if !annotated {
            failures.push(format!(
                "Corpus: a bad crate of {} has no `//~ {}` line",
                case.rule, case.rule
            ));
        }
        failures.extend(check_snapshot(case, &shown, bless));
    }
    failures
}

/// The differences between a file's `//~` annotations and its report.
fn compare(text: &str, source: &SourceFile, report: &FileReport) -> Vec<String> {
    let mut failures = Vec::new();
    for p in &report.problems {
        failures.push(format!("Problem: {}", p.message));
    }
    let expected = annotations(text);
    let reported: BTreeSet<(usize, String)> = report
        .diagnostics
        .iter()
        .map(|d| {
            (
                source.line_col(d.primary.span.start).line,
                d.rule.to_string(),
            )
        })
        .collect();
    let expected_lines: BTreeSet<usize> = expected.iter().map(|(l, _)| *l).collect();
    for (line, rule) in &expected {
        if !reported.contains(&(*line, rule.clone())) {
            let others: Vec<&str> = reported
                .iter()
                .filter(|(l, _)| l == line)
                .map(|(_, r)| r.as_str())
                .collect();
            if others.is_empty() {
                failures.push(format!("Missing: line {line}: expected {rule}"));
            } else {
                failures.push(format!(
                    "Wrong: line {line}: expected {rule}, got {}",
                    others.join(", ")
                ));
            }
        }
    }
    for d in &report.diagnostics {
        let line = source.line_col(d.primary.span.start).line;
        if !expected_lines.contains(&line) {
            failures.push(format!("Noisy: line {line}: {}: {}", d.rule, d.message));
        }
        failures.extend(placement(d, line));
        let first = d.message.chars().next().unwrap_or(' ');
        if first.is_uppercase() || d.message.ends_with('.') {
            failures.push(format!(
                "Style: line {line}: message must be lowercase without a trailing period: {}",
                d.message
            ));
        }
    }
    failures
}

/// A finding sits on text: its primary span and labels cover some, and a
/// fix edits some (two insertions at one offset wrap nothing, as `( +
/// 0.5)` does around a value made by no text, such as a merge of branches).
fn placement(d: &halfpixel::diagnostic::Diagnostic, line: usize) -> Vec<String> {
    let mut failures = Vec::new();
    let empty = |s: halfpixel::source::Span| s.end <= s.start;
    if empty(d.primary.span) || d.secondary.iter().any(|l| empty(l.span)) {
        failures.push(format!(
            "Span: line {line}: {}: a label covers no text: {}",
            d.rule, d.message
        ));
    }
    if let Some(fix) = &d.fix {
        let mut insertions: Vec<usize> = fix
            .edits
            .iter()
            .filter(|e| empty(e.span))
            .map(|e| e.span.start)
            .collect();
        insertions.sort_unstable();
        if insertions.windows(2).any(|w| w[0] == w[1]) {
            failures.push(format!(
                "Span: line {line}: {}: the fix wraps no text: {}",
                d.rule, fix.message
            ));
        }
    }
    failures
}

const BLESS_HINT: &str = "HALFPIXEL_BLESS=1 cargo test --test corpus";

/// A path under the repository root, with `/` separators: how snapshots
/// name files, so that they do not depend on where the checkout is.
fn relative(path: &Path) -> String {
    path.strip_prefix(env!("CARGO_MANIFEST_DIR"))
        .unwrap_or(path)
        .to_string_lossy()
        .replace('\\', "/")
}

/// `bad_x.rs` → `bad_x.rs.stderr`: the extension stays, since a rule may
/// have `bad_x.rs` and `bad_x.wgsl` side by side.
fn snapshot_path(path: &Path) -> PathBuf {
    let mut name = path.file_name().unwrap().to_os_string();
    name.push(".stderr");
    path.with_file_name(name)
}

/// What `halfpixel check --format human --color never` prints for the case
/// alone, the files named by their paths under the repository root.
fn rendered_human(files: &[(SourceFile, FileReport)]) -> String {
    let shown: Vec<SourceFile> = files
        .iter()
        .map(|(source, _)| {
            let mut shown = source.clone();
            shown.path = PathBuf::from(relative(&source.path));
            shown
        })
        .collect();
    let files: Vec<FileOutput> = shown
        .iter()
        .zip(files)
        .map(|(source, (_, report))| FileOutput { source, report })
        .collect();
    let mut out = Vec::new();
    emit::emit(Format::Human, &files, ColorChoice::Never, &mut out).unwrap();
    String::from_utf8(out).expect("human output is UTF-8")
}

/// Compares the rendered human output with the case's `.stderr` snapshot,
/// or (re)writes the snapshot when blessing.
fn check_snapshot(case: &Case, files: &[(SourceFile, FileReport)], bless: bool) -> Vec<String> {
    let actual = rendered_human(files);
    let path = snapshot_path(&case.path);
    let shown = relative(&path);
    let expected = std::fs::read_to_string(&path).ok();
    if expected.as_deref() == Some(actual.as_str()) {
        return Vec::new();
    }
    if bless {
        std::fs::write(&path, &actual).unwrap();
        return Vec::new();
    }
    match expected {
        None => vec![format!(
            "Snapshot: {shown} is missing (`{BLESS_HINT}` writes it)"
        )],
        Some(expected) => vec![format!(
            "Snapshot: human output differs from {shown} (`{BLESS_HINT}` updates it):\n{}",
            similar::TextDiff::from_lines(&expected, &actual)
                .unified_diff()
                .header(&shown, "actual")
        )],
    }
}

/// `.stderr` files under `rules/` that belong to no bad case: listed as
/// failures, or removed when blessing.
fn stale_snapshots(cases: &[Case], bless: bool) -> Vec<String> {
    let live: BTreeSet<PathBuf> = cases
        .iter()
        .filter(|c| c.bad)
        .map(|c| snapshot_path(&c.path))
        .collect();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("rules");
    let mut stale = Vec::new();
    for dir in std::fs::read_dir(&root).unwrap() {
        let dir = dir.unwrap().path();
        if !dir.is_dir() {
            continue;
        }
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "stderr") && !live.contains(&path) {
                stale.push(path);
            }
        }
    }
    stale.sort();
    if bless {
        for path in &stale {
            std::fs::remove_file(path).unwrap();
        }
        return Vec::new();
    }
    stale
        .iter()
        .map(|p| {
            format!(
                "Snapshot: {} belongs to no bad case (`{BLESS_HINT}` removes it)",
                relative(p)
            )
        })
        .collect()
}

fn fix_options(text: &str) -> FixOptions {
    FixOptions {
        unsafe_fixes: text
            .lines()
            .next()
            .is_some_and(|l| l.trim() == UNSAFE_MARKER),
    }
}

fn check_fix(case: &Case, source: &SourceFile, report: &FileReport) -> Vec<String> {
    let mut failures = Vec::new();
    let opts = fix_options(&source.text);
    let outcome = fix_source(source, &RuleFilter::default(), &opts);
    if let Some(err) = &outcome.error {
        failures.push(format!("Fix: {err}"));
        return failures;
    }
    let fixed_file = fixed_path(&case.path);
    match std::fs::read_to_string(&fixed_file) {
        Ok(expected) if expected == outcome.fixed => {}
        Ok(expected) => failures.push(format!(
            "Fix: result differs from {}:\n{}",
            fixed_file.display(),
            halfpixel::fix::unified_diff(&fixed_file, &expected, &outcome.fixed)
        )),
        Err(_) => failures.push(format!(
            "Fix: {} is missing (HALFPIXEL_BLESS=1 writes it)",
            fixed_file.display()
        )),
    }
    // What the rule could fix in the original, it must not report after;
    // findings without an applicable fix stay, with the same messages.
    let mut unfixable: Vec<&str> = report
        .diagnostics
        .iter()
        .filter(|d| {
            d.rule == case.rule
                && !d
                    .fix
                    .as_ref()
                    .is_some_and(|f| halfpixel::fix::applicable(f, &opts))
        })
        .map(|d| d.message.as_str())
        .collect();
    let mut still: Vec<&str> = outcome
        .report
        .diagnostics
        .iter()
        .filter(|d| d.rule == case.rule)
        .map(|d| d.message.as_str())
        .collect();
    unfixable.sort_unstable();
    still.sort_unstable();
    if still != unfixable {
        failures.push(format!(
            "Fix: after fixing, {} reports {still:?}, but the findings without a fix were {unfixable:?}",
            case.rule
        ));
    }
    failures
}

fn bless_fixed(case: &Case, source: &SourceFile) {
    if !case.bad {
        return;
    }
    let outcome = fix_source(source, &RuleFilter::default(), &fix_options(&source.text));
    if outcome.error.is_none() {
        std::fs::write(fixed_path(&case.path), &outcome.fixed).unwrap();
    }
}

/// Counts forms (annotated lines) and look-alikes (functions in good files)
/// per rule and language.
fn coverage(cases: &[Case]) -> BTreeMap<(String, &'static str), (usize, usize)> {
    let mut out: BTreeMap<(String, &'static str), (usize, usize)> = BTreeMap::new();
    for case in cases {
        let text = match case.path.is_dir() {
            true => std::fs::read_dir(&case.path)
                .unwrap()
                .map(|e| std::fs::read_to_string(e.unwrap().path()).unwrap_or_default())
                .collect::<Vec<_>>()
                .join("\n"),
            false => std::fs::read_to_string(&case.path).unwrap(),
        };
        let entry = out
            .entry((case.rule.clone(), case.language.name()))
            .or_default();
        if case.bad {
            entry.0 += annotations(&text)
                .iter()
                .filter(|(_, r)| *r == case.rule)
                .count();
        } else {
            entry.1 += text.matches("fn ").count();
        }
    }
    out
}

#[test]
fn corpus() {
    let bless = std::env::var_os("HALFPIXEL_BLESS").is_some();
    let filter: Option<String> = std::env::var("HALFPIXEL_RULE").ok();
    let cases = cases();
    assert!(!cases.is_empty(), "no corpus cases under rules/");
    let mut report = String::new();
    let mut failed = 0;
    for case in &cases {
        let failures = check_case(case, bless);
        let shown = filter
            .as_ref()
            .is_none_or(|f| case.rule.contains(f.as_str()));
        if !failures.is_empty() {
            failed += 1;
        }
        if shown {
            let rel = relative(&case.path);
            if failures.is_empty() {
                writeln!(report, "Validated  {rel}").unwrap();
            } else {
                for f in &failures {
                    writeln!(report, "FAILED     {rel}: {f}").unwrap();
                }
            }
        }
    }
    let stale = stale_snapshots(&cases, bless);
    for f in &stale {
        writeln!(report, "FAILED     {f}").unwrap();
    }
    failed += stale.len();
    // Every rule has a corpus, with enough forms and look-alikes in Rust.
    let cov = coverage(&cases);
    let mut thin = Vec::new();
    for rule in rules::all() {
        let (forms, lookalikes) = cov
            .get(&(rule.id.to_string(), "rust"))
            .copied()
            .unwrap_or_default();
        writeln!(
            report,
            "coverage   {:<30} rust: {forms} forms, {lookalikes} look-alikes",
            rule.id
        )
        .unwrap();
        if let Some((f, l)) = cov.get(&(rule.id.to_string(), "wgsl")) {
            writeln!(
                report,
                "coverage   {:<30} wgsl: {f} forms, {l} look-alikes",
                rule.id
            )
            .unwrap();
        }
        if forms < MIN_FORMS || lookalikes < MIN_LOOKALIKES {
            thin.push(format!("{} (rust)", rule.id));
        }
        // A rule whose docs say it works on WGSL needs a WGSL corpus too.
        let claims_wgsl = rule
            .docs
            .lines()
            .any(|l| l.starts_with("- **Languages:**") && l.contains("WGSL"));
        let (wf, wl) = cov
            .get(&(rule.id.to_string(), "wgsl"))
            .copied()
            .unwrap_or_default();
        if claims_wgsl && (wf < MIN_FORMS || wl < MIN_LOOKALIKES) {
            thin.push(format!("{} (wgsl)", rule.id));
        }
    }
    println!("{report}");
    assert!(
        failed == 0 && thin.is_empty(),
        "{failed} corpus case(s) failed; rules with fewer than {MIN_FORMS} forms or {MIN_LOOKALIKES} look-alikes: {thin:?}"
    );
}
