//! The shipped pre-commit hook (`.pre-commit-hooks.yaml`), built and run by
//! the real `pre-commit` (PyPI; `.ci/run` installs it) from a clone of this
//! repository: `pre-commit try-repo`, then `pre-commit run` with the
//! README's `repos:` entry pointing at the clone.
//!
//! `language: rust` makes pre-commit run `cargo install --bins --root ENV
//! --path .` in its own clone, a release build. The test keeps pre-commit's
//! steps (clone, install, run) and sets only cargo's environment, which
//! pre-commit passes through: `CARGO_TARGET_DIR` in `target/tmp` (kept
//! between runs, so the dependencies are built once), the release profile
//! at `opt-level = 0` without debug info (an unoptimized build is what the
//! test can afford; what the hook does does not depend on it) and
//! `CARGO_NET_OFFLINE` (`cargo install` ignores `Cargo.lock`, and the test
//! resolves against what is already downloaded). Without `pre-commit`, or
//! outside a git checkout, the test is skipped, or fails under `CI=true`.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Missing half-pixel offset at 3:17.
const BAD: &str =
    "fn uv(w: u32) {\n    for x in 0..w {\n        let u = x as f32 / w as f32;\n    }\n}\n";
const CLEAN: &str = "pub fn add(a: i32, b: i32) -> i32 {\n    a + b\n}\n";
/// A Bevy material shader: `VertexOutput` comes from a dependency; a
/// double half-pixel offset at 7:13.
const BEVY_SHADER: &str = "#import bevy_pbr::forward_io::VertexOutput\n\n@group(2) @binding(0) var screen: texture_2d<f32>;\n\n@fragment\nfn fragment(in: VertexOutput) -> @location(0) vec4<f32> {\n    let p = in.position.xy + 0.5;\n    return textureLoad(screen, vec2<i32>(p), 0);\n}\n";
const FORWARD_IO: &str = "#define_import_path bevy_pbr::forward_io\n\nstruct VertexOutput {\n    @builtin(position) position: vec4<f32>,\n    @location(0) uv: vec2<f32>,\n}\n";

fn under_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true" || v == "1")
}

/// A skip message, or a failure under `CI=true`.
fn missing(what: &str) {
    if under_ci() {
        panic!("{what} is required under CI=true; .ci/run installs it");
    }
    eprintln!("skipped: {what} not found (.ci/run installs it)");
}

/// The `pre-commit` command: on `PATH`, else the module of `python3`'s
/// (pip's `--user` scripts folder may not be on `PATH`).
fn pre_commit_command() -> Option<Vec<&'static str>> {
    let found = [vec!["pre-commit"], vec!["python3", "-m", "pre_commit"]]
        .into_iter()
        .find(|cmd| {
            Command::new(cmd[0])
                .args(&cmd[1..])
                .arg("--version")
                .output()
                .is_ok_and(|o| o.status.success())
        });
    if found.is_none() {
        missing("pre-commit");
    }
    found
}

fn write(dir: &Path, rel: &str, text: &str) {
    let p = dir.join(rel);
    fs::create_dir_all(p.parent().unwrap()).unwrap();
    fs::write(p, text).unwrap();
}

fn git(dir: &Path, args: &[&str]) -> String {
    let o = Command::new("git")
        .args([
            "-c",
            "user.name=halfpixel",
            "-c",
            "user.email=halfpixel@localhost",
        ])
        .args([
            "-c",
            "commit.gpgsign=false",
            "-c",
            "core.hooksPath=/dev/null",
        ])
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run git");
    assert!(o.status.success(), "git {args:?}: {}", text(&o));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// A clone of this repository with its uncommitted changes to tracked
/// files committed (what `pre-commit try-repo` does with a dirty checkout),
/// and that commit's id; `None` outside a git checkout.
fn clone_of_this_repository(into: &Path) -> Option<String> {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    let inside = Command::new("git")
        .args(["rev-parse", "--is-inside-work-tree"])
        .current_dir(here)
        .output()
        .is_ok_and(|o| o.status.success());
    if !inside {
        missing("a git checkout of halfpixel");
        return None;
    }
    let clone = into.to_str().unwrap();
    git(here, &["clone", "--quiet", "--no-hardlinks", ".", clone]);
    let changed = git(here, &["diff", "HEAD", "--name-only", "-z"]);
    for rel in changed.split('\0').filter(|r| !r.is_empty()) {
        let (from, to) = (here.join(rel), into.join(rel));
        match fs::read(&from) {
            Ok(bytes) => {
                fs::create_dir_all(to.parent().unwrap()).unwrap();
                fs::write(&to, bytes).unwrap();
            }
            Err(_) => {
                let _ = fs::remove_file(&to);
            }
        }
    }
    git(into, &["add", "-A"]);
    git(
        into,
        &[
            "commit",
            "--quiet",
            "--allow-empty",
            "-m",
            "uncommitted changes",
        ],
    );
    Some(git(into, &["rev-parse", "HEAD"]).trim().to_string())
}

struct PreCommit {
    cmd: Vec<&'static str>,
    home: PathBuf,
}

impl PreCommit {
    fn run(&self, dir: &Path, args: &[&str]) -> Output {
        let target = Path::new(env!("CARGO_TARGET_TMPDIR")).join("pre-commit-target");
        Command::new(self.cmd[0])
            .args(&self.cmd[1..])
            .args(args)
            .current_dir(dir)
            .env("PRE_COMMIT_HOME", &self.home)
            .env("CARGO_TARGET_DIR", target)
            .env("CARGO_PROFILE_RELEASE_OPT_LEVEL", "0")
            .env("CARGO_PROFILE_RELEASE_DEBUG", "false")
            .env("CARGO_NET_OFFLINE", "true")
            .env("NO_COLOR", "1")
            .env_remove("HALFPIXEL_INTERNAL_TEST_PANIC")
            .env_remove("SKIP")
            .output()
            .expect("run pre-commit")
    }
}

/// A git repository with a buggy file, a clean one, a buggy one the
/// configuration excludes, and a Bevy-style Cargo package whose shader
/// imports from a dependency (a path dependency: its sources are on disk).
fn project(dir: &Path) {
    git(dir, &["init", "--quiet"]);
    write(dir, "bad.rs", BAD);
    write(dir, "clean.rs", CLEAN);
    write(dir, "vendor/bad.rs", BAD);
    write(dir, "halfpixel.toml", "exclude = [\"vendor\"]\n");
    write(
        dir,
        "deps/bevy_pbr/Cargo.toml",
        "[package]\nname = \"bevy_pbr\"\nversion = \"0.19.0\"\nedition = \"2021\"\n",
    );
    write(dir, "deps/bevy_pbr/src/lib.rs", CLEAN);
    write(dir, "deps/bevy_pbr/src/render/forward_io.wgsl", FORWARD_IO);
    write(
        dir,
        "game/Cargo.toml",
        "[package]\nname = \"game\"\nversion = \"0.1.0\"\nedition = \"2021\"\n\n[dependencies]\nbevy_pbr = { path = \"../deps/bevy_pbr\" }\n",
    );
    write(dir, "game/src/lib.rs", CLEAN);
    write(dir, "game/assets/outline.wgsl", BEVY_SHADER);
}

#[test]
fn real_pre_commit_builds_and_runs_the_shipped_hook() {
    let Some(cmd) = pre_commit_command() else {
        return;
    };
    let hook_repo = tempfile::tempdir().unwrap();
    let Some(rev) = clone_of_this_repository(hook_repo.path()) else {
        return;
    };
    let repo = tempfile::tempdir().unwrap();
    let home = tempfile::tempdir().unwrap();
    let dir = repo.path();
    project(dir);
    git(dir, &["add", "bad.rs", "clean.rs"]);
    let pc = PreCommit {
        cmd,
        home: home.path().to_path_buf(),
    };
    let hooks = hook_repo.path().to_str().unwrap();

    // try-repo: the staged files; the buggy one fails the hook.
    let o = pc.run(dir, &["try-repo", hooks, "halfpixel", "--ref", &rev]);
    let out = text(&o);
    assert_eq!(o.status.code(), Some(1), "{out}");
    assert!(
        out.lines()
            .any(|l| l.starts_with("bad.rs:3:17: warning[missing-half-offset]")),
        "{out}"
    );
    assert!(!out.contains("clean.rs:"), "{out}");

    // The README's configuration, with the clone as the repository.
    write(
        dir,
        ".pre-commit-config.yaml",
        &format!(
            "repos:\n  - repo: '{hooks}'\n    rev: '{rev}'\n    hooks:\n      - id: halfpixel\n"
        ),
    );
    let run = |files: &[&str]| {
        let mut args = vec!["run", "--files"];
        args.extend_from_slice(files);
        let o = pc.run(dir, &args);
        let out = text(&o);
        (o.status.code(), out)
    };
    let (code, out) = run(&["clean.rs"]);
    assert_eq!(code, Some(0), "{out}");
    assert!(out.contains("halfpixel") && out.contains("Passed"), "{out}");

    // pre-commit names the excluded file; `--force-exclude` skips it.
    let (code, out) = run(&["vendor/bad.rs", "clean.rs"]);
    assert_eq!(code, Some(0), "{out}");
    assert!(!out.contains("vendor/bad.rs:"), "{out}");

    // The dependency's sources are on disk, but without a Cargo.lock cargo
    // cannot list them offline: the message says so and to run cargo fetch.
    let shader = ["game/assets/outline.wgsl", "game/src/lib.rs"];
    let (code, out) = run(&shader);
    assert_eq!(code, Some(1), "{out}");
    assert!(
        out.contains("unresolved import `bevy_pbr::forward_io::VertexOutput`")
            && out.contains("run `cargo fetch`"),
        "{out}"
    );
    let lock = Command::new("cargo")
        .args(["generate-lockfile", "--offline"])
        .current_dir(dir.join("game"))
        .output()
        .expect("run cargo");
    assert!(lock.status.success(), "{}", text(&lock));
    // Now the import resolves: the shader is linted, not a parse error.
    let (code, out) = run(&shader);
    assert_eq!(code, Some(1), "{out}");
    assert!(
        out.contains("game/assets/outline.wgsl:7:13: warning[double-half-offset]"),
        "{out}"
    );
    assert!(
        !out.contains("parse-error") && !out.contains("unresolved import"),
        "{out}"
    );
}
