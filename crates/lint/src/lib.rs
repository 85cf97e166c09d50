//! halfpixel's lint library: a static-analysis linter for pixel math,
//! without a command line, Cargo or an editor protocol (those are the
//! `halfpixel` package's), so an editor integration can use it.
//!
//! Data flows one way: source → front end → dataflow IR (`halfpixel_flow`)
//! → analysis → rules (queries over its facts) → diagnostics → emitter or
//! fixer. [`lint`] is the whole pipeline for one source text and
//! does no IO.

pub mod baseline;
pub mod config;
pub mod diagnostic;
pub mod driver;
pub mod emit;
pub mod fix;
pub mod frontend;
pub mod incremental;
pub mod manifest;
pub mod rules;
pub mod source;
pub mod suppress;
pub mod walk;

use diagnostic::Diagnostic;
use source::{Language, SourceFile, Span};

/// Every rule `halfpixel rules` lists: the catalogue and the suppression
/// pseudo-rules (`unused-suppression`, `invalid-suppression`).
pub fn listed_rules() -> Vec<&'static rules::Rule> {
    let mut v: Vec<&'static rules::Rule> = rules::all().iter().collect();
    v.extend(suppress::pseudo_rules());
    v
}

/// Which rules run, and how their findings are reported.
#[derive(Clone, Debug, Default)]
pub struct RuleFilter {
    /// `None` selects every rule.
    pub select: Option<Vec<String>>,
    pub ignore: Vec<String>,
    /// Levels that replace rules' default levels (from the configuration's
    /// `[rules]` table), by rule id.
    pub levels: std::collections::BTreeMap<String, diagnostic::Level>,
    /// Names the project uses for extents and pixel indices.
    pub names: NameHints,
}

/// Names a project's configuration gives for extents and pixel indices
/// (`[names]`): weak hints for the analysis, never the sole reason for a
/// safe fix.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct NameHints {
    /// Extra names of extents (`cols`, `canvas_w`), matched whole.
    pub extents: Vec<String>,
    /// Extra names of integer pixel-index parameters (`col_idx`), matched whole.
    pub pixel_indices: Vec<String>,
}

impl RuleFilter {
    pub fn enabled(&self, id: &str) -> bool {
        self.select
            .as_ref()
            .is_none_or(|s| s.iter().any(|x| x == id))
            && !self.ignore.iter().any(|x| x == id)
    }
}

/// Something that kept a file (or part of it) from being analysed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Problem {
    pub message: String,
    /// Where in the file, when known.
    pub span: Option<Span>,
}

/// The result of linting one source text.
#[derive(Clone, Debug, Default)]
pub struct FileReport {
    /// Findings, sorted by position, suppressions applied.
    pub diagnostics: Vec<Diagnostic>,
    /// Parse errors and other reasons parts of the file were not analysed.
    pub problems: Vec<Problem>,
    /// False when nothing of the file could be analysed.
    pub analysed: bool,
    /// How deeply the file was analysed and why not fully, for
    /// `--statistics` (see [`frontend::Depth`]).
    pub depth: frontend::Depth,
    /// Lines of a shader's conditional (`#ifdef`) code: how many there
    /// are and how many some linted configuration covered.
    pub lines: frontend::LineCoverage,
}

impl FileReport {
    /// A file that could not be analysed, with the one problem that says why.
    pub fn unanalysed(message: String) -> Self {
        FileReport {
            problems: vec![Problem {
                message,
                span: None,
            }],
            analysed: false,
            ..FileReport::default()
        }
    }

    /// Why the file was skipped on purpose (not an error unless strict).
    pub fn skipped(&self) -> Option<&str> {
        match &self.depth {
            frontend::Depth::Skipped(why) => Some(why),
            _ => None,
        }
    }
}

/// Lints one source text: front end, rules, suppressions. Never panics on
/// bad input; never does IO.
pub fn lint(source: &SourceFile, filter: &RuleFilter) -> FileReport {
    lint_with(source, filter, &frontend::wgsl::ShaderLibrary::new())
}

/// [`lint`], with WGSL `#import`s resolved against `shaders` (every shader
/// of the tree being linted; see [`frontend::wgsl::ShaderLibrary`]).
pub fn lint_with(
    source: &SourceFile,
    filter: &RuleFilter,
    shaders: &frontend::wgsl::ShaderLibrary,
) -> FileReport {
    let lowered = lower(source, shaders);
    let diagnostics = diagnose(source, filter, &lowered.embedded, &lowered.flow);
    report(source, filter, diagnostics, lowered)
}

/// The findings of the enabled rules on `flow` (a file's, or functions of
/// it that call only each other; `embedded`: the file's
/// [`frontend::Lowered::embedded`] WGSL); unsorted, suppressions not
/// applied. Configured names reach the queries through
/// [`rules::Context::names`], which never make a safe fix of them.
pub(crate) fn diagnose(
    source: &SourceFile,
    filter: &RuleFilter,
    embedded: &[source::Span],
    flow: &halfpixel_flow::ir::Module,
) -> Vec<Diagnostic> {
    let facts = halfpixel_flow::analysis::analyze(flow);
    let ctx = rules::Context {
        source,
        embedded,
        names: &filter.names,
        flow,
        facts: &facts,
    };
    let mut diagnostics = Vec::new();
    for rule in rules::all() {
        if filter.enabled(rule.id) {
            (rule.check)(&ctx, &mut diagnostics);
        }
    }
    diagnostics
}

/// The file's report from the findings of [`diagnose`]: sorted, de-duplicated,
/// suppressions and configured levels applied.
pub(crate) fn report(
    source: &SourceFile,
    filter: &RuleFilter,
    mut diagnostics: Vec<Diagnostic>,
    lowered: frontend::Lowered,
) -> FileReport {
    diagnostics.sort_by(|a, b| (a.primary.span, a.rule).cmp(&(b.primary.span, b.rule)));
    diagnostics.dedup_by(|a, b| a.rule == b.rule && a.primary.span == b.primary.span);
    let mut diagnostics = suppress::apply_with(source, diagnostics, filter, &lowered.statements);
    if !filter.levels.is_empty() {
        for d in &mut diagnostics {
            if let Some(level) = filter.levels.get(d.rule) {
                d.level = *level;
            }
        }
    }
    if !lowered.problems.is_empty() || lowered.depth != frontend::Depth::Full {
        // What could not be read (or was stubbed) may hold the findings a
        // suppression is for: none of them is reported as unused, and
        // `--fix` removes none.
        diagnostics.retain(|d| d.rule != rules::UNUSED_SUPPRESSION);
    }
    FileReport {
        diagnostics,
        problems: lowered.problems,
        analysed: lowered.analysed,
        depth: lowered.depth,
        lines: lowered.lines,
    }
}

/// The front end of the source's language.
pub fn lower(source: &SourceFile, shaders: &frontend::wgsl::ShaderLibrary) -> frontend::Lowered {
    match source.language {
        Language::Rust => frontend::rust::lower_with_library(source, shaders),
        Language::Wgsl => frontend::wgsl::lower_with_library(source, shaders),
    }
}
