//! Bad input never stops a run: each kind is reported, naming the file, and
//! the other files are still linted.

use std::fs;
use std::path::Path;
use std::process::{Command, Output};

fn halfpixel(dir: &Path, args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_halfpixel"));
    cmd.args(args)
        .current_dir(dir)
        .env_remove("HALFPIXEL_INTERNAL_TEST_PANIC")
        .env("NO_COLOR", "1");
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.output().expect("run halfpixel")
}

fn code(o: &Output) -> i32 {
    o.status.code().expect("exit code (not killed by a signal)")
}

fn all_output(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// A file with a finding on any code (a suppression of a rule that does
/// not fire): shows that the rest of the run went on.
const FINDING: &str = "fn f() -> i32 {\n    1 // halfpixel: allow(round-to-pixel) stale\n}\n";
const CLEAN: &str = "fn ok() {}\n";

/// A folder with `good.rs` (one finding) next to the bad input.
fn dir_with_good_file() -> tempfile::TempDir {
    let d = tempfile::tempdir().unwrap();
    fs::write(d.path().join("good.rs"), FINDING).unwrap();
    d
}

fn assert_run_went_on(o: &Output) {
    let all = all_output(o);
    assert!(
        all.contains("good.rs:2:7: warning[unused-suppression]"),
        "the other file was not linted:\n{all}"
    );
}

#[test]
fn syntax_error_is_reported_with_position_and_the_run_goes_on() {
    let d = dir_with_good_file();
    fs::write(
        d.path().join("broken.rs"),
        "fn ok() {}\n\nfn main() {\n    let x = ;\n}\n",
    )
    .unwrap();
    let o = halfpixel(d.path(), &["check", "--format", "concise"], &[]);
    let all = all_output(&o);
    assert_eq!(code(&o), 1, "{all}");
    // path, line, column and syn's message
    assert!(all.contains("broken.rs:4:13:"), "{all}");
    assert!(all.contains("expected an expression"), "{all}");
    assert_run_went_on(&o);
}

#[test]
fn syntax_error_alone_makes_the_exit_status_1() {
    let d = tempfile::tempdir().unwrap();
    fs::write(d.path().join("broken.rs"), "fn main( {}\n").unwrap();
    let o = halfpixel(d.path(), &["check", "--statistics"], &[]);
    assert_eq!(code(&o), 1, "{}", all_output(&o));
    assert!(all_output(&o).contains("rust: 0 analysed, 1 skipped"));
}

#[test]
fn not_utf8_is_reported_and_skipped() {
    let d = dir_with_good_file();
    fs::write(d.path().join("latin1.rs"), b"// caf\xe9\nfn f() {}\n").unwrap();
    let o = halfpixel(
        d.path(),
        &["check", "--format", "concise", "--statistics"],
        &[],
    );
    let all = all_output(&o);
    assert_eq!(code(&o), 1, "{all}");
    assert!(all.contains("latin1.rs"), "{all}");
    assert!(all.contains("not valid UTF-8"), "{all}");
    assert!(all.contains("rust: 1 analysed, 1 skipped"), "{all}");
    assert_run_went_on(&o);
}

#[cfg(unix)]
#[test]
fn broken_symlink_is_reported_and_skipped() {
    let d = dir_with_good_file();
    std::os::unix::fs::symlink("does-not-exist.rs", d.path().join("dangling.rs")).unwrap();
    std::os::unix::fs::symlink("loop.rs", d.path().join("loop.rs")).unwrap();
    let o = halfpixel(d.path(), &["check", "--format", "concise"], &[]);
    let all = all_output(&o);
    assert_eq!(code(&o), 1, "{all}");
    assert!(all.contains("dangling.rs"), "{all}");
    assert!(all.contains("broken symbolic link"), "{all}");
    assert!(all.contains("loop.rs"), "{all}");
    assert_run_went_on(&o);
    // Named on the command line, it is an unreadable path: exit 2.
    let o = halfpixel(d.path(), &["check", "dangling.rs", "good.rs"], &[]);
    assert_eq!(code(&o), 2, "{}", all_output(&o));
    assert!(all_output(&o).contains("dangling.rs"));
}

/// A file whose read fails even for root: `/proc/self/mem` reads fail with
/// EIO at offset 0. Without root, a `chmod 000` file is tested as well.
#[cfg(target_os = "linux")]
#[test]
fn unreadable_file_is_reported_and_skipped() {
    use std::os::unix::fs::PermissionsExt;
    let d = dir_with_good_file();
    std::os::unix::fs::symlink("/proc/self/mem", d.path().join("mem.rs")).unwrap();
    let locked = d.path().join("locked.rs");
    fs::write(&locked, CLEAN).unwrap();
    fs::set_permissions(&locked, fs::Permissions::from_mode(0o000)).unwrap();
    let root = fs::read(&locked).is_ok();
    let o = halfpixel(d.path(), &["check", "--format", "concise"], &[]);
    let all = all_output(&o);
    assert_eq!(code(&o), 1, "{all}");
    assert!(all.contains("mem.rs"), "{all}");
    assert!(all.contains("cannot read file"), "{all}");
    if !root {
        assert!(all.contains("locked.rs"), "{all}");
        assert!(all.contains("permission denied"), "{all}");
    }
    assert_run_went_on(&o);
    let o = halfpixel(d.path(), &["check", "mem.rs"], &[]);
    assert_eq!(code(&o), 2, "{}", all_output(&o));
    fs::set_permissions(&locked, fs::Permissions::from_mode(0o644)).unwrap();
}

/// A FIFO with a `.rs` name must not be opened (the read would block).
#[cfg(unix)]
#[test]
fn fifo_is_reported_not_opened() {
    let d = dir_with_good_file();
    let made = Command::new("mkfifo")
        .arg(d.path().join("pipe.rs"))
        .status()
        .is_ok_and(|s| s.success());
    if !made {
        return;
    }
    let o = halfpixel(d.path(), &["check", "--format", "concise"], &[]);
    let all = all_output(&o);
    assert_eq!(code(&o), 1, "{all}");
    assert!(all.contains("pipe.rs"), "{all}");
    assert!(all.contains("not a regular file"), "{all}");
    assert_run_went_on(&o);
}

#[test]
fn folder_named_like_a_source_file_is_walked() {
    let d = dir_with_good_file();
    fs::create_dir(d.path().join("x.rs")).unwrap();
    fs::write(d.path().join("x.rs").join("inner.rs"), CLEAN).unwrap();
    let o = halfpixel(d.path(), &["check", "--statistics"], &[]);
    assert_eq!(code(&o), 1, "{}", all_output(&o));
    assert!(all_output(&o).contains("rust: 2 analysed, 0 skipped"));
}

#[test]
fn deep_nesting_does_not_overflow_the_stack() {
    let d = dir_with_good_file();
    let n = 100_000;
    let rust = format!(
        "fn f() -> i32 {{\n    {}1{}\n}}\n",
        "(".repeat(n),
        ")".repeat(n)
    );
    fs::write(d.path().join("deep.rs"), rust).unwrap();
    let wgsl = format!(
        "fn f() -> f32 {{\n    return {}1.0{};\n}}\n",
        "(".repeat(n),
        ")".repeat(n)
    );
    fs::write(d.path().join("deep.wgsl"), wgsl).unwrap();
    let o = halfpixel(
        d.path(),
        &["check", "--format", "concise", "--statistics"],
        &[],
    );
    let all = all_output(&o);
    assert_eq!(code(&o), 1, "{all}");
    assert!(all.contains("deep.rs"), "{all}");
    assert!(all.contains("deep.wgsl"), "{all}");
    assert!(all.contains("nested"), "{all}");
    assert!(all.contains("rust: 1 analysed, 1 skipped"), "{all}");
    assert!(all.contains("wgsl: 0 analysed, 1 skipped"), "{all}");
    assert_run_went_on(&o);
}

#[test]
fn nesting_just_below_the_limit_is_parsed() {
    let d = tempfile::tempdir().unwrap();
    let n = halfpixel::driver::MAX_NESTING - 2;
    let rust = format!(
        "fn f() -> i32 {{\n    {}1{}\n}}\n",
        "(".repeat(n),
        ")".repeat(n)
    );
    fs::write(d.path().join("deep.rs"), rust).unwrap();
    let o = halfpixel(d.path(), &["check", "--statistics"], &[]);
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    assert!(all_output(&o).contains("rust: 1 analysed, 0 skipped"));
}

#[test]
fn panic_is_caught_named_and_exits_2() {
    let d = dir_with_good_file();
    fs::write(d.path().join("boom.rs"), CLEAN).unwrap();
    let o = halfpixel(
        d.path(),
        &["check", "--format", "concise", "--statistics"],
        &[("HALFPIXEL_INTERNAL_TEST_PANIC", "boom.rs")],
    );
    let all = all_output(&o);
    assert_eq!(code(&o), 2, "{all}");
    assert!(all.contains("internal error"), "{all}");
    assert!(all.contains("boom.rs"), "{all}");
    assert!(!all.contains("RUST_BACKTRACE"), "panic noise:\n{all}");
    assert!(all.contains("rust: 1 analysed, 1 skipped"), "{all}");
    assert_run_went_on(&o);
}

/// Long operator chains have no brackets to count: they must be analysed,
/// not skipped, and without a stack overflow or quadratic blow-up (this test
/// asserts completion and the result; speed is the benchmark's business).
#[test]
fn long_operator_chains_are_analysed() {
    let d = tempfile::tempdir().unwrap();
    let n = 100_000;
    let chains = [
        (
            "sum.rs",
            format!("fn f() -> i32 {{ {} }}\n", vec!["1"; n].join(" + ")),
        ),
        (
            "neg.rs",
            format!("fn f() -> i32 {{ {}1 }}\n", "-".repeat(n)),
        ),
        (
            "not.rs",
            format!("fn f() -> bool {{ {}true }}\n", "!".repeat(n)),
        ),
        (
            "abs.rs",
            format!("fn f() -> f32 {{ 1.0{} }}\n", ".abs()".repeat(n)),
        ),
    ];
    for (name, text) in &chains {
        fs::write(d.path().join(name), text).unwrap();
    }
    let o = halfpixel(d.path(), &["check", "--statistics"], &[]);
    assert_eq!(code(&o), 0, "{}", all_output(&o));
    assert!(
        all_output(&o).contains("rust: 4 analysed, 0 skipped"),
        "{}",
        all_output(&o)
    );
}

/// A file that does not parse may hold the very findings its suppressions
/// are for: `--fix` must not remove them as unused.
#[test]
fn fix_keeps_suppressions_in_a_file_that_does_not_parse() {
    let d = tempfile::tempdir().unwrap();
    let text = "fn f(x: u32, width: u32) -> f32 {\n    x as f32 / width as f32 // halfpixel: allow(missing-half-offset) edges\n}\nfn g( {\n";
    fs::write(d.path().join("broken.rs"), text).unwrap();
    let wgsl = "// halfpixel: allow(double-half-offset) on purpose\nfn f() -> f32 { return undefined_name; }\n";
    fs::write(d.path().join("broken.wgsl"), wgsl).unwrap();
    let o = halfpixel(d.path(), &["check", "--fix"], &[]);
    assert_eq!(code(&o), 1, "{}", all_output(&o));
    assert_eq!(
        fs::read_to_string(d.path().join("broken.rs")).unwrap(),
        text
    );
    assert_eq!(
        fs::read_to_string(d.path().join("broken.wgsl")).unwrap(),
        wgsl
    );
}

#[test]
fn a_wgsl_file_with_a_byte_order_mark_is_analysed() {
    let d = tempfile::tempdir().unwrap();
    let text = "\u{feff}@group(0) @binding(0) var t: texture_2d<f32>;\n@compute @workgroup_size(8, 8)\nfn main(@builtin(global_invocation_id) gid: vec3<u32>) {\n    let dims = textureDimensions(t);\n    let uv = vec2<f32>(gid.xy) / vec2<f32>(dims);\n}\n";
    fs::write(d.path().join("bom.wgsl"), text).unwrap();
    let o = halfpixel(
        d.path(),
        &["check", "--format", "concise", "--statistics"],
        &[],
    );
    let all = all_output(&o);
    assert!(all.contains("wgsl: 1 analysed, 0 skipped"), "{all}");
    assert!(
        all.contains("bom.wgsl:5:14: warning[missing-half-offset]"),
        "{all}"
    );
}
