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
    lint_in(source, filter, shaders, InCrate::Alone).0
}

pub use frontend::rust_crate::InCrate;

/// [`lint_with`], for a Rust file as `krate` says: alone, alone with its
/// part of its crate's summary made (returned; `None` otherwise, and for a
/// shader or a file that did not parse), or as a member of a crate (what
/// other files declare and write informs its calls and field reads).
pub fn lint_in(
    source: &SourceFile,
    filter: &RuleFilter,
    shaders: &frontend::wgsl::ShaderLibrary,
    krate: InCrate,
) -> (FileReport, Option<frontend::rust_crate::FileSummary>) {
    let mut lowered = match source.language {
        Language::Rust => frontend::rust::lower_in(source, shaders, &krate),
        Language::Wgsl => lower(source, shaders),
    };
    let facts = halfpixel_flow::analysis::analyze(&lowered.flow);
    let diagnostics = diagnose_with(source, filter, &lowered.embedded, &lowered.flow, &facts);
    let summary = crate_summary(source, &mut lowered, &facts);
    (report(source, filter, diagnostics, lowered), summary)
}

/// The file's part of its crate's summary: its declarations, and the
/// struct fields it writes with a value the analysis says can be negative.
fn crate_summary(
    source: &SourceFile,
    lowered: &mut frontend::Lowered,
    facts: &halfpixel_flow::analysis::ModuleFacts,
) -> Option<frontend::rust_crate::FileSummary> {
    let (declarations, used) = lowered.krate.take()?;
    let mut negative_fields = Vec::new();
    for w in &used.writes {
        let (Some(f), Some(ff)) = (
            lowered.flow.functions.get(w.function),
            facts.functions.get(w.function),
        ) else {
            continue;
        };
        let value = &f.values[w.value];
        if value.span.start >= value.span.end {
            continue;
        }
        let interval = ff.interval_at(w.value, value.block);
        let Some(e) = interval
            .negative()
            .filter(|e| !halfpixel_flow::interval::from_parameter(e))
        else {
            continue;
        };
        let text = |s: halfpixel_flow::ir::Span| source.text.get(s.start..s.end).unwrap_or("");
        let why = rules::flow::fill_texts(&e.message, source).replace("{text}", text(e.span));
        let line = source.line_col(value.span.start).line;
        let written = text(value.span);
        let what = match written == text(e.span) {
            true => format!("`{written}`: {why}"),
            false => format!("`{written}`, and {why}"),
        };
        let (strukt, field) = (&w.strukt, &w.field);
        // `self.top -= dy`: the whole assignment is the write's text.
        let why = match written.contains('=') {
            true => format!("changes `{strukt}::{field}` with {what}"),
            false => format!("sets `{strukt}::{field}` to {what}"),
        };
        negative_fields.push(frontend::rust_crate::NegativeField {
            strukt: strukt.clone(),
            field: field.clone(),
            line,
            why,
        });
    }
    let (calls, reads) = truncated_uses(&lowered.flow);
    Some(frontend::rust_crate::FileSummary {
        declarations,
        negative_fields,
        calls,
        reads,
    })
}

/// What the crate's summary could tell about the file's conversions to a
/// signed integer (a pixel position truncated): the methods they are
/// passed to, and the named fields they are computed from.
fn truncated_uses(flow: &halfpixel_flow::ir::Module) -> (Vec<String>, Vec<String>) {
    use halfpixel_flow::ir::{Callee, Op, Scalar};
    let (mut calls, mut reads) = (Vec::new(), Vec::new());
    for f in &flow.functions {
        let truncated = |v: usize| {
            let v = halfpixel_flow::analysis::strip_use(f, v);
            matches!(f.values[v].op, Op::Cast(_))
                && f.values[v].ty.scalar == (Scalar::Int { signed: true })
        };
        let mut stack = Vec::new();
        for (v, value) in f.values.iter().enumerate() {
            match &value.op {
                Op::Call(Callee::Method(m), args) if args.iter().any(|a| truncated(*a)) => {
                    calls.push(m.clone())
                }
                Op::Cast(x) if truncated(v) => stack.push((*x, 0)),
                _ => {}
            }
        }
        let mut seen = std::collections::HashSet::new();
        while let Some((v, depth)) = stack.pop() {
            if depth > 8 || !seen.insert(v) {
                continue;
            }
            match &f.values[v].op {
                Op::Field(_, name) => {
                    reads.push(name.clone());
                    continue;
                }
                // A getter, perhaps.
                Op::Call(Callee::Method(m), args) if args.len() == 1 => reads.push(m.clone()),
                _ => {}
            }
            if matches!(
                f.values[v].op,
                Op::Use(_) | Op::Binary(..) | Op::Unary(..) | Op::Phi(_) | Op::Call(..)
            ) {
                stack.extend(f.values[v].op.operands().map(|o| (o, depth + 1)));
            }
        }
    }
    calls.sort();
    calls.dedup();
    reads.sort();
    reads.dedup();
    (calls, reads)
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
    diagnose_with(source, filter, embedded, flow, &facts)
}

/// [`diagnose`], with the module's facts already analysed.
fn diagnose_with(
    source: &SourceFile,
    filter: &RuleFilter,
    embedded: &[source::Span],
    flow: &halfpixel_flow::ir::Module,
    facts: &halfpixel_flow::analysis::ModuleFacts,
) -> Vec<Diagnostic> {
    let ctx = rules::Context {
        source,
        embedded,
        names: &filter.names,
        flow,
        facts,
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
