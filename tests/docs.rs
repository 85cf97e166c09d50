//! One source for each rule's docs: `rules/<id>/README.md`. This test checks
//! that every rule's README has the required layout and agrees with the
//! rule's metadata, and that the rule table in the top-level README is the
//! one generated from them (`HALFPIXEL_BLESS=1` rewrites it).

use halfpixel::diagnostic::Level;
use halfpixel::rules::{self, FixAvailability, Rule};
use std::path::Path;

const SECTIONS: &[&str] = &[
    "## What it does",
    "## Why is this bad?",
    "## Example",
    "## Use instead",
    "## Fix safety",
];
const TABLE_START: &str = "<!-- rules:start -->";
const TABLE_END: &str = "<!-- rules:end -->";

fn level_name(level: Level) -> &'static str {
    level.name()
}

fn fix_word(fix: FixAvailability) -> &'static str {
    match fix {
        FixAvailability::None => "none",
        FixAvailability::Safe => "safe",
        FixAvailability::Unsafe => "unsafe",
        FixAvailability::Sometimes => "safe",
    }
}

fn check_rule_docs(rule: &Rule) -> Vec<String> {
    let mut errors = Vec::new();
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("rules")
        .join(rule.id)
        .join("README.md");
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    if on_disk != rule.docs {
        errors.push(format!(
            "{}: the compiled docs differ from {}",
            rule.id,
            path.display()
        ));
    }
    let docs = rule.docs;
    if docs.lines().next() != Some(&format!("# {}", rule.id)) {
        errors.push(format!(
            "{}: the README must start with `# {}`",
            rule.id, rule.id
        ));
    }
    let summary = rule.summary();
    if summary.is_empty() || !summary.ends_with('.') || summary.contains("TODO") {
        errors.push(format!(
            "{}: the summary must be one sentence: {summary:?}",
            rule.id
        ));
    }
    let mut last = 0;
    for section in SECTIONS {
        match docs.find(section) {
            Some(pos) if pos >= last => last = pos,
            Some(_) => errors.push(format!("{}: section `{section}` is out of order", rule.id)),
            None => errors.push(format!("{}: section `{section}` is missing", rule.id)),
        }
    }
    if docs.contains("TODO") {
        errors.push(format!("{}: the docs still say TODO", rule.id));
    }
    let level_line = format!("- **Default level:** {}", level_name(rule.level));
    if !docs.contains(&level_line) {
        errors.push(format!("{}: the docs must say `{level_line}`", rule.id));
    }
    let fix_line = format!("- **Fix:** {}", fix_word(rule.fix));
    if !docs.contains(&fix_line) {
        errors.push(format!(
            "{}: the docs must have a line starting `{fix_line}`",
            rule.id
        ));
    }
    errors
}

fn rule_table() -> String {
    let mut table = String::from("| rule | default level | fix | finds |\n|---|---|---|---|\n");
    for rule in rules::all() {
        table.push_str(&format!(
            "| [`{id}`](rules/{id}/README.md) | {} | {} | {} |\n",
            level_name(rule.level),
            rule.fix.name(),
            rule.summary(),
            id = rule.id
        ));
    }
    table
}

#[test]
fn every_rule_has_complete_docs() {
    let errors: Vec<String> = rules::all().iter().flat_map(check_rule_docs).collect();
    assert!(errors.is_empty(), "rule docs:\n{}", errors.join("\n"));
}

#[test]
fn readme_rule_table_is_generated_from_the_rule_docs() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md");
    let readme = std::fs::read_to_string(&path).expect("README.md");
    let start = readme
        .find(TABLE_START)
        .expect("README has the rules:start marker")
        + TABLE_START.len();
    let end = readme
        .find(TABLE_END)
        .expect("README has the rules:end marker");
    let current = readme[start..end].trim();
    let wanted = rule_table();
    if current != wanted.trim() {
        if std::env::var_os("HALFPIXEL_BLESS").is_some() {
            let updated = format!("{}\n{}{}", &readme[..start], wanted, &readme[end..]);
            std::fs::write(&path, updated).unwrap();
        } else {
            panic!(
                "the README's rule table is out of date (HALFPIXEL_BLESS=1 cargo test --test docs rewrites it); expected:\n{wanted}"
            );
        }
    }
}

#[test]
fn explain_prints_the_rule_readme() {
    for rule in rules::all() {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_halfpixel"))
            .args(["explain", rule.id])
            .output()
            .unwrap();
        assert!(out.status.success(), "explain {} failed", rule.id);
        let text = String::from_utf8(out.stdout).unwrap();
        assert_eq!(
            text.trim(),
            rule.docs.trim(),
            "explain {} differs from its README",
            rule.id
        );
    }
}

fn run_halfpixel(args: &[&str]) -> (i32, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_halfpixel"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
    )
}

#[test]
fn the_quick_start_finds_every_rule_in_the_bundled_examples() {
    let (status, out) = run_halfpixel(&["check", "examples", "--format", "concise"]);
    assert_eq!(status, 1, "findings mean exit status 1:\n{out}");
    for rule in rules::all() {
        assert!(
            out.contains(&format!("[{}]", rule.id)),
            "`check examples` shows no `{}` finding:\n{out}",
            rule.id
        );
    }
}

#[test]
fn the_readme_sample_is_real_output() {
    let readme =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap();
    let marker = "A finding looks like this:\n\n```\n";
    let start = readme.find(marker).expect("README shows a sample finding") + marker.len();
    let end = start + readme[start..].find("```").unwrap();
    let sample = &readme[start..end];
    let (_, out) = run_halfpixel(&["check", "examples/camera.rs", "--color", "never"]);
    let trimmed: String = out.lines().map(|l| format!("{}\n", l.trim_end())).collect();
    assert!(
        trimmed.starts_with(sample),
        "the README's sample differs from `halfpixel check examples/camera.rs`:\n{trimmed}"
    );
}

/// Dogfood: halfpixel's own code has no findings.
#[test]
fn halfpixel_lints_its_own_code_clean() {
    let (status, out) = run_halfpixel(&["check", "src", "tests", "benches", "--format", "concise"]);
    assert_eq!(status, 0, "{out}");
}
