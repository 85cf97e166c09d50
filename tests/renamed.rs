//! How much the findings rest on names: every Rust case of the rule corpus
//! is linted again with each name the file chooses (locals, parameters,
//! free functions, constants, its structs' fields) renamed to a neutral
//! one (`zq0`, `zq1`, …; lines kept; methods, paths and attributes are the
//! API's and stay), and the findings are compared by line and rule. What
//! is lost (with whether it had a safe fix) and what appears is recorded
//! in `tests/renamed.txt`, blessed with `HALFPIXEL_BLESS=1`: a change that
//! makes findings depend on names, or frees them from names, shows in
//! review. The last line is the figure the README quotes.

use halfpixel::diagnostic::Applicability;
use halfpixel::source::{Language, SourceFile};
use halfpixel::{lint, RuleFilter};
use proc_macro2::{Delimiter, Spacing, TokenStream, TokenTree};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use syn::visit::Visit;

/// The names a file chooses: bound by patterns (locals, parameters,
/// closure and loop variables), free functions, constants and statics, and
/// the fields of its own structs. Methods are left alone: their names are
/// what the API table reads on library types.
#[derive(Default)]
struct Chosen {
    values: BTreeSet<String>,
    fields: BTreeSet<String>,
}

impl<'a> Visit<'a> for Chosen {
    fn visit_pat_ident(&mut self, p: &'a syn::PatIdent) {
        self.values.insert(p.ident.to_string());
        syn::visit::visit_pat_ident(self, p);
    }
    fn visit_item_fn(&mut self, f: &'a syn::ItemFn) {
        self.values.insert(f.sig.ident.to_string());
        syn::visit::visit_item_fn(self, f);
    }
    fn visit_item_const(&mut self, c: &'a syn::ItemConst) {
        self.values.insert(c.ident.to_string());
        syn::visit::visit_item_const(self, c);
    }
    fn visit_item_static(&mut self, s: &'a syn::ItemStatic) {
        self.values.insert(s.ident.to_string());
        syn::visit::visit_item_static(self, s);
    }
    fn visit_item_struct(&mut self, s: &'a syn::ItemStruct) {
        for f in &s.fields {
            if let Some(i) = &f.ident {
                self.fields.insert(i.to_string());
            }
        }
        syn::visit::visit_item_struct(self, s);
    }
}

/// Where an identifier token stands, as far as renaming cares.
#[derive(Clone, Copy, PartialEq)]
enum Place {
    /// `a.name(` or `a.name::<`: a method, left alone.
    Method,
    /// `a.name`, `Struct { name: … }`, `Struct { name, … }`: a field.
    Field,
    /// `name::…` or `…::name`: a path segment, left alone.
    Path,
    /// Anything else: a value.
    Value,
}

struct Token {
    start: proc_macro2::LineColumn,
    end: proc_macro2::LineColumn,
    name: String,
    place: Place,
}

fn is_punct(t: Option<&TokenTree>, c: char) -> bool {
    matches!(t, Some(TokenTree::Punct(p)) if p.as_char() == c)
}

fn is_path_sep(a: Option<&TokenTree>, b: Option<&TokenTree>) -> bool {
    matches!((a, b), (Some(TokenTree::Punct(p)), Some(TokenTree::Punct(q)))
        if p.as_char() == ':' && p.spacing() == Spacing::Joint && q.as_char() == ':')
}

fn tokens(stream: TokenStream, in_braces: bool, out: &mut Vec<Token>) {
    let trees: Vec<TokenTree> = stream.into_iter().collect();
    for (i, t) in trees.iter().enumerate() {
        match t {
            // An attribute's words are the API's (`#[spirv(frag_coord)]`).
            TokenTree::Group(g)
                if g.delimiter() == Delimiter::Bracket
                    && (is_punct(i.checked_sub(1).map(|j| &trees[j]), '#')
                        || is_punct(i.checked_sub(2).map(|j| &trees[j]), '#')) => {}
            TokenTree::Group(g) => {
                tokens(g.stream(), g.delimiter() == Delimiter::Brace, out);
            }
            TokenTree::Ident(id) => {
                let before = |k: usize| i.checked_sub(k).map(|j| &trees[j]);
                let after = |k: usize| trees.get(i + k);
                let dot_before = is_punct(before(1), '.') && !is_punct(before(2), '.');
                let place = if dot_before
                    && (matches!(after(1), Some(TokenTree::Group(g)) if g.delimiter() == Delimiter::Parenthesis)
                        || is_path_sep(after(1), after(2)))
                {
                    Place::Method
                } else if is_path_sep(after(1), after(2)) || is_path_sep(before(2), before(1)) {
                    Place::Path
                } else if dot_before
                    || in_braces
                        && (i == 0 || is_punct(before(1), ','))
                        && (is_punct(after(1), ',')
                            || after(1).is_none()
                            || (is_punct(after(1), ':') && !is_path_sep(after(1), after(2))))
                {
                    Place::Field
                } else {
                    Place::Value
                };
                let span = id.span();
                out.push(Token {
                    start: span.start(),
                    end: span.end(),
                    name: id.to_string(),
                    place,
                });
            }
            _ => {}
        }
    }
}

/// `text` with every chosen name renamed, lines and their order kept.
fn renamed(text: &str) -> String {
    let file = syn::parse_file(text).expect("corpus case parses");
    let mut chosen = Chosen::default();
    chosen.visit_file(&file);
    let mut toks = Vec::new();
    tokens(text.parse().expect("corpus case lexes"), false, &mut toks);
    // A name that is also a field of a type the file does not declare
    // (`v.x` on a glam vector, `UVec2 { x, y }`) keeps its name everywhere.
    let mut keep: BTreeSet<&str> = BTreeSet::new();
    for t in &toks {
        if t.place == Place::Field && !chosen.fields.contains(&t.name) {
            keep.insert(&t.name);
        }
    }
    let mut new_names: BTreeMap<&str, String> = BTreeMap::new();
    for name in chosen.values.iter().chain(&chosen.fields) {
        if name != "self" && name != "_" && !keep.contains(name.as_str()) {
            let n = new_names.len();
            new_names.entry(name).or_insert_with(|| format!("zq{n}"));
        }
    }
    let line_starts: Vec<usize> = std::iter::once(0)
        .chain(text.match_indices('\n').map(|(i, _)| i + 1))
        .collect();
    let offset = |lc: proc_macro2::LineColumn| {
        let line = &text[line_starts[lc.line - 1]..];
        line_starts[lc.line - 1]
            + line
                .char_indices()
                .nth(lc.column)
                .map_or(line.len(), |(i, _)| i)
    };
    let mut out = text.to_string();
    for t in toks.iter().rev() {
        let rename = match t.place {
            Place::Method | Place::Path => false,
            Place::Field => chosen.fields.contains(&t.name),
            Place::Value => chosen.values.contains(&t.name) || chosen.fields.contains(&t.name),
        };
        if let Some(new) = new_names.get(t.name.as_str()).filter(|_| rename) {
            out.replace_range(offset(t.start)..offset(t.end), new);
        }
    }
    out
}

#[derive(Clone, PartialEq, Eq, PartialOrd, Ord)]
struct Finding {
    line: usize,
    rule: &'static str,
    safe_fix: bool,
}

fn findings(path: &Path, text: &str) -> Vec<Finding> {
    let source = SourceFile::new(path, Language::Rust, text);
    let report = lint(&source, &RuleFilter::default());
    assert!(
        report.problems.is_empty(),
        "{}: {:?}\n{text}",
        path.display(),
        report.problems
    );
    let mut out: Vec<Finding> = report
        .diagnostics
        .iter()
        .map(|d| Finding {
            line: source.line_col(d.primary.span.start).line,
            rule: d.rule,
            safe_fix: d
                .fix
                .as_ref()
                .is_some_and(|f| f.applicability == Applicability::Safe),
        })
        .collect();
    out.sort();
    out.dedup();
    out
}

fn cases() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("rules");
    let mut out: Vec<PathBuf> = walkdir::WalkDir::new(&root)
        .into_iter()
        .filter_map(Result::ok)
        .map(|e| e.into_path())
        .filter(|p| {
            let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
            (name.starts_with("bad_") || name.starts_with("good_"))
                && name.ends_with(".rs")
                && !name.contains(".fixed.")
        })
        .collect();
    out.sort();
    out
}

#[test]
fn names_are_weak_priors() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut record = String::new();
    let (mut kept, mut total) = (0, 0);
    for path in cases() {
        let text = std::fs::read_to_string(&path).unwrap();
        let rel = path.strip_prefix(root).unwrap().display().to_string();
        let before = findings(&path, &text);
        let after_text = renamed(&text);
        let after = findings(&path, &after_text);
        let same = |a: &Finding, b: &Finding| a.line == b.line && a.rule == b.rule;
        total += before.len();
        for f in &before {
            if after.iter().any(|g| same(f, g)) {
                kept += 1;
            } else {
                let fix = if f.safe_fix {
                    "safe fix"
                } else {
                    "no safe fix"
                };
                record.push_str(&format!("{rel}:{} {} lost ({fix})\n", f.line, f.rule));
            }
        }
        for g in &after {
            if !before.iter().any(|f| same(f, g)) {
                record.push_str(&format!("{rel}:{} {} gained\n", g.line, g.rule));
            }
        }
    }
    record.push_str(&format!(
        "{kept} of {total} findings kept with every chosen name renamed\n"
    ));
    let snapshot = root.join("tests/renamed.txt");
    if std::env::var_os("HALFPIXEL_BLESS").is_some() {
        std::fs::write(&snapshot, &record).unwrap();
    } else {
        let want = std::fs::read_to_string(&snapshot).unwrap_or_default();
        assert_eq!(
            want, record,
            "findings that depend on names changed; bless with HALFPIXEL_BLESS=1 after reading the diff"
        );
    }
}

#[test]
fn renaming_keeps_lines_and_library_names() {
    let text = "use glam::Vec2;
pub fn f(img: &image::GrayImage, width: u32) -> Vec2 {
    let v = Vec2::new(1.0, 2.0);
    let n = img.width();
    let s = S { width, h: 1 };
    Vec2 { x: v.x, y: s.h as f32 } * (n + width) as f32
}
struct S { width: u32, h: u32 }
";
    let out = renamed(text);
    assert_eq!(out.lines().count(), text.lines().count());
    assert!(out.contains(".width()"), "{out}");
    assert!(out.contains("x: zq") && out.contains(".x,"), "{out}");
    assert!(out.contains("Vec2::new"), "{out}");
    assert!(!out.contains("width:"), "{out}");
    assert!(!out.contains("let n"), "{out}");
    syn::parse_file(&out).unwrap();
}
