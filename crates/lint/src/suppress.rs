//! Inline suppressions: `// halfpixel: allow(rule-id) reason`.
//!
//! # Syntax
//!
//! A suppression is a plain comment (`//` or `/* … */`, not a doc comment
//! `///`, `//!`, `/** */`, `/*! */`) whose text, after optional whitespace,
//! starts with `halfpixel:`:
//!
//! ```text
//! // halfpixel: allow(ID[, ID]...) [reason]
//! // halfpixel: allow-file(ID[, ID]...) [reason]
//! /* halfpixel: allow(ID[, ID]...) [reason] */
//! ```
//!
//! - `allow(...)` as a trailing comment silences those rules on the line it
//!   ends and on every line of a statement or item that ends on that line
//!   (a finding is on a line when its primary span starts, ends or passes
//!   there).
//! - `allow(...)` alone on its line silences those rules on the next line
//!   that is not itself a comment line (so several suppression comments can
//!   be stacked above one line), and on every line of a statement or item
//!   that starts there (or in the comment lines above it: doc comments and
//!   attributes belong to their item). A block comment before code on its
//!   line works the same way for that line.
//! - The statement and item extents come from the front end
//!   ([`crate::frontend::Lowered::statements`]), so a statement rustfmt
//!   wraps over several lines stays covered.
//! - `allow-file(...)` silences those rules in the whole file. It must sit at
//!   the top level of the file, outside any `{ ... }` block; anywhere else it
//!   is reported as misplaced.
//! - Rule ids are separated by commas; spaces around them are ignored. The
//!   reason is free text and optional (but recommended).
//! - The same syntax works in WGSL (and in the naga_oil dialect). Inside a
//!   Rust string literal (WGSL embedded in a raw string) a suppression still
//!   silences findings, but is never reported as unused or invalid: the
//!   linter cannot tell shader code from text.
//!
//! # `invalid-suppression`
//!
//! A `halfpixel:` comment that cannot be read — malformed (`alow(…)`, a
//! missing `)` or `:`, no rule id), a misplaced `allow-file`, or naming an
//! unknown rule id (with a "did you mean" for a near miss) — is reported as
//! `invalid-suppression`, with **no** fix: the comment says what the user
//! meant, and only the user can say it right. Findings it would have covered
//! (the whole file, for an `allow-file`) are still reported, but their fixes
//! are withheld, so `--fix` never applies the very fix the comment was
//! written to block.
//!
//! # `unused-suppression`
//!
//! A well-formed suppression of a known rule that silences nothing is
//! reported as `unused-suppression` (a warning with a safe fix that removes
//! the comment, or the whole line when the comment stands alone, or only the
//! unused ids; ids that are unknown are kept for the user to correct). It is
//! not reported when its rule is not enabled (`--select`/`--ignore`), nor
//! when `unused-suppression` itself is disabled. Both pseudo-rules can be
//! silenced like any rule (`allow-file(unused-suppression)`).

use crate::diagnostic::{Applicability, Diagnostic, Edit, Fix, Level};
use crate::rules::{self, FixAvailability, Rule, INVALID_SUPPRESSION, UNUSED_SUPPRESSION};
use crate::source::{SourceFile, Span};
use crate::RuleFilter;

/// The documentation of `unused-suppression`, shown by `halfpixel explain`.
pub const UNUSED_SUPPRESSION_DOCS: &str = "# unused-suppression

A `// halfpixel: allow(rule-id)` comment that silences nothing.

## What it does

Reports suppression comments (`// halfpixel: allow(ID) reason` on or above a
statement, `// halfpixel: allow-file(ID) reason` at the top level of a file)
of known rules that no longer silence any finding. Comments that cannot be
read (unknown rule ids, malformed, misplaced) are `invalid-suppression`.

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
still used (or unknown: those are left for you to correct). It is not
reported for rules that are not enabled by `--select`/`--ignore`, and a
suppression whose rule fired anywhere in the statement it covers is used.
`--fix` removes only suppressions that were unused in the file as it was
read, never one that fixes of other findings made unused.
";

/// The documentation of `invalid-suppression`, shown by `halfpixel explain`.
pub const INVALID_SUPPRESSION_DOCS: &str = "# invalid-suppression

A `halfpixel:` suppression comment that cannot be read.

## What it does

Reports `halfpixel:` comments that do not say what they mean:
`// halfpixel: allow(missing-half-ofset)` (an unknown rule id, with a
\"did you mean `missing-half-offset`?\"), `// halfpixel: alow(...)`, a missing
`)` or `:`, `allow()` without a rule id, and `allow-file(...)` inside a
block. While such a comment is there, the findings it would cover are still
reported, but their fixes are withheld.

## Why is this bad?

The comment was written to silence a finding and to keep `--fix` off that
code. Read wrongly, it silences nothing, and a fixer that removed it would
apply the very change it was written to block.

## Example

```rust
let u = x as f32 / w as f32; // halfpixel: allow(missing-half-ofset) grid edges
```

## Use instead

```rust
let u = x as f32 / w as f32; // halfpixel: allow(missing-half-offset) grid edges
```

## Fix safety

There is no fix: only the author knows which rule was meant. `--fix`
neither removes the comment nor applies any fix to the code it covers (the
whole file for an `allow-file`) until it is corrected.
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

/// `invalid-suppression` as a [`Rule`], for listings. Its check lives in
/// [`apply`].
pub static INVALID_SUPPRESSION_RULE: Rule = Rule {
    id: INVALID_SUPPRESSION,
    level: Level::Warning,
    fix: FixAvailability::None,
    docs: INVALID_SUPPRESSION_DOCS,
    check: no_check,
};

/// The suppression pseudo-rules, for listings.
pub fn pseudo_rules() -> [&'static Rule; 2] {
    [&UNUSED_SUPPRESSION_RULE, &INVALID_SUPPRESSION_RULE]
}

/// Every rule id a user may name: the catalogue plus the suppression
/// pseudo-rules.
pub fn is_known_rule(id: &str) -> bool {
    id == UNUSED_SUPPRESSION || id == INVALID_SUPPRESSION || rules::find(id).is_some()
}

/// The known rule id nearest to an unknown `id` (`missing_half_ofset` →
/// `missing-half-offset`), for a "did you mean"; `None` when none is close.
pub fn suggest_rule(id: &str) -> Option<&'static str> {
    let wanted = id.trim().to_ascii_lowercase().replace('_', "-");
    rules::all()
        .iter()
        .map(|r| r.id)
        .chain([UNUSED_SUPPRESSION, INVALID_SUPPRESSION])
        .map(|c| (strsim::damerau_levenshtein(&wanted, c), c))
        .filter(|&(d, c)| d <= (c.len() / 4).max(2))
        .min_by_key(|&(d, _)| d)
        .map(|(_, c)| c)
}

/// A comment found by [`lex`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Comment {
    /// From `//` to the end of the line (line ending excluded), or to the end
    /// of the enclosing string literal; for a block comment, from `/*` to
    /// after its `*/`.
    pub span: Span,
    /// A `/* … */` comment.
    pub block: bool,
    /// Inside a string literal (e.g. WGSL embedded in Rust).
    pub in_string: bool,
    /// `{` nesting depth at the comment.
    pub brace_depth: usize,
}

/// A cheap lexical scan, good enough for comments and bracket nesting: finds
/// line and block comments (nested), skips string, raw-string and char
/// literals. Comments inside string literals are reported with `in_string`.
/// Returns the comments and the deepest bracket nesting (`(`, `[`, `{`).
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
                    block: false,
                    in_string: false,
                    brace_depth: braces,
                });
                i = end;
            }
            b'/' if i + 1 < n && b[i + 1] == b'*' => {
                let start = i;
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
                comments.push(Comment {
                    span: Span::new(start, i.min(n)),
                    block: true,
                    in_string: false,
                    brace_depth: braces,
                });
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
/// string. Records `//` and `/* */` comments inside the string.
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
                block: false,
                in_string: true,
                brace_depth: braces,
            });
            continue;
        }
        if b[i] == b'/' && i + 1 < n && b[i + 1] == b'*' {
            let start = i;
            i += 2;
            while i < n && closes(i).is_none() && !(b[i] == b'*' && i + 1 < n && b[i + 1] == b'/') {
                if raw.is_none() && b[i] == b'\\' {
                    i += 1;
                }
                i += 1;
            }
            if i + 1 < n && b[i] == b'*' {
                i += 2;
            }
            comments.push(Comment {
                span: Span::new(start, i.min(n)),
                block: true,
                in_string: true,
                brace_depth: braces,
            });
            continue;
        }
        i += 1;
    }
    n
}

/// Where a line-level suppression comment sits on its line(s).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Placement {
    /// After code on its line: covers that line.
    Trailing,
    /// Alone on its line(s): covers the next code line.
    OwnLine,
    /// A block comment before code on its line: covers that line.
    Leading,
}

#[derive(Clone, Debug)]
struct RuleId {
    name: String,
    span: Span,
    used: bool,
}

#[derive(Clone, Debug)]
struct Suppression {
    comment: Comment,
    file_level: bool,
    /// Span of the text between the parentheses.
    list: Span,
    ids: Vec<RuleId>,
    placement: Placement,
    /// 0-based line the suppression is attached to (line-level only).
    target_line: usize,
    /// 0-based inclusive line ranges it covers (line-level only): the target
    /// line and the statements attached to it.
    scope: Vec<(usize, usize)>,
    /// Set when the comment is not usable at all (malformed, misplaced).
    invalid: Option<String>,
}

impl Suppression {
    /// Whether some part of the comment cannot be read: it is malformed or
    /// misplaced, or names an unknown rule.
    fn is_broken(&self) -> bool {
        self.invalid.is_some() || self.ids.iter().any(|id| !is_known_rule(&id.name))
    }

    /// Whether it covers a finding on the 0-based lines `first..=last`.
    fn covers(&self, first: usize, last: usize) -> bool {
        self.file_level || self.scope.iter().any(|&(a, b)| a <= last && first <= b)
    }

    fn covers_more_than_a_line(&self) -> bool {
        self.scope.iter().any(|&(a, b)| a != b)
    }
}

/// The 0-based line of the last byte of `span`.
fn last_line(source: &SourceFile, span: Span) -> usize {
    source.line_index(span.end.max(span.start + 1) - 1)
}

/// The line ranges a line-level suppression covers: the target line, plus
/// the statements that end on it (a trailing comment) or start on it or in
/// the comment lines just above it (a comment above code).
fn scope_of(
    source: &SourceFile,
    comment: Comment,
    placement: Placement,
    target: usize,
    statements: &[Span],
) -> Vec<(usize, usize)> {
    let mut scope = vec![(target, target)];
    if target >= source.line_count() {
        return scope;
    }
    match placement {
        Placement::Trailing => {
            for &s in statements {
                if last_line(source, s) == target {
                    scope.push((source.line_index(s.start), target));
                }
            }
        }
        Placement::OwnLine | Placement::Leading => {
            let mut first = source.line_index(comment.span.start);
            while first > 0 && source.line_text(first - 1).trim_start().starts_with("//") {
                first -= 1;
            }
            for &s in statements {
                let line = source.line_index(s.start);
                let after = placement == Placement::OwnLine || s.start >= comment.span.end;
                if (first..=target).contains(&line) && after {
                    scope.push((line, last_line(source, s)));
                }
            }
        }
    }
    scope.sort_unstable();
    scope.dedup();
    scope
}

const MALFORMED: &str = "malformed suppression comment: expected `halfpixel: allow(rule-id) reason` or `halfpixel: allow-file(rule-id) reason`";

fn parse(source: &SourceFile, comment: Comment, statements: &[Span]) -> Option<Suppression> {
    let text = source.slice(comment.span);
    let body = if comment.block {
        let inner = text.strip_prefix("/*")?;
        if inner.starts_with('!') || (inner.starts_with('*') && !inner.starts_with("*/")) {
            return None; // doc comment
        }
        inner.strip_suffix("*/").unwrap_or(inner)
    } else {
        let inner = text.strip_prefix("//")?;
        if inner.starts_with('/') || inner.starts_with('!') {
            return None; // doc comment
        }
        inner
    };
    let body_start = comment.span.start + 2;
    let trimmed = body.trim_start();
    let after_name = trimmed.strip_prefix("halfpixel")?;
    let spaced = after_name.trim_start();
    let missing_colon = !spaced.starts_with(':');
    if missing_colon && !(spaced.len() < after_name.len() && spaced.starts_with("allow")) {
        return None; // prose that mentions the tool
    }
    let rest = spaced.strip_prefix(':').unwrap_or(spaced);

    let start_line = source.line_index(comment.span.start);
    let end_line = last_line(source, comment.span);
    let line_end = |l: usize| source.line_start(l) + source.line_text(l).len();
    let before = &source.text[source.line_start(start_line)..comment.span.start];
    let after = &source.text[comment.span.end.min(line_end(end_line))..line_end(end_line)];
    let placement = if !before.trim().is_empty() {
        Placement::Trailing
    } else if after.trim().is_empty() {
        Placement::OwnLine
    } else {
        Placement::Leading
    };
    let target_line = match placement {
        Placement::Trailing => start_line,
        Placement::Leading => end_line,
        Placement::OwnLine => {
            let mut t = end_line + 1;
            while t < source.line_count() && source.line_text(t).trim_start().starts_with("//") {
                t += 1;
            }
            t
        }
    };
    let keyword: String = rest
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || *c == '-' || *c == '_')
        .collect();
    let mut s = Suppression {
        comment,
        file_level: keyword.contains("file"),
        list: comment.span,
        ids: Vec::new(),
        placement,
        target_line,
        scope: scope_of(source, comment, placement, target_line, statements),
        invalid: None,
    };
    if missing_colon {
        s.invalid = Some("malformed suppression comment: expected `:` after `halfpixel`".into());
        return Some(s);
    }
    let trimmed_rest = rest.trim_start();
    let kw_start = body_start + (body.len() - trimmed_rest.len());
    let (file_level, args) = if let Some(a) = trimmed_rest.strip_prefix("allow-file(") {
        (true, a)
    } else if let Some(a) = trimmed_rest.strip_prefix("allow(") {
        (false, a)
    } else {
        let hint = match keyword.as_str() {
            "" => String::new(),
            k => format!(" (found `{k}`)"),
        };
        s.invalid = Some(format!("{MALFORMED}{hint}"));
        return Some(s);
    };
    s.file_level = file_level;
    let Some(close) = args.find(')') else {
        s.invalid = Some("malformed suppression comment: missing `)`".into());
        return Some(s);
    };
    let list_start = kw_start + (trimmed_rest.len() - args.len());
    s.list = Span::new(list_start, list_start + close);
    let mut offset = list_start;
    for part in args[..close].split(',') {
        let name = part.trim();
        if !name.is_empty() {
            let start = offset + (part.len() - part.trim_start().len());
            s.ids.push(RuleId {
                name: name.to_string(),
                span: Span::new(start, start + name.len()),
                used: false,
            });
        }
        offset += part.len() + 1;
    }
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

/// [`apply_with`] without statement extents: a line-level suppression
/// covers its target line only.
pub fn apply(
    source: &SourceFile,
    diagnostics: Vec<Diagnostic>,
    filter: &RuleFilter,
) -> Vec<Diagnostic> {
    apply_with(source, diagnostics, filter, &[])
}

/// Drops the diagnostics that a suppression comment silences, withholds the
/// fixes of those an unreadable suppression covers, and reports unreadable
/// suppressions as `invalid-suppression` and those that silence nothing as
/// `unused-suppression`. `statements` are the byte ranges of the file's
/// statements and items ([`crate::frontend::Lowered::statements`]).
pub fn apply_with(
    source: &SourceFile,
    diagnostics: Vec<Diagnostic>,
    filter: &RuleFilter,
    statements: &[Span],
) -> Vec<Diagnostic> {
    if !source.text.contains("halfpixel") {
        return diagnostics;
    }
    let (comments, _) = lex(&source.text);
    let mut sups: Vec<Suppression> = comments
        .into_iter()
        .filter_map(|c| parse(source, c, statements))
        .collect();
    if sups.is_empty() {
        return diagnostics;
    }
    let mut kept = Vec::with_capacity(diagnostics.len());
    for mut d in diagnostics {
        if silence(source, &mut sups, &d) {
            continue;
        }
        withhold_fix(source, &sups, &mut d);
        kept.push(d);
    }
    let mut extra = Vec::new();
    if filter.enabled(INVALID_SUPPRESSION) {
        extra.extend(sups.iter().filter_map(invalid_diagnostic));
    }
    if filter.enabled(UNUSED_SUPPRESSION) {
        extra.extend(
            sups.iter()
                .filter_map(|s| unused_diagnostic(source, s, filter)),
        );
    }
    if !extra.is_empty() {
        for d in extra {
            if !silence(source, &mut sups, &d) {
                kept.push(d);
            }
        }
        kept.sort_by(|a, b| (a.primary.span, a.rule).cmp(&(b.primary.span, b.rule)));
    }
    kept
}

/// The 0-based lines a diagnostic's primary span starts and ends on.
fn lines_of(source: &SourceFile, d: &Diagnostic) -> (usize, usize) {
    let first = source.line_index(d.primary.span.start);
    (first, last_line(source, d.primary.span).max(first))
}

/// Whether a suppression silences `d`; marks the ids that do as used.
fn silence(source: &SourceFile, sups: &mut [Suppression], d: &Diagnostic) -> bool {
    let (first, last) = lines_of(source, d);
    let mut hit = false;
    for s in sups.iter_mut() {
        if s.invalid.is_some() || !s.covers(first, last) {
            continue;
        }
        for id in s.ids.iter_mut() {
            if id.name == d.rule {
                id.used = true;
                hit = true;
            }
        }
    }
    hit
}

/// Drops the fix of a finding that an unreadable suppression covers: the
/// comment was probably written to keep exactly this code as it is.
fn withhold_fix(source: &SourceFile, sups: &[Suppression], d: &mut Diagnostic) {
    if d.fix.is_none() {
        return;
    }
    let (first, last) = lines_of(source, d);
    if let Some(s) = sups.iter().find(|s| s.is_broken() && s.covers(first, last)) {
        d.fix = None;
        let line = source.line_index(s.comment.span.start) + 1;
        d.notes.push(format!(
            "no fix offered: the suppression comment on line {line} cannot be read; correct or remove it"
        ));
    }
}

fn invalid_diagnostic(s: &Suppression) -> Option<Diagnostic> {
    if s.comment.in_string {
        return None;
    }
    if let Some(why) = &s.invalid {
        return Some(Diagnostic::new(
            INVALID_SUPPRESSION,
            Level::Warning,
            why.clone(),
            s.comment.span,
        ));
    }
    let unknown: Vec<&RuleId> = s.ids.iter().filter(|id| !is_known_rule(&id.name)).collect();
    if unknown.is_empty() {
        return None;
    }
    let message = unknown
        .iter()
        .map(|id| match suggest_rule(&id.name) {
            Some(c) => format!(
                "unknown rule id `{}` in suppression; did you mean `{c}`?",
                id.name
            ),
            None => format!("unknown rule id `{}` in suppression", id.name),
        })
        .collect::<Vec<_>>()
        .join("; ");
    let mut d = Diagnostic::new(
        INVALID_SUPPRESSION,
        Level::Warning,
        message,
        unknown[0].span,
    );
    d.primary.message = "not a rule id; `halfpixel rules` lists them".into();
    for id in &unknown[1..] {
        d = d.with_label(id.span, "not a rule id");
    }
    Some(d)
}

fn unused_diagnostic(
    source: &SourceFile,
    s: &Suppression,
    filter: &RuleFilter,
) -> Option<Diagnostic> {
    if s.comment.in_string || s.invalid.is_some() {
        return None;
    }
    let mut reasons = Vec::new();
    let mut keep = Vec::new();
    let where_ = if s.file_level {
        "in this file"
    } else if s.covers_more_than_a_line() {
        "in the statement it covers"
    } else {
        "on this line"
    };
    for id in &s.ids {
        let name = id.name.as_str();
        // Unknown ids are left for the user to correct; the rules that do
        // not run, and the pseudo-rules, cannot tell whether they are used.
        let kept = id.used
            || !is_known_rule(name)
            || !filter.enabled(name)
            || name == UNUSED_SUPPRESSION
            || name == INVALID_SUPPRESSION;
        if kept {
            keep.push(name);
        } else {
            reasons.push(format!("unused suppression: no `{name}` finding {where_}"));
        }
    }
    if reasons.is_empty() {
        return None;
    }
    let fix = if keep.is_empty() {
        Fix {
            message: "remove the suppression comment".into(),
            applicability: Applicability::Safe,
            edits: vec![removal_edit(source, s)],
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
    if !s.file_level && s.placement != Placement::Trailing && s.target_line < source.line_count() {
        let start = source.line_start(s.target_line);
        let end = start + source.line_text(s.target_line).len();
        if end > start {
            d = d.with_label(Span::new(start, end), "this line has no such finding");
        }
    }
    Some(d)
}

/// The edit removing a suppression comment: the whole line(s) when the
/// comment stands alone, else the comment and the whitespace between it and
/// the code.
fn removal_edit(source: &SourceFile, s: &Suppression) -> Edit {
    let line = source.line_index(s.comment.span.start);
    let start = source.line_start(line);
    let span = match s.placement {
        Placement::OwnLine => {
            let last = last_line(source, s.comment.span);
            let end = if last + 1 < source.line_count() {
                source.line_start(last + 1)
            } else {
                source.text.len()
            };
            Span::new(start, end)
        }
        Placement::Trailing => {
            let before = &source.text[start..s.comment.span.start];
            let code_end = start + before.trim_end().len();
            Span::new(code_end, s.comment.span.end)
        }
        Placement::Leading => {
            let rest = &source.text[s.comment.span.end..];
            let ws = rest.len() - rest.trim_start_matches([' ', '\t']).len();
            Span::new(s.comment.span.start, s.comment.span.end + ws)
        }
    };
    Edit {
        span,
        replacement: String::new(),
    }
}
