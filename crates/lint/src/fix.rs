//! Applying fixes: sorted, non-overlapping edits, repeated to a fixpoint.
//!
//! The fixer sits at the end of the pipeline (source → front end → IR →
//! rules → diagnostics → fixer) and, apart from [`write_atomic`],
//! [`write_if_changed`] and [`write_fixed`], does no IO. The drivers use it
//! like this:
//!
//! ```no_run
//! use halfpixel_lint::fix::{fix_source, unified_diff, write_fixed, FixOptions};
//! # fn demo(source: &halfpixel_lint::source::SourceFile, filter: &halfpixel_lint::RuleFilter, diff: bool) {
//! let outcome = fix_source(source, filter, &FixOptions { unsafe_fixes: false });
//! if let Some(error) = &outcome.error {
//!     eprintln!("{}: error: fixes not applied: {error}", source.path.display());
//! } else if diff {
//!     print!("{}", unified_diff(&source.path, &outcome.original, &outcome.fixed));
//! } else if outcome.is_changed() {
//!     // Refuses read-only files and files changed since they were read.
//!     if let Err(e) = write_fixed(&source.path, &outcome.original, &outcome.fixed) {
//!         eprintln!("{}: error: fixes not applied: {e}", source.path.display());
//!     }
//! }
//! // `outcome.report` holds what is left to report in `outcome.fixed`.
//! # }
//! ```
//!
//! Invariants:
//! - the edits applied in one pass never overlap, and all edits of one fix
//!   are applied together or not at all; a fix that conflicts with one
//!   already accepted waits for the next pass;
//! - passes repeat until no applicable fix is left, at most [`MAX_PASSES`]
//!   times; a result that has not converged by then is discarded;
//! - a result that has more parse problems than the original is discarded;
//! - a discarded result leaves the text exactly as it was
//!   ([`FixOutcome::fixed`] equals [`FixOutcome::original`]) and says why in
//!   [`FixOutcome::error`];
//! - line endings are kept: in a CRLF file, `\n` in replacement text becomes
//!   `\r\n`;
//! - an `unused-suppression` fix is applied only to a suppression that was
//!   already unused in the original text: one that silenced a finding before
//!   other fixes removed it is the user's, and stays;
//! - [`write_fixed`] writes nothing to a read-only file or to a file that
//!   changed on disk after it was read.

use std::io::{self, Write};
use std::path::Path;

use crate::diagnostic::{Applicability, Edit, Fix};
use crate::frontend::wgsl::ShaderLibrary;
use crate::source::{Language, SourceFile, Span};
use crate::{FileReport, RuleFilter};

/// How many lint-and-apply passes [`fix_source`] runs at most.
pub const MAX_PASSES: usize = 10;

/// Which fixes may be applied.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FixOptions {
    /// Also apply [`Applicability::Unsafe`] fixes (`--unsafe-fixes`).
    pub unsafe_fixes: bool,
}

/// Whether `fix` may be applied under `opts`: safe fixes always, unsafe ones
/// only with `unsafe_fixes`.
pub fn applicable(fix: &Fix, opts: &FixOptions) -> bool {
    match fix.applicability {
        Applicability::Safe => true,
        Applicability::Unsafe => opts.unsafe_fixes,
    }
}

/// The line ending a text uses, judged by its first line break.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineEnding {
    Lf,
    CrLf,
}

impl LineEnding {
    /// `CrLf` when the first `\n` of `text` is preceded by `\r`; `Lf`
    /// otherwise (also for a text without line breaks).
    pub fn detect(text: &str) -> LineEnding {
        match text.find('\n') {
            Some(i) if text[..i].ends_with('\r') => LineEnding::CrLf,
            _ => LineEnding::Lf,
        }
    }

    /// Rewrites every line break of `text` (`\n` or `\r\n`) to this ending.
    pub fn normalize(self, text: &str) -> String {
        let lf = text.replace("\r\n", "\n");
        match self {
            LineEnding::Lf => lf,
            LineEnding::CrLf => lf.replace('\n', "\r\n"),
        }
    }
}

/// Whether two edits cannot both be applied in one pass: their ranges
/// overlap, an insertion falls strictly inside a replaced range, or they
/// start at the same point and one of them is an insertion (the order of
/// the two would be ambiguous). Edits that merely touch
/// (`[a, b)` and `[b, c)`) do not conflict.
pub fn conflicts(a: Span, b: Span) -> bool {
    (a.start < b.end && b.start < a.end) || (a.start == b.start && (a.is_empty() || b.is_empty()))
}

/// The edits of one fix sorted by position, or `None` when the fix cannot
/// be applied to `text` at all: no edits, a span out of bounds or not on a
/// character boundary, or two of its own edits overlapping. Insertions at the
/// same point keep the order the fix gives them.
fn sorted_edits<'f>(text: &str, fix: &'f Fix) -> Option<Vec<&'f Edit>> {
    if fix.edits.is_empty() {
        return None;
    }
    let mut edits: Vec<&Edit> = fix.edits.iter().collect();
    edits.sort_by_key(|e| (e.span.start, e.span.end));
    let mut last_end = 0;
    for e in &edits {
        let Span { start, end } = e.span;
        if start > end
            || end > text.len()
            || !text.is_char_boundary(start)
            || !text.is_char_boundary(end)
            || start < last_end
        {
            return None;
        }
        last_end = end;
    }
    Some(edits)
}

/// The result of one pass of [`apply_fixes_detailed`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Applied {
    /// The text with the accepted fixes applied.
    pub text: String,
    /// Indices (into the `fixes` argument) of the fixes applied, in the
    /// order they were accepted.
    pub applied: Vec<usize>,
    /// Indices of the fixes that conflict with an accepted fix; they may
    /// apply in the next pass.
    pub deferred: Vec<usize>,
    /// Indices of the fixes that can never apply to this text (no edits,
    /// spans out of bounds or off character boundaries, self-overlapping).
    pub invalid: Vec<usize>,
}

/// One pass: applies the fixes whose edits do not conflict (see
/// [`conflicts`]) with those of a fix accepted before them. Fixes are
/// considered in order of their first edit's position (ties keep the input
/// order), so the result does not depend on the order of `fixes`. All edits
/// of a fix are applied together or not at all. Replacement text takes the
/// line ending of `text` ([`LineEnding::detect`]).
pub fn apply_fixes_detailed(text: &str, fixes: &[&Fix]) -> Applied {
    let ending = LineEnding::detect(text);
    let mut candidates = Vec::new();
    let mut invalid = Vec::new();
    for (i, fix) in fixes.iter().enumerate() {
        match sorted_edits(text, fix) {
            Some(edits) => candidates.push((i, edits)),
            None => invalid.push(i),
        }
    }
    candidates.sort_by_key(|(i, edits)| (edits[0].span.start, edits[0].span.end, *i));

    let mut accepted: Vec<&Edit> = Vec::new();
    let mut applied = Vec::new();
    let mut deferred = Vec::new();
    for (i, edits) in candidates {
        let clash = edits
            .iter()
            .any(|e| accepted.iter().any(|a| conflicts(a.span, e.span)));
        if clash {
            deferred.push(i);
        } else {
            accepted.extend(edits);
            applied.push(i);
        }
    }
    // Stable: edits of one fix at the same point keep their order, and
    // edits of different fixes never share a start point with an insertion.
    accepted.sort_by_key(|e| (e.span.start, e.span.end));

    let (out, _) = splice(text, &accepted, ending);
    deferred.sort_unstable();
    Applied {
        text: out,
        applied,
        deferred,
        invalid,
    }
}

/// Writes the sorted, non-overlapping `edits` into `text`; returns the new
/// text and where each replacement landed in it.
fn splice(text: &str, edits: &[&Edit], ending: LineEnding) -> (String, Vec<Span>) {
    let mut out = String::with_capacity(text.len());
    let mut spans = Vec::with_capacity(edits.len());
    let mut cursor = 0;
    for e in edits {
        out.push_str(&text[cursor..e.span.start]);
        let start = out.len();
        out.push_str(&ending.normalize(&e.replacement));
        spans.push(Span::new(start, out.len()));
        cursor = e.span.end;
    }
    out.push_str(&text[cursor..]);
    (out, spans)
}

/// One fix applied alone, as `--fix` would apply it: the new text and where
/// each replacement landed in it (for showing the fixed code). `None` when
/// the fix's edits are invalid for `text`.
pub fn apply_fix(text: &str, fix: &Fix) -> Option<(String, Vec<Span>)> {
    let edits = sorted_edits(text, fix)?;
    Some(splice(text, &edits, LineEnding::detect(text)))
}

/// Applies the non-conflicting fixes of `fixes` to `text` in one pass (see
/// [`apply_fixes_detailed`]); returns the new text and how many fixes were
/// applied.
pub fn apply_fixes(text: &str, fixes: &[&Fix]) -> (String, usize) {
    let a = apply_fixes_detailed(text, fixes);
    let n = a.applied.len();
    (a.text, n)
}

/// Parse problems of a text according to its language's front end, plus
/// whether syn itself accepts it (Rust only; `None` for WGSL).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct ParseState {
    problems: usize,
    analysed: bool,
    invalid_shaders: usize,
    syn_ok: Option<bool>,
}

/// Parses `text` with syn on a thread with a large stack (deeply nested
/// expressions must not overflow the caller's stack); the thread's span
/// source map goes away with the thread. The error is syn's message with
/// its 1-based line and column in `text`.
fn syn_parses(text: &str) -> Result<(), String> {
    let owned = text.to_owned();
    std::thread::Builder::new()
        .name("halfpixel-reparse".into())
        .stack_size(crate::driver::STACK_SIZE)
        .spawn(move || {
            syn::parse_file(&owned).map(drop).map_err(|e| {
                let lc = e.span().start();
                format!(
                    "{e} (line {}, column {} of the fixed text)",
                    lc.line,
                    lc.column + 1
                )
            })
        })
        .map_err(|e| format!("cannot start the re-parse thread: {e}"))?
        .join()
        .unwrap_or_else(|_| Err("syn panicked while parsing".into()))
}

/// The parse state of `text`, the front end's first problem and syn's
/// error, each with its line and column.
/// `path` matters for WGSL: imports resolve relative to the file (nearest
/// module, include files beside it), exactly as when it was linted.
fn parse_state(
    path: &Path,
    language: Language,
    edition: Option<crate::source::Edition>,
    text: &str,
    shaders: &ShaderLibrary,
) -> (ParseState, Option<String>, Option<String>) {
    let source = SourceFile::new(path, language, text).with_edition(edition);
    let lowered = crate::lower(&source, shaders);
    let syn_result = match language {
        Language::Rust => Some(syn_parses(text)),
        Language::Wgsl => None,
    };
    let syn_ok = syn_result.as_ref().map(Result::is_ok);
    let first = lowered.problems.first().map(|p| match p.span {
        Some(span) => {
            let lc = source.line_col(span.start.min(text.len()));
            format!(
                "{} (line {}, column {} of the fixed text)",
                p.message, lc.line, lc.column
            )
        }
        None => p.message.clone(),
    });
    let syn_error = syn_result.and_then(Result::err);
    (
        ParseState {
            problems: lowered.problems.len(),
            analysed: lowered.analysed,
            invalid_shaders: lowered.invalid_shaders,
            syn_ok,
        },
        first,
        syn_error,
    )
}

fn compare_parse(
    before: ParseState,
    path: &Path,
    language: Language,
    edition: Option<crate::source::Edition>,
    fixed: &str,
    shaders: &ShaderLibrary,
) -> Result<(), String> {
    let (after, first, syn_error) = parse_state(path, language, edition, fixed, shaders);
    if after.problems > before.problems || (before.analysed && !after.analysed) {
        return Err(format!(
            "the fixed text does not parse: {}",
            first.unwrap_or_else(|| "the front end could not read it".into())
        ));
    }
    if after.invalid_shaders > before.invalid_shaders {
        return Err("the fixed shader does not validate with naga".into());
    }
    if before.syn_ok == Some(true) && after.syn_ok == Some(false) {
        return Err(format!(
            "the fixed text does not parse: {}",
            syn_error.unwrap_or_else(|| "syn rejects it".into())
        ));
    }
    Ok(())
}

/// Checks that `fixed` parses at least as well as `original`: the
/// language's front end reports no more problems for it, and, for Rust, syn
/// accepts it whenever it accepts the original. The error names the first
/// parse problem.
pub fn verify_reparse(language: Language, original: &str, fixed: &str) -> Result<(), String> {
    let shaders = ShaderLibrary::new();
    let path = Path::new("<fix>");
    let (before, _, _) = parse_state(path, language, None, original, &shaders);
    compare_parse(before, path, language, None, fixed, &shaders)
}

/// The rules whose findings in `report` offer a fix `opts` would apply.
fn offering_rules<'r>(report: &'r FileReport, opts: &FixOptions) -> Vec<&'r str> {
    report
        .diagnostics
        .iter()
        .filter(|d| d.fix.as_ref().is_some_and(|f| applicable(f, opts)))
        .map(|d| d.rule)
        .collect()
}

/// What [`fix_source`] did to one file.
#[derive(Clone, Debug)]
pub struct FixOutcome {
    /// The text before fixing.
    pub original: String,
    /// The text after fixing; equal to `original` when nothing applied or
    /// when `error` is set.
    pub fixed: String,
    /// How many fixes went into `fixed` (0 when `error` is set).
    pub applied: usize,
    /// How many passes applied at least one fix.
    pub passes: usize,
    /// Why the fixes were discarded: the result did not re-parse, or did
    /// not converge within [`MAX_PASSES`] passes.
    pub error: Option<String>,
    /// With `error`: where in the original text the first finding lies
    /// whose fix was discarded, when known.
    pub error_span: Option<Span>,
    /// The lint report of `fixed` (what is left to report after fixing).
    pub report: FileReport,
}

impl FixOutcome {
    /// Whether `fixed` differs from `original` (and so should be written).
    pub fn is_changed(&self) -> bool {
        self.fixed != self.original
    }
}

/// Lints `source` with [`crate::lint`] and `filter`, applies the applicable
/// fixes, and repeats on the new text until no applicable fix is left (or
/// none of them can apply), at most [`MAX_PASSES`] passes. Every pass must
/// re-parse ([`verify_reparse`]); on a parse failure or non-convergence the
/// whole result is discarded and the text stays the original.
pub fn fix_source(source: &SourceFile, filter: &RuleFilter, opts: &FixOptions) -> FixOutcome {
    fix_source_in(source, filter, opts, &ShaderLibrary::new())
}

/// [`fix_source`], with WGSL `#import`s resolved against `shaders`, both
/// when linting and when checking that the fixed text still parses and
/// validates.
pub fn fix_source_in(
    source: &SourceFile,
    filter: &RuleFilter,
    opts: &FixOptions,
    shaders: &ShaderLibrary,
) -> FixOutcome {
    fix_source_in_crate(source, filter, opts, shaders, crate::InCrate::Alone)
}

/// [`fix_source_in`], for a Rust file linted as part of a crate
/// ([`crate::lint_in`]).
pub fn fix_source_in_crate(
    source: &SourceFile,
    filter: &RuleFilter,
    opts: &FixOptions,
    shaders: &ShaderLibrary,
    krate: crate::InCrate,
) -> FixOutcome {
    fix_loop(
        source,
        opts,
        |s| crate::lint_in(s, filter, shaders, krate.clone()).0,
        shaders,
    )
}

/// [`fix_source`] with another linter in place of [`crate::lint`]: `lint`
/// is called on the original and on the text after every pass (the
/// [`SourceFile`] keeps `source`'s path and language).
pub fn fix_source_with(
    source: &SourceFile,
    opts: &FixOptions,
    lint: impl FnMut(&SourceFile) -> FileReport,
) -> FixOutcome {
    fix_loop(source, opts, lint, &ShaderLibrary::new())
}

fn fix_loop(
    source: &SourceFile,
    opts: &FixOptions,
    mut lint: impl FnMut(&SourceFile) -> FileReport,
    shaders: &ShaderLibrary,
) -> FixOutcome {
    let original = source.text.clone();
    let first_report = lint(source);
    let mut report = first_report.clone();
    let mut text = original.clone();
    let mut applied = 0;
    let mut passes = 0;
    let mut baseline: Option<ParseState> = None;

    let fail = |error: String, passes: usize, rules: &[&str]| FixOutcome {
        original: original.clone(),
        fixed: original.clone(),
        applied: 0,
        passes,
        error: Some(error),
        error_span: first_report
            .diagnostics
            .iter()
            .filter(|d| d.fix.as_ref().is_some_and(|f| applicable(f, opts)))
            .find(|d| rules.contains(&d.rule))
            .map(|d| d.primary.span),
        report: first_report.clone(),
    };
    // The suppressions unused in the original, followed through the edits.
    let mut removable: Vec<Span> = first_report
        .diagnostics
        .iter()
        .filter(|d| d.rule == crate::rules::UNUSED_SUPPRESSION)
        .map(|d| d.primary.span)
        .collect();

    loop {
        let fixes: Vec<&Fix> = report
            .diagnostics
            .iter()
            .filter(|d| {
                d.rule != crate::rules::UNUSED_SUPPRESSION || removable.contains(&d.primary.span)
            })
            .filter_map(|d| d.fix.as_ref())
            .filter(|f| applicable(f, opts))
            .collect();
        if fixes.is_empty() {
            break;
        }
        if passes == MAX_PASSES {
            let rules = offering_rules(&report, opts);
            return fail(
                format!(
                    "fixes did not converge after {MAX_PASSES} passes (still offered by: {})",
                    rules.join(", ")
                ),
                passes,
                &rules,
            );
        }
        let pass = apply_fixes_detailed(&text, &fixes);
        let (new_text, n) = (pass.text, pass.applied.len());
        if n == 0 || new_text == text {
            break;
        }
        let mut edits: Vec<&Edit> = pass
            .applied
            .iter()
            .flat_map(|&i| fixes[i].edits.iter())
            .collect();
        edits.sort_by_key(|e| (e.span.start, e.span.end));
        let ending = LineEnding::detect(&text);
        removable = removable
            .into_iter()
            .filter_map(|s| shift_through(s, &edits, ending))
            .collect();
        let before = *baseline.get_or_insert_with(|| {
            parse_state(
                &source.path,
                source.language,
                source.edition,
                &original,
                shaders,
            )
            .0
        });
        if let Err(e) = compare_parse(
            before,
            &source.path,
            source.language,
            source.edition,
            &new_text,
            shaders,
        ) {
            let rules = offering_rules(&report, opts);
            return fail(
                format!("{e} (after applying fixes from: {})", rules.join(", ")),
                passes + 1,
                &rules,
            );
        }
        passes += 1;
        applied += n;
        text = new_text;
        report = lint(&source.with_text(text.as_str()));
    }

    FixOutcome {
        original,
        fixed: text,
        applied,
        passes,
        error: None,
        error_span: None,
        report,
    }
}

/// Where `span` lands after the sorted, non-overlapping `edits`; `None`
/// when an edit touches it.
fn shift_through(span: Span, edits: &[&Edit], ending: LineEnding) -> Option<Span> {
    let mut delta = 0isize;
    for e in edits {
        if e.span.end <= span.start {
            delta += ending.normalize(&e.replacement).len() as isize - e.span.len() as isize;
        } else if e.span.start >= span.end {
            break;
        } else {
            return None;
        }
    }
    let at = |p: usize| (p as isize + delta) as usize;
    Some(Span::new(at(span.start), at(span.end)))
}

/// Why [`write_fixed`] (or [`write_atomic`]) left a file as it was.
#[derive(Debug)]
pub enum WriteError {
    /// The file has no write permission bit (e.g. mode `444`): whoever made
    /// it read-only meant it to stay as it is, even for root, and even when
    /// its folder is writable.
    ReadOnly,
    /// The file on disk is no longer the text the fixes were made for.
    ChangedOnDisk,
    Io(io::Error),
}

impl std::fmt::Display for WriteError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            WriteError::ReadOnly => f.write_str("file is read-only"),
            WriteError::ChangedOnDisk => {
                f.write_str("file changed on disk after it was read; run again")
            }
            WriteError::Io(e) => write!(f, "cannot write fixes: {}", crate::walk::io_message(e)),
        }
    }
}

impl std::error::Error for WriteError {}

impl From<io::Error> for WriteError {
    fn from(e: io::Error) -> Self {
        WriteError::Io(e)
    }
}

impl From<WriteError> for io::Error {
    fn from(e: WriteError) -> Self {
        match e {
            WriteError::Io(e) => e,
            WriteError::ReadOnly => io::Error::new(io::ErrorKind::PermissionDenied, e),
            WriteError::ChangedOnDisk => io::Error::other(e),
        }
    }
}

/// Whether the existing file `target` must not be written: it has no write
/// permission bit, or (for a user other than root) opening it for writing
/// is denied. The bits are checked because root can open any file.
fn is_read_only(target: &Path, meta: &std::fs::Metadata) -> bool {
    meta.permissions().readonly()
        || matches!(
            std::fs::OpenOptions::new().write(true).open(target),
            Err(e) if e.kind() == io::ErrorKind::PermissionDenied
        )
}

/// Writes the fixed text of a file that was read as `original`: like
/// [`write_if_changed`], but a read-only file ([`WriteError::ReadOnly`]) or
/// a file whose contents are no longer `original`, checked once more just
/// before the rename ([`WriteError::ChangedOnDisk`]), is left untouched.
/// Returns whether the file was written.
pub fn write_fixed(path: &Path, original: &str, fixed: &str) -> Result<bool, WriteError> {
    match std::fs::read(path) {
        Ok(old) if old == fixed.as_bytes() => return Ok(false),
        Ok(old) if old != original.as_bytes() => return Err(WriteError::ChangedOnDisk),
        Ok(_) => {}
        Err(e) => return Err(e.into()),
    }
    write_checked(path, fixed, Some(original.as_bytes()))?;
    Ok(true)
}

/// Writes `contents` to `path` atomically: a temporary file in the same
/// directory, flushed to disk, then renamed over `path`. An existing file's
/// permissions are kept (a new file gets `0o644` on Unix); a symlink is
/// followed, so the link stays a link and its target is replaced. A
/// read-only file is not replaced (an error of kind `PermissionDenied`).
pub fn write_atomic(path: &Path, contents: &str) -> io::Result<()> {
    write_checked(path, contents, None).map_err(io::Error::from)
}

/// [`write_atomic`]; with `expect`, the file must still hold exactly
/// `expect` right before the rename.
fn write_checked(path: &Path, contents: &str, expect: Option<&[u8]>) -> Result<(), WriteError> {
    let target = match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => std::fs::canonicalize(path)?,
        _ => path.to_path_buf(),
    };
    let dir = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    };
    let permissions = match std::fs::metadata(&target) {
        Ok(m) if is_read_only(&target, &m) => return Err(WriteError::ReadOnly),
        Ok(m) => Some(m.permissions()),
        Err(e) if e.kind() == io::ErrorKind::NotFound && expect.is_none() => None,
        Err(e) => return Err(e.into()),
    };
    let mut tmp = tempfile::Builder::new()
        .prefix(".halfpixel-")
        .suffix(".tmp")
        .tempfile_in(&dir)?;
    tmp.write_all(contents.as_bytes())?;
    tmp.flush()?;
    match permissions {
        Some(p) => tmp.as_file().set_permissions(p)?,
        None => {
            #[cfg(unix)]
            {
                use std::os::unix::fs::PermissionsExt;
                tmp.as_file()
                    .set_permissions(std::fs::Permissions::from_mode(0o644))?;
            }
        }
    }
    tmp.as_file().sync_all()?;
    if let Some(expect) = expect {
        // The temporary file is removed when `tmp` is dropped.
        if std::fs::read(&target)? != expect {
            return Err(WriteError::ChangedOnDisk);
        }
    }
    tmp.persist(&target).map_err(|e| e.error)?;
    Ok(())
}

/// Writes `contents` to `path` with [`write_atomic`] unless the file already
/// holds exactly `contents`, in which case it is not touched (its mtime stays).
/// Returns whether the file was written.
pub fn write_if_changed(path: &Path, contents: &str) -> io::Result<bool> {
    match std::fs::read(path) {
        Ok(old) if old == contents.as_bytes() => return Ok(false),
        Ok(_) => {}
        Err(e) if e.kind() == io::ErrorKind::NotFound => {}
        Err(e) => return Err(e),
    }
    write_atomic(path, contents)?;
    Ok(true)
}

/// A unified diff (3 lines of context) from `old` to `new`, with
/// `--- a/<path>` and `+++ b/<path>` headers; empty when they are equal.
/// A leading `./` of `path` is dropped and `\` becomes `/`.
pub fn unified_diff(path: &Path, old: &str, new: &str) -> String {
    if old == new {
        return String::new();
    }
    let shown = path.to_string_lossy().replace('\\', "/");
    let shown = shown.strip_prefix("./").unwrap_or(&shown);
    similar::TextDiff::from_lines(old, new)
        .unified_diff()
        .context_radius(3)
        .header(&format!("a/{shown}"), &format!("b/{shown}"))
        .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn edit(start: usize, end: usize, r: &str) -> Edit {
        Edit {
            span: Span::new(start, end),
            replacement: r.into(),
        }
    }

    fn fix(edits: Vec<Edit>) -> Fix {
        Fix {
            message: "test".into(),
            applicability: Applicability::Safe,
            edits,
        }
    }

    #[test]
    fn conflict_rules() {
        let s = Span::new;
        assert!(conflicts(s(0, 3), s(2, 5)));
        assert!(conflicts(s(0, 5), s(1, 2)));
        assert!(!conflicts(s(0, 3), s(3, 5)), "touching ranges are fine");
        assert!(conflicts(s(3, 3), s(3, 3)), "two insertions at one point");
        assert!(
            conflicts(s(3, 3), s(3, 5)),
            "insertion at a replacement's start"
        );
        assert!(
            !conflicts(s(5, 5), s(3, 5)),
            "insertion at a replacement's end"
        );
        assert!(
            conflicts(s(4, 4), s(3, 5)),
            "insertion inside a replacement"
        );
        assert!(!conflicts(s(2, 2), s(3, 3)));
    }

    #[test]
    fn line_endings() {
        assert_eq!(LineEnding::detect("a\r\nb\n"), LineEnding::CrLf);
        assert_eq!(LineEnding::detect("a\nb\r\n"), LineEnding::Lf);
        assert_eq!(LineEnding::detect("abc"), LineEnding::Lf);
        assert_eq!(LineEnding::CrLf.normalize("a\nb\r\nc"), "a\r\nb\r\nc");
        assert_eq!(LineEnding::Lf.normalize("a\r\nb\nc"), "a\nb\nc");
    }

    #[test]
    fn invalid_fixes_are_reported_not_applied() {
        let text = "héllo";
        let empty = fix(vec![]);
        let out_of_bounds = fix(vec![edit(3, 99, "x")]);
        let mid_char = fix(vec![edit(2, 2, "x")]);
        let self_overlap = fix(vec![edit(0, 2, "x"), edit(1, 3, "y")]);
        let good = fix(vec![edit(0, 1, "H")]);
        let a = apply_fixes_detailed(
            text,
            &[&empty, &out_of_bounds, &mid_char, &self_overlap, &good],
        );
        assert_eq!(a.text, "Héllo");
        assert_eq!(a.applied, vec![4]);
        assert_eq!(a.invalid, vec![0, 1, 2, 3]);
        assert!(a.deferred.is_empty());
    }

    #[test]
    fn insertions_within_one_fix_keep_their_order() {
        let f = fix(vec![edit(1, 1, "b"), edit(1, 1, "c"), edit(1, 2, "X")]);
        assert_eq!(apply_fixes("a_d", &[&f]), ("abcXd".to_string(), 1));
    }

    #[test]
    fn unsafe_needs_opt_in() {
        let mut f = fix(vec![edit(0, 0, "x")]);
        assert!(applicable(&f, &FixOptions::default()));
        f.applicability = Applicability::Unsafe;
        assert!(!applicable(&f, &FixOptions::default()));
        assert!(applicable(&f, &FixOptions { unsafe_fixes: true }));
    }

    #[test]
    fn diff_headers() {
        let d = unified_diff(Path::new("./src/a.rs"), "a\nb\n", "a\nc\n");
        assert!(d.starts_with("--- a/src/a.rs\n+++ b/src/a.rs\n@@"), "{d}");
        assert!(d.contains("-b\n+c\n"), "{d}");
        assert_eq!(unified_diff(Path::new("x.rs"), "same", "same"), "");
    }
}
