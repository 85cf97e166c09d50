//! Offset-preserving preprocessing of the naga_oil (Bevy) dialect.
//!
//! The output has exactly the byte length and line structure of the input,
//! so every span naga reports on it is a span of the user's file:
//!
//! - directive lines (`#import`, `#define_import_path`, `#ifdef`, `#ifndef`,
//!   `#if`, `#else`, `#else ifdef`, `#elif`, `#endif`, `#define`, …) are
//!   replaced by spaces (line breaks are kept);
//! - of each conditional, the branch that holds when **no shader defs are
//!   set** (only the file's own `#define`s) is kept, the others are blanked:
//!   `#ifdef X` is false, `#ifndef X` true, `#if X == 3` false, so the
//!   `#else` branch is linted;
//! - `#{NAME}` substitutions become the number `1`, right-aligned in the
//!   same width (`#{N}u` → `   1u`);
//! - `#import` directives are parsed into [`Import`]s for the resolver.

use std::collections::HashMap;

/// One imported path: `#import a::b::{c, d as e}` gives `a::b::c` and
/// `a::b::d as e`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Import {
    pub path: Vec<String>,
    pub alias: Option<String>,
}

#[derive(Clone, Debug)]
pub struct Preprocessed {
    /// Same length as the input; directives and inactive branches blanked.
    pub text: String,
    /// `#define_import_path`, when the file declares one.
    pub import_path: Option<String>,
    pub imports: Vec<Import>,
    /// Whether any naga_oil directive was seen.
    pub dialect: bool,
    /// `virtual fn` names (the keyword is blanked).
    pub virtuals: Vec<String>,
    /// `override fn a::b::f` paths (the keyword is blanked).
    pub overrides: Vec<String>,
    /// Per line of the input: a non-blank line of code inside some
    /// `#ifdef`/`#if` branch (directives themselves are not).
    pub conditional: Vec<bool>,
    /// Per line: kept in this configuration (directive lines are not).
    pub active: Vec<bool>,
}

struct Frame {
    /// The enclosing region is active.
    outer: bool,
    /// A branch of this conditional was already taken.
    taken: bool,
    /// The current branch is active.
    active: bool,
}

fn blank(line: &str, out: &mut String) {
    for c in line.chars() {
        if c == '\n' || c == '\r' {
            out.push(c);
        } else {
            for _ in 0..c.len_utf8() {
                out.push(' ');
            }
        }
    }
}

/// Replaces `#{NAME}` (and the older `#NAME`) with a right-aligned `1`.
fn substitute(line: &str, out: &mut String) {
    let mut rest = line;
    while let Some(i) = rest.find('#') {
        let after = &rest[i + 1..];
        // `##NAME##`, replaced by the host program (bevy's
        // `##TEXTURE_FORMAT##`): a storage format where a format goes.
        if let Some(name) = after.strip_prefix('#') {
            let n = name
                .bytes()
                .take_while(|b| b.is_ascii_alphanumeric() || *b == b'_')
                .count();
            if n > 0 && name[n..].starts_with("##") {
                let width = n + 4;
                let value = if name[..n].contains("FORMAT") && width >= 11 {
                    "rgba16float"
                } else {
                    "1"
                };
                out.push_str(&rest[..i]);
                out.push_str(&" ".repeat(width - value.len()));
                out.push_str(value);
                rest = &rest[i + width..];
                continue;
            }
        }
        let j = if after.starts_with('{') {
            match rest[i..].find('}') {
                Some(j) => j,
                None => break,
            }
        } else {
            let n = after
                .bytes()
                .take_while(|b| b.is_ascii_alphanumeric() || *b == b'_')
                .count();
            if n == 0 {
                out.push_str(&rest[..=i]);
                rest = &rest[i + 1..];
                continue;
            }
            n
        };
        out.push_str(&rest[..i]);
        let width = j + 1;
        for _ in 0..width - 1 {
            out.push(' ');
        }
        out.push('1');
        rest = &rest[i + width..];
    }
    out.push_str(rest);
}

fn eval_if(expr: &str, defs: &HashMap<String, String>) -> bool {
    let expr = expr.split("//").next().unwrap_or("").trim();
    let parts: Vec<&str> = expr.split_whitespace().collect();
    match parts.as_slice() {
        [name] => defs.get(*name).is_some_and(|v| v != "false" && v != "0"),
        [name, op, value] => {
            let Some(have) = defs.get(*name) else {
                return false;
            };
            let ord = match (have.parse::<i64>(), value.parse::<i64>()) {
                (Ok(a), Ok(b)) => a.cmp(&b),
                _ => have.as_str().cmp(value),
            };
            match *op {
                "==" => ord.is_eq(),
                "!=" => ord.is_ne(),
                "<" => ord.is_lt(),
                "<=" => ord.is_le(),
                ">" => ord.is_gt(),
                ">=" => ord.is_ge(),
                _ => false,
            }
        }
        _ => false,
    }
}

fn first_word(s: &str) -> &str {
    s.split(|c: char| c.is_whitespace() || c == '/')
        .next()
        .unwrap_or("")
}

/// Parses the text after `#import` (possibly several lines).
pub fn parse_imports(text: &str) -> Vec<Import> {
    let cleaned: String = text
        .lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join(" ");
    let mut out = Vec::new();
    let mut p = ImportParser {
        s: cleaned.as_bytes(),
        i: 0,
    };
    p.list(&mut Vec::new(), &mut out, false);
    out
}

struct ImportParser<'a> {
    s: &'a [u8],
    i: usize,
}

impl ImportParser<'_> {
    fn ws(&mut self) {
        while self.i < self.s.len() && self.s[self.i].is_ascii_whitespace() {
            self.i += 1;
        }
    }

    fn ident(&mut self) -> Option<String> {
        self.ws();
        let start = self.i;
        if self.i < self.s.len() && self.s[self.i] == b'"' {
            self.i += 1;
            while self.i < self.s.len() && self.s[self.i] != b'"' {
                self.i += 1;
            }
            self.i = (self.i + 1).min(self.s.len());
        } else {
            while self.i < self.s.len()
                && (self.s[self.i].is_ascii_alphanumeric() || self.s[self.i] == b'_')
            {
                self.i += 1;
            }
        }
        (self.i > start).then(|| String::from_utf8_lossy(&self.s[start..self.i]).into_owned())
    }

    /// `item (, item)*`, inside braces when `braced`.
    fn list(&mut self, prefix: &mut Vec<String>, out: &mut Vec<Import>, braced: bool) {
        loop {
            self.ws();
            if self.i >= self.s.len() {
                return;
            }
            if braced && self.s[self.i] == b'}' {
                self.i += 1;
                return;
            }
            let before = self.i;
            self.item(prefix, out);
            self.ws();
            // skip a `,`, or one byte when nothing was read
            if (self.i < self.s.len() && self.s[self.i] == b',') || self.i == before {
                self.i += 1;
            }
        }
    }

    fn item(&mut self, prefix: &mut Vec<String>, out: &mut Vec<Import>) {
        let depth = prefix.len();
        loop {
            self.ws();
            if self.i < self.s.len() && self.s[self.i] == b'{' {
                self.i += 1;
                self.list(prefix, out, true);
                prefix.truncate(depth);
                return;
            }
            let Some(seg) = self.ident() else {
                prefix.truncate(depth);
                return;
            };
            prefix.push(seg);
            if self.s[self.i..].starts_with(b"::") {
                self.i += 2;
                continue;
            }
            break;
        }
        self.ws();
        let mut alias = None;
        if self.s[self.i..].starts_with(b"as") {
            self.i += 2;
            alias = self.ident();
        }
        out.push(Import {
            path: prefix.clone(),
            alias,
        });
        prefix.truncate(depth);
    }
}

/// Which shader defs are assumed set.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Defs<'a> {
    /// None but the file's own `#define`s: `#ifdef X` is false, the `#else`
    /// branch is linted. Tried first.
    None,
    /// Every def is set: the first branch of each `#ifdef`/`#if` is linted,
    /// `#ifndef` is false. The fallback when the default configuration
    /// does not compile (shaders that only exist with a feature on).
    All,
    /// Exactly these defs are set (besides the file's own `#define`s): the
    /// configuration searched for when neither of the above compiles (see
    /// [`defs_declaring`]).
    Set(&'a std::collections::BTreeSet<String>),
}

pub fn preprocess(src: &str) -> Preprocessed {
    preprocess_with(src, Defs::None)
}

pub fn preprocess_with(src: &str, policy: Defs) -> Preprocessed {
    let all = policy == Defs::All;
    let defined = |defs: &HashMap<String, String>, name: &str| all || defs.contains_key(name);
    let test_if = |defs: &HashMap<String, String>, e: &str| all || eval_if(e, defs);
    let mut out = String::with_capacity(src.len());
    let mut defs: HashMap<String, String> = HashMap::new();
    if let Defs::Set(set) = policy {
        for d in set {
            let (name, value) = d.split_once('=').unwrap_or((d, "true"));
            defs.insert(name.to_string(), value.to_string());
        }
    }
    let mut conditional = Vec::new();
    let mut active_lines = Vec::new();
    let mut virtuals = Vec::new();
    let mut overrides = Vec::new();
    let mut stack: Vec<Frame> = Vec::new();
    let mut imports = Vec::new();
    let mut import_path = None;
    let mut dialect = false;
    let mut lines = src.split_inclusive('\n');
    while let Some(line) = lines.next() {
        let active = stack.last().is_none_or(|f| f.active);
        let t = line.trim_start();
        let is_directive = t.starts_with('#') && !t.starts_with("#{");
        conditional.push(!is_directive && !stack.is_empty() && !t.trim().is_empty());
        active_lines.push(active && !is_directive);
        let Some(directive) = t.strip_prefix('#').filter(|d| !d.starts_with('{')) else {
            if active {
                let line = strip_overridable(line, &mut virtuals, &mut overrides);
                substitute(&push_constant_as_immediate(&line), &mut out);
            } else {
                blank(line, &mut out);
            }
            continue;
        };
        dialect = true;
        blank(line, &mut out);
        let word = first_word(directive);
        let rest = directive[word.len()..].trim();
        match word {
            "ifdef" | "ifndef" | "if" => {
                let cond = match word {
                    "ifdef" => defined(&defs, first_word(rest)),
                    "ifndef" => !defined(&defs, first_word(rest)),
                    _ => test_if(&defs, rest),
                };
                stack.push(Frame {
                    outer: active,
                    taken: cond,
                    active: active && cond,
                });
            }
            "else" | "elif" => {
                if let Some(f) = stack.last_mut() {
                    let (kind, arg) = if word == "elif" {
                        ("if", rest)
                    } else {
                        let k = first_word(rest);
                        (k, rest[k.len()..].trim())
                    };
                    let cond = match kind {
                        "ifdef" => defined(&defs, first_word(arg)),
                        "ifndef" => !defined(&defs, first_word(arg)),
                        "if" => test_if(&defs, arg),
                        _ => true,
                    };
                    let now = !f.taken && cond;
                    f.active = f.outer && now;
                    f.taken |= now;
                }
            }
            "endif" => {
                stack.pop();
            }
            "define" if active => {
                let name = first_word(rest).to_string();
                let value = rest[name.len()..].trim();
                let value = value.split("//").next().unwrap_or("").trim();
                defs.insert(
                    name,
                    if value.is_empty() { "true" } else { value }.to_string(),
                );
            }
            "define_import_path" if active => {
                let p = rest.split("//").next().unwrap_or("").trim();
                if !p.is_empty() {
                    import_path = Some(p.to_string());
                }
            }
            "import" => {
                let mut text = rest.to_string();
                let open = |s: &str| s.matches('{').count() as i64 - s.matches('}').count() as i64;
                let mut depth = open(&text);
                while depth > 0 {
                    let Some(next) = lines.next() else {
                        break;
                    };
                    conditional.push(false);
                    active_lines.push(false);
                    blank(next, &mut out);
                    depth += open(next);
                    text.push('\n');
                    text.push_str(next);
                }
                if active {
                    imports.extend(parse_imports(&legacy_items(&text)));
                }
            }
            _ => {}
        }
    }
    debug_assert_eq!(out.len(), src.len());
    Preprocessed {
        text: out,
        import_path,
        imports,
        dialect: dialect || !virtuals.is_empty() || !overrides.is_empty(),
        virtuals,
        overrides,
        conditional,
        active: active_lines,
    }
}

/// `var<push_constant>`, the spelling most wgpu code still uses, is naga
/// 30's `var<immediate>`: renamed and padded with spaces inside the angle
/// brackets, so no byte moves.
fn push_constant_as_immediate(line: &str) -> std::borrow::Cow<'_, str> {
    const OLD: &str = "push_constant";
    if !line.contains(OLD) {
        return line.into();
    }
    let mut out = line.to_string();
    let mut at = 0;
    while let Some(p) = out[at..].find(OLD) {
        let s = at + p;
        let e = s + OLD.len();
        let before = out[..s].trim_end();
        let in_var = before
            .strip_suffix('<')
            .map(str::trim_end)
            .and_then(|b| b.strip_suffix("var"))
            .is_some_and(|b| !b.ends_with(|c: char| c.is_ascii_alphanumeric() || c == '_'));
        let after = out[e..].trim_start();
        if in_var && (after.starts_with('>') || after.starts_with(',')) {
            out.replace_range(s..e, "immediate    ");
        }
        at = e;
    }
    out.into()
}

/// naga_oil's `virtual fn f` and `override fn a::b::f`: the keyword is
/// blanked (same length), the names are recorded.
fn strip_overridable(
    line: &str,
    virtuals: &mut Vec<String>,
    overrides: &mut Vec<String>,
) -> String {
    let t = line.trim_start();
    let indent = line.len() - t.len();
    for (kw, list) in [("virtual", virtuals), ("override", overrides)] {
        let Some(rest) = t.strip_prefix(kw) else {
            continue;
        };
        let after = rest.trim_start();
        if rest.len() == after.len() || !after.starts_with("fn") {
            continue;
        }
        let name: String = after[2..]
            .trim_start()
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_' || *c == ':')
            .collect();
        if name.is_empty() {
            continue;
        }
        list.push(name);
        let mut s = line[..indent].to_string();
        s.push_str(&" ".repeat(kw.len()));
        s.push_str(rest);
        return s;
    }
    line.to_string()
}

/// naga_oil's older item syntax `#import a::b x, y` is `a::b::{x, y}`.
fn legacy_items(text: &str) -> String {
    let t = text.trim();
    if t.contains('{') {
        return text.to_string();
    }
    let Some((path, items)) = t.split_once(char::is_whitespace) else {
        return text.to_string();
    };
    let items = items.trim();
    if items.is_empty() || items.starts_with("as ") || items.starts_with("//") {
        return text.to_string();
    }
    format!("{path}::{{{items}}}")
}

/// Per line of `text`: the shader defs (`NAME`, or `NAME=VALUE` for
/// `#if NAME == VALUE`) that, set with no others, keep the line — for
/// covering every branch. `None` outside conditionals and on directives.
/// Branches after the first need the earlier conditions false: an
/// `#ifndef X`'s `#else` sets `X`, an `#ifdef X`'s leaves `X` unset.
pub fn line_requirements(text: &str) -> Vec<Option<Vec<String>>> {
    // Per open conditional: what its current branch needs, and what the
    // earlier branches' conditions being false needs.
    let mut stack: Vec<(Vec<String>, Vec<String>)> = Vec::new();
    let mut out = Vec::new();
    let cond = |kind: &str, arg: &str| -> (Vec<String>, Vec<String>) {
        let name = first_word(arg).to_string();
        match kind {
            "ifdef" => (vec![name], vec![]),
            "ifndef" => (vec![], vec![name]),
            "if" => {
                let expr = arg.split("//").next().unwrap_or("").trim();
                let parts: Vec<&str> = expr.split_whitespace().collect();
                let value = match parts.as_slice() {
                    [n] => return (vec![n.to_string()], vec![]),
                    [n, op, v] => {
                        let num = v.parse::<i64>().ok();
                        let v = match (*op, num) {
                            ("==" | "<=" | ">=", _) => v.to_string(),
                            ("!=" | ">", Some(k)) => (k + 1).to_string(),
                            ("<", Some(k)) => (k - 1).to_string(),
                            ("!=", None) => format!("{v}_"),
                            _ => return (vec![], vec![]),
                        };
                        format!("{n}={v}")
                    }
                    _ => return (vec![], vec![]),
                };
                (vec![value], vec![])
            }
            _ => (vec![], vec![]),
        }
    };
    for line in text.split_inclusive('\n') {
        let t = line.trim_start();
        let Some(d) = t.strip_prefix('#').filter(|d| !d.starts_with('{')) else {
            let keep = !stack.is_empty() && !t.trim().is_empty();
            out.push(keep.then(|| stack.iter().flat_map(|f| f.0.iter().cloned()).collect()));
            continue;
        };
        out.push(None);
        let word = first_word(d);
        let rest = d[word.len()..].trim();
        match word {
            "ifdef" | "ifndef" | "if" => {
                let (need, negated) = cond(word, rest);
                stack.push((need, negated));
            }
            "else" | "elif" => {
                let (kind, arg) = if word == "elif" {
                    ("if", rest)
                } else {
                    let k = first_word(rest);
                    (k, rest[k.len()..].trim())
                };
                if let Some(top) = stack.last_mut() {
                    let (need, negated) = cond(kind, arg);
                    // the earlier branches false, then this one's condition
                    let mut all = top.1.clone();
                    all.extend(need);
                    top.1.extend(negated);
                    top.0 = all;
                }
            }
            "endif" => {
                stack.pop();
            }
            _ => {}
        }
    }
    out
}

/// The defs that, set, make a conditional region of `text` declare `name`
/// (a struct member `name:`, or an item/let `const name`, `var name`,
/// `fn name`, `struct name`, `let name`): the innermost `#ifdef D` /
/// `#else ifdef D` / `#if D` around such a line, for the def search.
pub fn defs_declaring(text: &str, name: &str) -> Vec<String> {
    let mut stack: Vec<Option<String>> = Vec::new();
    let mut out: Vec<String> = Vec::new();
    for line in text.lines() {
        let t = line.trim_start();
        if let Some(d) = t.strip_prefix('#') {
            let word = first_word(d);
            let rest = d[word.len()..].trim();
            match word {
                "ifdef" | "if" => stack.push(Some(first_word(rest).to_string())),
                "ifndef" => stack.push(None),
                "else" | "elif" => {
                    let k = first_word(rest);
                    let def = match (word, k) {
                        ("elif", _) => Some(k.to_string()),
                        (_, "ifdef" | "if") => Some(first_word(rest[k.len()..].trim()).to_string()),
                        _ => None,
                    };
                    if let Some(top) = stack.last_mut() {
                        *top = def;
                    }
                }
                "endif" => {
                    stack.pop();
                }
                _ => {}
            }
            continue;
        }
        let Some(Some(def)) = stack.last() else {
            continue;
        };
        let code = t.split("//").next().unwrap_or("");
        let declares = code.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'));
        let words: Vec<&str> = declares.filter(|w| !w.is_empty()).collect();
        let var_decl = code.match_indices("var").any(|(i, _)| {
            let before = code[..i].chars().next_back();
            let mut rest = &code[i + 3..];
            if before.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_') {
                return false;
            }
            if let Some(r) = rest.trim_start().strip_prefix('<') {
                rest = r.split_once('>').map_or("", |(_, r)| r);
            }
            let r = rest.trim_start();
            r.strip_prefix(name)
                .is_some_and(|t| !t.starts_with(|c: char| c.is_ascii_alphanumeric() || c == '_'))
        });
        let hit = var_decl
            || words.windows(2).any(|w| {
                w[1] == name && matches!(w[0], "const" | "var" | "fn" | "struct" | "let" | "alias")
            })
            || {
                // a member `name: T` (possibly after attributes)
                let after_attrs = code.rsplit(')').next().unwrap_or(code).trim_start();
                after_attrs
                    .strip_prefix(name)
                    .is_some_and(|r| r.trim_start().starts_with(':'))
            };
        if hit && !def.is_empty() && !out.contains(def) {
            out.push(def.clone());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_offsets_and_picks_the_default_branch() {
        let src = "#import a::b\n#ifdef X\nfn f() {}\n#else\nfn g() {}\n#endif\nconst N = #{N}u;\n";
        let p = preprocess(src);
        assert_eq!(p.text.len(), src.len());
        assert!(p.text.contains("fn g() {}"));
        assert!(!p.text.contains("fn f"));
        assert!(p.text.contains("const N =    1u;"));
        assert_eq!(p.imports[0].path, vec!["a", "b"]);
    }

    #[test]
    fn push_constant_is_immediate_in_the_same_width() {
        let src =
            "var<push_constant> pc: P;\nvar < push_constant > q: P;\nconst push_constant = 1;\n";
        let p = preprocess(src);
        assert_eq!(p.text.len(), src.len());
        assert!(p.text.starts_with("var<immediate    > pc: P;\n"));
        assert!(p.text.contains("var < immediate     > q: P;"));
        assert!(p.text.contains("const push_constant = 1;"));
    }

    #[test]
    fn parses_nested_imports() {
        let i = parse_imports(
            "bevy_pbr::{\n mesh_view_bindings::view, forward_io::{VertexOutput as V},\n}",
        );
        assert_eq!(i.len(), 2);
        assert_eq!(i[0].path, vec!["bevy_pbr", "mesh_view_bindings", "view"]);
        assert_eq!(i[1].alias.as_deref(), Some("V"));
        let i = parse_imports("a::b as c");
        assert_eq!(i[0].path, vec!["a", "b"]);
        assert_eq!(i[0].alias.as_deref(), Some("c"));
    }
}
