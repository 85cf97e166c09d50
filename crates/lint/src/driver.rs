//! Checking files on disk: the IO side of the linter, shared by the
//! `halfpixel` CLI, `cargo halfpixel` and any future editor integration.
//!
//! [`check_paths`] walks the given paths ([`crate::walk`]), reads and lints
//! every file in parallel (rayon, on threads with a [`STACK_SIZE`] stack),
//! optionally applies fixes, and returns the results sorted by path, so the
//! output does not depend on scheduling. [`check_source`] lints one text with
//! the same guards (nesting limit, caught panics) and no IO.
//! [`check_stdin`] lints standard input's text as if it were a named file.
//!
//! Bad input never stops a run:
//! - a file that is not UTF-8, cannot be read, or is a broken symlink
//!   becomes an [`InputError`] and is skipped;
//! - a file nested deeper than [`MAX_NESTING`] brackets is reported as a
//!   problem (`analysed: false`) without being parsed;
//! - a panic while linting a file is caught and becomes an
//!   [`InputErrorKind::Internal`] error naming the file (exit status 2).
//!   For tests, the environment variable `HALFPIXEL_INTERNAL_TEST_PANIC`
//!   set to a file name makes the driver panic on files of that name.

use crate::frontend::rust_crate::{CrateScope, FileSummary};
use std::cell::{Cell, RefCell};
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, Once};
use std::time::{Duration, Instant};

use rayon::prelude::*;

use crate::config::{ConfigError, Resolver};
use crate::diagnostic::Level;
use crate::emit::{FileOutput, InputError, InputErrorKind};
use crate::fix::{self, FixOptions};
use crate::frontend::wgsl::ShaderLibrary;
use crate::source::{Language, SourceFile};
use crate::walk::{self, io_message, FoundFile};
use crate::{FileReport, Problem, RuleFilter};

/// Stack size of the linting threads: deep but legal nesting must not
/// overflow the stack.
/// (1 GiB of address space: pages are only committed as they are used;
/// debug builds of syn need several KiB per level of unary nesting.)
pub const STACK_SIZE: usize = 1 << 30;

/// Bracket nesting beyond which a file is not parsed but reported as too
/// deeply nested.
pub const MAX_NESTING: usize = 1000;

/// Hidden test hook: a file name on which the driver panics.
pub const TEST_PANIC_ENV: &str = "HALFPIXEL_INTERNAL_TEST_PANIC";

/// What to do with fixes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FixMode {
    /// Report only.
    #[default]
    Off,
    /// Apply fixes and write the files (`--fix`).
    Write,
    /// Compute fixes and keep a unified diff; write nothing (`--diff`).
    Diff,
}

#[derive(Clone, Debug, Default)]
pub struct CheckOptions {
    pub filter: RuleFilter,
    /// `--exclude` globs.
    pub exclude: Vec<String>,
    pub fix: FixMode,
    pub unsafe_fixes: bool,
    /// Print a warning on stderr when one file takes longer than this
    /// (a hung front end otherwise looks like a hung run).
    pub slow_file_warning: Option<Duration>,
    /// More folders whose shaders WGSL `#import`s may resolve against,
    /// besides the lint roots (a Cargo workspace's dependencies).
    pub shader_roots: Vec<PathBuf>,
    /// Package boundaries of the walk (`cargo halfpixel`), `--no-ignore`,
    /// `--force-exclude`.
    pub walk: walk::WalkOptions,
    /// Whose dependencies' shaders `#import`s also resolve against, when
    /// a shader imports something.
    pub dependencies: DependencyShaders,
    /// Configuration files (`halfpixel.toml`, `Cargo.toml` metadata): each
    /// file's rules, levels and name hints, and `exclude` globs. `None`:
    /// `filter` for every file.
    pub config: Option<Arc<Resolver>>,
    /// Files skipped on purpose (shader templates and fixtures that do not
    /// compile) are errors too (`--strict`).
    pub strict: bool,
    /// The Rust edition of every file (`--edition`); `None`: each file's
    /// from its nearest `Cargo.toml`.
    pub edition: Option<crate::source::Edition>,
}

/// Where the Cargo dependencies whose shaders `#import`s may name are.
#[derive(Clone, Default)]
pub enum DependencyShaders {
    /// Nowhere: only the lint roots and `shader_roots`.
    #[default]
    None,
    /// Listed by this function of the paths given to [`check_paths`], when
    /// a shader imports something: the dependencies' folders, and a hint
    /// for unresolved imports when they could not be listed. The
    /// `halfpixel` package lists them with `cargo metadata`: the
    /// dependencies of one workspace (`cargo halfpixel`), or of the
    /// workspace nearest above each path (the pre-commit hook).
    Listed(DependencyLister),
}

/// Lists dependency folders for [`DependencyShaders::Listed`].
pub type DependencyLister = Arc<dyn Fn(&[PathBuf]) -> (Vec<PathBuf>, Option<String>) + Send + Sync>;

impl std::fmt::Debug for DependencyShaders {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DependencyShaders::None => f.write_str("None"),
            DependencyShaders::Listed(_) => f.write_str("Listed(..)"),
        }
    }
}

impl CheckOptions {
    /// The rule filter for `path`: its configuration's, or `filter`.
    pub fn filter_for(&self, path: &Path) -> std::borrow::Cow<'_, RuleFilter> {
        match &self.config {
            Some(c) => std::borrow::Cow::Owned(c.filter_for(path)),
            None => std::borrow::Cow::Borrowed(&self.filter),
        }
    }
}

/// Why [`check_paths`] could not run.
#[derive(Debug)]
pub enum CheckError {
    /// An invalid `--exclude` glob.
    Exclude(globset::Error),
    /// Invalid configuration files (exit status 2).
    Config(Vec<ConfigError>),
}

impl std::fmt::Display for CheckError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CheckError::Exclude(e) => write!(f, "invalid --exclude glob: {e}"),
            CheckError::Config(errs) => {
                for (i, e) in errs.iter().enumerate() {
                    if i > 0 {
                        writeln!(f)?;
                        write!(f, "error: ")?;
                    }
                    write!(f, "{e}")?;
                }
                Ok(())
            }
        }
    }
}

impl std::error::Error for CheckError {}

/// Why the fixes of a file were not applied, and where: the first finding
/// whose fix was discarded, or `1:1` when the reason concerns the whole file
/// (read-only, changed on disk). Line and column are 1-based, the column in
/// characters, as in `--format concise`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FixError {
    pub line: usize,
    pub column: usize,
    pub message: String,
}

impl FixError {
    /// The error `message` at `span` of `source` (`1:1` without a span).
    pub fn at(source: &SourceFile, span: Option<crate::source::Span>, message: String) -> Self {
        let lc = span
            .filter(|s| s.start <= source.text.len())
            .map(|s| source.line_col(s.start));
        FixError {
            line: lc.map_or(1, |lc| lc.line),
            column: lc.map_or(1, |lc| lc.column),
            message,
        }
    }
}

impl std::fmt::Display for FixError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

/// How one file went.
// One per file in a `Vec`, nearly all `Linted`: boxing would buy nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub enum Outcome {
    /// The file was read and linted (possibly with parse problems).
    Linted {
        /// The text linted last (after fixes with `--fix`). Emptied when
        /// there is nothing to report, to keep memory flat on large trees.
        source: SourceFile,
        report: FileReport,
        /// How many fixes were applied (`--fix`) or would be (`--diff`).
        fixes: usize,
        /// The unified diff (`--diff`, when the file would change).
        diff: Option<String>,
        /// Fixes were computed but discarded or could not be written.
        fix_error: Option<FixError>,
    },
    /// The file could not be linted at all.
    Failed(InputError),
}

#[derive(Clone, Debug)]
pub struct FileResult {
    pub path: PathBuf,
    pub language: Language,
    /// Named on the command line.
    pub explicit: bool,
    pub outcome: Outcome,
}

impl FileResult {
    /// Why the file was not analysed, if it was not.
    pub fn skip_reason(&self) -> Option<String> {
        match &self.outcome {
            Outcome::Failed(e) => Some(e.message.clone()),
            Outcome::Linted { source, report, .. } if !report.analysed => Some(
                report
                    .problems
                    .first()
                    .map(|p| problem_text(source, p))
                    .or_else(|| report.skipped().map(str::to_string))
                    .unwrap_or_else(|| "not analysed".to_string()),
            ),
            Outcome::Linted { .. } => None,
        }
    }
}

fn problem_text(source: &SourceFile, p: &Problem) -> String {
    match p.span {
        Some(span) if !source.text.is_empty() && span.start <= source.text.len() => {
            let lc = source.line_col(span.start);
            format!("{}:{}: {}", lc.line, lc.column, p.message)
        }
        _ => p.message.clone(),
    }
}

/// Files analysed and skipped for one language.
#[derive(Clone, Debug, Default)]
pub struct LanguageStats {
    pub analysed: usize,
    /// Path and reason of each skipped file.
    pub skipped: Vec<(PathBuf, String)>,
    /// Path and reason of each file analysed only partially (names a
    /// shader uses stubbed, older-edition syntax rewritten); counted in
    /// `analysed` too.
    pub partial: Vec<(PathBuf, String)>,
    /// Path and reason of each shader that parsed as written but that
    /// naga's validator rejects (types from naga's type resolution, an
    /// expression it cannot type unknown); counted in `analysed` too.
    pub unvalidated: Vec<(PathBuf, String)>,
    /// Shader lines: non-blank lines of analysed files, of those inside
    /// `#ifdef` branches, and how many of these some configuration covered.
    pub lines: crate::frontend::LineCoverage,
}

#[derive(Clone, Debug, Default)]
pub struct Statistics {
    pub rust: LanguageStats,
    pub wgsl: LanguageStats,
    /// Files named on the command line whose kind is not linted.
    pub other: Vec<(PathBuf, String)>,
    /// Findings per rule id (after suppressions, fixes applied).
    pub findings: BTreeMap<&'static str, usize>,
}

/// How findings turn into the exit status.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ExitPolicy {
    /// `--exit-zero`: findings at level `warn` do not fail the run.
    pub exit_zero: bool,
    /// `--exit-non-zero-on-fix`: fixes applied by `--fix` fail the run,
    /// even when no finding is left.
    pub exit_non_zero_on_fix: bool,
}

/// The result of a run.
#[derive(Clone, Debug, Default)]
pub struct CheckRun {
    /// Sorted by path.
    pub files: Vec<FileResult>,
    /// Paths named on the command line that do not exist, cannot be read or
    /// are not files or folders (exit status 2).
    pub path_errors: Vec<InputError>,
    /// Files named on the command line that are not linted (a `.glsl`, a
    /// `.md`), with the message saying so; not an error.
    pub skipped: Vec<(PathBuf, String)>,
    pub fix_mode: FixMode,
}

impl CheckRun {
    /// The linted files, for [`crate::emit::emit_with_errors`].
    pub fn outputs(&self) -> Vec<FileOutput<'_>> {
        self.files
            .iter()
            .filter_map(|f| match &f.outcome {
                Outcome::Linted { source, report, .. } => Some(FileOutput { source, report }),
                Outcome::Failed(_) => None,
            })
            .collect()
    }

    /// Every input error: path errors and files that could not be linted,
    /// sorted by path.
    pub fn input_errors(&self) -> Vec<InputError> {
        let mut v: Vec<InputError> = self.path_errors.clone();
        v.extend(self.files.iter().filter_map(|f| match &f.outcome {
            Outcome::Failed(e) => Some(e.clone()),
            Outcome::Linted { .. } => None,
        }));
        v.sort_by(|a, b| a.path.cmp(&b.path));
        v
    }

    /// Any internal error (caught panic) or bad path on the command line.
    pub fn has_fatal(&self) -> bool {
        !self.path_errors.is_empty()
            || self.files.iter().any(
                |f| matches!(&f.outcome, Outcome::Failed(e) if e.kind == InputErrorKind::Internal),
            )
    }

    /// Findings left to report (after fixes, with `--fix`).
    pub fn findings(&self) -> usize {
        self.files
            .iter()
            .map(|f| match &f.outcome {
                Outcome::Linted { report, .. } => report.diagnostics.len(),
                Outcome::Failed(_) => 0,
            })
            .sum()
    }

    /// Files that could not be (fully) checked: input errors, parse
    /// problems, fixes that could not be applied.
    pub fn errors(&self) -> usize {
        self.path_errors.len()
            + self
                .files
                .iter()
                .map(|f| match &f.outcome {
                    Outcome::Linted {
                        report, fix_error, ..
                    } => report.problems.len() + usize::from(fix_error.is_some()),
                    Outcome::Failed(_) => 1,
                })
                .sum::<usize>()
    }

    /// Files that `--diff` would change.
    pub fn diffs(&self) -> usize {
        self.files
            .iter()
            .filter(|f| matches!(&f.outcome, Outcome::Linted { diff: Some(_), .. }))
            .count()
    }

    /// Fixes applied (`--fix`) or that would be (`--diff`).
    pub fn fixes(&self) -> usize {
        self.files
            .iter()
            .map(|f| match &f.outcome {
                Outcome::Linted { fixes, .. } => *fixes,
                Outcome::Failed(_) => 0,
            })
            .sum()
    }

    /// Findings at `level` left to report.
    pub fn findings_at(&self, level: Level) -> usize {
        self.files
            .iter()
            .map(|f| match &f.outcome {
                Outcome::Linted { report, .. } => report
                    .diagnostics
                    .iter()
                    .filter(|d| d.level == level)
                    .count(),
                Outcome::Failed(_) => 0,
            })
            .sum()
    }

    /// [`CheckRun::exit_code_with`] the default policy.
    pub fn exit_code(&self) -> i32 {
        self.exit_code_with(ExitPolicy::default())
    }

    /// The exit status policy:
    /// - 2: a path on the command line is missing or unreadable, or the
    ///   linter failed internally on some file (a caught panic);
    /// - 1: a file that could not be checked (parse error, not UTF-8,
    ///   unreadable, too deeply nested, fixes not applicable); with
    ///   `--diff`, a file that would change; findings at level `deny`
    ///   (error); findings at level `warn` unless `--exit-zero`; with
    ///   `--fix` and `--exit-non-zero-on-fix`, any fix applied;
    /// - 0: otherwise.
    pub fn exit_code_with(&self, policy: ExitPolicy) -> i32 {
        let failed = if self.has_fatal() {
            return 2;
        } else if self.errors() > 0 {
            true
        } else if self.fix_mode == FixMode::Diff {
            self.diffs() > 0
        } else {
            self.findings_at(Level::Error) > 0
                || (!policy.exit_zero && self.findings_at(Level::Warning) > 0)
                || (policy.exit_non_zero_on_fix
                    && self.fix_mode == FixMode::Write
                    && self.fixes() > 0)
        };
        i32::from(failed)
    }

    pub fn statistics(&self) -> Statistics {
        let mut s = Statistics::default();
        for f in &self.files {
            let lang = match f.language {
                Language::Rust => &mut s.rust,
                Language::Wgsl => &mut s.wgsl,
            };
            match f.skip_reason() {
                Some(reason) => lang.skipped.push((f.path.clone(), reason)),
                None => lang.analysed += 1,
            }
            if let Outcome::Linted { report, .. } = &f.outcome {
                if report.analysed {
                    match &report.depth {
                        crate::frontend::Depth::Partial(why) => {
                            lang.partial.push((f.path.clone(), why.clone()));
                        }
                        crate::frontend::Depth::Unvalidated(why) => {
                            lang.unvalidated.push((f.path.clone(), why.clone()));
                        }
                        _ => {}
                    }
                }
                let l = &mut lang.lines;
                l.total += report.lines.total;
                l.linted += report.lines.linted;
                l.conditional += report.lines.conditional;
                l.covered += report.lines.covered;
                l.first += report.lines.first;
                l.configurations += report.lines.configurations;
                for d in &report.diagnostics {
                    *s.findings.entry(d.rule).or_default() += 1;
                }
            }
        }
        for e in &self.path_errors {
            let lang = match Language::from_path(&e.path) {
                Some(Language::Wgsl) => &mut s.wgsl,
                Some(Language::Rust) => &mut s.rust,
                None => continue,
            };
            lang.skipped.push((e.path.clone(), e.message.clone()));
        }
        s.other = self.skipped.clone();
        s
    }
}

/// Walks `paths`, lints every file found, applies fixes per `opts`.
/// Fails only on an invalid `--exclude` glob or configuration file.
pub fn check_paths(paths: &[PathBuf], opts: &CheckOptions) -> Result<CheckRun, CheckError> {
    let excludes = walk::build_excludes(&opts.exclude).map_err(CheckError::Exclude)?;
    let walked = walk::walk_with(
        paths,
        &excludes,
        &walk::WalkOptions {
            config: opts.config.clone(),
            ..opts.walk.clone()
        },
    );
    let mut config_roots = Vec::new();
    if let Some(c) = &opts.config {
        // Every file's configuration is loaded (and checked) before any
        // file is linted.
        for f in &walked.files {
            c.config_for(&f.path);
        }
        let errors = c.errors();
        if !errors.is_empty() {
            return Err(CheckError::Config(errors));
        }
        config_roots = c.import_roots();
    }
    let mut run = CheckRun {
        fix_mode: opts.fix,
        skipped: walked.skipped.clone(),
        ..CheckRun::default()
    };
    let mut extra = Vec::new();
    for e in walked.errors {
        let err = InputError::new(&e.path, InputErrorKind::Unreadable, e.message);
        if e.explicit {
            run.path_errors.push(err);
        } else {
            extra.push(FileResult {
                path: e.path,
                language: e.language.unwrap_or(Language::Rust),
                explicit: false,
                outcome: Outcome::Failed(err),
            });
        }
    }
    // `#import`s resolve against every shader under the lint roots.
    let mut library = ShaderLibrary::new();
    if walked.files.iter().any(|f| f.language == Language::Wgsl) {
        let mut roots: Vec<PathBuf> = paths
            .iter()
            .map(|p| match p.is_file() {
                true => p
                    .parent()
                    .filter(|d| !d.as_os_str().is_empty())
                    .map_or_else(|| PathBuf::from("."), Path::to_path_buf),
                false => p.clone(),
            })
            .chain(opts.shader_roots.iter().cloned())
            .chain(config_roots)
            .collect();
        // `check *.wgsl` names one folder many times: walk it once, and not
        // again inside another root.
        roots.sort();
        roots.dedup();
        let mut kept: Vec<PathBuf> = Vec::new();
        for r in roots {
            if !kept.iter().any(|k| r.starts_with(k)) {
                kept.push(r);
            }
        }
        // `cargo metadata` with dependencies costs a few hundred ms: only
        // when a shader imports something.
        let mut hint = None;
        if let DependencyShaders::Listed(list) = &opts.dependencies {
            if imports_anything(&walked.files) {
                let (dirs, h) = list(paths);
                for d in dirs {
                    if !kept.iter().any(|k| d.starts_with(k)) {
                        kept.push(d);
                    }
                }
                hint = h;
            }
        }
        library = ShaderLibrary::from_paths(&kept);
        library.set_unresolved_hint(hint);
    }
    run.files = check_files(&walked.files, opts, &library);
    run.files.extend(extra);
    run.files.sort_by(|a, b| a.path.cmp(&b.path));
    // An explicit file that cannot be read is an error on the command line.
    let (bad, files): (Vec<_>, Vec<_>) =
        std::mem::take(&mut run.files).into_iter().partition(|f| {
            f.explicit
                && matches!(&f.outcome, Outcome::Failed(e) if e.kind == InputErrorKind::Unreadable)
        });
    run.files = files;
    for f in bad {
        if let Outcome::Failed(e) = f.outcome {
            run.path_errors.push(e);
        }
    }
    Ok(run)
}

/// Whether a shader among `files` has an `#import` line.
fn imports_anything(files: &[FoundFile]) -> bool {
    files
        .iter()
        .filter(|f| f.language == Language::Wgsl)
        .filter_map(|f| std::fs::read_to_string(&f.path).ok())
        .any(|t| t.lines().any(|l| l.trim_start().starts_with("#import")))
}

/// Lints `files` in parallel, WGSL `#import`s resolving against `shaders`;
/// the result is in the order of `files`.
pub fn check_files(
    files: &[FoundFile],
    opts: &CheckOptions,
    shaders: &ShaderLibrary,
) -> Vec<FileResult> {
    install_panic_hook();
    let panic_on = std::env::var_os(TEST_PANIC_ENV);
    let editions = crate::manifest::Editions::new(opts.edition);
    let in_flight: Mutex<HashMap<usize, (Instant, bool)>> = Mutex::new(HashMap::new());
    let one = |i: usize, opts: &CheckOptions, krate: crate::InCrate| {
        if opts.slow_file_warning.is_some() {
            lock(&in_flight).insert(i, (Instant::now(), false));
        }
        let r = check_file(
            &files[i],
            opts,
            shaders,
            &editions,
            panic_on.as_deref(),
            krate,
        );
        if opts.slow_file_warning.is_some() {
            lock(&in_flight).remove(&i);
        }
        r
    };
    // With fixes, Rust files are first only linted, for their crate's
    // summary, and fixed in the second pass, in their crate.
    let lint_only = CheckOptions {
        fix: FixMode::Off,
        ..opts.clone()
    };
    let first_opts = |f: &FoundFile| match (opts.fix, f.language) {
        (FixMode::Off, _) | (_, Language::Wgsl) => opts,
        _ => &lint_only,
    };
    let work = || {
        let first: Vec<(FileResult, Option<FileSummary>)> = (0..files.len())
            .into_par_iter()
            .map(|i| one(i, first_opts(&files[i]), crate::InCrate::Summarized))
            .collect();
        let mut results = Vec::with_capacity(files.len());
        let mut summaries = Vec::with_capacity(files.len());
        for (r, s) in first {
            results.push(r);
            summaries.push(s);
        }
        // The second pass: the files their crate's other files tell
        // something (all Rust files, with fixes), linted in their crate.
        let again = in_crates(files, summaries, &editions, opts.fix != FixMode::Off);
        let redone: Vec<(usize, FileResult)> = again
            .into_par_iter()
            .map(|(i, krate)| (i, one(i, opts, krate).0))
            .collect();
        for (i, r) in redone {
            results[i] = r;
        }
        results
    };
    // The watcher wakes every 200 ms, and at once when the work is done
    // (the sender is dropped), so a short run does not wait for it.
    let (done, wake) = std::sync::mpsc::channel::<()>();
    std::thread::scope(|scope| {
        if let Some(after) = opts.slow_file_warning {
            let in_flight = &in_flight;
            scope.spawn(move || {
                while let Err(std::sync::mpsc::RecvTimeoutError::Timeout) =
                    wake.recv_timeout(Duration::from_millis(200))
                {
                    for (i, (start, warned)) in lock(in_flight).iter_mut() {
                        if !*warned && start.elapsed() >= after {
                            *warned = true;
                            eprintln!(
                                "warning: still linting {} after {} s",
                                crate::emit::display_path(&files[*i].path),
                                after.as_secs()
                            );
                        }
                    }
                }
            });
        }
        let results = match rayon::ThreadPoolBuilder::new()
            .stack_size(STACK_SIZE)
            .thread_name(|i| format!("halfpixel-lint-{i}"))
            .build()
        {
            Ok(pool) => pool.install(work),
            Err(_) => work(),
        };
        drop(done);
        results
    })
}

/// The files to lint again in their crates, each with its crate's summary
/// and its index there: those the summary tells something
/// ([`CrateScope::informs`]); with `all`, every other Rust file too, alone.
fn in_crates(
    files: &[FoundFile],
    summaries: Vec<Option<FileSummary>>,
    editions: &crate::manifest::Editions,
    all: bool,
) -> Vec<(usize, crate::InCrate)> {
    type Member = (usize, String, FileSummary);
    let mut crates: HashMap<PathBuf, Vec<Member>> = HashMap::new();
    let mut again = Vec::new();
    for (i, s) in summaries.into_iter().enumerate() {
        match s {
            Some(s) => {
                let path = &files[i].path;
                let (package, folder) = editions.package_and_folder(path);
                let key = crate_root(package.as_deref(), &folder, path);
                crates
                    .entry(key)
                    .or_default()
                    .push((i, crate::emit::display_path(path), s))
            }
            None if all && files[i].language == Language::Rust => {
                again.push((i, crate::InCrate::Alone))
            }
            None => {}
        }
    }
    for members in crates.into_values() {
        if members.len() < 2 {
            again.extend(all.then(|| (members[0].0, crate::InCrate::Alone)));
            continue;
        }
        let scope = std::sync::Arc::new(CrateScope::new(
            members.iter().map(|(_, shown, s)| (shown.as_str(), s)),
        ));
        for (k, (i, _, s)) in members.iter().enumerate() {
            // A file the summary tells nothing is fixed alone, as `check`
            // reports it: a member's lint may see more (a field's type),
            // and a fix must never go beyond the findings.
            if scope.informs(k, s) {
                again.push((*i, crate::InCrate::Member(scope.clone(), k)));
            } else if all {
                again.push((*i, crate::InCrate::Alone));
            }
        }
    }
    again.sort_by_key(|(i, _)| *i);
    again
}

/// The crate a file of a package is part of, as a path that names it: a
/// package's `build.rs`, each of its `examples/`, `tests/`, `benches/` and
/// `src/bin/` targets (a file, or a folder of files), and the rest (the
/// library and `src/main.rs`). A file under no package is a crate with
/// the files of the nearest folder above it that has a `main.rs` or
/// `lib.rs`, or else of its own folder.
fn crate_root(package: Option<&Path>, folder: &Path, path: &Path) -> PathBuf {
    let Some(package) = package else {
        // A module tree grows from a `main.rs` or `lib.rs`.
        return folder
            .ancestors()
            .find(|d| d.join("main.rs").is_file() || d.join("lib.rs").is_file())
            .unwrap_or(folder)
            .to_path_buf();
    };
    let name = path.file_name().unwrap_or_default();
    let Ok(rel) = folder.strip_prefix(package) else {
        return package.to_path_buf();
    };
    let parts: Vec<&std::ffi::OsStr> = rel.iter().collect();
    match parts.as_slice() {
        [] if name == "build.rs" => package.join("build.rs"),
        [dir, rest @ ..] if ["examples", "tests", "benches"].iter().any(|d| dir == d) => {
            match rest.first() {
                Some(target) => package.join(dir).join(target),
                None => package.join(dir).join(name),
            }
        }
        [src, bin, rest @ ..] if *src == "src" && *bin == "bin" => match rest.first() {
            Some(target) => package.join("src/bin").join(target),
            None => package.join("src/bin").join(name),
        },
        _ => package.to_path_buf(),
    }
}

/// The Rust file at `path` is in its package's `no_std` crate: the
/// library's and `src/main.rs`'s, not a `src/bin`, example or test target,
/// which links std on its own.
fn in_no_std_crate(editions: &crate::manifest::Editions, path: &Path) -> bool {
    let (package, folder) = editions.package_and_folder(path);
    package
        .as_deref()
        .is_some_and(|p| crate_root(Some(p), &folder, path) == p)
        && editions.no_std_of(path)
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

fn check_file(
    f: &FoundFile,
    opts: &CheckOptions,
    shaders: &ShaderLibrary,
    editions: &crate::manifest::Editions,
    panic_on: Option<&std::ffi::OsStr>,
    krate: crate::InCrate,
) -> (FileResult, Option<FileSummary>) {
    let mut summary = None;
    let result = |outcome| FileResult {
        path: f.path.clone(),
        language: f.language,
        explicit: f.explicit,
        outcome,
    };
    let fail =
        |kind, message: String| result(Outcome::Failed(InputError::new(&f.path, kind, message)));
    let bytes = match std::fs::read(&f.path) {
        Ok(b) => b,
        Err(e) => {
            let message = format!("cannot read file: {}", io_message(&e));
            return (fail(InputErrorKind::Unreadable, message), None);
        }
    };
    let text = match String::from_utf8(bytes) {
        Ok(t) => t,
        Err(e) => {
            let at = e.utf8_error().valid_up_to();
            let message = format!("not valid UTF-8 (first invalid byte at offset {at})");
            return (fail(InputErrorKind::NotUtf8, message), None);
        }
    };
    let edition = match f.language {
        Language::Rust => editions.for_file(&f.path),
        Language::Wgsl => None,
    };
    let no_std = f.language == Language::Rust && in_no_std_crate(editions, &f.path);
    let source = SourceFile::new(&f.path, f.language, text)
        .with_edition(edition)
        .with_no_std(no_std);
    let test_panic = panic_on.is_some_and(|n| f.path.file_name() == Some(n));
    let linted = guarded(&f.path, || {
        if test_panic {
            panic!("test panic requested by {TEST_PANIC_ENV}");
        }
        lint_or_fix(
            &source,
            opts,
            &opts.filter_for(&f.path),
            shaders,
            krate,
            &mut summary,
        )
    });
    let outcome = match linted {
        Ok((mut report, fixed_text, fixes, diff, fix_error)) => {
            strict_skips(&mut report, opts);
            let mut source = match fixed_text {
                Some(t) => SourceFile::new(&f.path, f.language, t),
                None => source,
            };
            if report.diagnostics.is_empty() && report.problems.is_empty() {
                source = SourceFile::new(&f.path, f.language, String::new());
            }
            result(Outcome::Linted {
                source,
                report,
                fixes,
                diff,
                fix_error,
            })
        }
        Err(message) => fail(InputErrorKind::Internal, message),
    };
    (outcome, summary)
}

/// With `--strict`, a file skipped on purpose is an error.
fn strict_skips(report: &mut FileReport, opts: &CheckOptions) {
    if opts.strict {
        if let Some(why) = report.skipped() {
            let message = format!("skipped (an error with --strict): {why}");
            report.problems.push(Problem {
                message,
                span: None,
            });
        }
    }
}

type Linted = (
    FileReport,
    Option<String>,
    usize,
    Option<String>,
    Option<FixError>,
);

fn lint_or_fix(
    source: &SourceFile,
    opts: &CheckOptions,
    filter: &RuleFilter,
    shaders: &ShaderLibrary,
    krate: crate::InCrate,
    summary: &mut Option<FileSummary>,
) -> Linted {
    if let Some(report) = nesting_guard(source) {
        return (report, None, 0, None, None);
    }
    let out = match opts.fix {
        FixMode::Off => {
            let (report, s) = crate::lint_in(source, filter, shaders, krate);
            *summary = s;
            (report, None, 0, None, None)
        }
        FixMode::Write | FixMode::Diff => {
            let outcome = fix::fix_source_in_crate(
                source,
                filter,
                &FixOptions {
                    unsafe_fixes: opts.unsafe_fixes,
                },
                shaders,
                krate.clone(),
            );
            let mut fix_error = outcome
                .error
                .clone()
                .map(|e| FixError::at(source, outcome.error_span, e));
            let changed = outcome.is_changed();
            let mut diff = None;
            let mut fixed_text = None;
            let mut fixes = outcome.applied;
            if changed && opts.fix == FixMode::Diff {
                diff = Some(fix::unified_diff(
                    &source.path,
                    &outcome.original,
                    &outcome.fixed,
                ));
            } else if changed {
                match fix::write_fixed(&source.path, &outcome.original, &outcome.fixed) {
                    Ok(_) => fixed_text = Some(outcome.fixed.clone()),
                    Err(e) => {
                        fix_error = Some(FixError::at(source, None, e.to_string()));
                        fixes = 0;
                    }
                }
            }
            // The report is shown against the text it was made from: the
            // written file after `--fix`, the file on disk with `--diff`.
            // When nothing changed, the fixer's report is the original's.
            let report = if fixed_text.is_some() || !changed {
                outcome.report
            } else {
                crate::lint_in(source, filter, shaders, krate).0
            };
            (report, fixed_text, fixes, diff, fix_error)
        }
    };
    if source.language == Language::Rust {
        proc_macro2::extra::invalidate_current_thread_spans();
    }
    out
}

/// A report for a file nested too deeply to parse safely, or `None`.
fn nesting_guard(source: &SourceFile) -> Option<FileReport> {
    let (_, depth) = crate::suppress::lex(&source.text);
    (depth > MAX_NESTING).then(|| {
        FileReport::unanalysed(format!(
            "brackets nested {depth} levels deep (limit {MAX_NESTING}); file not parsed"
        ))
    })
}

/// Lints one source text with the driver's guards: the nesting limit and a
/// caught panic (reported as `Err` with a message naming the file). Runs on
/// the calling thread: callers with deep inputs should give it a large stack.
pub fn check_source(source: &SourceFile, filter: &RuleFilter) -> Result<FileReport, String> {
    check_source_in(source, filter, &ShaderLibrary::new())
}

/// [`check_source`], with WGSL `#import`s resolved against `shaders`.
pub fn check_source_in(
    source: &SourceFile,
    filter: &RuleFilter,
    shaders: &ShaderLibrary,
) -> Result<FileReport, String> {
    install_panic_hook();
    guarded(&source.path, || {
        nesting_guard(source).unwrap_or_else(|| crate::lint_with(source, filter, shaders))
    })
}

/// [`check_source_in`] through `cache`, which keeps what the last lint of
/// the same document found (see [`crate::incremental`]): the same report.
/// After a panic the cache starts afresh.
pub fn check_incrementally(
    cache: &mut crate::incremental::Incremental,
    source: &SourceFile,
    filter: &RuleFilter,
    shaders: &ShaderLibrary,
) -> Result<FileReport, String> {
    install_panic_hook();
    let report = guarded(&source.path, || {
        nesting_guard(source).unwrap_or_else(|| cache.lint(source, filter, shaders))
    });
    if report.is_err() {
        *cache = crate::incremental::Incremental::new();
        proc_macro2::extra::invalidate_current_thread_spans();
    }
    report
}

thread_local! {
    static IN_GUARD: Cell<bool> = const { Cell::new(false) };
    static LAST_PANIC: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Installs (once) a panic hook that, inside [`guarded`], records the panic
/// message and location instead of printing them; elsewhere it defers to
/// the previous hook.
fn install_panic_hook() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if IN_GUARD.with(Cell::get) {
                let msg = if let Some(s) = info.payload().downcast_ref::<&str>() {
                    (*s).to_string()
                } else if let Some(s) = info.payload().downcast_ref::<String>() {
                    s.clone()
                } else {
                    "unknown panic payload".to_string()
                };
                let at = info
                    .location()
                    .map(|l| format!(" at {}:{}", l.file(), l.line()))
                    .unwrap_or_default();
                LAST_PANIC.with(|p| *p.borrow_mut() = Some(format!("{msg}{at}")));
            } else {
                previous(info);
            }
        }));
    });
}

fn guarded<T>(path: &Path, f: impl FnOnce() -> T) -> Result<T, String> {
    let was = IN_GUARD.with(|g| g.replace(true));
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f));
    IN_GUARD.with(|g| g.set(was));
    r.map_err(|payload| {
        let recorded = LAST_PANIC.with(|p| p.borrow_mut().take());
        let msg = recorded.unwrap_or_else(|| {
            payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".to_string())
        });
        format!(
            "internal error while linting {}: the linter panicked: {msg}; please report this bug",
            crate::emit::display_path(path)
        )
    })
}

/// What [`check_stdin`] returns: the run (one file, named `path`) and, with
/// [`FixMode::Write`], the fixed text (the text itself when nothing
/// changed), which is never written anywhere.
#[derive(Clone, Debug)]
pub struct StdinRun {
    pub run: CheckRun,
    pub fixed: Option<String>,
}

/// Lints `text` as if it were the file `path` (`check -` with
/// `--stdin-filename`): its language from `path`'s extension (Rust when it
/// has none we know), WGSL `#import`s resolved against the shaders beside
/// `path` and `opts.shader_roots`. Nothing is read from or written to
/// `path`: with [`FixMode::Write`] the fixed text is returned, with
/// [`FixMode::Diff`] a diff. The report is of the fixed text with
/// `FixMode::Write`, of `text` otherwise.
pub fn check_stdin(path: &Path, text: String, opts: &CheckOptions) -> StdinRun {
    install_panic_hook();
    let language = Language::from_path(path).unwrap_or(Language::Rust);
    let mut library = ShaderLibrary::new();
    if language == Language::Wgsl {
        let mut roots: Vec<PathBuf> = path
            .parent()
            .filter(|d| !d.as_os_str().is_empty() && d.is_dir())
            .map(Path::to_path_buf)
            .into_iter()
            .chain(opts.shader_roots.iter().cloned())
            .collect();
        roots.dedup();
        library = ShaderLibrary::from_paths(&roots);
    }
    let edition = match language {
        Language::Rust => crate::manifest::Editions::new(opts.edition).for_file(path),
        Language::Wgsl => None,
    };
    let source = SourceFile::new(path, language, text).with_edition(edition);
    let work = || {
        guarded(path, || {
            if let Some(report) = nesting_guard(&source) {
                return (report, None, 0, None, None);
            }
            let filter = &opts.filter_for(path);
            if opts.fix == FixMode::Off {
                return (
                    crate::lint_with(&source, filter, &library),
                    None,
                    0,
                    None,
                    None,
                );
            }
            let outcome = fix::fix_source_in(
                &source,
                filter,
                &FixOptions {
                    unsafe_fixes: opts.unsafe_fixes,
                },
                &library,
            );
            let changed = outcome.is_changed();
            let fixes = outcome.applied;
            if opts.fix == FixMode::Diff {
                let diff =
                    changed.then(|| fix::unified_diff(path, &outcome.original, &outcome.fixed));
                let report = if changed {
                    crate::lint_with(&source, filter, &library)
                } else {
                    outcome.report
                };
                let error = outcome
                    .error
                    .map(|e| FixError::at(&source, outcome.error_span, e));
                (report, None, fixes, diff, error)
            } else {
                let error = outcome
                    .error
                    .map(|e| FixError::at(&source, outcome.error_span, e));
                let fixed = Some(outcome.fixed);
                (outcome.report, fixed, fixes, None, error)
            }
        })
    };
    let work = &work;
    let linted = std::thread::scope(|s| {
        std::thread::Builder::new()
            .stack_size(STACK_SIZE)
            .name("halfpixel-lint-stdin".to_string())
            .spawn_scoped(s, work)
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err("the linter panicked".to_string()))
            })
            .unwrap_or_else(|_| work())
    });
    let (outcome, fixed) = match linted {
        Ok((mut report, fixed_text, fixes, diff, fix_error)) => {
            strict_skips(&mut report, opts);
            let fixed = match (opts.fix, fixed_text) {
                (FixMode::Write, Some(t)) => Some(t),
                (FixMode::Write, None) => Some(source.text.clone()),
                _ => None,
            };
            let shown = match &fixed {
                Some(t) if *t != source.text => SourceFile::new(path, language, t.clone()),
                _ => source.clone(),
            };
            let outcome = Outcome::Linted {
                source: shown,
                report,
                fixes,
                diff,
                fix_error,
            };
            (outcome, fixed)
        }
        Err(message) => {
            let fixed = (opts.fix == FixMode::Write).then(|| source.text.clone());
            let error = InputError::new(path, InputErrorKind::Internal, message);
            (Outcome::Failed(error), fixed)
        }
    };
    StdinRun {
        run: CheckRun {
            files: vec![FileResult {
                path: path.to_path_buf(),
                language,
                explicit: true,
                outcome,
            }],
            path_errors: Vec::new(),
            fix_mode: opts.fix,
            ..CheckRun::default()
        },
        fixed,
    }
}

/// The crates of the files an editor lints, each summarised once from the
/// files on disk, as `halfpixel check <package>` does: what
/// [`crate::lint_in`] needs to lint an open document as part of its crate.
/// A file saved or changed on disk makes its crate summarised again.
#[derive(Default)]
pub struct CrateScopes {
    editions: crate::manifest::Editions,
    /// By crate ([`crate_root`]): the scope and its files (canonical).
    crates: HashMap<PathBuf, Option<Summarised>>,
}

/// A crate's scope and its files (canonical) with their summaries.
type Summarised = (Arc<CrateScope>, Vec<(PathBuf, FileSummary)>);

impl CrateScopes {
    pub fn new() -> Self {
        CrateScopes::default()
    }

    /// How to lint the Rust file at `path` (an editor's document; its text
    /// on disk is what its crate's summary read): as a member of its crate
    /// when the summary tells it something, else alone. A file under no
    /// package is linted alone.
    pub fn for_file(&mut self, path: &Path) -> crate::InCrate {
        let (Some(package), folder) = self.editions.package_and_folder(path) else {
            return crate::InCrate::Alone;
        };
        let root = crate_root(Some(&package), &folder, path);
        let file = folder.join(path.file_name().unwrap_or_default());
        if !self.crates.contains_key(&root) {
            let built = self.summarise(&package, &root);
            self.crates.insert(root.clone(), built);
        }
        let Some(Some((scope, files))) = self.crates.get(&root) else {
            return crate::InCrate::Alone;
        };
        match files.iter().position(|(p, _)| *p == file) {
            Some(k) if scope.informs(k, &files[k].1) => crate::InCrate::Member(scope.clone(), k),
            _ => crate::InCrate::Alone,
        }
    }

    /// The Rust file at `path` is in a `no_std` crate (as `check` tells).
    pub fn no_std(&self, path: &Path) -> bool {
        in_no_std_crate(&self.editions, path)
    }

    /// Forgets the summary of the crate `path` is part of (it changed on
    /// disk).
    pub fn changed(&mut self, path: &Path) {
        if let (Some(package), folder) = self.editions.package_and_folder(path) {
            self.crates
                .remove(&crate_root(Some(&package), &folder, path));
        }
    }

    /// Every `.rs` file of the crate `root` of `package`, linted alone and
    /// summarised; `None` when it has fewer than two.
    fn summarise(&self, package: &Path, root: &Path) -> Option<Summarised> {
        let walked = walk::walk_with(
            &[package.to_path_buf()],
            &globset::GlobSet::empty(),
            &walk::WalkOptions {
                stop_at_packages: true,
                packages: vec![package.to_path_buf()],
                ..Default::default()
            },
        );
        // One file after another, on the caller's (large) stack.
        let members: Vec<(PathBuf, String, FileSummary)> = walked
            .files
            .iter()
            .filter(|f| f.language == Language::Rust)
            .filter_map(|f| {
                let (_, folder) = self.editions.package_and_folder(&f.path);
                if crate_root(Some(package), &folder, &f.path) != root {
                    return None;
                }
                let text = std::fs::read_to_string(&f.path).ok()?;
                let source = SourceFile::new(&f.path, Language::Rust, text);
                let (_, summary) = guarded(&f.path, || {
                    let linted = crate::lint_in(
                        &source,
                        &RuleFilter::default(),
                        &ShaderLibrary::new(),
                        crate::InCrate::Summarized,
                    );
                    proc_macro2::extra::invalidate_current_thread_spans();
                    linted
                })
                .ok()?;
                let canonical = folder.join(f.path.file_name()?);
                Some((canonical, crate::emit::display_path(&f.path), summary?))
            })
            .collect();
        if members.len() < 2 {
            return None;
        }
        let scope = CrateScope::new(members.iter().map(|(_, shown, s)| (shown.as_str(), s)));
        let files = members.into_iter().map(|(p, _, s)| (p, s)).collect();
        Some((Arc::new(scope), files))
    }
}

/// [`check_source_in`] for a Rust file linted as `krate` says
/// ([`crate::lint_in`]), with the same guards.
pub fn check_source_in_crate(
    source: &SourceFile,
    filter: &RuleFilter,
    shaders: &ShaderLibrary,
    krate: crate::InCrate,
) -> Result<FileReport, String> {
    install_panic_hook();
    guarded(&source.path, || {
        nesting_guard(source).unwrap_or_else(|| crate::lint_in(source, filter, shaders, krate).0)
    })
}
