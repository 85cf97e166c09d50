//! Resolving naga_oil `#import`s against a [`ShaderLibrary`].
//!
//! The user's file keeps its bytes: its qualified paths `a::b::c` become the
//! same-length identifiers `a__b__c`. Every imported item it needs
//! (transitively) is appended *after* the file's text, renamed to a
//! canonical `module__path__item` (vello-style includes of a file without
//! `#define_import_path` keep plain names), plus an `alias`/`const`/copy
//! under the name the user's file writes. Spans below the file's length are
//! the user's; functions from the appended part are not lowered.

use std::cell::RefCell;
use std::collections::{BTreeSet, HashMap, HashSet, VecDeque};
use std::path::{Path, PathBuf};
use std::sync::Arc as Rc;

use super::preprocess::{preprocess_with, Defs, Import, Preprocessed};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum ItemKind {
    Fn,
    Struct,
    Const,
    Var,
    Override,
    Alias,
}

#[derive(Clone, Debug)]
struct Item {
    name: String,
    kind: ItemKind,
    start: usize,
    end: usize,
}

#[derive(Clone, Debug)]
struct LibModule {
    path: PathBuf,
    /// Preprocessed with [`Defs::None`] and [`Defs::All`].
    pres: [Pre; 2],
    /// The raw text, for other configurations and the def search.
    text: String,
    /// A file without `#define_import_path`, imported by its file stem
    /// (vello's `#import config`): a textual include with plain names.
    include: bool,
}

/// Every shader module of a tree, by `#define_import_path` (and, for files
/// without one, by file stem), for resolving `#import`s.
#[derive(Clone, Debug, Default)]
pub struct ShaderLibrary {
    /// Several files may declare the same path (naga_oil's examples copy
    /// bevy's): the one nearest to the importing file wins.
    modules: HashMap<String, Vec<LibModule>>,
    by_stem: HashMap<String, Vec<String>>,
    /// Said after an unresolved import (why the library may lack it).
    unresolved_hint: Option<String>,
}

impl ShaderLibrary {
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds one `.wgsl`/`.wesl` file.
    pub fn add(&mut self, path: impl Into<PathBuf>, text: &str) {
        let path = path.into();
        let pres = [Defs::None, Defs::All].map(|d| {
            let pre = preprocess_with(text, d);
            let items = scan_items(&pre.text);
            Rc::new((pre, items))
        });
        let pre = &pres[0].0;
        let (key, include) = match &pre.import_path {
            Some(p) => (p.clone(), false),
            None => (format!("file:{}", path.display()), true),
        };
        if include {
            if let Some(stem) = path.file_stem().and_then(|s| s.to_str()) {
                self.by_stem
                    .entry(stem.to_string())
                    .or_default()
                    .push(key.clone());
            }
        }
        self.modules.entry(key).or_default().push(LibModule {
            path,
            pres,
            text: text.to_string(),
            include,
        });
    }

    /// Reads every `.wgsl`/`.wesl` file under `roots` (unreadable files are
    /// skipped; the linter reports them on its own).
    pub fn from_paths<P: AsRef<Path>>(roots: &[P]) -> Self {
        let mut lib = Self::new();
        for root in roots {
            for entry in walkdir::WalkDir::new(root)
                .into_iter()
                .filter_entry(|e| {
                    let n = e.file_name().to_string_lossy();
                    e.depth() == 0 || (!n.starts_with('.') && n != "target")
                })
                .flatten()
            {
                let p = entry.path();
                let ext = p.extension().and_then(|e| e.to_str());
                if entry.file_type().is_file() && matches!(ext, Some("wgsl" | "wesl")) {
                    if let Ok(text) = std::fs::read_to_string(p) {
                        lib.add(p, &text);
                    }
                }
            }
        }
        lib
    }

    /// A sentence added to the message of an unresolved import: why the
    /// library may lack the module and what to do (`cargo fetch`).
    pub fn set_unresolved_hint(&mut self, hint: Option<String>) {
        self.unresolved_hint = hint;
    }

    /// Drops every module read from `path`; returns whether there was one.
    pub fn remove(&mut self, path: &Path) -> bool {
        let mut found = false;
        self.modules.retain(|_, ms| {
            let before = ms.len();
            ms.retain(|m| m.path != path);
            found |= ms.len() != before;
            !ms.is_empty()
        });
        let modules = &self.modules;
        self.by_stem.retain(|_, keys| {
            keys.retain(|k| modules.contains_key(k));
            !keys.is_empty()
        });
        found
    }

    /// [`ShaderLibrary::add`] in place of what `path` held before (an
    /// editor's unsaved text of a shader).
    pub fn replace(&mut self, path: impl Into<PathBuf>, text: &str) {
        let path = path.into();
        self.remove(&path);
        self.add(path, text);
    }

    pub fn len(&self) -> usize {
        self.modules.len()
    }

    pub fn is_empty(&self) -> bool {
        self.modules.is_empty()
    }

    /// The module `key` as seen from the file at `from`.
    fn get(&self, key: &str, from: &Path) -> Option<&LibModule> {
        self.modules
            .get(key)?
            .iter()
            .max_by_key(|m| nearness(&m.path, from))
    }

    fn contains(&self, key: &str) -> bool {
        self.modules.contains_key(key)
    }

    /// The include module for `#import stem` from `from`: the candidate
    /// nearest to the importing file.
    fn include_for(&self, stem: &str, from: &Path) -> Option<&str> {
        let keys = self.by_stem.get(stem)?;
        keys.iter()
            .max_by_key(|k| nearness(&self.modules[k.as_str()][0].path, from))
            .map(String::as_str)
    }
}

/// How close `path` is to `from`: the depth of their common ancestor.
fn nearness(path: &Path, from: &Path) -> usize {
    path.ancestors()
        .skip(1)
        .find(|a| from.starts_with(a))
        .map_or(0, |a| a.components().count())
}

// ------------------------------------------------------------------ tokens

#[derive(Clone, Debug)]
enum Tok {
    /// An identifier or a `a::b::c` path.
    Path(Vec<String>),
    Punct(u8),
    Other,
}

#[derive(Clone, Debug)]
struct Token {
    start: usize,
    end: usize,
    tok: Tok,
}

fn is_ident_start(b: u8) -> bool {
    b.is_ascii_alphabetic() || b == b'_'
}

fn is_ident(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

fn tokens(text: &str) -> Vec<Token> {
    let s = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < s.len() {
        let b = s[i];
        if b.is_ascii_whitespace() {
            i += 1;
        } else if s[i..].starts_with(b"//") {
            while i < s.len() && s[i] != b'\n' {
                i += 1;
            }
        } else if s[i..].starts_with(b"/*") {
            let mut depth = 0;
            while i < s.len() {
                if s[i..].starts_with(b"/*") {
                    depth += 1;
                    i += 2;
                } else if s[i..].starts_with(b"*/") {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if is_ident_start(b) {
            let start = i;
            let mut segs = Vec::new();
            loop {
                let seg_start = i;
                while i < s.len() && is_ident(s[i]) {
                    i += 1;
                }
                segs.push(text[seg_start..i].to_string());
                if s[i..].starts_with(b"::") && i + 2 < s.len() && is_ident_start(s[i + 2]) {
                    i += 2;
                } else {
                    break;
                }
            }
            out.push(Token {
                start,
                end: i,
                tok: Tok::Path(segs),
            });
        } else if b.is_ascii_digit() {
            let start = i;
            while i < s.len() && (is_ident(s[i]) || s[i] == b'.') {
                i += 1;
            }
            out.push(Token {
                start,
                end: i,
                tok: Tok::Other,
            });
        } else {
            out.push(Token {
                start: i,
                end: i + 1,
                tok: Tok::Punct(b),
            });
            i += 1;
        }
    }
    out
}

fn is_punct(t: Option<&Token>, c: u8) -> bool {
    matches!(t, Some(Token { tok: Tok::Punct(p), .. }) if *p == c)
}

fn kw(t: &Token) -> Option<ItemKind> {
    match &t.tok {
        Tok::Path(s) if s.len() == 1 => match s[0].as_str() {
            "fn" => Some(ItemKind::Fn),
            "struct" => Some(ItemKind::Struct),
            "const" => Some(ItemKind::Const),
            "var" => Some(ItemKind::Var),
            "override" => Some(ItemKind::Override),
            "alias" => Some(ItemKind::Alias),
            _ => None,
        },
        _ => None,
    }
}

/// Module-scope declarations of a preprocessed text.
fn scan_items(text: &str) -> Vec<Item> {
    let toks = tokens(text);
    let mut items = Vec::new();
    let mut i = 0;
    let mut attr_start: Option<usize> = None;
    while i < toks.len() {
        let t = &toks[i];
        if is_punct(Some(t), b'@') {
            attr_start.get_or_insert(t.start);
            // skip the attribute's name and arguments
            i += 2;
            if is_punct(toks.get(i), b'(') {
                let mut depth = 0;
                while i < toks.len() {
                    if is_punct(toks.get(i), b'(') {
                        depth += 1;
                    } else if is_punct(toks.get(i), b')') {
                        depth -= 1;
                        if depth == 0 {
                            i += 1;
                            break;
                        }
                    }
                    i += 1;
                }
            }
            continue;
        }
        let Some(kind) = kw(t) else {
            attr_start = None;
            i += 1;
            continue;
        };
        let start = attr_start.take().unwrap_or(t.start);
        i += 1;
        if kind == ItemKind::Var && is_punct(toks.get(i), b'<') {
            while i < toks.len() && !is_punct(toks.get(i), b'>') {
                i += 1;
            }
            i += 1;
        }
        let name = match toks.get(i).map(|t| &t.tok) {
            Some(Tok::Path(s)) => s.join("::"),
            _ => continue,
        };
        // the end: `}` of the body for fn/struct, else `;`
        let mut depth = 0i32;
        let mut end = text.len();
        while i < toks.len() {
            match toks[i].tok {
                Tok::Punct(b'{') => depth += 1,
                Tok::Punct(b'}') => {
                    depth -= 1;
                    if depth == 0 && matches!(kind, ItemKind::Fn | ItemKind::Struct) {
                        end = toks[i].end;
                        i += 1;
                        break;
                    }
                }
                Tok::Punct(b';')
                    if depth == 0 && !matches!(kind, ItemKind::Fn | ItemKind::Struct) =>
                {
                    end = toks[i].end;
                    i += 1;
                    break;
                }
                _ => {}
            }
            i += 1;
        }
        items.push(Item {
            name,
            kind,
            start,
            end,
        });
    }
    items
}

// ------------------------------------------------------------------ scopes

type Pre = Rc<(Preprocessed, Vec<Item>)>;

/// One composition: the library, the importing file, the defs, and the
/// names naga reported undefined on an earlier attempt.
struct Ctx<'a> {
    lib: &'a ShaderLibrary,
    root: &'a Path,
    defs: Defs<'a>,
    /// Names naga found no definition for: looked up, as a fallback, among
    /// the items of whole-module imports (naga_oil's older unqualified
    /// style) and in include files next to the importing file (iced joins
    /// `quad.wgsl` and `quad/solid.wgsl` at run time; vello's
    /// `shared/util.wgsl` uses `config` from `shared/config.wgsl`).
    extra: &'a BTreeSet<String>,
    cache: RefCell<HashMap<PathBuf, Pre>>,
}

impl Ctx<'_> {
    fn pre(&self, m: &LibModule) -> Pre {
        match self.defs {
            Defs::None => m.pres[0].clone(),
            Defs::All => m.pres[1].clone(),
            Defs::Set(_) => self
                .cache
                .borrow_mut()
                .entry(m.path.clone())
                .or_insert_with(|| {
                    let pre = preprocess_with(&m.text, self.defs);
                    let items = scan_items(&pre.text);
                    Rc::new((pre, items))
                })
                .clone(),
        }
    }

    fn module(&self, key: &str) -> Option<&LibModule> {
        self.lib.get(key, self.root)
    }

    fn has(&self, key: &str, item: &str) -> bool {
        self.module(key)
            .is_some_and(|m| self.pre(m).1.iter().any(|i| i.name == item))
    }

    /// An include file (no `#define_import_path`) in the importing file's
    /// folder or its parent that declares `item`; a file named after the
    /// folder (`quad.wgsl` for `quad/solid.wgsl`) first.
    fn nearby(&self, item: &str) -> Option<String> {
        let dir = self.root.parent()?;
        let folder = dir.file_name().and_then(|n| n.to_str()).unwrap_or("");
        let mut best: Option<(usize, String)> = None;
        for (key, ms) in &self.lib.modules {
            let m = &ms[0];
            if !m.include || m.path == self.root {
                continue;
            }
            let Some(mdir) = m.path.parent() else {
                continue;
            };
            let stem = m.path.file_stem().and_then(|s| s.to_str()).unwrap_or("");
            let rank = if mdir == dir {
                2
            } else if Some(mdir) == dir.parent() {
                if stem == folder {
                    3
                } else {
                    1
                }
            } else if mdir.parent().is_some() && mdir.parent() == dir.parent() {
                // a sibling folder (iced's `color/linear_rgb.wgsl` for
                // `quad/gradient.wgsl`; the first by name)
                0
            } else {
                continue;
            };
            if best
                .as_ref()
                .is_some_and(|(r, k)| *r > rank || (*r == rank && k <= key))
            {
                continue;
            }
            if self.pre(m).1.iter().any(|i| i.name == item) {
                best = Some((rank, key.clone()));
            }
        }
        best.map(|(_, k)| k)
    }
}

/// What names mean in one file.
#[derive(Default)]
struct Scope {
    /// `None` for the user's file (its items keep their names).
    own: Option<String>,
    own_items: HashSet<String>,
    modules: HashMap<String, String>,
    items: HashMap<String, (String, String)>,
    includes: Vec<String>,
    unresolved: Vec<String>,
}

fn canon(lib: &ShaderLibrary, key: &str, item: &str) -> String {
    if lib.modules.get(key).is_some_and(|m| m[0].include) {
        return item.to_string();
    }
    let m: String = key
        .replace("::", "__")
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    format!("{m}__{item}")
}

impl Scope {
    fn new(
        ctx: &Ctx,
        own: Option<&str>,
        imports: &[Import],
        from: &Path,
        own_items: HashSet<String>,
    ) -> Scope {
        let lib = ctx.lib;
        let mut s = Scope {
            own: own.map(str::to_string),
            own_items,
            ..Scope::default()
        };
        for imp in imports {
            let full = imp.path.join("::");
            let last = imp.path.last().cloned().unwrap_or_default();
            let name = imp.alias.clone().unwrap_or(last.clone());
            if lib.contains(&full) {
                s.modules.insert(name, full);
                continue;
            }
            if imp.path.len() == 1 {
                if let Some(k) = lib.include_for(&full, from) {
                    s.includes.push(k.to_string());
                    continue;
                }
            }
            if imp.path.len() >= 2 {
                let prefix = imp.path[..imp.path.len() - 1].join("::");
                if ctx.has(&prefix, &last) {
                    s.items.insert(name, (prefix, last));
                    continue;
                }
            }
            s.unresolved.push(full);
        }
        s
    }

    fn resolve(&self, ctx: &Ctx, segs: &[String]) -> Option<(String, String)> {
        let item = segs.last()?.clone();
        if segs.len() == 1 {
            if self.own_items.contains(&item) {
                return self.own.clone().map(|k| (k, item));
            }
            if let Some(r) = self.items.get(&item) {
                return Some(r.clone());
            }
            for k in &self.includes {
                if ctx.has(k, &item) {
                    return Some((k.clone(), item));
                }
            }
            if ctx.extra.contains(&item) {
                let mut glob: Vec<&String> = self.modules.values().collect();
                glob.sort();
                if let Some(k) = glob.into_iter().find(|k| ctx.has(k, &item)) {
                    return Some((k.clone(), item));
                }
                if let Some(k) = ctx.nearby(&item) {
                    return Some((k, item));
                }
            }
            return None;
        }
        let prefix = segs[..segs.len() - 1].join("::");
        if ctx.has(&prefix, &item) {
            return Some((prefix, item));
        }
        if let Some(base) = self.modules.get(&segs[0]) {
            let mut key = base.clone();
            for s in &segs[1..segs.len() - 1] {
                key = format!("{key}::{s}");
            }
            if ctx.has(&key, &item) {
                return Some((key, item));
            }
        }
        None
    }
}

/// Identifier uses that name things (not fields, attribute names, struct
/// member declarations or builtin attribute arguments).
fn name_uses(toks: &[Token]) -> Vec<usize> {
    let mut out = Vec::new();
    let mut brace = 0i32;
    let mut struct_body: Option<i32> = None;
    let mut pending_struct = false;
    let mut skip_parens_from: Option<usize> = None;
    for (i, t) in toks.iter().enumerate() {
        match &t.tok {
            Tok::Punct(b'{') => {
                brace += 1;
                if pending_struct {
                    struct_body = Some(brace);
                    pending_struct = false;
                }
            }
            Tok::Punct(b'}') => {
                if struct_body == Some(brace) {
                    struct_body = None;
                }
                brace -= 1;
            }
            Tok::Punct(b')') => skip_parens_from = None,
            Tok::Path(segs) => {
                if segs.len() == 1 && segs[0] == "struct" {
                    pending_struct = true;
                }
                let prev = i.checked_sub(1).map(|p| &toks[p]);
                if is_punct(prev, b'.') {
                    continue;
                }
                if is_punct(prev, b'@') {
                    if matches!(segs[0].as_str(), "builtin" | "interpolate" | "diagnostic") {
                        skip_parens_from = Some(i);
                    }
                    continue;
                }
                if skip_parens_from.is_some() {
                    continue;
                }
                if struct_body == Some(brace) && is_punct(toks.get(i + 1), b':') {
                    continue;
                }
                out.push(i);
            }
            _ => {}
        }
    }
    out
}

/// The result of composing a file with its imports.
pub struct Composed {
    /// The file's preprocessed text (same length as the file) followed by
    /// the imported declarations.
    pub text: String,
    /// Length of the user's part.
    pub limit: usize,
    /// `(range in text, module key, item)` of appended declarations.
    pub appended: Vec<(std::ops::Range<usize>, String, String)>,
    /// Imports that name no module or item of the library.
    pub unresolved: Vec<String>,
    /// Whether the file uses naga_oil directives.
    pub dialect: bool,
    /// Raw texts of the library modules the file imports (directly or
    /// transitively), for the def search.
    pub module_texts: Vec<String>,
    /// A composition naga_oil itself rejects (an `override fn` of a
    /// function that is not `virtual`).
    pub invalid: Option<String>,
    /// The library's hint for unresolved imports.
    pub hint: Option<String>,
}

/// Blanks entry-point attributes of an imported function: naga_oil lets a
/// shader call an imported entry point as a plain function.
fn demote_entry_point(body: &mut String) {
    for attr in ["@fragment", "@vertex", "@compute"] {
        while let Some(i) = body.find(attr) {
            body.replace_range(i..i + attr.len(), &" ".repeat(attr.len()));
        }
    }
    while let Some(i) = body.find("@workgroup_size") {
        let end = body[i..].find(')').map_or(body.len(), |j| i + j + 1);
        body.replace_range(i..end, &" ".repeat(end - i));
    }
}

/// Composes `source` (at `path`) with the items it imports from `lib`.
/// `extra` are names naga reported undefined on an earlier attempt (see
/// [`Ctx::extra`]).
pub fn compose(
    lib: &ShaderLibrary,
    path: &Path,
    source: &str,
    defs: Defs,
    extra: &BTreeSet<String>,
) -> Composed {
    let ctx = Ctx {
        lib,
        root: path,
        defs,
        extra,
        cache: RefCell::default(),
    };
    let pre = preprocess_with(source, defs);
    // Nothing to resolve (no import, `override fn`, qualified path or
    // extra name): the file alone, as the scan below would leave it.
    if pre.imports.is_empty()
        && pre.overrides.is_empty()
        && extra.is_empty()
        && !pre.text.contains("::")
    {
        let limit = pre.text.len();
        let mut text = pre.text;
        text.push('\n');
        return Composed {
            text,
            limit,
            appended: Vec::new(),
            unresolved: Vec::new(),
            dialect: pre.dialect,
            module_texts: Vec::new(),
            invalid: None,
            hint: lib.unresolved_hint.clone(),
        };
    }
    let root_items: HashSet<String> = scan_items(&pre.text).into_iter().map(|i| i.name).collect();
    let scope = Scope::new(&ctx, None, &pre.imports, path, root_items);
    let toks = tokens(&pre.text);
    let mut text = pre.text.clone();
    let mut queue: VecDeque<(String, String)> = VecDeque::new();
    let mut seen: HashSet<(String, String)> = HashSet::new();
    let mut root_names: Vec<(String, String, String)> = Vec::new();
    let mut unresolved = scope.unresolved.clone();
    let mut invalid = None;
    // `override fn a::b::f`: the user's function replaces the imported one.
    for o in &pre.overrides {
        let segs: Vec<String> = o.split("::").map(str::to_string).collect();
        match scope.resolve(&ctx, &segs) {
            Some((k, item)) => {
                let virt = ctx
                    .module(&k)
                    .is_some_and(|m| ctx.pre(m).0.virtuals.contains(&item));
                if !virt {
                    invalid.get_or_insert(format!(
                        "`override fn {o}`: `{k}::{item}` is not a `virtual fn`"
                    ));
                }
                seen.insert((k, item));
            }
            None => unresolved.push(o.clone()),
        }
    }
    for i in name_uses(&toks) {
        let Tok::Path(segs) = &toks[i].tok else {
            continue;
        };
        if segs.len() > 1 {
            // `a::b::c` → `a__b__c`, same length
            let t = &toks[i];
            let replaced = text[t.start..t.end].replace("::", "__");
            text.replace_range(t.start..t.end, &replaced);
        }
        if scope.own_items.contains(&segs.join("::")) {
            continue;
        }
        match scope.resolve(&ctx, segs) {
            Some((k, item)) => {
                if pre.overrides.contains(&segs.join("::")) {
                    continue;
                }
                let n = segs.join("__");
                if seen.insert((k.clone(), item.clone())) {
                    queue.push_back((k.clone(), item.clone()));
                }
                root_names.push((n, k, item));
            }
            None if segs.len() > 1 => unresolved.push(segs.join("::")),
            None => {}
        }
    }
    let limit = text.len();
    text.push('\n');
    let mut appended = Vec::new();
    let mut scopes: HashMap<String, Scope> = HashMap::new();
    let mut rewritten: HashMap<(String, String), String> = HashMap::new();
    let mut module_keys: Vec<String> = scope.modules.values().cloned().collect();
    module_keys.extend(scope.items.values().map(|(k, _)| k.clone()));
    module_keys.extend(scope.includes.iter().cloned());
    while let Some((key, item)) = queue.pop_front() {
        let Some(m) = ctx.module(&key) else {
            continue;
        };
        let mp = ctx.pre(m);
        module_keys.push(key.clone());
        let scope = scopes.entry(key.clone()).or_insert_with(|| {
            let own: HashSet<String> = mp.1.iter().map(|i| i.name.clone()).collect();
            Scope::new(&ctx, Some(&key), &mp.0.imports, &m.path, own)
        });
        let Some(it) = mp.1.iter().find(|i| i.name == item) else {
            continue;
        };
        let slice = &mp.0.text[it.start..it.end];
        let toks = tokens(slice);
        let mut out = String::with_capacity(slice.len() + 64);
        let mut last = 0;
        for i in name_uses(&toks) {
            let Tok::Path(segs) = &toks[i].tok else {
                continue;
            };
            let t = &toks[i];
            let new = match scope.resolve(&ctx, segs) {
                Some((k, name)) => {
                    let c = canon(lib, &k, &name);
                    if seen.insert((k.clone(), name.clone())) {
                        queue.push_back((k, name));
                    }
                    c
                }
                None if segs.len() > 1 => segs.join("__"),
                None => continue,
            };
            out.push_str(&slice[last..t.start]);
            out.push_str(&new);
            last = t.end;
        }
        out.push_str(&slice[last..]);
        if it.kind == ItemKind::Fn {
            demote_entry_point(&mut out);
        }
        let start = text.len();
        text.push_str(&out);
        text.push('\n');
        appended.push((start..text.len(), key.clone(), item.clone()));
        rewritten.insert((key, item), out);
    }
    // The names the user's file writes for imported items.
    let mut declared: HashSet<String> = HashSet::new();
    for (n, k, item) in root_names {
        let c = canon(lib, &k, &item);
        if n == c || !declared.insert(n.clone()) {
            continue;
        }
        let Some(kind) = ctx
            .module(&k)
            .and_then(|m| ctx.pre(m).1.iter().find(|i| i.name == item).map(|i| i.kind))
        else {
            continue;
        };
        let decl = match kind {
            ItemKind::Struct | ItemKind::Alias => format!("alias {n} = {c};"),
            ItemKind::Const => format!("const {n} = {c};"),
            ItemKind::Fn | ItemKind::Var | ItemKind::Override => {
                let Some(body) = rewritten.get(&(k.clone(), item.clone())) else {
                    continue;
                };
                replace_decl_name(body, &c, &n)
            }
        };
        let start = text.len();
        text.push_str(&decl);
        text.push('\n');
        appended.push((start..text.len(), k, item));
    }
    for u in &unresolved {
        let segs: Vec<&str> = u.split("::").collect();
        for n in 1..segs.len() {
            let k = segs[..n].join("::");
            if lib.contains(&k) {
                module_keys.push(k);
            }
        }
    }
    let mut module_texts = Vec::new();
    let mut done = HashSet::new();
    for k in module_keys {
        if done.insert(k.clone()) {
            if let Some(m) = ctx.module(&k) {
                module_texts.push(m.text.clone());
            }
        }
    }
    Composed {
        text,
        limit,
        appended,
        unresolved,
        dialect: pre.dialect,
        module_texts,
        invalid,
        hint: lib.unresolved_hint.clone(),
    }
}

/// Renames the first whole-word `from` in `body` to `to`.
fn replace_decl_name(body: &str, from: &str, to: &str) -> String {
    let b = body.as_bytes();
    let mut at = 0;
    while let Some(p) = body[at..].find(from) {
        let s = at + p;
        let e = s + from.len();
        if (s == 0 || !is_ident(b[s - 1])) && (e >= b.len() || !is_ident(b[e])) {
            return format!("{}{}{}", &body[..s], to, &body[e..]);
        }
        at = e;
    }
    body.to_string()
}
