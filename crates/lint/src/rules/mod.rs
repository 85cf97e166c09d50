//! The rule catalogue. One rule per file; each file holds the rule's
//! metadata (docs come from `rules/<id>/README.md`, the single source) and its
//! check. Rules read the dataflow IR and its facts, never a syntax tree, do
//! no IO and never call each other.

use crate::diagnostic::{Diagnostic, Level};
use crate::source::SourceFile;

mod corner_aligned_extent;
mod corner_centered_jitter;
mod double_half_offset;
pub(crate) mod flow;
mod index_as_position;
mod integer_division_before_cast;
mod missing_half_offset;
mod round_to_pixel;
mod signed_remainder_wrap;
mod truncating_coordinate_cast;
mod unclamped_texel_index;

/// What a rule's check sees of one file.
pub struct Context<'a> {
    pub source: &'a SourceFile,
    /// The byte ranges of WGSL embedded in a Rust file
    /// ([`crate::frontend::Lowered::embedded`]).
    pub embedded: &'a [crate::source::Span],
    /// The project's configured names for extents and pixel indices.
    pub names: &'a crate::NameHints,
    /// The file in the dataflow IR, and what the analysis says of it.
    pub flow: &'a halfpixel_flow::ir::Module,
    pub facts: &'a halfpixel_flow::analysis::ModuleFacts,
}

impl<'a> Context<'a> {
    /// The language of the code at `span`: WGSL embedded in a Rust file
    /// is WGSL.
    pub fn language_at(&self, span: crate::source::Span) -> crate::source::Language {
        if self
            .embedded
            .iter()
            .any(|e| e.start <= span.start && span.end <= e.end)
        {
            crate::source::Language::Wgsl
        } else {
            self.source.language
        }
    }
}

/// Which kind of fix a rule offers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FixAvailability {
    None,
    Safe,
    Unsafe,
    /// Safe in some forms, unsafe in others (the docs say which).
    Sometimes,
}

impl FixAvailability {
    pub fn name(self) -> &'static str {
        match self {
            FixAvailability::None => "none",
            FixAvailability::Safe => "safe",
            FixAvailability::Unsafe => "unsafe",
            FixAvailability::Sometimes => "sometimes",
        }
    }
}

pub struct Rule {
    pub id: &'static str,
    pub level: Level,
    pub fix: FixAvailability,
    /// The rule's README (`rules/<id>/README.md`), the one source of its docs.
    pub docs: &'static str,
    pub check: fn(&Context, &mut Vec<Diagnostic>),
}

impl Rule {
    /// The one-line summary: the first paragraph after the title.
    pub fn summary(&self) -> &'static str {
        self.docs
            .lines()
            .find(|l| !l.starts_with('#') && !l.trim().is_empty())
            .unwrap_or("")
            .trim()
    }
}

/// The edits that wrap the factor at `span` as `(F + 0.5)`: the fix of the
/// rules that find a missing half-pixel offset.
pub(crate) fn wrap_plus_half(span: crate::source::Span) -> Vec<crate::diagnostic::Edit> {
    use crate::diagnostic::Edit;
    use crate::source::Span;
    vec![
        Edit {
            span: Span::new(span.start, span.start),
            replacement: "(".into(),
        },
        Edit {
            span: Span::new(span.end, span.end),
            replacement: " + 0.5)".into(),
        },
    ]
}

/// The pseudo-rule for suppression comments that silence nothing.
pub const UNUSED_SUPPRESSION: &str = "unused-suppression";

/// The pseudo-rule for suppression comments that cannot be read (unknown
/// rule ids, malformed, misplaced).
pub const INVALID_SUPPRESSION: &str = "invalid-suppression";

/// Every rule, in catalogue order.
pub fn all() -> &'static [Rule] {
    &[
        missing_half_offset::RULE,
        corner_aligned_extent::RULE,
        round_to_pixel::RULE,
        double_half_offset::RULE,
        corner_centered_jitter::RULE,
        integer_division_before_cast::RULE,
        unclamped_texel_index::RULE,
        truncating_coordinate_cast::RULE,
        signed_remainder_wrap::RULE,
        index_as_position::RULE,
    ]
}

pub fn find(id: &str) -> Option<&'static Rule> {
    all().iter().find(|r| r.id == id)
}
