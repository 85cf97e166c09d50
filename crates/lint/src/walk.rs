//! File discovery: which files `halfpixel check PATH...` lints.
//!
//! - A directory is walked recursively (the `ignore` crate's walker, entries
//!   sorted by name). Below it, folders named `target`, hidden folders (name
//!   starting with `.`, which covers `.git`), anything matched by an
//!   `--exclude` glob or a configuration's `exclude`, and, inside a git
//!   repository, what `.gitignore` files (with `.git/info/exclude` and git's
//!   global excludes) ignore unless `--no-ignore`, are skipped. Files with
//!   the extensions `.rs`, `.wgsl` and `.wesl` are linted; others are
//!   ignored.
//! - Symbolic links to files are followed; a broken link (or a link loop)
//!   with a lintable extension is reported and skipped. Links to folders
//!   are not followed (no cycles, no linting outside the tree).
//! - Something with a lintable extension that is not a regular file (a FIFO,
//!   a socket, a device) is reported and skipped; it is never opened.
//! - A path given explicitly that is a file is linted whatever its folder
//!   or the `--exclude` globs; one with an extension that is not linted
//!   (`.glsl`, `.md`) is skipped with a message, not read as Rust. With
//!   `--force-exclude`, a path (file or folder) that `--exclude` or the
//!   configuration's `exclude` matches, itself or through one of its
//!   folders, is skipped. An explicit path that does not exist or cannot be
//!   read is an
//!   error the caller should turn into exit status 2.
//! - `--exclude GLOB` (globset syntax, `*` also matches `/`) is matched
//!   against the path relative to the walked root, the path as walked, and
//!   the file or folder name: `--exclude vendor`, `--exclude '*.gen.rs'` and
//!   `--exclude 'crates/*/tests'` all work.
//!
//! - With [`WalkOptions::stop_at_packages`] (`cargo halfpixel`), a folder
//!   below a walked root that has its own `Cargo.toml` is another package
//!   and is not walked, unless it is one of [`WalkOptions::packages`] (the
//!   selected ones); [`WalkOptions::skip_dirs`] are never walked (cargo's
//!   target folder, whatever its name).
//!
//! The result is sorted by path and free of duplicates.

use std::fs;
use std::io;
use std::path::{Component, Path, PathBuf};

use std::sync::Arc;

use globset::{Glob, GlobSet, GlobSetBuilder};

use crate::config::Resolver;
use crate::source::Language;

/// A file to lint.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FoundFile {
    pub path: PathBuf,
    pub language: Language,
    /// Given on the command line (not found by walking a folder).
    pub explicit: bool,
}

/// A path that could not be walked or is not a lintable file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WalkError {
    pub path: PathBuf,
    /// The language its extension names, if any (for statistics).
    pub language: Option<Language>,
    pub message: String,
    /// Given on the command line: a usage-level error (exit status 2).
    pub explicit: bool,
}

/// What a walk found.
#[derive(Clone, Debug, Default)]
pub struct Walked {
    pub files: Vec<FoundFile>,
    pub errors: Vec<WalkError>,
    /// Files named on the command line whose extension is not linted, with
    /// the message saying so.
    pub skipped: Vec<(PathBuf, String)>,
}

/// How to walk: Cargo package boundaries, `.gitignore`, configuration.
#[derive(Clone, Debug, Default)]
pub struct WalkOptions {
    /// Do not walk into a folder (below a root) that has a `Cargo.toml`,
    /// unless it is one of `packages`.
    pub stop_at_packages: bool,
    /// The selected packages' folders (absolute).
    pub packages: Vec<PathBuf>,
    /// Folders never walked (absolute).
    pub skip_dirs: Vec<PathBuf>,
    /// `--no-ignore`: do not read `.gitignore` files.
    pub no_ignore: bool,
    /// `--force-exclude`: skip excluded paths even when named explicitly.
    pub force_exclude: bool,
    /// Configuration files, whose `exclude` globs apply too.
    pub config: Option<Arc<Resolver>>,
}

/// Compiles `--exclude` globs.
pub fn build_excludes(globs: &[String]) -> Result<GlobSet, globset::Error> {
    let mut b = GlobSetBuilder::new();
    for g in globs {
        let g = g.trim_end_matches('/');
        b.add(Glob::new(g)?);
    }
    b.build()
}

fn strip_dot(p: &Path) -> &Path {
    p.strip_prefix(".").unwrap_or(p)
}

fn excluded(excludes: &GlobSet, root: &Path, path: &Path) -> bool {
    if excludes.is_empty() {
        return false;
    }
    let rel = path.strip_prefix(root).unwrap_or(path);
    excludes.is_match(rel)
        || excludes.is_match(strip_dot(path))
        || path.file_name().is_some_and(|n| excludes.is_match(n))
}

/// Whether a folder below a walked root is skipped: `target`, hidden.
pub fn skipped_dir_name(name: &str) -> bool {
    name == "target" || (name.starts_with('.') && name != "." && name != "..")
}

pub fn io_message(e: &io::Error) -> String {
    match e.kind() {
        io::ErrorKind::NotFound => "no such file or directory".to_string(),
        io::ErrorKind::PermissionDenied => "permission denied".to_string(),
        _ => e.to_string(),
    }
}

fn not_linted(path: &Path) -> String {
    let kind = match path.extension().and_then(|e| e.to_str()) {
        Some(ext) => format!("a `.{ext}` file"),
        None => "a file without an extension".to_string(),
    };
    format!("not linted: {kind} (halfpixel lints `.rs`, `.wgsl` and `.wesl` files)")
}

/// Walks `paths` (see the module docs), reading `.gitignore` files.
pub fn walk(paths: &[PathBuf], excludes: &GlobSet) -> Walked {
    walk_with(paths, excludes, &WalkOptions::default())
}

/// [`walk`] with `opts`: package boundaries, `.gitignore`, configured
/// excludes, `--force-exclude`.
pub fn walk_with(paths: &[PathBuf], excludes: &GlobSet, opts: &WalkOptions) -> Walked {
    let mut out = Walked::default();
    for root in paths {
        if opts.force_exclude && explicitly_excluded(root, excludes, opts) {
            continue;
        }
        walk_one(root, excludes, opts, &mut out);
    }
    // `./src/a.rs` and `src/a.rs` (from `check . src`) are one file: lint
    // and fix it once.
    let key = |p: &Path| fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf());
    let mut keyed: Vec<(PathBuf, FoundFile)> =
        out.files.drain(..).map(|f| (key(&f.path), f)).collect();
    keyed.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.path.cmp(&b.1.path)));
    keyed.dedup_by(|a, b| {
        if a.0 == b.0 {
            b.1.explicit |= a.1.explicit;
            true
        } else {
            false
        }
    });
    out.files = keyed.into_iter().map(|(_, f)| f).collect();
    out.files.sort_by(|a, b| a.path.cmp(&b.path));
    out.errors.sort_by(|a, b| a.path.cmp(&b.path));
    out.errors.dedup_by(|a, b| a.path == b.path);
    out.skipped.sort();
    out.skipped.dedup();
    out
}

/// With `--force-exclude`: whether a path named on the command line, or
/// one of its folders, is excluded by `--exclude` or the configuration.
pub fn explicitly_excluded(path: &Path, excludes: &GlobSet, opts: &WalkOptions) -> bool {
    let given = strip_dot(path);
    let by_flag = !excludes.is_empty()
        && given.ancestors().any(|a| {
            !a.as_os_str().is_empty()
                && (excludes.is_match(a) || a.file_name().is_some_and(|n| excludes.is_match(n)))
        });
    by_flag
        || opts
            .config
            .as_ref()
            .is_some_and(|c| c.excluded_by(path, true).is_some())
}

fn error_path(e: &ignore::Error) -> Option<&Path> {
    match e {
        ignore::Error::WithPath { path, .. } => Some(path),
        ignore::Error::WithDepth { err, .. } | ignore::Error::WithLineNumber { err, .. } => {
            error_path(err)
        }
        ignore::Error::Loop { child, .. } => Some(child),
        _ => None,
    }
}

fn walk_one(root: &Path, excludes: &GlobSet, opts: &WalkOptions, out: &mut Walked) {
    let meta = match fs::metadata(root) {
        Ok(m) => m,
        Err(e) => {
            let message = match fs::symlink_metadata(root) {
                Ok(m) if m.file_type().is_symlink() => {
                    format!("broken symbolic link ({})", io_message(&e))
                }
                _ => io_message(&e),
            };
            out.errors.push(WalkError {
                path: root.to_path_buf(),
                language: Language::from_path(root),
                message,
                explicit: true,
            });
            return;
        }
    };
    if !meta.is_dir() {
        if meta.is_file() {
            match Language::from_path(root) {
                Some(language) => out.files.push(FoundFile {
                    path: root.to_path_buf(),
                    language,
                    explicit: true,
                }),
                None => out.skipped.push((root.to_path_buf(), not_linted(root))),
            }
        } else {
            out.errors.push(WalkError {
                path: root.to_path_buf(),
                language: Language::from_path(root),
                message: "not a regular file".to_string(),
                explicit: true,
            });
        }
        return;
    }
    let excludes = excludes.clone();
    let config = opts.config.clone();
    let stop_at_packages = opts.stop_at_packages;
    let packages = opts.packages.clone();
    let skip_dirs = opts.skip_dirs.clone();
    let walk_root = root.to_path_buf();
    let gitignore = !opts.no_ignore;
    let walker = ignore::WalkBuilder::new(root)
        .standard_filters(false)
        .git_ignore(gitignore)
        .git_exclude(gitignore)
        .git_global(gitignore)
        .parents(gitignore)
        .follow_links(false)
        .sort_by_file_name(|a, b| a.cmp(b))
        .filter_entry(move |e| {
            if e.depth() == 0 {
                return true;
            }
            let is_dir = e.file_type().is_some_and(|t| t.is_dir());
            if is_dir {
                if e.file_name().to_str().is_some_and(skipped_dir_name) {
                    return false;
                }
                if stop_at_packages
                    && e.path().join("Cargo.toml").is_file()
                    && !packages.contains(&absolute(e.path()))
                {
                    return false;
                }
                if !skip_dirs.is_empty() && skip_dirs.contains(&absolute(e.path())) {
                    return false;
                }
            }
            !excluded(&excludes, &walk_root, e.path())
                && config
                    .as_ref()
                    .is_none_or(|c| c.excluded_by(e.path(), false).is_none())
        })
        .build();
    for entry in walker {
        let entry = match entry {
            Ok(e) => e,
            Err(e) => {
                let path = error_path(&e).unwrap_or(root).to_path_buf();
                let message = e
                    .io_error()
                    .map(io_message)
                    .unwrap_or_else(|| e.to_string());
                out.errors.push(WalkError {
                    language: Language::from_path(&path),
                    path,
                    message: format!("cannot read directory entry: {message}"),
                    explicit: false,
                });
                continue;
            }
        };
        let Some(ft) = entry.file_type() else {
            continue;
        };
        if ft.is_dir() {
            continue;
        }
        let Some(language) = Language::from_path(entry.path()) else {
            continue;
        };
        let path = entry.path().to_path_buf();
        let is_file = if entry.path_is_symlink() {
            match fs::metadata(&path) {
                Ok(m) if m.is_file() => true,
                Ok(m) if m.is_dir() => continue,
                Ok(_) => false,
                Err(e) => {
                    out.errors.push(WalkError {
                        path,
                        language: Some(language),
                        message: format!("broken symbolic link ({})", io_message(&e)),
                        explicit: false,
                    });
                    continue;
                }
            }
        } else {
            ft.is_file()
        };
        if is_file {
            out.files.push(FoundFile {
                path,
                language,
                explicit: false,
            });
        } else {
            out.errors.push(WalkError {
                path,
                language: Some(language),
                message: "not a regular file (FIFO, socket or device)".to_string(),
                explicit: false,
            });
        }
    }
}

/// `path` made absolute without touching the file system (no symlinks
/// resolved), `.` and `..` removed.
pub fn absolute(path: &Path) -> PathBuf {
    let p = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
}
