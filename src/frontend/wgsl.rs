//! WGSL front end: naga's WGSL parser and validator, lowered into the
//! language-neutral [`Model`].
//!
//! Pipeline for one file:
//!
//! 1. [`preprocess`]: the naga_oil (Bevy) dialect is preprocessed without
//!    moving a byte: directives are blanked, of each `#ifdef`/`#if` the
//!    branch that holds with no shader defs set is kept (the `#else`
//!    branch of `#ifdef X`), `#{NAME}` becomes a right-aligned `1`.
//! 2. [`library::compose`]: `#import`s are resolved against a
//!    [`ShaderLibrary`] (every shader of the walked tree, by
//!    `#define_import_path` or, for vello-style `#import name`, by file
//!    stem); the imported items are appended after the user's text, so the
//!    user's spans stay the file's spans.
//! 3. naga parses and validates the composed text (all capabilities); types
//!    come from the validator's `ModuleInfo`, or from naga's typifier when
//!    validation fails (the file is still analysed).
//! 4. [`lower`](lower::lower_module): each function and entry point of the
//!    user's part becomes a model `Function`.
//!
//! A file naga cannot parse is not analysed: `Lowered::analysed` is false and
//! the problem says why in one line (an unresolved import, an undefined
//! identifier, a parse error at line:column).

mod library;
mod lower;
pub mod preprocess;

use std::sync::{Arc, RwLock};

pub use library::ShaderLibrary;

use super::Lowered;
use crate::model::Model;
use crate::source::{SourceFile, Span};
use crate::Problem;
use preprocess::Defs;

static DEFAULT_LIBRARY: RwLock<Option<Arc<ShaderLibrary>>> = RwLock::new(None);

/// Makes `library` the one [`lower`] resolves `#import`s against (the CLI
/// builds it once from the lint roots with [`ShaderLibrary::from_paths`]).
pub fn set_default_library(library: Arc<ShaderLibrary>) {
    if let Ok(mut l) = DEFAULT_LIBRARY.write() {
        *l = Some(library);
    }
}

fn default_library() -> Arc<ShaderLibrary> {
    DEFAULT_LIBRARY
        .read()
        .ok()
        .and_then(|l| l.clone())
        .unwrap_or_default()
}

/// Lowers a `.wgsl` file, resolving imports against the default library
/// (see [`set_default_library`]; empty unless set).
pub fn lower(source: &SourceFile) -> Lowered {
    lower_with_library(source, &default_library())
}

/// Lowers a `.wgsl` file, resolving imports against `library`.
pub fn lower_with_library(source: &SourceFile, library: &ShaderLibrary) -> Lowered {
    lower_text(&source.path, &source.text, library)
}

/// Lowers WGSL embedded in another file — for the Rust front end: the body
/// of a raw string literal `r#"…"#` holding a shader. `text` is the literal's
/// content (between the quotes), `offset_in_file` the byte offset of its
/// first byte in the `.rs` file. Every span of the result (expressions,
/// bindings, problems) is shifted into the `.rs` file. Raw strings map 1:1
/// to bytes; a non-raw literal is only correct when it has no escapes (pass
/// it only then). `#import`s resolve against the default library.
pub fn lower_embedded(text: &str, offset_in_file: usize) -> Lowered {
    let mut l = lower_text(std::path::Path::new("<embedded>"), text, &default_library());
    for f in &mut l.model.functions {
        for e in &mut f.exprs {
            e.span = e.span.shifted(offset_in_file);
        }
        for b in &mut f.bindings {
            b.span = b.span.shifted(offset_in_file);
        }
    }
    for p in &mut l.problems {
        p.span = p.span.map(|s| s.shifted(offset_in_file));
    }
    l
}

fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

fn missing_enable(message: &str) -> Option<&str> {
    let rest = message.strip_prefix("the `")?;
    let (ext, tail) = rest.split_once('`')?;
    tail.starts_with(" enable extension is not enabled")
        .then_some(ext)
}

fn lower_text(path: &std::path::Path, text: &str, library: &ShaderLibrary) -> Lowered {
    let mut first_error = None;
    for defs in [Defs::None, Defs::All] {
        let composed = library::compose(library, path, text, defs);
        // `enable` directives the composed module needs (a polyfill without
        // its `enable f16;`, an imported binding array) go in a prefix whose
        // length is subtracted from every span.
        let mut prefix = String::new();
        for _ in 0..4 {
            let full = format!("{prefix}{}", composed.text);
            match naga::front::wgsl::parse_str(&full) {
                Ok(m) => return lower_parsed(&m, &full, prefix.len(), &composed),
                Err(e) => match missing_enable(e.message()) {
                    Some(ext) if !prefix.contains(ext) => {
                        prefix = format!("enable {ext};{prefix}");
                    }
                    _ => {
                        first_error
                            .get_or_insert_with(|| explain(&e, &composed, text, prefix.len()));
                        break;
                    }
                },
            }
        }
        if !composed.dialect {
            break;
        }
    }
    Lowered {
        model: Model::default(),
        problems: first_error.into_iter().collect(),
        analysed: false,
    }
}

fn lower_parsed(
    module: &naga::Module,
    full: &str,
    offset: usize,
    composed: &library::Composed,
) -> Lowered {
    let mut validator = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::all(),
    );
    let info = validator.validate(module).ok();
    let limit = composed.limit;
    let functions = lower::lower_module(module, info.as_ref(), full, offset, offset + limit);
    let mut model = Model { functions };
    // Spans into the user's text; nothing may point past it.
    let fix = |s: Span| {
        let s = Span::new(s.start.saturating_sub(offset), s.end.saturating_sub(offset));
        if s.end > limit {
            Span::new(limit, limit)
        } else {
            s
        }
    };
    for f in &mut model.functions {
        for e in &mut f.exprs {
            e.span = fix(e.span);
        }
        for b in &mut f.bindings {
            b.span = fix(b.span);
        }
    }
    Lowered {
        model,
        problems: Vec::new(),
        analysed: true,
    }
}

/// One line saying why a file was not analysed.
fn explain(
    e: &naga::front::wgsl::ParseError,
    composed: &library::Composed,
    text: &str,
    offset: usize,
) -> Problem {
    let span = e
        .labels()
        .next()
        .and_then(|(s, _)| s.to_range())
        .map(|r| r.start.saturating_sub(offset)..r.end.saturating_sub(offset));
    let message = e.message().to_string();
    match span {
        Some(r) if r.start < composed.limit => {
            let (line, col) = line_col(text, r.start);
            let what = &composed.text[r.clone()];
            let unresolved = composed
                .unresolved
                .iter()
                .find(|u| u.ends_with(&what.replace("__", "::")) || u.ends_with(what));
            let message = match unresolved {
                Some(u) if message.contains("no definition in scope") => {
                    format!("unresolved import `{u}` (used at {line}:{col})")
                }
                _ if message.contains("no definition in scope")
                    && !composed.unresolved.is_empty() =>
                {
                    format!(
                        "undefined identifier `{}` at {line}:{col} (unresolved imports: {})",
                        what.replace("__", "::"),
                        composed.unresolved.join(", ")
                    )
                }
                _ => format!("{message} at {line}:{col}"),
            };
            Problem {
                message,
                span: Some(Span::new(r.start, r.end)),
            }
        }
        Some(r) => {
            let origin = composed
                .appended
                .iter()
                .find(|(range, _, _)| range.contains(&r.start))
                .map(|(_, k, i)| format!("`{k}::{i}`"))
                .unwrap_or_else(|| "an imported item".into());
            Problem {
                message: format!("imported {origin} does not compile: {message}"),
                span: None,
            }
        }
        None => Problem {
            message,
            span: None,
        },
    }
}
