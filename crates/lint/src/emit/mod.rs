//! Emitters: the only code that knows output formats.
//!
//! Architecture invariant: nothing outside this module knows what `human`,
//! `concise`, `json`, `sarif`, `github`, `gitlab` or `junit` output looks
//! like, and nothing in here analyses code. An emitter gets the linted files
//! and renders them, reading only the diagnostics, the source text they
//! point into and the rules' metadata (fingerprints come from
//! [`crate::baseline`], a function of the same).
//!
//! # Input
//!
//! - [`FileOutput`]: a file that was read and linted: its [`SourceFile`] and
//!   its [`FileReport`] (diagnostics, plus the [`Problem`](crate::Problem)s
//!   such as parse errors that kept parts of it from being analysed).
//! - [`InputError`]: a file that could not be linted at all: unreadable, a
//!   broken symlink, not UTF-8, or a panic while linting it. There is no
//!   source text to point into, so it carries a path, an [`InputErrorKind`]
//!   and a message.
//!
//! [`emit`] renders files only; [`emit_with_errors`] renders files and input
//! errors (input errors come first, since they are usually fewer and more
//! urgent). Both write the whole output for one run: JSON and SARIF are one
//! document per run.
//!
//! # Ids
//!
//! Findings carry their rule id. Problems and input errors carry a stable id
//! too ([`PARSE_ERROR`], and [`InputErrorKind::id`]), rendered in the place of
//! the rule id: `error[parse-error]: ...`.
//!
//! # Cargo
//!
//! The cargo JSON message stream (`cargo halfpixel --message-format json`)
//! needs the workspace's packages besides the files, so it is the
//! `halfpixel` package's (`halfpixel::emit::cargo`), built on the helpers
//! here.
//!
//! # Colour
//!
//! Only `human` output is coloured. [`ColorChoice::Auto`] means colour when
//! standard output is a terminal and `NO_COLOR` is unset or empty.

pub mod concise;
mod github;
mod gitlab;
pub mod human;
mod json;
mod junit;
mod sarif;

use std::io::{self, IsTerminal, Write};
use std::path::{Path, PathBuf};

use crate::diagnostic::{Applicability, Diagnostic};
use crate::source::{SourceFile, Span};
use crate::FileReport;

/// The project's home page: SARIF's `informationUri`, and the base of each
/// rule's `helpUri` (`<HOMEPAGE>/blob/main/rules/<id>/README.md`).
pub const HOMEPAGE: &str = env!("CARGO_PKG_REPOSITORY");

/// The web page of a rule's documentation.
pub fn help_uri(rule: &str) -> String {
    if rule == crate::rules::UNUSED_SUPPRESSION || rule == crate::rules::INVALID_SUPPRESSION {
        format!("{HOMEPAGE}/blob/main/README.md#suppressions")
    } else {
        format!("{HOMEPAGE}/blob/main/rules/{rule}/README.md")
    }
}

/// The id under which a [`Problem`](crate::Problem) of a linted file is
/// reported (a file that does not parse, or a part of it that was skipped).
pub const PARSE_ERROR: &str = "parse-error";

/// An output format (`--format`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Format {
    #[default]
    Human,
    Concise,
    Json,
    Sarif,
    Github,
    Gitlab,
    Junit,
}

impl Format {
    /// Every format, in `--help` order.
    pub const ALL: [Format; 7] = [
        Format::Human,
        Format::Concise,
        Format::Json,
        Format::Sarif,
        Format::Github,
        Format::Gitlab,
        Format::Junit,
    ];

    /// The format's name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Format::Human => "human",
            Format::Concise => "concise",
            Format::Json => "json",
            Format::Sarif => "sarif",
            Format::Github => "github",
            Format::Gitlab => "gitlab",
            Format::Junit => "junit",
        }
    }

    /// What the format's output is, for `--help`.
    pub fn description(self) -> &'static str {
        match self {
            Format::Human => {
                "rustc-style diagnostics with source snippets, notes and suggested code"
            }
            Format::Concise => "One line per finding: `path:line:col: level[rule-id] message`",
            Format::Json => "A versioned JSON document (see `docs/json-schema.md`)",
            Format::Sarif => "SARIF 2.1.0",
            Format::Github => "GitHub Actions workflow commands (`::warning file=...::message`)",
            Format::Gitlab => "GitLab Code Quality JSON",
            Format::Junit => "JUnit XML",
        }
    }

    /// Formats read by programs: nothing but the document goes to stdout.
    pub fn is_machine(self) -> bool {
        !matches!(self, Format::Human | Format::Concise)
    }
}

/// Whether `human` output is coloured (`--color`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ColorChoice {
    /// Colour when standard output is a terminal and `NO_COLOR` is not set.
    #[default]
    Auto,
    Always,
    Never,
}

impl ColorChoice {
    /// Every choice, in `--help` order.
    pub const ALL: [ColorChoice; 3] = [ColorChoice::Auto, ColorChoice::Always, ColorChoice::Never];

    /// The choice's name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ColorChoice::Auto => "auto",
            ColorChoice::Always => "always",
            ColorChoice::Never => "never",
        }
    }

    /// Resolves `Auto` against standard output and `NO_COLOR`.
    pub fn use_color(self) -> bool {
        match self {
            ColorChoice::Always => true,
            ColorChoice::Never => false,
            ColorChoice::Auto => {
                let no_color = std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty());
                !no_color && io::stdout().is_terminal()
            }
        }
    }
}

/// One linted file: its source and what linting it found.
#[derive(Clone, Copy, Debug)]
pub struct FileOutput<'a> {
    pub source: &'a SourceFile,
    pub report: &'a FileReport,
}

/// Why a file could not be linted at all.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum InputErrorKind {
    /// The file or path could not be read (permissions, broken symlink, ...).
    Unreadable,
    /// The file is not valid UTF-8.
    NotUtf8,
    /// The linter itself failed on this file (a caught panic).
    Internal,
}

impl InputErrorKind {
    /// The stable id rendered in place of a rule id.
    pub fn id(self) -> &'static str {
        match self {
            InputErrorKind::Unreadable => "unreadable-file",
            InputErrorKind::NotUtf8 => "invalid-utf8",
            InputErrorKind::Internal => "internal-error",
        }
    }

    pub fn all() -> [InputErrorKind; 3] {
        [
            InputErrorKind::Unreadable,
            InputErrorKind::NotUtf8,
            InputErrorKind::Internal,
        ]
    }

    fn description(self) -> &'static str {
        match self {
            InputErrorKind::Unreadable => "a file or path could not be read",
            InputErrorKind::NotUtf8 => "a file is not valid UTF-8 and was skipped",
            InputErrorKind::Internal => "the linter failed on a file (internal error)",
        }
    }
}

/// A file that could not be linted at all.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InputError {
    pub path: PathBuf,
    pub kind: InputErrorKind,
    pub message: String,
}

impl InputError {
    pub fn new(path: impl Into<PathBuf>, kind: InputErrorKind, message: impl Into<String>) -> Self {
        InputError {
            path: path.into(),
            kind,
            message: message.into(),
        }
    }
}

/// Renders the linted files in `format`.
pub fn emit(
    format: Format,
    files: &[FileOutput],
    color: ColorChoice,
    out: &mut dyn Write,
) -> io::Result<()> {
    emit_with_errors(format, files, &[], color, out)
}

/// Renders the linted files and the files that could not be linted.
pub fn emit_with_errors(
    format: Format,
    files: &[FileOutput],
    errors: &[InputError],
    color: ColorChoice,
    out: &mut dyn Write,
) -> io::Result<()> {
    match format {
        Format::Human => human::emit(files, errors, color.use_color(), out),
        Format::Concise => concise::emit(files, errors, out),
        Format::Json => json::emit(files, errors, out),
        Format::Sarif => sarif::emit(files, errors, out),
        Format::Github => github::emit(files, errors, out),
        Format::Gitlab => gitlab::emit(files, errors, out),
        Format::Junit => junit::emit(files, errors, out),
    }
}

/// Counts over a run, for the closing line of `human` output and for
/// drivers that print their own.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Summary {
    /// Findings (diagnostics of every rule, `unused-suppression` included).
    pub findings: usize,
    /// Findings with a safe fix (applied by `--fix`).
    pub fixable: usize,
    /// Findings with an unsafe fix (applied by `--fix --unsafe-fixes`).
    pub unsafe_fixable: usize,
    /// Problems of linted files (parse errors) plus input errors.
    pub errors: usize,
}

impl Summary {
    pub fn new(files: &[FileOutput], errors: &[InputError]) -> Summary {
        let mut s = Summary {
            errors: errors.len(),
            ..Summary::default()
        };
        for f in files {
            s.errors += f.report.problems.len();
            for d in &f.report.diagnostics {
                s.findings += 1;
                match d.fix.as_ref().map(|f| f.applicability) {
                    Some(Applicability::Safe) => s.fixable += 1,
                    Some(Applicability::Unsafe) => s.unsafe_fixable += 1,
                    None => {}
                }
            }
        }
        s
    }

    pub fn is_clean(&self) -> bool {
        self.findings == 0 && self.errors == 0
    }
}

impl std::fmt::Display for Summary {
    /// `found 3 problems (2 fixable with --fix, 1 more with --unsafe-fixes); 1 error kept code from being checked`
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let plural =
            |n: usize, one: &'static str, many: &'static str| if n == 1 { one } else { many };
        if self.findings == 0 {
            write!(f, "no problems found")?;
        } else {
            write!(
                f,
                "found {} {}",
                self.findings,
                plural(self.findings, "problem", "problems")
            )?;
        }
        match (self.fixable, self.unsafe_fixable) {
            (0, 0) => {}
            (n, 0) => write!(f, " ({n} fixable with --fix)")?,
            (0, u) => write!(f, " ({u} fixable with --fix --unsafe-fixes)")?,
            (n, u) => write!(f, " ({n} fixable with --fix, {u} more with --unsafe-fixes)")?,
        }
        if self.errors > 0 {
            write!(
                f,
                "; {} {} code from being checked",
                self.errors,
                plural(self.errors, "error kept", "errors kept")
            )?;
        }
        Ok(())
    }
}

// ---- helpers shared by the emitters ----

/// The path as shown to users: as given, with a leading `./` removed.
pub fn display_path(path: &Path) -> String {
    let s = path.to_string_lossy();
    let s = s.strip_prefix("./").unwrap_or(&s);
    s.to_string()
}

/// A span clamped into the text and onto character boundaries, so that a
/// slightly wrong span from a rule never makes an emitter panic.
pub fn clamp_span(source: &SourceFile, span: Span) -> Span {
    let text = &source.text;
    let mut start = span.start.min(text.len());
    while !text.is_char_boundary(start) {
        start -= 1;
    }
    let mut end = span.end.clamp(start, text.len());
    while !text.is_char_boundary(end) {
        end += 1;
    }
    Span::new(start, end)
}

/// The fixed text of the region the fix touches (the primary span widened to
/// cover every edit), when it is one line: shown inline in a `help:`.
/// `fixed` is the whole text with the fix applied ([`crate::fix::apply_fix`]).
pub(crate) fn fixed_snippet(source: &SourceFile, diag: &Diagnostic, fixed: &str) -> Option<String> {
    let fix = diag.fix.as_ref()?;
    let primary = clamp_span(source, diag.primary.span);
    let mut region = primary;
    for e in &fix.edits {
        let s = clamp_span(source, e.span);
        region = Span::new(region.start.min(s.start), region.end.max(s.end));
    }
    // Every edit lies inside `region`, so in the fixed text the region
    // starts at the same offset and its length changes by the growth.
    let end = (region.end + fixed.len()).checked_sub(source.text.len())?;
    let out = fixed.get(region.start..end)?;
    let out = out.trim();
    if out.is_empty() || out.contains('\n') || out.chars().count() > 120 {
        None
    } else {
        Some(out.to_string())
    }
}

pub(crate) fn applicability_name(a: Applicability) -> &'static str {
    match a {
        Applicability::Safe => "safe",
        Applicability::Unsafe => "unsafe",
    }
}
