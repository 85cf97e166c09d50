//! Speed on real code, as ratios against baselines measured in the same run
//! (these machines are noisy; absolute seconds mean little).
//!
//! ```sh
//! bash ../shared/bench/make-corpus.sh /tmp/halfpixel-corpus
//! cargo bench --bench corpus -- /tmp/halfpixel-corpus
//! ```
//!
//! Baselines, all on one thread: reading every file, and a bare
//! `syn::parse_file` of every `.rs` file (the cost any syn-based linter
//! pays). Then `halfpixel::lint` of every file on one thread, and the whole
//! driver (`driver::check_paths`, parallel) as `halfpixel check` runs it.

use halfpixel::source::{Language, SourceFile};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

fn files(root: &Path) -> Vec<(PathBuf, Language)> {
    let mut out: Vec<(PathBuf, Language)> = walkdir::WalkDir::new(root)
        .into_iter()
        .filter_map(Result::ok)
        .filter(|e| e.file_type().is_file())
        .filter_map(|e| Language::from_path(e.path()).map(|l| (e.into_path(), l)))
        .collect();
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

fn timed<T>(f: impl FnOnce() -> T) -> (T, Duration) {
    let start = Instant::now();
    let out = f();
    (out, start.elapsed())
}

/// Linting allocates many small, short-lived values (syn trees, IR
/// vectors); mimalloc serves them faster than the system allocator.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    let root = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .unwrap_or_else(|| "/tmp/halfpixel-corpus".into());
    let root = PathBuf::from(root);
    if !root.is_dir() {
        eprintln!(
            "no corpus at {}: build it with `bash ../shared/bench/make-corpus.sh {}`",
            root.display(),
            root.display()
        );
        return;
    }
    let files = files(&root);
    let (texts, read) = timed(|| {
        files
            .iter()
            .filter_map(|(p, l)| {
                std::fs::read_to_string(p)
                    .ok()
                    .map(|t| SourceFile::new(p, *l, t))
            })
            .collect::<Vec<_>>()
    });
    let rust: Vec<&SourceFile> = texts
        .iter()
        .filter(|s| s.language == Language::Rust)
        .collect();
    let (parsed, parse) = timed(|| {
        let ok = rust
            .iter()
            .filter(|s| syn::parse_file(&s.text).is_ok())
            .count();
        proc_macro2::extra::invalidate_current_thread_spans();
        ok
    });
    let filter = halfpixel::RuleFilter::default();
    let (findings, lint_rust) = timed(|| {
        rust.iter()
            .map(|s| {
                let r = halfpixel::lint(s, &filter);
                proc_macro2::extra::invalidate_current_thread_spans();
                r.diagnostics.len()
            })
            .sum::<usize>()
    });
    let wgsl: Vec<&SourceFile> = texts
        .iter()
        .filter(|s| s.language == Language::Wgsl)
        .collect();
    // WGSL with its imports resolved, as `check` does (the library's own
    // walk and reads are timed too).
    let (_, lint_wgsl) = timed(|| {
        let shaders =
            halfpixel::frontend::wgsl::ShaderLibrary::from_paths(std::slice::from_ref(&root));
        wgsl.iter()
            .map(|s| halfpixel::lint_with(s, &filter, &shaders).diagnostics.len())
            .sum::<usize>()
    });
    let opts = halfpixel::driver::CheckOptions::default();
    let (_, driver) = timed(|| halfpixel::driver::check_paths(std::slice::from_ref(&root), &opts));
    let ratio = |d: Duration| d.as_secs_f64() / parse.as_secs_f64();
    println!(
        "corpus: {} ({} .rs, {} parse; {} .wgsl)",
        root.display(),
        rust.len(),
        parsed,
        wgsl.len()
    );
    println!("{:<58} {:>8} {:>10}", "step", "seconds", "x parse");
    for (name, d) in [
        ("read every file (1 thread)", read),
        ("bare syn::parse_file of every .rs (1 thread)", parse),
        ("halfpixel::lint of every .rs (1 thread)", lint_rust),
        (
            "halfpixel::lint of every .wgsl, imports resolved (1 thread)",
            lint_wgsl,
        ),
        ("halfpixel check, whole driver (parallel)", driver),
    ] {
        println!("{name:<58} {:>8.2} {:>10.2}", d.as_secs_f64(), ratio(d));
    }
    println!("findings in .rs: {findings}");
}
