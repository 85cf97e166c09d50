//! Front ends: source text → [`Lowered`], whose `flow` is the file in the
//! dataflow IR ([`halfpixel_flow::ir`]). A front end never fails: what it
//! cannot read becomes a [`Problem`], and the rest is still lowered.

pub mod edition;
pub mod rust;
pub mod rust_crate;
pub mod rust_ir;
pub mod wgsl;

use crate::source::Span;
use crate::Problem;

#[derive(Default)]
pub struct Lowered {
    pub problems: Vec<Problem>,
    /// False when nothing of the file could be read.
    pub analysed: bool,
    /// Shader modules that parsed but that naga's validator rejects (the
    /// file is still analysed, with types from naga's typifier). A fix must
    /// not add to them.
    pub invalid_shaders: usize,
    pub depth: Depth,
    pub lines: LineCoverage,
    /// Byte ranges of the statements and items of the file (Rust: syn's
    /// `Stmt`, `Item`, impl/trait items, match arms; WGSL: a light scan),
    /// nested ones included, in no particular order. Suppression comments
    /// cover the statements they are attached to. Collected only when the
    /// file mentions `halfpixel` (they serve nothing else).
    pub statements: Vec<Span>,
    /// The byte ranges of WGSL embedded in a Rust file (string literals
    /// passed to `ShaderSource::Wgsl`): code there is WGSL, and its fixes
    /// are spelled as WGSL.
    pub embedded: Vec<Span>,
    /// The file's functions in the dataflow IR (see `halfpixel_flow`):
    /// what the rules' queries read.
    pub flow: halfpixel_flow::ir::Module,
    /// A shader lowered from one configuration: what naga parsed besides
    /// the user's text (the `enable` prefix, the imported items and stubs
    /// appended), so that the same user text in the same context lowers
    /// the same way (`incremental.rs`). `None` otherwise.
    pub context: Option<String>,
    /// A Rust file's declarations and what lowering found for its crate's
    /// summary (`rust_crate`); `None` for a shader.
    pub krate: Option<(rust_crate::Declarations, rust_ir::CrateUse)>,
}

/// How much of a file the front end could analyse.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum Depth {
    /// Parsed (and, for a shader, resolved) as written.
    #[default]
    Full,
    /// Analysed only after the front end filled gaps it names: names a
    /// shader uses but nothing defines were stubbed, or older-edition
    /// Rust syntax was rewritten. Findings that need what is missing may
    /// be absent.
    Partial(String),
    /// Parsed as written, but naga's validator rejects it (the reason
    /// given): types come from naga's type resolution, and an expression
    /// it cannot type stays unknown, so findings that need its type are
    /// absent.
    Unvalidated(String),
    /// Not analysed, on purpose, for the reason given: a shader template or
    /// fixture that does not compile, syntax of another Rust edition. Not an
    /// error unless the user asks (`--strict`).
    Skipped(String),
}

/// A shader's non-blank lines: how many there are, how many were linted
/// (in some configuration of shader defs), how many lie inside
/// `#ifdef`/`#if` branches and how many of those were linted.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LineCoverage {
    pub total: usize,
    pub linted: usize,
    pub conditional: usize,
    pub covered: usize,
    /// Of `covered`, how many the first configuration covered (all that
    /// one configuration per file would see).
    pub first: usize,
    /// How many configurations were linted.
    pub configurations: usize,
}

/// Whether statement extents are worth collecting for `text`: only
/// suppression comments use them.
pub(crate) fn wants_statements(text: &str) -> bool {
    text.contains("halfpixel")
}
