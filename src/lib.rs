//! halfpixel: a static-analysis linter for pixel math.
//!
//! This package is the shell around the lint library (`halfpixel-lint`,
//! re-exported here whole): the command lines ([`cli`]), Cargo workspaces
//! ([`cargo`], and cargo's JSON message stream in [`emit::cargo`]), the
//! language server ([`lsp`]) and `--diff-base` ([`changed`]). The library
//! depends on none of clap, cargo_metadata and the LSP crates, so an editor
//! integration can use it alone (`tests/architecture.rs` keeps it so).

pub use halfpixel_lint::*;

pub mod cargo;
pub mod changed;
pub mod cli;
pub mod lsp;

/// Emitters: the library's ([`halfpixel_lint::emit`]), and cargo's JSON
/// message stream, which needs the workspace's packages.
pub mod emit {
    pub use halfpixel_lint::emit::*;

    pub mod cargo;
}
