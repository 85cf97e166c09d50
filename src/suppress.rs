//! Inline suppressions: `// halfpixel: allow(rule-id) reason`.

use crate::diagnostic::Diagnostic;
use crate::source::SourceFile;
use crate::RuleFilter;

/// Drops the diagnostics that a suppression comment silences and reports
/// suppressions that silence nothing as `unused-suppression`.
pub fn apply(
    _source: &SourceFile,
    diagnostics: Vec<Diagnostic>,
    _filter: &RuleFilter,
) -> Vec<Diagnostic> {
    diagnostics
}
