//! The `halfpixel` and `cargo-halfpixel` command lines, run as built.

use std::fs;
use std::path::Path;
use std::process::{Command, Output};

fn halfpixel(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_halfpixel"))
        .args(args)
        .current_dir(dir)
        .env_remove("HALFPIXEL_INTERNAL_TEST_PANIC")
        .env("NO_COLOR", "1")
        .output()
        .expect("run halfpixel")
}

fn code(o: &Output) -> i32 {
    o.status.code().expect("exit code")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn all_output(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

fn write(dir: &Path, rel: &str, text: &str) {
    let p = dir.join(rel);
    fs::create_dir_all(p.parent().unwrap()).unwrap();
    fs::write(p, text).unwrap();
}

/// A file with a finding that exists whatever rules are in the catalogue: a
/// suppression of a rule that does not fire (`unused-suppression`, safe fix).
const FINDING: &str = "fn f() -> i32 {\n    1 // halfpixel: allow(round-to-pixel) stale\n}\n";
const FINDING_FIXED: &str = "fn f() -> i32 {\n    1\n}\n";
const CLEAN: &str = "fn f() -> i32 {\n    1\n}\n";

fn tmp() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

#[test]
fn clean_folder_exits_0() {
    let d = tmp();
    write(d.path(), "src/lib.rs", CLEAN);
    write(
        d.path(),
        "shaders/a.wgsl",
        "fn f() -> f32 { return 1.0; }\n",
    );
    let o = halfpixel(d.path(), &["check"]);
    assert_eq!(code(&o), 0, "{}", all_output(&o));
}

#[test]
fn findings_exit_1() {
    let d = tmp();
    write(d.path(), "src/lib.rs", FINDING);
    let o = halfpixel(d.path(), &["check", "--format", "concise"]);
    assert_eq!(code(&o), 1, "{}", all_output(&o));
    let out = stdout(&o);
    assert!(
        out.contains("src/lib.rs:2:7: warning[unused-suppression]"),
        "{out}"
    );
}

#[test]
fn ignore_unused_suppression_exits_0() {
    let d = tmp();
    write(d.path(), "src/lib.rs", FINDING);
    let o = halfpixel(d.path(), &["check", "--ignore", "unused-suppression"]);
    assert_eq!(code(&o), 0, "{}", all_output(&o));
}

#[test]
fn unknown_rule_id_is_a_usage_error() {
    let d = tmp();
    write(d.path(), "a.rs", CLEAN);
    for flag in ["--select", "--ignore"] {
        let o = halfpixel(
            d.path(),
            &["check", flag, "unused-suppression,no-such-rule"],
        );
        assert_eq!(code(&o), 2, "{flag}: {}", all_output(&o));
        assert!(all_output(&o).contains("unknown rule id `no-such-rule`"));
    }
}

#[test]
fn bad_flag_and_bad_glob_are_usage_errors() {
    let d = tmp();
    assert_eq!(code(&halfpixel(d.path(), &["check", "--no-such-flag"])), 2);
    assert_eq!(code(&halfpixel(d.path(), &["check", "--format", "xml"])), 2);
    assert_eq!(
        code(&halfpixel(d.path(), &["check", "--exclude", "a[b"])),
        2
    );
    assert_eq!(code(&halfpixel(d.path(), &["no-such-command"])), 2);
    assert_eq!(code(&halfpixel(d.path(), &["check", "--fix", "--diff"])), 2);
}

#[test]
fn missing_path_exits_2_and_the_run_goes_on() {
    let d = tmp();
    write(d.path(), "a.rs", FINDING);
    let o = halfpixel(
        d.path(),
        &["check", "--format", "concise", "nope.rs", "a.rs"],
    );
    assert_eq!(code(&o), 2, "{}", all_output(&o));
    let all = all_output(&o);
    assert!(all.contains("nope.rs"), "{all}");
    assert!(all.contains("a.rs:2:7"), "{all}");
}

#[test]
fn exclude_globs_skip_files_and_folders() {
    let d = tmp();
    write(d.path(), "src/lib.rs", CLEAN);
    write(d.path(), "vendor/x/lib.rs", FINDING);
    write(d.path(), "src/gen.gen.rs", FINDING);
    write(d.path(), "crates/a/tests/t.rs", FINDING);
    let o = halfpixel(
        d.path(),
        &[
            "check",
            "--exclude",
            "vendor",
            "--exclude",
            "*.gen.rs",
            "--exclude=crates/*/tests",
        ],
    );
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    let o = halfpixel(d.path(), &["check", "--exclude", "vendor"]);
    assert_eq!(code(&o), 1);
}

#[test]
fn hidden_folders_and_target_are_skipped() {
    let d = tmp();
    write(d.path(), "src/lib.rs", CLEAN);
    write(d.path(), "target/debug/build/x.rs", FINDING);
    write(d.path(), ".git/hooks/x.rs", FINDING);
    write(
        d.path(),
        ".hidden/x.wgsl",
        "// halfpixel: allow(no-such-rule)\n",
    );
    write(d.path(), "src/notes.txt", FINDING);
    let o = halfpixel(d.path(), &["check", "--statistics"]);
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    assert!(
        stdout(&o).contains("rust: 1 analysed, 0 skipped"),
        "{}",
        stdout(&o)
    );
    assert!(stdout(&o).contains("wgsl: 0 analysed, 0 skipped"));
}

#[test]
fn explicit_file_is_linted_wherever_it_is() {
    let d = tmp();
    write(d.path(), "target/x.rs", FINDING);
    write(d.path(), ".hidden/y.rs", FINDING);
    // An explicit file wins over folder rules and --exclude.
    for p in ["target/x.rs", ".hidden/y.rs"] {
        let o = halfpixel(d.path(), &["check", "--exclude", "*.rs", p]);
        assert_eq!(code(&o), 1, "{p}: {}", all_output(&o));
    }
    // An explicit folder is walked even if its name would be skipped.
    let o = halfpixel(d.path(), &["check", "target"]);
    assert_eq!(code(&o), 1, "{}", all_output(&o));
    let o = halfpixel(d.path(), &["check", "--exclude", "*.rs", "target"]);
    assert_eq!(code(&o), 0, "{}", all_output(&o));
}

#[test]
fn explicit_file_of_another_kind_is_skipped_with_a_message() {
    let d = tmp();
    write(d.path(), "notes.txt", FINDING);
    write(
        d.path(),
        "shader.glsl",
        "void main() { gl_FragColor = vec4(0.5); }\n",
    );
    write(d.path(), "README.md", "# not Rust (\n");
    let o = halfpixel(
        d.path(),
        &[
            "check",
            "--statistics",
            "shader.glsl",
            "README.md",
            "notes.txt",
        ],
    );
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    for (name, ext) in [
        ("shader.glsl", "glsl"),
        ("README.md", "md"),
        ("notes.txt", "txt"),
    ] {
        assert!(
            err.contains(&format!("{name}: skipped: not linted: a `.{ext}` file")),
            "{err}"
        );
    }
    assert!(!stdout(&o).contains("parse"), "{}", stdout(&o));
    assert!(stdout(&o).contains("other: 3 skipped"), "{}", stdout(&o));
    assert!(stdout(&o).contains("rust: 0 analysed, 0 skipped"));
}

#[test]
fn shader_template_is_skipped_once_and_fails_only_with_strict() {
    let d = tmp();
    let template = "@group(0) @binding(0) var<storage, read> a: array<{{type}}>;\nfn f() {}\n";
    write(d.path(), "shaders/copy.wgsl", template);
    write(d.path(), "src/lib.rs", CLEAN);
    let o = halfpixel(d.path(), &["check", "--statistics"]);
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    assert_eq!(err.matches("copy.wgsl: skipped: ").count(), 1, "{err}");
    assert!(err.contains("template"), "{err}");
    assert!(
        stdout(&o).contains("wgsl: 0 analysed, 1 skipped"),
        "{}",
        stdout(&o)
    );
    let o = halfpixel(d.path(), &["check", "--strict", "--format", "concise"]);
    assert_eq!(code(&o), 1, "{}", all_output(&o));
    assert!(
        stdout(&o).contains("shaders/copy.wgsl"),
        "{}",
        all_output(&o)
    );
}

#[test]
fn statistics_count_ifdef_lines() {
    let d = tmp();
    write(
        d.path(),
        "a.wgsl",
        "fn f(x: u32) -> f32 {\n#ifdef A\n    return f32(x) * 2.0;\n#else\n    return f32(x);\n#endif\n}\n",
    );
    let o = halfpixel(d.path(), &["check", "--statistics"]);
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    assert!(
        stdout(&o).contains("lines: 7 of 7 linted; #ifdef branches: 2 of 2 lines in 2 configurations (1 in the first)"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn output_is_sorted_by_path() {
    let d = tmp();
    let names: Vec<String> = (0..40).map(|i| format!("m{:02}.rs", 39 - i)).collect();
    for n in &names {
        write(d.path(), &format!("src/{n}"), FINDING);
    }
    let o = halfpixel(d.path(), &["check", "--format", "concise"]);
    let out = stdout(&o);
    let lines: Vec<&str> = out
        .lines()
        .filter(|l| l.starts_with("src/"))
        .map(|l| l.split(':').next().unwrap())
        .collect();
    let mut sorted = lines.clone();
    sorted.sort();
    assert_eq!(lines.len(), 40);
    assert_eq!(lines, sorted);
}

#[test]
fn rules_lists_every_rule() {
    let d = tmp();
    let o = halfpixel(d.path(), &["rules"]);
    assert_eq!(code(&o), 0);
    let out = stdout(&o);
    assert!(out.starts_with("ID"), "{out}");
    let line = out
        .lines()
        .find(|l| l.starts_with("unused-suppression"))
        .expect("unused-suppression listed");
    assert!(line.contains("warning") && line.contains("safe"), "{line}");
    let line = out
        .lines()
        .find(|l| l.starts_with("invalid-suppression"))
        .expect("invalid-suppression listed");
    assert!(line.contains("warning") && line.contains("none"), "{line}");
    for r in halfpixel::rules::all() {
        let line = out
            .lines()
            .find(|l| l.split_whitespace().next() == Some(r.id))
            .unwrap_or_else(|| panic!("{} not listed", r.id));
        assert!(line.contains(r.level.name()) && line.contains(r.fix.name()));
        assert!(line.contains(r.summary()));
    }
}

#[test]
fn explain_prints_the_docs() {
    let d = tmp();
    let o = halfpixel(d.path(), &["explain", "unused-suppression"]);
    assert_eq!(code(&o), 0);
    assert!(stdout(&o).contains("## What it does"));
    for r in halfpixel::rules::all() {
        let o = halfpixel(d.path(), &["explain", r.id]);
        assert_eq!(code(&o), 0);
        assert_eq!(stdout(&o).trim_end(), r.docs.trim_end());
    }
    let o = halfpixel(d.path(), &["explain", "no-such-rule"]);
    assert_eq!(code(&o), 2);
    assert!(all_output(&o).contains("unknown rule id `no-such-rule`"));
}

#[test]
fn diff_prints_a_patch_and_writes_nothing() {
    let d = tmp();
    write(d.path(), "a.rs", FINDING);
    let o = halfpixel(d.path(), &["check", "--diff"]);
    assert_eq!(code(&o), 1, "{}", all_output(&o));
    let out = stdout(&o);
    assert!(out.contains("a.rs"), "{out}");
    assert!(
        out.contains("-    1 // halfpixel: allow(round-to-pixel) stale"),
        "{out}"
    );
    assert!(out.contains("+    1\n"), "{out}");
    assert_eq!(fs::read_to_string(d.path().join("a.rs")).unwrap(), FINDING);
    // Nothing to change: exit 0, no output.
    write(d.path(), "a.rs", CLEAN);
    let o = halfpixel(d.path(), &["check", "--diff"]);
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    assert_eq!(stdout(&o), "");
}

#[test]
fn fix_writes_the_fixes() {
    let d = tmp();
    write(d.path(), "a.rs", FINDING);
    write(d.path(), "b.rs", CLEAN);
    let before = fs::metadata(d.path().join("b.rs"))
        .unwrap()
        .modified()
        .unwrap();
    let o = halfpixel(d.path(), &["check", "--fix"]);
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    assert_eq!(
        fs::read_to_string(d.path().join("a.rs")).unwrap(),
        FINDING_FIXED
    );
    let after = fs::metadata(d.path().join("b.rs"))
        .unwrap()
        .modified()
        .unwrap();
    assert_eq!(before, after, "an unchanged file is not rewritten");
    assert!(String::from_utf8_lossy(&o.stderr).contains("applied 1 fix in 1 file"));
}

#[test]
fn statistics_summary_lines() {
    let d = tmp();
    write(d.path(), "a.rs", FINDING);
    write(d.path(), "b.rs", CLEAN);
    write(d.path(), "c.wgsl", "fn f() -> f32 { return 1.0; }\n");
    fs::write(d.path().join("bad.wgsl"), [0xff, 0xfe, 0x00]).unwrap();
    let o = halfpixel(d.path(), &["check", "--statistics"]);
    let out = stdout(&o);
    assert!(
        out.lines().any(|l| l == "rust: 2 analysed, 0 skipped"),
        "{out}"
    );
    assert!(
        out.lines().any(|l| l == "wgsl: 1 analysed, 1 skipped"),
        "{out}"
    );
    assert!(out.contains("  skipped bad.wgsl: not valid UTF-8"), "{out}");
    assert!(out.contains("  unused-suppression: 1"), "{out}");
    // Machine formats keep stdout clean: statistics go to stderr.
    let o = halfpixel(d.path(), &["check", "--statistics", "--format", "json"]);
    let _: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json on stdout");
    assert!(String::from_utf8_lossy(&o.stderr).contains("rust: 2 analysed, 0 skipped"));
}

#[test]
fn json_and_sarif_are_json() {
    let d = tmp();
    write(d.path(), "a.rs", FINDING);
    for f in ["json", "sarif"] {
        let o = halfpixel(d.path(), &["check", "--format", f]);
        assert_eq!(code(&o), 1);
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect(f);
        assert!(v.to_string().contains("unused-suppression"), "{f}");
    }
}

#[test]
fn help_documents_the_exit_status() {
    let d = tmp();
    let o = halfpixel(d.path(), &["check", "--help"]);
    assert_eq!(code(&o), 0);
    let out = stdout(&o);
    assert!(out.contains("Exit status:"), "{out}");
    assert!(out.contains("does not parse"), "{out}");
}

fn cargo_halfpixel(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cargo-halfpixel"))
        .args(args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .output()
        .expect("run cargo-halfpixel")
}

fn workspace(d: &Path) {
    write(
        d,
        "Cargo.toml",
        "[workspace]\nmembers = [\"crates/*\"]\nresolver = \"2\"\n",
    );
    for m in ["a", "b"] {
        write(
            d,
            &format!("crates/{m}/Cargo.toml"),
            &format!("[package]\nname = \"{m}\"\nversion = \"0.1.0\"\nedition = \"2021\"\n"),
        );
        write(d, &format!("crates/{m}/src/lib.rs"), CLEAN);
    }
    write(d, "crates/b/src/bad.rs", FINDING);
    write(d, "crates/b/target/x.rs", FINDING);
    write(d, "not_a_member/x.rs", FINDING);
}

#[test]
fn cargo_subcommand_lints_the_workspace() {
    let d = tmp();
    workspace(d.path());
    let o = cargo_halfpixel(
        d.path(),
        &["halfpixel", "--format", "concise", "--statistics"],
    );
    assert_eq!(code(&o), 1, "{}", all_output(&o));
    let out = stdout(&o);
    assert!(out.contains("crates/b/src/bad.rs:2:7"), "{out}");
    assert!(!out.contains("not_a_member"), "{out}");
    assert!(!out.contains("target"), "{out}");
    assert!(out.contains("rust: 3 analysed, 0 skipped"), "{out}");
}

#[test]
fn cargo_subcommand_manifest_path_and_options() {
    let d = tmp();
    workspace(d.path());
    let elsewhere = tmp();
    let manifest = d.path().join("crates/a/Cargo.toml");
    let o = cargo_halfpixel(
        elsewhere.path(),
        &["halfpixel", "--manifest-path", manifest.to_str().unwrap()],
    );
    // A member's manifest selects that member alone, as in cargo (`a` is
    // clean; the finding is in `b`).
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    let manifest = d.path().join("Cargo.toml");
    let o = cargo_halfpixel(
        elsewhere.path(),
        &[
            "halfpixel",
            "check",
            "--manifest-path",
            manifest.to_str().unwrap(),
            "--ignore",
            "unused-suppression",
        ],
    );
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    let o = cargo_halfpixel(elsewhere.path(), &["halfpixel", "rules"]);
    assert_eq!(code(&o), 0);
    assert!(stdout(&o).contains("unused-suppression"));
    let o = cargo_halfpixel(
        elsewhere.path(),
        &["halfpixel", "--manifest-path", "/nonexistent/Cargo.toml"],
    );
    assert_eq!(code(&o), 2);
}

const PIXEL_BUG: &str = "fn render(width: u32) {\n    for x in 0..width {\n        let u = x as f32 / width as f32;\n        let _ = u;\n    }\n}\n";

#[test]
fn real_rule_findings_and_select() {
    if halfpixel::rules::find("missing-half-offset").is_none() {
        return;
    }
    let d = tmp();
    write(d.path(), "src/render.rs", PIXEL_BUG);
    let o = halfpixel(d.path(), &["check", "--format", "concise"]);
    assert_eq!(code(&o), 1, "{}", all_output(&o));
    assert!(
        stdout(&o).contains("src/render.rs:3:17: warning[missing-half-offset]"),
        "{}",
        stdout(&o)
    );
    let o = halfpixel(d.path(), &["check", "--select", "round-to-pixel"]);
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    let o = halfpixel(d.path(), &["check", "--ignore=missing-half-offset"]);
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    let o = halfpixel(
        d.path(),
        &[
            "check",
            "--select",
            "missing-half-offset,round-to-pixel",
            "--ignore",
            "round-to-pixel",
        ],
    );
    assert_eq!(code(&o), 1, "{}", all_output(&o));
}

const MAPPING: &str = "pub fn u(width: u32) -> Vec<f32> {\n    (0..width).map(|x| x as f32 / width as f32).collect()\n}\n";

#[test]
fn a_file_reached_by_two_paths_is_linted_and_fixed_once() {
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "src/a.rs", MAPPING);
    let o = halfpixel(
        d.path(),
        &["check", "--format", "concise", ".", "src", "./src/a.rs"],
    );
    assert_eq!(stdout(&o).lines().count(), 1, "{}", all_output(&o));
    let o = halfpixel(d.path(), &["check", "--diff", ".", "src"]);
    assert_eq!(stdout(&o).matches("+++ ").count(), 1, "{}", all_output(&o));
    let o = halfpixel(d.path(), &["check", "--fix", ".", "src"]);
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    let fixed = fs::read_to_string(d.path().join("src/a.rs")).unwrap();
    assert_eq!(fixed.matches("+ 0.5").count(), 1, "{fixed}");
}

#[test]
fn unsafe_fixes_alone_is_a_usage_error() {
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "a.rs", MAPPING);
    let o = halfpixel(d.path(), &["check", "--unsafe-fixes"]);
    assert_eq!(code(&o), 2, "{}", all_output(&o));
    assert!(all_output(&o).contains("--unsafe-fixes needs --fix or --diff"));
}

#[test]
fn a_shader_named_by_bare_file_name_resolves_its_imports() {
    let d = tempfile::tempdir().unwrap();
    write(
        d.path(),
        "util.wgsl",
        "#define_import_path my::util\n\nfn half() -> f32 {\n    return 0.5;\n}\n",
    );
    write(
        d.path(),
        "main.wgsl",
        "#import my::util::half\n\n@fragment\nfn fs() -> @location(0) vec4<f32> {\n    return vec4<f32>(half());\n}\n",
    );
    let o = halfpixel(d.path(), &["check", "--statistics", "main.wgsl"]);
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    assert!(
        all_output(&o).contains("wgsl: 1 analysed, 0 skipped"),
        "{}",
        all_output(&o)
    );
}

/// Through cargo, a workspace shader's `#import` resolves against the
/// shaders of the packages it depends on (here a path dependency outside
/// the workspace folder, as bevy's crates are in cargo's registry).
#[test]
fn cargo_subcommand_resolves_imports_from_dependencies() {
    let d = tmp();
    write(
        d.path(),
        "dep/Cargo.toml",
        "[package]\nname = \"dep\"\nversion = \"0.1.0\"\nedition = \"2021\"\n",
    );
    write(d.path(), "dep/src/lib.rs", CLEAN);
    write(
        d.path(),
        "dep/src/util.wgsl",
        "#define_import_path dep::util\n\nfn half() -> f32 {\n    return 0.5;\n}\n",
    );
    write(
        d.path(),
        "app/Cargo.toml",
        "[package]\nname = \"app\"\nversion = \"0.1.0\"\nedition = \"2021\"\n\n[dependencies]\ndep = { path = \"../dep\" }\n",
    );
    write(d.path(), "app/src/lib.rs", CLEAN);
    write(
        d.path(),
        "app/src/main.wgsl",
        "#import dep::util::half\n\n@fragment\nfn fs() -> @location(0) vec4<f32> {\n    return vec4<f32>(half());\n}\n",
    );
    let app = d.path().join("app");
    // Dependencies are read from the lock file only (`--frozen`): linting
    // never writes Cargo.lock or downloads anything.
    let o = cargo_halfpixel(&app, &["halfpixel", "--statistics"]);
    assert!(
        !app.join("Cargo.lock").exists(),
        "cargo halfpixel wrote Cargo.lock"
    );
    assert!(
        all_output(&o).contains("wgsl: 0 analysed, 1 skipped"),
        "{}",
        all_output(&o)
    );
    // The skipped shader says why the import did not resolve.
    assert!(
        all_output(&o).contains("unresolved import `dep::util::half`")
            && all_output(&o).contains("run `cargo fetch`"),
        "{}",
        all_output(&o)
    );
    let lock = Command::new("cargo")
        .args(["generate-lockfile", "--offline"])
        .current_dir(&app)
        .output()
        .expect("run cargo");
    assert!(
        lock.status.success(),
        "{}",
        String::from_utf8_lossy(&lock.stderr)
    );
    let o = cargo_halfpixel(&app, &["halfpixel", "--statistics"]);
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    assert!(
        all_output(&o).contains("wgsl: 1 analysed, 0 skipped"),
        "{}",
        all_output(&o)
    );
}

/// The value of `key:` in the single hook of `.pre-commit-hooks.yaml`.
fn hook_field(key: &str) -> String {
    let yaml = include_str!("../.pre-commit-hooks.yaml");
    let prefix = format!("{key}:");
    yaml.lines()
        .map(|l| l.trim_start_matches(['-', ' ']))
        .find_map(|l| l.strip_prefix(&prefix))
        .unwrap_or_else(|| panic!("`{key}` in .pre-commit-hooks.yaml"))
        .trim()
        .to_string()
}

/// What pre-commit runs: the hook's `entry`, then every staged file its
/// `files` pattern matches.
fn run_hook(dir: &Path, staged: &[&str]) -> Output {
    let files = regex::Regex::new(&hook_field("files")).unwrap();
    let entry = hook_field("entry");
    let mut words = entry.split_whitespace();
    assert_eq!(
        words.next(),
        Some("halfpixel"),
        "the hook runs the installed binary"
    );
    let args: Vec<&str> = words
        .chain(staged.iter().copied().filter(|f| files.is_match(f)))
        .collect();
    halfpixel(dir, &args)
}

#[test]
fn pre_commit_hook_fails_on_findings_and_passes_clean_files() {
    let d = tmp();
    write(
        d.path(),
        "src/camera.rs",
        include_str!("../examples/camera.rs"),
    );
    write(d.path(), "src/clean.rs", CLEAN);
    write(
        d.path(),
        "shaders/blit.wgsl",
        include_str!("../examples/shader.wgsl"),
    );
    write(d.path(), "notes.txt", "not Rust (\n");
    write(d.path(), "README.md", "# not Rust either (\n");

    let o = run_hook(
        d.path(),
        &[
            "src/camera.rs",
            "shaders/blit.wgsl",
            "notes.txt",
            "README.md",
        ],
    );
    let out = stdout(&o);
    assert_eq!(code(&o), 1, "{}", all_output(&o));
    assert!(
        out.lines().any(|l| l.starts_with("src/camera.rs:")),
        "{out}"
    );
    assert!(
        out.lines().any(|l| l.starts_with("shaders/blit.wgsl:")),
        "{out}"
    );
    assert!(
        !out.contains("notes.txt") && !out.contains("README.md"),
        "{out}"
    );

    let o = run_hook(d.path(), &["src/clean.rs", "notes.txt"]);
    assert_eq!(code(&o), 0, "{}", all_output(&o));
}

/// The hook runs on staged files, not through cargo: a Bevy-style shader
/// inside a Cargo package still resolves `#import bevy_pbr::…` against the
/// package's dependencies (found from the nearest `Cargo.toml`), and says
/// how to get them when their sources are not on disk.
#[test]
fn pre_commit_hook_resolves_imports_from_the_packages_dependencies() {
    let d = tmp();
    write(
        d.path(),
        "vendor/bevy_pbr/Cargo.toml",
        "[package]\nname = \"bevy_pbr\"\nversion = \"0.19.0\"\nedition = \"2021\"\n",
    );
    write(d.path(), "vendor/bevy_pbr/src/lib.rs", CLEAN);
    write(
        d.path(),
        "vendor/bevy_pbr/src/render/forward_io.wgsl",
        "#define_import_path bevy_pbr::forward_io\n\nstruct VertexOutput {\n    @builtin(position) position: vec4<f32>,\n    @location(0) uv: vec2<f32>,\n}\n",
    );
    write(
        d.path(),
        "game/Cargo.toml",
        "[package]\nname = \"game\"\nversion = \"0.1.0\"\nedition = \"2021\"\n\n[dependencies]\nbevy_pbr = { path = \"../vendor/bevy_pbr\" }\n",
    );
    write(d.path(), "game/src/lib.rs", CLEAN);
    write(
        d.path(),
        "game/assets/shaders/outline.wgsl",
        "#import bevy_pbr::forward_io::VertexOutput\n\n@group(2) @binding(0) var screen: texture_2d<f32>;\n\n@fragment\nfn fragment(in: VertexOutput) -> @location(0) vec4<f32> {\n    let p = in.position.xy + 0.5;\n    return textureLoad(screen, vec2<i32>(p), 0);\n}\n",
    );
    let staged = ["game/assets/shaders/outline.wgsl", "game/src/lib.rs"];
    // No Cargo.lock yet: cargo cannot list the dependencies offline.
    let o = run_hook(d.path(), &staged);
    let out = all_output(&o);
    assert_eq!(code(&o), 1, "{out}");
    assert!(
        out.contains("unresolved import `bevy_pbr::forward_io::VertexOutput`")
            && out.contains("run `cargo fetch`"),
        "{out}"
    );
    assert!(
        !d.path().join("game/Cargo.lock").exists(),
        "the hook wrote Cargo.lock"
    );
    let lock = Command::new("cargo")
        .args(["generate-lockfile", "--offline"])
        .current_dir(d.path().join("game"))
        .output()
        .expect("run cargo");
    assert!(
        lock.status.success(),
        "{}",
        String::from_utf8_lossy(&lock.stderr)
    );
    let o = run_hook(d.path(), &staged);
    let out = stdout(&o);
    assert_eq!(code(&o), 1, "{}", all_output(&o));
    assert!(
        out.contains("game/assets/shaders/outline.wgsl:7:13: warning[double-half-offset]"),
        "{}",
        all_output(&o)
    );
    assert!(!out.contains("parse-error"), "{out}");
}

fn halfpixel_stdin(dir: &Path, args: &[&str], input: &str) -> Output {
    use std::io::Write as _;
    let mut child = Command::new(env!("CARGO_BIN_EXE_halfpixel"))
        .args(args)
        .current_dir(dir)
        .env_remove("HALFPIXEL_INTERNAL_TEST_PANIC")
        .env("NO_COLOR", "1")
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("run halfpixel");
    // A usage error exits before reading: a closed pipe is no failure.
    let _ = child.stdin.take().unwrap().write_all(input.as_bytes());
    child.wait_with_output().unwrap()
}

#[test]
fn stdin_is_linted_as_the_named_file() {
    let d = tmp();
    let args = [
        "check",
        "--format",
        "concise",
        "-",
        "--stdin-filename",
        "src/render.rs",
    ];
    let o = halfpixel_stdin(d.path(), &args, PIXEL_BUG);
    assert_eq!(code(&o), 1, "{}", all_output(&o));
    assert!(
        stdout(&o).starts_with("src/render.rs:3:17: warning[missing-half-offset]"),
        "{}",
        all_output(&o)
    );
    assert!(!d.path().join("src").exists(), "nothing is written");
    // Without a name: Rust, shown as `<stdin>`.
    let o = halfpixel_stdin(d.path(), &["check", "--format", "concise", "-"], PIXEL_BUG);
    assert!(
        stdout(&o).starts_with("<stdin>:3:17:"),
        "{}",
        all_output(&o)
    );
    // The language comes from the name; a shader's imports resolve against
    // the shaders beside it.
    write(
        d.path(),
        "shaders/util.wgsl",
        "#define_import_path my::util\n\nfn half() -> f32 {\n    return 0.5;\n}\n",
    );
    let shader = "#import my::util::half\n\n@fragment\nfn fs(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {\n    let c = p.xy + half();\n    return vec4<f32>(c, 0.0, 1.0);\n}\n";
    let o = halfpixel_stdin(
        d.path(),
        &[
            "check",
            "--format",
            "concise",
            "-",
            "--stdin-filename",
            "shaders/fs.wgsl",
        ],
        shader,
    );
    assert!(!all_output(&o).contains("unresolved"), "{}", all_output(&o));
    assert!(
        !all_output(&o).contains("parse-error"),
        "{}",
        all_output(&o)
    );
    let o = halfpixel_stdin(
        d.path(),
        &[
            "check",
            "--format",
            "concise",
            "-",
            "--stdin-filename",
            "shaders/fs.wgsl",
        ],
        "fn broken( {",
    );
    assert!(
        stdout(&o).contains("shaders/fs.wgsl:1:") && stdout(&o).contains("parse-error"),
        "parsed as WGSL: {}",
        all_output(&o)
    );
    // Configuration applies as for the named file.
    write(
        d.path(),
        "cfg/halfpixel.toml",
        "[per-file-ignores]\n\"sub/*.rs\" = [\"missing-half-offset\"]\n",
    );
    let named = |name: &str| {
        halfpixel_stdin(
            d.path(),
            &[
                "check",
                "--format",
                "concise",
                "-",
                "--stdin-filename",
                name,
            ],
            PIXEL_BUG,
        )
    };
    let o = named("cfg/sub/a.rs");
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    assert_eq!(stdout(&o), "All checks passed.\n");
    let o = named("cfg/other.rs");
    assert_eq!(code(&o), 1, "{}", all_output(&o));
    write(d.path(), "cfg/halfpixel.toml", "bogus = 1\n");
    let o = named("cfg/sub/a.rs");
    assert_eq!(code(&o), 2, "{}", all_output(&o));
    assert!(
        all_output(&o).contains("cfg/halfpixel.toml:1:1"),
        "{}",
        all_output(&o)
    );
    // `-` beside other paths is a usage error.
    let o = halfpixel_stdin(d.path(), &["check", "-", "shaders"], PIXEL_BUG);
    assert_eq!(code(&o), 2, "{}", all_output(&o));
}

#[test]
fn stdin_fix_prints_the_fixed_text() {
    let d = tmp();
    write(d.path(), "src/render.rs", CLEAN);
    let o = halfpixel_stdin(
        d.path(),
        &["check", "--fix", "-", "--stdin-filename", "src/render.rs"],
        PIXEL_BUG,
    );
    let fixed = stdout(&o);
    assert!(
        fixed.contains("let u = (x as f32 + 0.5) / width as f32;"),
        "{}",
        all_output(&o)
    );
    assert_eq!(fixed, PIXEL_BUG.replace("x as f32 /", "(x as f32 + 0.5) /"));
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    assert_eq!(
        fs::read_to_string(d.path().join("src/render.rs")).unwrap(),
        CLEAN,
        "the named file is not touched"
    );
    // A text without fixes comes back unchanged; --diff prints a patch.
    let o = halfpixel_stdin(d.path(), &["check", "--fix", "-"], CLEAN);
    assert_eq!(stdout(&o), CLEAN);
    // Bytes that are not UTF-8 come back as they were, reported.
    let mut child = Command::new(env!("CARGO_BIN_EXE_halfpixel"))
        .args(["check", "--fix", "-"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let latin1 = b"fn f() {} // caf\xe9\n";
    std::io::Write::write_all(&mut child.stdin.take().unwrap(), latin1).unwrap();
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.stdout, latin1);
    assert_eq!(code(&o), 1);
    assert!(
        all_output(&o).contains("invalid-utf8"),
        "{}",
        all_output(&o)
    );
    let o = halfpixel_stdin(d.path(), &["check", "--diff", "-"], PIXEL_BUG);
    assert_eq!(code(&o), 1);
    assert!(
        stdout(&o).contains("+        let u = (x as f32 + 0.5) / width as f32;"),
        "{}",
        all_output(&o)
    );
}

#[test]
fn a_clean_run_says_so_unless_quiet() {
    let d = tmp();
    write(d.path(), "a.rs", CLEAN);
    for format in ["human", "concise"] {
        let o = halfpixel(d.path(), &["check", "--format", format, "a.rs"]);
        assert_eq!(code(&o), 0);
        assert_eq!(stdout(&o), "All checks passed.\n", "{format}");
        let o = halfpixel(d.path(), &["check", "--quiet", "--format", format, "a.rs"]);
        assert_eq!(all_output(&o), "", "{format}");
    }
    // Machine formats stay pure.
    let o = halfpixel(d.path(), &["check", "--format", "json", "a.rs"]);
    let _: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let o = halfpixel(d.path(), &["check", "--format", "github", "a.rs"]);
    assert_eq!(stdout(&o), "");
    let o = halfpixel(d.path(), &["check", "--format", "junit", "a.rs"]);
    assert!(stdout(&o).starts_with("<?xml"));
    // Findings: no such line.
    write(d.path(), "b.rs", PIXEL_BUG);
    let o = halfpixel(d.path(), &["check", "b.rs"]);
    assert!(!stdout(&o).contains("All checks passed"));
    // Nothing to check: said, with the paths.
    fs::create_dir(d.path().join("empty")).unwrap();
    fs::create_dir(d.path().join("docs")).unwrap();
    write(d.path(), "docs/x.md", "# not code\n");
    let o = halfpixel(d.path(), &["check", "empty", "docs"]);
    assert_eq!(code(&o), 0);
    assert_eq!(stdout(&o), "no files to check in empty, docs\n");
    let o = halfpixel(d.path(), &["check", "-q", "empty"]);
    assert_eq!(all_output(&o), "");
    let o = halfpixel(d.path(), &["check", "--format", "sarif", "empty"]);
    let _: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(String::from_utf8_lossy(&o.stderr).contains("no files to check in empty"));
}

#[test]
fn older_edition_syntax_is_linted_not_a_parse_error() {
    let d = tmp();
    // no `edition`: cargo's default, 2015
    write(
        d.path(),
        "Cargo.toml",
        "[package]\nname = \"old\"\nversion = \"0.1.0\"\n",
    );
    let lib = "pub fn shade(width: u32, cb: Box<Fn(f32) -> f32>) -> Vec<f32> {\n    let mut out = Vec::new();\n    for x in 0..width {\n        let async = x as f32 / width as f32;\n        out.push(cb(async));\n    }\n    out\n}\n";
    write(d.path(), "src/lib.rs", lib);
    let o = halfpixel(d.path(), &["check", "--format", "concise", "--statistics"]);
    let out = stdout(&o);
    assert_eq!(code(&o), 1, "{}", all_output(&o));
    assert!(
        out.contains("src/lib.rs:4:21: warning[missing-half-offset]"),
        "{out}"
    );
    assert!(!out.contains("parse-error"), "{out}");
    assert!(
        out.contains("partially src/lib.rs: 2015-edition syntax rewritten for the parser"),
        "{out}"
    );
    // `--edition 2021` says otherwise: then it is a parse error
    let o = halfpixel(
        d.path(),
        &["check", "--format", "concise", "--edition", "2021"],
    );
    assert!(
        stdout(&o).contains("error[parse-error]"),
        "{}",
        all_output(&o)
    );
    let o = halfpixel(d.path(), &["check", "--edition", "2017"]);
    assert_eq!(code(&o), 2, "{}", all_output(&o));
}

#[test]
fn older_edition_code_the_parser_cannot_read_is_skipped() {
    let d = tmp();
    write(
        d.path(),
        "Cargo.toml",
        "[package]\nname = \"old\"\nversion = \"0.1.0\"\nedition = \"2018\"\n",
    );
    write(d.path(), "src/lib.rs", "fn g( {\n");
    let o = halfpixel(d.path(), &["check", "--statistics"]);
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    assert!(
        err.contains("src/lib.rs: skipped: 2018-edition syntax the parser does not read (1:"),
        "{err}"
    );
    assert!(
        stdout(&o).contains("rust: 0 analysed, 1 skipped"),
        "{}",
        stdout(&o)
    );
    let o = halfpixel(d.path(), &["check", "--strict"]);
    assert_eq!(code(&o), 1, "{}", all_output(&o));
}

/// `--fix` and `--diff` fix exactly what `check` reports, however many
/// files the crate has: a file the crate's summary tells nothing is fixed
/// as it was linted, alone (a member's lint may type more, here a field
/// of the file's own struct, and find what `check` never showed).
#[test]
fn fixes_follow_the_findings_in_a_crate_of_several_files() {
    let dir = tempfile::tempdir().unwrap();
    let text = "pub struct P {\n    pub x: f32,\n}\n\npub fn split(p: &P) -> (i32, f32) {\n    (p.x.floor() as i32, p.x.fract())\n}\n";
    write(dir.path(), "f.rs", text);
    write(dir.path(), "z.rs", "pub fn z(x: f32) -> f32 {\n    x\n}\n");
    let check = halfpixel(dir.path(), &["check", ".", "--format", "concise"]);
    let reported = stdout(&check)
        .lines()
        .filter(|l| l.contains("warning["))
        .count();
    let diff = halfpixel(dir.path(), &["check", ".", "--diff"]);
    let would = all_output(&diff);
    let fixes = would
        .lines()
        .find_map(|l| l.split(" fix").next()?.trim().parse::<usize>().ok())
        .unwrap_or(0);
    assert!(
        fixes <= reported,
        "{reported} reported, but --diff: {would}"
    );
    let fixed = halfpixel(dir.path(), &["check", ".", "--fix"]);
    assert_eq!(
        fs::read_to_string(dir.path().join("f.rs")).unwrap(),
        text,
        "{}",
        all_output(&fixed)
    );
}
