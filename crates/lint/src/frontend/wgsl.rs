//! WGSL front end: naga's WGSL parser and validator, lowered into the
//! dataflow IR ([`halfpixel_flow::ir`]).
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
//! 4. [`ir::lower_module`]: each function and entry point of the user's
//!    part becomes an IR function in `Lowered::flow`.
//!
//! Configurations, in turn, until one parses: no shader defs; every def;
//! then a def set searched for (an `#ifdef D` region of the file or of a
//! module it imports that declares an identifier or struct member naga
//! missed adds `D`: fxaa's `EDGE_THRESH_MIN_LOW`, bevy's
//! `VERTEX_OUTPUT_INSTANCE_INDEX`). In each, a name naga reports undefined
//! is looked up once more among the items of whole-module imports and in
//! include files (no `#define_import_path`) next to the file, as iced and
//! vello join them at run time. naga_oil's `virtual fn` / `override fn a::f`
//! are blanked keywords (the override replaces the import; overriding a
//! function that is not virtual is reported), the older `#import a x, y`
//! is `a::{x, y}`, entry points of imported modules become plain functions.
//!
//! Once one configuration compiled, more are linted until every `#ifdef`
//! line has been ([`cover_branches`]). When none compiles, names naga finds
//! no definition for are stubbed ([`with_stubs`], `Depth::Partial`); a
//! template or test fixture that still does not compile is skipped on
//! purpose (`Depth::Skipped`); anything else is not analysed:
//! `Lowered::analysed` is false and the problem says why in one line (an
//! unresolved import, a parse error at line:column).

pub mod ir;
mod library;
pub mod preprocess;
mod statements;

use std::collections::{BTreeSet, HashMap};

pub use library::ShaderLibrary;

use halfpixel_flow::ir as flow;

use super::Lowered;
use crate::source::{Language, SourceFile, Span};
use crate::Problem;
use preprocess::Defs;

/// Lowers a `.wgsl` file on its own: `#import`s resolve against nothing.
pub fn lower(source: &SourceFile) -> Lowered {
    lower_with_library(source, &ShaderLibrary::new())
}

/// Lowers a `.wgsl` file, resolving imports against `library`.
pub fn lower_with_library(source: &SourceFile, library: &ShaderLibrary) -> Lowered {
    lower_text(&source.path, &source.text, library)
}

/// Lowers WGSL embedded in another file — for the Rust front end: the body
/// of a raw string literal `r#"…"#` holding a shader. `text` is the literal's
/// content (between the quotes), `offset_in_file` the byte offset of its
/// first byte in the `.rs` file. Every span of the result (functions,
/// parameters, values, problems, statements) is shifted into the `.rs` file. Raw strings map 1:1
/// to bytes; a non-raw literal is only correct when it has no escapes (pass
/// it only then). `#import`s resolve against `library`.
pub fn lower_embedded(text: &str, offset_in_file: usize, library: &ShaderLibrary) -> Lowered {
    let mut l = lower_text(std::path::Path::new("<embedded>"), text, library);
    for f in &mut l.flow.functions {
        let shift = |s: &mut halfpixel_flow::ir::Span| {
            *s = halfpixel_flow::ir::Span::new(s.start + offset_in_file, s.end + offset_in_file)
        };
        shift(&mut f.span);
        f.params.iter_mut().for_each(|p| shift(&mut p.span));
        f.values.iter_mut().for_each(|v| shift(&mut v.span));
    }
    for p in &mut l.problems {
        p.span = p.span.map(|s| s.shifted(offset_in_file));
    }
    for s in &mut l.statements {
        *s = s.shifted(offset_in_file);
    }
    l
}

fn missing_enable(message: &str) -> Option<&str> {
    let rest = message.strip_prefix("the `")?;
    let (ext, tail) = rest.split_once('`')?;
    tail.starts_with(" enable extension is not enabled")
        .then_some(ext)
}

/// What one attempt of a configuration says: lowered, or why not and the
/// identifier naga missed (for the fallbacks).
enum Attempt {
    Done(Box<Lowered>),
    Failed {
        problem: Problem,
        /// `no definition in scope for identifier` / `invalid field accessor`.
        missing: Option<String>,
        /// Whether `missing` is an undefined identifier (not a field).
        undefined: bool,
        module_texts: Vec<String>,
    },
}

/// One configuration: composes, parses, lowers. With `repair`, what naga's
/// front end rejects in parts is left out ([`read_atomics_as_values`],
/// [`leave_out_rejected`]) rather than failing the attempt.
fn attempt(
    path: &std::path::Path,
    text: &str,
    library: &ShaderLibrary,
    defs: Defs,
    extra: &BTreeSet<String>,
    stubs: &str,
    repair: bool,
) -> (Attempt, bool) {
    let mut composed = library::compose(library, path, text, defs, extra);
    composed.text.push_str(stubs);
    if let Some(why) = &composed.invalid {
        let problem = Problem {
            message: why.clone(),
            span: None,
        };
        let a = Attempt::Failed {
            problem,
            missing: None,
            undefined: false,
            module_texts: Vec::new(),
        };
        return (a, false);
    }
    // `enable` directives the composed module needs (a polyfill without
    // its `enable f16;`, an imported binding array) go in a prefix whose
    // length is subtracted from every span.
    let mut prefix = String::new();
    let mut left_out: Vec<String> = Vec::new();
    let mut atomics_as_values = false;
    loop {
        let full = format!("{prefix}{}", composed.text);
        match naga::front::wgsl::parse_str(&full) {
            Ok(m) => {
                let mut l = lower_parsed(&m, &full, prefix.len(), &composed, text);
                let appended = composed.text.get(composed.limit..).unwrap_or_default();
                l.context = Some(format!("{prefix}\0{appended}"));
                let mut repairs = Vec::new();
                if atomics_as_values {
                    repairs.push("atomics read as plain values".to_string());
                }
                if !left_out.is_empty() {
                    repairs.push(format!("statements left out: {}", left_out.join(", ")));
                }
                if !repairs.is_empty() {
                    let why = format!("naga rejects parts: {}", repairs.join("; "));
                    add_partial(&mut l.depth, why);
                }
                return (Attempt::Done(Box::new(l)), composed.dialect);
            }
            Err(e) => match missing_enable(e.message()) {
                Some(ext) if !prefix.contains(ext) && prefix.len() < 200 => {
                    prefix = format!("enable {ext};{prefix}");
                }
                _ if repair
                    && !atomics_as_values
                    && e.message()
                        .starts_with("atomic variables cannot be accessed directly")
                    && read_atomics_as_values(&mut composed.text) =>
                {
                    atomics_as_values = true;
                }
                _ if repair
                    && left_out.len() < MAX_LEFT_OUT
                    && leave_out_rejected(&e, &mut composed, text, prefix.len(), &mut left_out) => {
                }
                _ => {
                    let msg = e.message();
                    let quoted = msg.split('`').nth(1).map(str::to_string);
                    let undefined = msg.contains("no definition in scope for identifier");
                    let missing =
                        quoted.filter(|_| undefined || msg.contains("invalid field accessor"));
                    let problem = explain(&e, &composed, text, prefix.len());
                    let a = Attempt::Failed {
                        problem,
                        missing,
                        undefined,
                        module_texts: composed.module_texts,
                    };
                    return (a, composed.dialect);
                }
            },
        }
    }
}

/// At most this many statements of a file are left out (see
/// [`leave_out_rejected`]); a file with more is not analysed.
const MAX_LEFT_OUT: usize = 8;

/// A statement in a function body that naga's front end rejects on a
/// question of types (an atomic built-in on a pointer that is not atomic,
/// a built-in called with the wrong arguments: not a syntax error, not an
/// undefined name) is blanked in `composed` (same length), so the rest of
/// the file parses and keeps its types. Only a call statement that writes
/// nothing the analysis follows ([`writes_nothing_local`]): a declaration
/// left out would leave its names undefined, an assignment or a branch
/// left out would hide a write. Records `line:column (message)` in `left_out`; returns
/// whether it blanked anything.
fn leave_out_rejected(
    e: &naga::front::wgsl::ParseError,
    composed: &mut library::Composed,
    text: &str,
    offset: usize,
    left_out: &mut Vec<String>,
) -> bool {
    let message = e.message();
    if message.contains("no definition in scope")
        || message.contains("invalid field accessor")
        || message.starts_with("expected ")
        || message.starts_with("unexpected ")
    {
        return false;
    }
    let Some(at) = e
        .labels()
        .next()
        .and_then(|(s, _)| s.to_range())
        .map(|r| r.start.saturating_sub(offset))
    else {
        return false;
    };
    let user = &composed.text[..composed.limit];
    if at >= user.len() {
        return false;
    }
    let spans = statements::scan(user);
    let containing = |s: &Span| s.start <= at && at < s.end;
    let Some(stmt) = spans
        .iter()
        .filter(|s| containing(s))
        .min_by_key(|s| s.end - s.start)
        .copied()
    else {
        return false;
    };
    let nested = spans
        .iter()
        .any(|s| *s != stmt && s.start <= stmt.start && stmt.end <= s.end);
    if !nested || !writes_nothing_local(user, &user[stmt.start..stmt.end]) {
        return false;
    }
    let blank: String = user[stmt.start..stmt.end]
        .bytes()
        .map(|b| {
            if b == b'\n' || b == b'\r' {
                b as char
            } else {
                ' '
            }
        })
        .collect();
    composed.text.replace_range(stmt.start..stmt.end, &blank);
    let pos = SourceFile::new("", Language::Wgsl, text).line_col(stmt.start);
    left_out.push(format!("{}:{} ({message})", pos.line, pos.column));
    true
}

/// A shader that reads atomics without `atomicLoad` (older naga accepted
/// it; naga 30 rejects the whole file): every `atomic<T>` in `text` becomes
/// `T` and every `atomicLoad(` a dereference `*(`, padded with spaces to
/// the same length, so the reads parse with the type the author meant. The
/// other atomic built-ins then name a pointer that is not atomic, and their
/// statements are left out ([`leave_out_rejected`]). Returns whether
/// anything changed.
fn read_atomics_as_values(text: &mut String) -> bool {
    let mut edits: Vec<(usize, String)> = Vec::new();
    let b = text.as_bytes();
    let boundary = |i: usize| i == 0 || !ir::is_ident_byte(b[i - 1]);
    for (i, _) in text.match_indices("atomic<") {
        let Some(close) = text[i..].find('>').map(|j| i + j) else {
            continue;
        };
        let inner = text[i + "atomic<".len()..close].trim();
        if !boundary(i) || !is_plain_ident(inner) {
            continue;
        }
        let len = close + 1 - i;
        edits.push((i, format!("{inner:<len$}")));
    }
    for (i, _) in text.match_indices("atomicLoad") {
        let rest = text[i + "atomicLoad".len()..].trim_start();
        if boundary(i) && rest.starts_with('(') {
            edits.push((i, format!("{:>10}", "*")));
        }
    }
    for (i, with) in &edits {
        text.replace_range(*i..*i + with.len(), with);
    }
    !edits.is_empty()
}

/// Whether `stmt` is a call statement (`f(a, b);`) that hides no write the
/// analysis would miss once it is left out: not a declaration, assignment,
/// branch, loop or return, and every pointer it passes (`&x[i]`) is to a
/// module-scope variable (declared `var<…> x` in `user`), whose value the
/// analysis does not follow.
fn writes_nothing_local(user: &str, stmt: &str) -> bool {
    let callee: String = stmt
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
        .collect();
    let keyword = matches!(
        callee.as_str(),
        "let" | "var" | "const" | "if" | "for" | "while" | "loop" | "switch" | "return"
    );
    let Some(args) = stmt[callee.len()..].trim_start().strip_prefix('(') else {
        return false;
    };
    let mut depth = 1;
    let mut close = None;
    for (i, c) in args.char_indices() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            _ => {}
        }
        if depth == 0 {
            close = Some(i);
            break;
        }
    }
    let Some(close) = close else { return false };
    if callee.is_empty() || keyword || args[close + 1..].trim() != ";" {
        return false;
    }
    let args = &args[..close];
    args.match_indices('&').all(|(i, _)| {
        let root: String = args[i + 1..]
            .trim_start()
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        !root.is_empty()
            && user.match_indices(&root).any(|(j, _)| {
                let before = user[..j].trim_end();
                let after = user[j + root.len()..].trim_start();
                before.ends_with('>')
                    && before
                        .rfind("var<")
                        .is_some_and(|v| !before[v..].contains([';', '{', '}']))
                    && after.starts_with(':')
            })
    })
}

/// Marks a file as partially analysed for `why`, keeping what was said
/// before.
fn add_partial(depth: &mut super::Depth, why: String) {
    *depth = match std::mem::take(depth) {
        super::Depth::Full => super::Depth::Partial(why),
        super::Depth::Unvalidated(before) | super::Depth::Partial(before) => {
            super::Depth::Partial(format!("{why}; {before}"))
        }
        skipped @ super::Depth::Skipped(_) => skipped,
    };
}

/// Tries configurations in turn: no shader defs, every def, then a def set
/// searched for: each `#ifdef D` region (of the file or of a module it
/// imports) that declares an identifier or struct member naga missed adds
/// `D`. In each, a name naga reports undefined is looked up once more
/// among whole-module imports and include files next to the file (see
/// `library::Ctx::extra`). The first problem of the first configuration is
/// the one reported when none compiles. Then more configurations are
/// linted until every branch has been (see [`cover_branches`]).
fn lower_text(path: &std::path::Path, text: &str, library: &ShaderLibrary) -> Lowered {
    let mut lowered = lower_configurations(path, text, library);
    if super::wants_statements(text) {
        lowered.statements = statements::scan(text);
    }
    lowered
}

/// The statement extents [`lower_with_library`] collects for `text`.
pub(crate) fn statement_spans(text: &str) -> Vec<Span> {
    if super::wants_statements(text) {
        statements::scan(text)
    } else {
        Vec::new()
    }
}

/// The line coverage of `text` linted from one configuration when it has
/// no `#ifdef`/`#if` branch (as [`cover_branches`] finds it then).
pub(crate) fn unconditional_lines(text: &str) -> super::LineCoverage {
    let total = non_blank_lines(text);
    super::LineCoverage {
        total,
        linted: total,
        configurations: 1,
        ..Default::default()
    }
}

/// Non-blank lines, a byte-order mark counted as spaces.
fn non_blank_lines(text: &str) -> usize {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    text.lines().filter(|l| !l.trim().is_empty()).count()
}

fn lower_configurations(path: &std::path::Path, text: &str, library: &ShaderLibrary) -> Lowered {
    // A byte-order mark becomes three spaces: naga rejects it, and the
    // offsets of everything after it stay the file's offsets.
    let without_bom;
    let text = match text.strip_prefix('\u{feff}') {
        Some(rest) => {
            without_bom = format!("   {rest}");
            without_bom.as_str()
        }
        None => text,
    };
    let total = non_blank_lines(text);
    // A configuration that compiles as written beats one that compiles
    // only with parts left out.
    let first = first_configuration(path, text, library, false)
        .map(|(l, c)| (l, c, false))
        .or_else(|not_analysed| {
            first_configuration(path, text, library, true)
                .map(|(l, c)| (l, c, true))
                .map_err(|_| not_analysed)
        });
    match first {
        Ok((mut lowered, config, repair)) => {
            cover_branches(&mut lowered, path, text, library, &config, repair);
            let l = &mut lowered.lines;
            l.total = total;
            l.linted = total - (l.conditional - l.covered);
            lowered
        }
        Err(not_analysed) => {
            let mut l =
                with_stubs(path, text, library).unwrap_or_else(|| skip(path, text, *not_analysed));
            l.lines.total = total;
            if l.analysed {
                l.lines.linted = total;
            }
            l
        }
    }
}

/// A shader whose names are defined elsewhere (fragments a project joins at
/// run time, placeholders such as `CALL_EFFECTS` its host replaces): each
/// identifier naga finds no definition for is declared after the user's
/// text — a function returning `vec4<f32>` where it is called, an array of
/// them where it is indexed, a `vec4<f32>` otherwise — until the file
/// parses. The file is analysed partially: what the stubs stand for is
/// unknown, so findings that need it are missed. Names an unresolved
/// `#import` would define are not stubbed: the import is the problem.
fn with_stubs(path: &std::path::Path, text: &str, library: &ShaderLibrary) -> Option<Lowered> {
    let (blanked, placeholders) = blank_placeholders(text);
    let text = blanked.as_str();
    for defs in [Defs::None, Defs::All] {
        let mut stubs = String::new();
        let mut names: Vec<String> = placeholders.clone();
        let extra = BTreeSet::new();
        for _ in 0..12 {
            match attempt(path, text, library, defs, &extra, &stubs, true).0 {
                Attempt::Done(mut l) => {
                    if names.is_empty() {
                        return Some(*l);
                    }
                    let list: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
                    let why = format!("undefined names stubbed: {}", list.join(", "));
                    // The stubs' types are guesses: what the validator
                    // says of them is no news.
                    if let super::Depth::Unvalidated(_) = l.depth {
                        l.depth = super::Depth::Full;
                    }
                    add_partial(&mut l.depth, why);
                    return Some(*l);
                }
                // A name an unresolved import explains stays that problem:
                // the import can be fixed (`cargo fetch`, a lint root).
                Attempt::Failed {
                    missing: Some(x),
                    undefined: true,
                    module_texts,
                    problem,
                } if !names.contains(&x)
                    && is_plain_ident(&x)
                    && !problem.message.contains("unresolved import") =>
                {
                    let texts: Vec<&str> = std::iter::once(text)
                        .chain(module_texts.iter().map(String::as_str))
                        .collect();
                    stubs.push_str(&stub_for(&texts, &x));
                    names.push(x);
                }
                Attempt::Failed { .. } => break,
            }
        }
    }
    None
}

/// A line that is only an upper-case name (`CALL_EFFECTS`, `CALL_EFFECTS;`)
/// is a placeholder the host program replaces with statements: blanked
/// (same length). Returns the text and the names.
fn blank_placeholders(text: &str) -> (String, Vec<String>) {
    let mut out = String::with_capacity(text.len());
    let mut names = Vec::new();
    for line in text.split_inclusive('\n') {
        let code = line.split("//").next().unwrap_or("").trim();
        let name = code.strip_suffix(';').unwrap_or(code).trim_end();
        let placeholder = name.len() > 1
            && name.starts_with(|c: char| c.is_ascii_uppercase())
            && name
                .chars()
                .all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == '_');
        if placeholder {
            names.push(name.to_string());
            let (body, end) = match line.find(['\r', '\n']) {
                Some(i) => line.split_at(i),
                None => (line, ""),
            };
            out.push_str(&" ".repeat(body.len()));
            out.push_str(end);
        } else {
            out.push_str(line);
        }
    }
    (out, names)
}

fn is_plain_ident(s: &str) -> bool {
    s.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_')
        && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// A declaration of `name` that fits its uses in `texts` (the file and
/// the modules it imports): a function where it is called; else a value,
/// an array of 4 where it is indexed, of a struct with a `vec4<f32>`
/// member for each member read (`mesh.model`, `m[i].world_from_local`),
/// else of `vec4<f32>` (whose swizzles `.xy` need nothing).
fn stub_for(texts: &[&str], name: &str) -> String {
    let is_ident = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let mut called = false;
    let mut indexed = false;
    let mut members: Vec<String> = Vec::new();
    for text in texts {
        let b = text.as_bytes();
        for (i, _) in text.match_indices(name) {
            let e = i + name.len();
            if (i > 0 && is_ident(b[i - 1])) || (e < b.len() && is_ident(b[e])) {
                continue;
            }
            if i > 0 && b[i - 1] == b'.' {
                continue;
            }
            let mut rest = text[e..].trim_start();
            if rest.starts_with('(') {
                called = true;
                continue;
            }
            if let Some(r) = rest.strip_prefix('[') {
                indexed = true;
                rest = r.split_once(']').map_or("", |(_, r)| r).trim_start();
            }
            if let Some(r) = rest.strip_prefix('.') {
                let m: String = r
                    .trim_start()
                    .bytes()
                    .take_while(|c| is_ident(*c))
                    .map(char::from)
                    .collect();
                let swizzle = !m.is_empty()
                    && m.len() <= 4
                    && (m.chars().all(|c| "xyzw".contains(c))
                        || m.chars().all(|c| "rgba".contains(c)));
                if !m.is_empty() && !swizzle && !members.contains(&m) {
                    members.push(m);
                }
            }
        }
    }
    if called {
        return format!("\nfn {name}() -> vec4<f32> {{ return vec4<f32>(); }}\n");
    }
    let mut out = String::from("\n");
    let mut ty = "vec4<f32>".to_string();
    if !members.is_empty() {
        ty = format!("halfpixel_stub_{name}");
        let fields: Vec<String> = members.iter().map(|m| format!("{m}: vec4<f32>")).collect();
        out.push_str(&format!("struct {ty} {{ {} }}\n", fields.join(", ")));
    }
    if indexed {
        ty = format!("array<{ty}, 4>");
    }
    out.push_str(&format!("var<private> {name}: {ty};\n"));
    out
}

/// A shader naga rejects whatever the configuration: a template (`{{type}}`,
/// `{% if %}`) or a test fixture (under a `tests`/`fixtures` folder) is
/// skipped on purpose, once, with the reason — not an error, since no
/// compiler ever sees it as it is ([`super::Depth::Skipped`]); anything else
/// stays a problem.
fn skip(path: &std::path::Path, text: &str, mut not_analysed: Lowered) -> Lowered {
    let why = not_analysed
        .problems
        .first()
        .map(|p| match p.span {
            Some(s) => {
                let at = SourceFile::new("", Language::Wgsl, text).line_col(s.start);
                let msg = p
                    .message
                    .trim_end_matches(&format!(" at {}:{}", at.line, at.column));
                format!("{}:{}: {msg}", at.line, at.column)
            }
            None => p.message.clone(),
        })
        .unwrap_or_else(|| "naga rejects it".into());
    let template = (text.contains("{{") && text.contains("}}")) || text.contains("{%");
    let fixture = path.components().any(|c| {
        let c = c.as_os_str().to_string_lossy().to_ascii_lowercase();
        matches!(
            c.as_str(),
            "tests" | "test" | "testdata" | "test-data" | "fixtures" | "fixture" | "snapshots"
        )
    });
    let reason = if template {
        format!("a shader template, not WGSL until it is filled in ({why})")
    } else if fixture {
        format!("a test fixture that naga rejects ({why})")
    } else {
        return not_analysed;
    };
    not_analysed.problems.clear();
    not_analysed.depth = super::Depth::Skipped(reason);
    not_analysed
}

/// The shader defs of a configuration that compiled.
enum Config {
    None,
    All,
    Set(BTreeSet<String>),
}

impl Config {
    fn defs(&self) -> Defs<'_> {
        match self {
            Config::None => Defs::None,
            Config::All => Defs::All,
            Config::Set(s) => Defs::Set(s),
        }
    }
}

fn first_configuration(
    path: &std::path::Path,
    text: &str,
    library: &ShaderLibrary,
    repair: bool,
) -> Result<(Lowered, Config), Box<Lowered>> {
    let mut first_error: Option<Problem> = None;
    let not_analysed = |p: Option<Problem>| {
        Box::new(Lowered {
            problems: p.into_iter().collect(),
            analysed: false,
            ..Default::default()
        })
    };
    let mut dialect = false;
    for defs in [Defs::None, Defs::All] {
        let mut extra = BTreeSet::new();
        for _ in 0..8 {
            let (a, d) = attempt(path, text, library, defs, &extra, "", repair);
            dialect |= d;
            match a {
                Attempt::Done(l) => {
                    let config = match defs {
                        Defs::All => Config::All,
                        _ => Config::None,
                    };
                    return Ok((*l, config));
                }
                Attempt::Failed {
                    problem,
                    missing,
                    undefined,
                    ..
                } => {
                    if problem.message.contains("is not a `virtual fn`") {
                        return Err(not_analysed(Some(problem)));
                    }
                    match missing {
                        Some(x) if undefined && extra.insert(x.clone()) => {
                            first_error.get_or_insert(problem);
                        }
                        _ => {
                            first_error.get_or_insert(problem);
                            break;
                        }
                    }
                }
            }
        }
        if !dialect {
            return Err(not_analysed(first_error));
        }
    }
    match search_defs(path, text, library, BTreeSet::new(), repair) {
        Some((l, set)) => Ok((l, Config::Set(set))),
        None => Err(not_analysed(first_error)),
    }
}

/// The def search, from `set`: while naga misses a name that an `#ifdef D`
/// region (of the file or of a module it imports) declares, `D` is added,
/// in place of a def added earlier for a name `D` declares as well.
/// Returns the lowered configuration and the defs it ended with.
fn search_defs(
    path: &std::path::Path,
    text: &str,
    library: &ShaderLibrary,
    mut set: BTreeSet<String>,
    repair: bool,
) -> Option<(Lowered, BTreeSet<String>)> {
    let mut extra = BTreeSet::new();
    let mut added: Vec<(String, String)> = Vec::new();
    let mut dropped: BTreeSet<String> = BTreeSet::new();
    for _ in 0..16 {
        let (a, _) = attempt(path, text, library, Defs::Set(&set), &extra, "", repair);
        let (missing, undefined, module_texts) = match a {
            Attempt::Done(l) => return Some((*l, set)),
            Attempt::Failed {
                missing,
                undefined,
                module_texts,
                ..
            } => (missing, undefined, module_texts),
        };
        let x = missing?;
        let name = x.rsplit("__").next().unwrap_or(&x).to_string();
        let texts: Vec<&str> = std::iter::once(text)
            .chain(module_texts.iter().map(String::as_str))
            .collect();
        let declaring = |name: &str| -> Vec<String> {
            texts
                .iter()
                .flat_map(|t| preprocess::defs_declaring(t, name))
                .collect()
        };
        let def = declaring(&name)
            .into_iter()
            .find(|d| !set.contains(d) && !dropped.contains(d));
        match def {
            Some(d) => {
                // A def added earlier for a name `d` declares too was one
                // of its alternatives (bevy's meshlet passes each declare
                // the same bindings): `d` replaces it.
                added.retain(|(earlier, why): &(String, String)| {
                    let replaced = declaring(why).contains(&d);
                    if replaced {
                        set.remove(earlier);
                        dropped.insert(earlier.clone());
                    }
                    !replaced
                });
                set.insert(d.clone());
                added.push((d, name));
            }
            None if undefined && extra.insert(x) => {}
            None => return None,
        }
    }
    None
}

/// At most this many configurations are linted per file besides the first
/// (bevy's largest shaders have dozens of defs).
const MAX_CONFIGURATIONS: usize = 24;

/// Lints more configurations of shader defs until every line of every
/// `#ifdef`/`#if` branch has been linted once (or no configuration that
/// keeps it compiles): for the first line no configuration so far kept, the
/// defs its enclosing branches need (with the def search when naga misses
/// a name). Functions that bring nothing new (every value's span already
/// lowered, no call of a function that does) are dropped ([`merge_flow`]); findings on shared lines are the same
/// findings, de-duplicated by [`crate::lint_with`].
fn cover_branches(
    lowered: &mut Lowered,
    path: &std::path::Path,
    text: &str,
    library: &ShaderLibrary,
    first: &Config,
    repair: bool,
) {
    let pre = preprocess::preprocess_with(text, first.defs());
    let conditional = pre.conditional;
    let mut covered: Vec<bool> = pre
        .active
        .iter()
        .zip(&conditional)
        .map(|(a, c)| *a && *c)
        .collect();
    lowered.lines = super::LineCoverage {
        conditional: conditional.iter().filter(|c| **c).count(),
        configurations: 1,
        ..Default::default()
    };
    lowered.lines.first = covered.iter().filter(|c| **c).count();
    if lowered.lines.conditional > 0 {
        let requirements = preprocess::line_requirements(text);
        let mut tried: BTreeSet<BTreeSet<String>> = BTreeSet::new();
        if let Config::Set(s) = first {
            tried.insert(s.clone());
        }
        let mut attempts = 0;
        for line in 0..conditional.len() {
            if !conditional[line] || covered[line] || attempts == MAX_CONFIGURATIONS {
                continue;
            }
            let Some(Some(need)) = requirements.get(line) else {
                continue;
            };
            let set: BTreeSet<String> = need.iter().cloned().collect();
            if !tried.insert(set.clone()) {
                continue;
            }
            attempts += 1;
            let Some((more, set)) = search_defs(path, text, library, set, repair) else {
                continue;
            };
            let active = preprocess::preprocess_with(text, Defs::Set(&set)).active;
            if !active.get(line).copied().unwrap_or(false) {
                continue;
            }
            tried.insert(set);
            for (c, a) in covered.iter_mut().zip(active.iter().zip(&conditional)) {
                *c |= *a.0 && *a.1;
            }
            lowered.lines.configurations += 1;
            lowered.context = None;
            lowered.invalid_shaders += more.invalid_shaders;
            merge_flow(&mut lowered.flow, more.flow);
        }
    }
    lowered.lines.covered = covered.iter().filter(|c| **c).count();
}

/// Adds the functions of another configuration that lower something new:
/// a function of another configuration is added when it has a value at a span the same-named functions lack,
/// or calls a function that is added; its calls of the other
/// configuration's functions go to the added copy, or else to the function
/// of that name already there.
fn merge_flow(flow: &mut flow::Module, more: flow::Module) {
    use std::collections::HashSet;
    let mut seen: HashMap<String, Vec<HashSet<flow::Span>>> = HashMap::new();
    for f in &flow.functions {
        seen.entry(f.name.clone())
            .or_default()
            .push(f.values.iter().map(|v| v.span).collect());
    }
    let by_name: HashMap<String, usize> = flow
        .functions
        .iter()
        .enumerate()
        .rev()
        .map(|(i, f)| (f.name.clone(), i))
        .collect();
    let names: Vec<String> = more.functions.iter().map(|f| f.name.clone()).collect();
    let base = flow.functions.len();
    let mut known: Vec<bool> = more
        .functions
        .iter()
        .map(|f| {
            seen.get(&f.name).is_some_and(|sets| {
                sets.iter()
                    .any(|s| f.values.iter().all(|v| s.contains(&v.span)))
            })
        })
        .collect();
    // A caller of an added function is added too: what it passes is what
    // the added copy's parameters get.
    let calls: Vec<Vec<usize>> = more
        .functions
        .iter()
        .map(|f| {
            f.values
                .iter()
                .filter_map(|v| match v.op {
                    flow::Op::Call(flow::Callee::Local(id), _) => Some(id),
                    _ => None,
                })
                .collect()
        })
        .collect();
    let mut changed = true;
    while changed {
        changed = false;
        for i in 0..known.len() {
            if known[i] && calls[i].iter().any(|&c| known.get(c) == Some(&false)) {
                known[i] = false;
                changed = true;
            }
        }
    }
    let mut ids = HashMap::new();
    let mut added = Vec::new();
    for (i, f) in more.functions.into_iter().enumerate() {
        if !known[i] {
            ids.insert(i, base + added.len());
            added.push(f);
        }
    }
    for f in &mut added {
        for v in &mut f.values {
            if let flow::Op::Call(callee, _) = &mut v.op {
                if let flow::Callee::Local(id) = *callee {
                    *callee = match ids.get(&id).or_else(|| by_name.get(&names[id])) {
                        Some(&t) => flow::Callee::Local(t),
                        None => flow::Callee::Path(names[id].clone()),
                    };
                }
            }
        }
    }
    flow.functions.extend(added);
}

/// The import path (`bevy_pbr::utils::sample_disk`) of each function the
/// resolver appended from a module with a `#define_import_path`, by its
/// name in the composed module (canonical, or the copy under the name the
/// file writes).
fn import_paths(
    module: &naga::Module,
    offset: usize,
    composed: &library::Composed,
) -> HashMap<String, String> {
    let mut out = HashMap::new();
    for (h, fun) in module.functions.iter() {
        let Some(name) = &fun.name else {
            continue;
        };
        let start = module.functions.get_span(h).to_range().or_else(|| {
            fun.expressions
                .iter()
                .find_map(|(e, _)| fun.expressions.get_span(e).to_range())
        });
        let Some(at) = start.and_then(|r| r.start.checked_sub(offset)) else {
            continue;
        };
        if at < composed.limit {
            continue;
        }
        let found = composed
            .appended
            .iter()
            .find(|(range, key, _)| range.contains(&at) && !key.starts_with("file:"));
        if let Some((_, key, item)) = found {
            out.insert(name.clone(), format!("{key}::{item}"));
        }
    }
    out
}

fn lower_parsed(
    module: &naga::Module,
    full: &str,
    offset: usize,
    composed: &library::Composed,
    text: &str,
) -> Lowered {
    use naga::valid::{Capabilities, ValidationFlags, Validator};
    let validated = Validator::new(ValidationFlags::all(), Capabilities::all()).validate(module);
    let invalid_shaders = usize::from(validated.is_err());
    // Bindings that collide (two `#ifdef` branches' resources at one
    // slot, as a def set the search chose may join) say nothing of types:
    // without that check the validator still types every expression.
    let relaxed = ValidationFlags::all() - ValidationFlags::BINDINGS;
    let validated = match validated {
        Ok(info) => Ok(info),
        Err(_) => Validator::new(relaxed, Capabilities::all()).validate(module),
    };
    let (info, depth) = match validated {
        Ok(info) => (Some(info), super::Depth::Full),
        Err(e) => (None, super::Depth::Unvalidated(rejection(&e, offset, text))),
    };
    let limit = composed.limit;
    let flow = ir::lower_module(
        module,
        info.as_ref(),
        full,
        offset,
        offset + limit,
        &import_paths(module, offset, composed),
    );
    Lowered {
        problems: Vec::new(),
        analysed: true,
        invalid_shaders,
        depth,
        flow,
        ..Default::default()
    }
}

/// One line for what naga's validator rejects: where (the innermost span
/// naga gives, when it is in the user's `text`) and the chain of causes,
/// innermost last.
fn rejection(
    e: &naga::WithSpan<naga::valid::ValidationError>,
    offset: usize,
    text: &str,
) -> String {
    let mut causes = vec![e.as_inner().to_string()];
    let mut source = std::error::Error::source(e.as_inner());
    while let Some(s) = source {
        causes.push(s.to_string());
        source = s.source();
    }
    causes.dedup();
    let at = e
        .spans()
        .filter_map(|(s, _)| s.to_range())
        .map(|r| r.start.saturating_sub(offset))
        .filter(|&start| start < text.len())
        .last()
        .map(|start| {
            let p = SourceFile::new("", Language::Wgsl, text).line_col(start);
            format!("{}:{}: ", p.line, p.column)
        })
        .unwrap_or_default();
    format!("naga's validator rejects it: {at}{}", causes.join(": "))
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
            let at = SourceFile::new("", Language::Wgsl, text).line_col(r.start);
            let (line, col) = (at.line, at.column);
            let what = &composed.text[r.clone()];
            let unresolved = composed
                .unresolved
                .iter()
                .find(|u| u.ends_with(&what.replace("__", "::")) || u.ends_with(what));
            let hint = composed
                .hint
                .as_ref()
                .map(|h| format!("; {h}"))
                .unwrap_or_default();
            let message = match unresolved {
                Some(u) if message.contains("no definition in scope") => {
                    format!("unresolved import `{u}` (used at {line}:{col}){hint}")
                }
                _ if message.contains("no definition in scope")
                    && !composed.unresolved.is_empty() =>
                {
                    format!(
                        "undefined identifier `{}` at {line}:{col} (unresolved imports: {}){hint}",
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
