//! Inline suppressions: `// halfpixel: allow(rule-id) reason`.
//!
//! # Syntax
//!
//! A suppression is a plain line comment (`//`, not a doc comment `///` or
//! `//!`) whose text, after optional whitespace, starts with `halfpixel:`:
//!
//! ```text
//! // halfpixel: allow(ID[, ID]...) [reason]
//! // halfpixel: allow-file(ID[, ID]...) [reason]
//! ```
//!
//! - `allow(...)` as a trailing comment silences those rules on the line it
//!   ends (a finding is on a line when its primary span starts, ends or
//!   passes there).
//! - `allow(...)` alone on its line silences those rules on the next line
//!   that is not itself a comment line (so several suppression comments can
//!   be stacked above one line).
//! - `allow-file(...)` silences those rules in the whole file. It must sit at
//!   the top level of the file, outside any `{ ... }` block; anywhere else it
//!   is reported as misplaced.
//! - Rule ids are separated by commas; spaces around them are ignored. The
//!   reason is free text and optional (but recommended).
//! - The same syntax works in WGSL (and in the naga_oil dialect), whose
//!   comments are also `//`. Inside a Rust string literal (WGSL embedded in a
//!   raw string) a suppression still silences findings on its line, but is
//!   never reported as unused: the linter cannot tell shader code from text.
//!
//! # `unused-suppression`
//!
//! A suppression that silences nothing is reported as `unused-suppression`
//! (a warning with a safe fix that removes the comment, or the whole line
//! when the comment stands alone, or only the unused ids). It is not reported
//! when its rule is not enabled (`--select`/`--ignore`), nor when
//! `unused-suppression` itself is disabled. An unknown rule id or a malformed
//! `halfpixel:` comment is reported the same way. `unused-suppression` can
//! itself be silenced with `allow(unused-suppression)` or
//! `allow-file(unused-suppression)`.

use crate::diagnostic::{Applicability, Diagnostic, Edit, Fix, Level};
use crate::rules::{self, FixAvailability, Rule, UNUSED_SUPPRESSION};
use crate::source::{SourceFile, Span};
use crate::RuleFilter;

/// The documentation of `unused-suppression`, shown by `halfpixel explain`.
pub const UNUSED_SUPPRESSION_DOCS: &str = "# unused-suppression

A `// halfpixel: allow(rule-id)` comment that silences nothing.

## What it does

Reports suppression comments (`// halfpixel: allow(ID) reason` on or above a
line, `// halfpixel: allow-file(ID) reason` at the top level of a file) that
no longer silence any finding, that name an unknown rule id, that are
malformed, or (`allow-file`) that are not at the top level.

## Why is this bad?

A stale suppression hides the next real bug on that line and tells readers
something that is no longer true.

## Example

```rust
let u = (x as f32 + 0.5) / w as f32; // halfpixel: allow(missing-half-offset) legacy
```

## Use instead

```rust
let u = (x as f32 + 0.5) / w as f32;
```

## Fix safety

The fix is safe: it deletes the comment (the whole line when the comment is
alone on it), or only the unused ids when others in the same comment are
still used. It is not reported for rules that are not enabled by
`--select`/`--ignore`.
";

fn no_check(_: &rules::Context, _: &mut Vec<Diagnostic>) {}

/// `unused-suppression` as a [`Rule`], for listings (`halfpixel rules`,
/// `explain`, SARIF rule tables). Its check lives in [`apply`].
pub static UNUSED_SUPPRESSION_RULE: Rule = Rule {
    id: UNUSED_SUPPRESSION,
    level: Level::Warning,
    fix: FixAvailability::Safe,
    docs: UNUSED_SUPPRESSION_DOCS,
    check: no_check,
};

/// Every rule id a user may name: the catalogue plus `unused-suppression`.
pub fn is_known_rule(id: &str) -> bool {
    id == UNUSED_SUPPRESSION || rules::find(id).is_some()
}

/// A comment found by [`lex`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Comment {
    /// From `//` to the end of the line (line ending excluded), or to the end
    /// of the enclosing string literal.
    pub span: Span,
    /// Inside a string literal (e.g. WGSL embedded in Rust).
    pub in_string: bool,
    /// `{` nesting depth at the comment.
    pub brace_depth: usize,
}

/// A cheap lexical scan, good enough for comments and bracket nesting: skips
/// block comments (nested), string, raw-string and char literals. Line
/// comments inside string literals are reported with `in_string`. Returns
/// the comments and the deepest bracket nesting (`(`, `[`, `{`).
pub(crate) fn lex(text: &str) -> (Vec<Comment>, usize) {
    let b = text.as_bytes();
    let n = b.len();
    let mut comments = Vec::new();
    let mut i = 0;
    let mut depth = 0usize;
    let mut braces = 0usize;
    let mut max_depth = 0usize;
    let line_end = |from: usize| {
        let mut e = from;
        while e < n && b[e] != b'\n' {
            e += 1;
        }
        if e > from && b[e - 1] == b'\r' {
            e -= 1;
        }
        e
    };
    let is_ident = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    while i < n {
        let c = b[i];
        match c {
            b'/' if i + 1 < n && b[i + 1] == b'/' => {
                let end = line_end(i);
                comments.push(Comment {
                    span: Span::new(i, end),
                    in_string: false,
                    brace_depth: braces,
                });
                i = end;
            }
            b'/' if i + 1 < n && b[i + 1] == b'*' => {
                let mut level = 1;
                i += 2;
                while i < n && level > 0 {
                    if b[i] == b'/' && i + 1 < n && b[i + 1] == b'*' {
                        level += 1;
                        i += 2;
                    } else if b[i] == b'*' && i + 1 < n && b[i + 1] == b'/' {
                        level -= 1;
                        i += 2;
                    } else {
                        i += 1;
                    }
                }
            }
            b'"' => {
                i = skip_string(b, i + 1, None, braces, &mut comments);
            }
            b'r' | b'b' | b'c' if i == 0 || !is_ident(b[i - 1]) => {
                // r"..", r#".."#, br"..", cr#".."#
                let mut j = i + 1;
                if c != b'r' && j < n && b[j] == b'r' {
                    j += 1;
                } else if c != b'r' {
                    i += 1;
                    continue;
                }
                let mut hashes = 0;
                while j < n && b[j] == b'#' {
                    hashes += 1;
                    j += 1;
                }
                if j < n && b[j] == b'"' {
                    i = skip_string(b, j + 1, Some(hashes), braces, &mut comments);
                } else {
                    i += 1;
                }
            }
            b'\'' => {
                // char literal or lifetime/label
                if i + 1 < n && b[i + 1] == b'\\' {
                    let mut j = i + 2;
                    while j < n && b[j] != b'\'' && b[j] != b'\n' {
                        j += 1;
                    }
                    i = j + 1;
                } else {
                    let ch_len = text[i + 1..].chars().next().map_or(1, char::len_utf8);
                    if i + 1 + ch_len < n && b[i + 1 + ch_len] == b'\'' {
                        i += 2 + ch_len;
                    } else {
                        i += 1;
                    }
                }
            }
            b'(' | b'[' | b'{' => {
                depth += 1;
                max_depth = max_depth.max(depth);
                if c == b'{' {
                    braces += 1;
                }
                i += 1;
            }
            b')' | b']' | b'}' => {
                depth = depth.saturating_sub(1);
                if c == b'}' {
                    braces = braces.saturating_sub(1);
                }
                i += 1;
            }
            _ => i += 1,
        }
    }
    (comments, max_depth)
}

/// Skips a string body starting at `i` (after the opening quote); returns the
/// index after the closing delimiter. `raw` is the number of `#` of a raw
/// string. Records `//` comments inside the string.
fn skip_string(
    b: &[u8],
    mut i: usize,
    raw: Option<usize>,
    braces: usize,
    comments: &mut Vec<Comment>,
) -> usize {
    let n = b.len();
    let closes = |i: usize| -> Option<usize> {
        if b[i] != b'"' {
            return None;
        }
        match raw {
            None => Some(i + 1),
            Some(h) => {
                (i + h < n && b[i + 1..=i + h].iter().all(|&c| c == b'#')).then_some(i + 1 + h)
            }
        }
    };
    while i < n {
        if raw.is_none() && b[i] == b'\\' {
            i += 2;
            continue;
        }
        if let Some(end) = closes(i) {
            return end;
        }
        if b[i] == b'/' && i + 1 < n && b[i + 1] == b'/' {
            let start = i;
            while i < n && b[i] != b'\n' && closes(i).is_none() {
                if raw.is_none() && b[i] == b'\\' {
                    i += 1;
                }
                i += 1;
            }
            let mut end = i.min(n);
            if end > start && b[end - 1] == b'\r' {
                end -= 1;
            }
            comments.push(Comment {
                span: Span::new(start, end),
                in_string: true,
                brace_depth: braces,
            });
            continue;
        }
        i += 1;
    }
    n
}

#[derive(Clone, Debug)]
struct Suppression {
    comment: Comment,
    file_level: bool,
    /// Span of the text between the parentheses.
    list: Span,
    ids: Vec<(String, bool)>,
    /// 0-based line the suppression applies to (line-level only).
    target_line: usize,
    /// Whether the comment stands alone on its line.
    own_line: bool,
    /// Set when the comment is not usable at all (malformed, misplaced).
    invalid: Option<String>,
}

fn parse(source: &SourceFile, comment: Comment) -> Option<Suppression> {
    let text = source.slice(comment.span);
    let body = text.strip_prefix("//")?;
    if body.starts_with('/') || body.starts_with('!') {
        return None; // doc comment
    }
    let lead = body.len() - body.trim_start().len();
    let rest = body.trim_start().strip_prefix("halfpixel:")?;
    let line = source.line_index(comment.span.start);
    let before = &source.text[source.line_start(line)..comment.span.start];
    let own_line = before.trim().is_empty();
    let target_line = if own_line {
        let mut t = line + 1;
        while t < source.line_count() && source.line_text(t).trim_start().starts_with("//") {
            t += 1;
        }
        t
    } else {
        line
    };
    let mut s = Suppression {
        comment,
        file_level: false,
        list: comment.span,
        ids: Vec::new(),
        target_line,
        own_line,
        invalid: None,
    };
    let after_prefix = comment.span.start + 2 + lead + "halfpixel:".len();
    let trimmed = rest.trim_start();
    let kw_start = after_prefix + (rest.len() - trimmed.len());
    let (file_level, args) = if let Some(a) = trimmed.strip_prefix("allow-file(") {
        (true, a)
    } else if let Some(a) = trimmed.strip_prefix("allow(") {
        (false, a)
    } else {
        s.invalid = Some(
            "malformed suppression comment: expected `halfpixel: allow(rule-id) reason`".into(),
        );
        return Some(s);
    };
    s.file_level = file_level;
    let Some(close) = args.find(')') else {
        s.invalid = Some("malformed suppression comment: missing `)`".into());
        return Some(s);
    };
    let list_start = kw_start + (trimmed.len() - args.len());
    s.list = Span::new(list_start, list_start + close);
    s.ids = args[..close]
        .split(',')
        .map(|id| id.trim().to_string())
        .filter(|id| !id.is_empty())
        .map(|id| (id, false))
        .collect();
    if s.ids.is_empty() {
        s.invalid = Some("malformed suppression comment: no rule id in `allow()`".into());
    } else if file_level && comment.brace_depth > 0 && !comment.in_string {
        s.invalid = Some(
            "misplaced `allow-file` suppression: it must be at the top level of the file, outside any block"
                .into(),
        );
    }
    Some(s)
}

/// Drops the diagnostics that a suppression comment silences and reports
/// suppressions that silence nothing as `unused-suppression`.
pub fn apply(
    source: &SourceFile,
    diagnostics: Vec<Diagnostic>,
    filter: &RuleFilter,
) -> Vec<Diagnostic> {
    if !source.text.contains("halfpixel:") {
        return diagnostics;
    }
    let (comments, _) = lex(&source.text);
    let mut sups: Vec<Suppression> = comments
        .into_iter()
        .filter_map(|c| parse(source, c))
        .collect();
    if sups.is_empty() {
        return diagnostics;
    }
    let mut kept = Vec::with_capacity(diagnostics.len());
    for d in diagnostics {
        if !silence(source, &mut sups, &d) {
            kept.push(d);
        }
    }
    if filter.enabled(UNUSED_SUPPRESSION) {
        let mut unused = Vec::new();
        for s in &sups {
            if let Some(d) = unused_diagnostic(source, s, filter) {
                unused.push(d);
            }
        }
        for d in unused {
            if !silence(source, &mut sups, &d) {
                kept.push(d);
            }
        }
        kept.sort_by(|a, b| (a.primary.span, a.rule).cmp(&(b.primary.span, b.rule)));
    }
    kept
}

/// Whether a suppression silences `d`; marks the ids that do as used.
fn silence(source: &SourceFile, sups: &mut [Suppression], d: &Diagnostic) -> bool {
    let first = source.line_index(d.primary.span.start);
    let last = source.line_index(d.primary.span.end.max(d.primary.span.start + 1) - 1);
    let last = last.max(first);
    let mut hit = false;
    for s in sups.iter_mut() {
        if s.invalid.is_some() {
            continue;
        }
        if !s.file_level && !(first..=last).contains(&s.target_line) {
            continue;
        }
        for (id, used) in s.ids.iter_mut() {
            if id == d.rule {
                *used = true;
                hit = true;
            }
        }
    }
    hit
}

fn unused_diagnostic(
    source: &SourceFile,
    s: &Suppression,
    filter: &RuleFilter,
) -> Option<Diagnostic> {
    if s.comment.in_string {
        return None;
    }
    let removal = removal_edit(source, s);
    if let Some(why) = &s.invalid {
        return Some(
            Diagnostic::new(
                UNUSED_SUPPRESSION,
                Level::Warning,
                why.clone(),
                s.comment.span,
            )
            .with_fix(Fix {
                message: "remove the suppression comment".into(),
                applicability: Applicability::Safe,
                edits: vec![removal],
            }),
        );
    }
    let mut reasons = Vec::new();
    let mut keep = Vec::new();
    for (id, used) in &s.ids {
        if *used {
            keep.push(id.as_str());
        } else if !is_known_rule(id) {
            reasons.push(format!("unknown rule id `{id}` in suppression"));
        } else if !filter.enabled(id) || id == UNUSED_SUPPRESSION {
            keep.push(id.as_str());
        } else if s.file_level {
            reasons.push(format!(
                "unused suppression: no `{id}` finding in this file"
            ));
        } else {
            reasons.push(format!(
                "unused suppression: no `{id}` finding on this line"
            ));
        }
    }
    if reasons.is_empty() {
        return None;
    }
    let fix = if keep.is_empty() {
        Fix {
            message: "remove the suppression comment".into(),
            applicability: Applicability::Safe,
            edits: vec![removal],
        }
    } else {
        Fix {
            message: "remove the unused rule ids".into(),
            applicability: Applicability::Safe,
            edits: vec![Edit {
                span: s.list,
                replacement: keep.join(", "),
            }],
        }
    };
    let mut d = Diagnostic::new(
        UNUSED_SUPPRESSION,
        Level::Warning,
        reasons.join("; "),
        s.comment.span,
    )
    .with_fix(fix);
    if !s.file_level && s.target_line < source.line_count() {
        let start = source.line_start(s.target_line);
        let end = start + source.line_text(s.target_line).len();
        if s.own_line && end > start {
            d = d.with_label(Span::new(start, end), "this line has no such finding");
        }
    }
    Some(d)
}

/// The edit removing a suppression comment: the whole line when the comment
/// stands alone on it, else the comment and the whitespace before it.
fn removal_edit(source: &SourceFile, s: &Suppression) -> Edit {
    let line = source.line_index(s.comment.span.start);
    let start = source.line_start(line);
    let span = if s.own_line {
        let end = if line + 1 < source.line_count() {
            source.line_start(line + 1)
        } else {
            source.text.len()
        };
        Span::new(start, end)
    } else {
        let before = &source.text[start..s.comment.span.start];
        let code_end = start + before.trim_end().len();
        Span::new(code_end, s.comment.span.end)
    };
    Edit {
        span,
        replacement: String::new(),
    }
}
