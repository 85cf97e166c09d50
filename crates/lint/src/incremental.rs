//! Linting a Rust text again after an edit, redoing only what the edit can
//! change: the language server's path to [`crate::lint_with`]'s result.
//!
//! The text is cut into *parts*: runs of whole lines, each ending with a
//! top-level item (`fn`, `impl`, `mod`, `use`, …). A part is parsed alone;
//! the front ends and rules see only whole items, so each part lowers as it
//! does in the whole file. What a part's functions depend on outside the
//! part is the file's `use` items and the functions it calls: parts joined
//! by calls (the names their lowering looked up among the file's
//! functions, in either direction) form a *group*, which the analysis sees
//! as a module of its own: its facts (summaries of callees, the facts
//! callers pass, the rounds until they settle) are those of the whole file,
//! as no fact crosses a function boundary except along a call.
//!
//! A group's findings are kept, keyed by the texts of its parts in order
//! (and the lines near suppression comments in them), and reused with
//! their spans moved with their parts; the rest (sorting, suppressions,
//! levels) is redone for the whole file. Anything else — a part that does
//! not parse alone, inner attributes after the first part, WGSL embedded in
//! Rust — is linted whole. A WGSL file is cut by its functions instead
//! ([`Incremental::lint_shader`]). The result always equals
//! [`crate::lint_with`]'s (`tests/incremental.rs` checks it edit by edit).

use std::collections::{BTreeSet, HashMap};
use std::rc::Rc;

use halfpixel_flow::ir::{self, Callee, Op};

use crate::diagnostic::Diagnostic;
use crate::frontend::{self, rust_ir, wgsl::ShaderLibrary};
use crate::source::{Language, SourceFile, Span};
use crate::{FileReport, RuleFilter};

/// What is kept between lints of one document.
#[derive(Default)]
pub struct Incremental {
    /// What the kept groups were linted under.
    settings: Option<Settings>,
    parts: HashMap<Rc<str>, PartInfo>,
    groups: HashMap<GroupKey, GroupResult>,
    scope: Option<KeptScope>,
    last: Option<Reuse>,
    shader: Option<KeptShader>,
}

/// How the last lint went: `None` in [`Incremental::reuse`] when the text
/// was linted whole.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Reuse {
    /// Groups of functions whose findings were kept.
    pub kept: usize,
    /// Groups linted anew.
    pub linted: usize,
    /// For a shader: how many of its functions naga parsed, validated and
    /// lowered again (all of them, unless an edit inside one function let
    /// only its group be re-lowered).
    pub lowered: usize,
}

/// What every group's findings depend on besides its own text.
#[derive(PartialEq)]
struct Settings {
    filter: String,
    uses: Vec<(String, String)>,
    statements: bool,
}

/// What a part's text says, wherever it is in the file.
struct PartInfo {
    fn_names: Vec<String>,
    uses: Vec<(String, String)>,
    /// Its `const`s and `static`s, and which are permutation tables.
    tables: Vec<(String, bool)>,
    inner_attributes: bool,
    /// The names its lowering looked up among the file's functions.
    looked_up: Vec<String>,
}

/// The parts of a group in order: their texts and, relative to each part,
/// the lines near `halfpixel` comments.
type GroupKey = Vec<(Text, Vec<usize>)>;

/// A part's text, compared by identity: while a key holds it, its `Rc` is
/// the one [`Incremental::parts`] holds for that text, so the same `Rc` is
/// the same text (and hashing a pointer is cheaper than hashing the text).
#[derive(Clone)]
struct Text(Rc<str>);

impl PartialEq for Text {
    fn eq(&self, other: &Self) -> bool {
        Rc::ptr_eq(&self.0, &other.0)
    }
}

impl Eq for Text {}

impl std::hash::Hash for Text {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        (Rc::as_ptr(&self.0) as *const u8 as usize).hash(h);
    }
}

/// The file's names as the last lint read them.
struct KeptScope {
    names: Vec<String>,
    uses: Vec<(String, String)>,
    tables: Vec<(String, bool)>,
    canonical: Vec<(String, String)>,
    scope: rust_ir::FileScope,
}

struct GroupResult {
    /// Where its parts were when the findings were made.
    ranges: Vec<Span>,
    diagnostics: Vec<Diagnostic>,
    statements: Vec<Span>,
}

/// A part of the text being linted.
struct Part<'t> {
    span: Span,
    /// 0-based line of its start.
    line: usize,
    text: &'t str,
    file: Option<syn::File>,
    /// Its functions' IR, with `Callee::Local` ids of the whole file.
    flow: Option<Vec<ir::Function>>,
    /// Index in the file's functions of its first function.
    first_fn: usize,
    /// Its text's entry among the lint's [`PartInfo`]s.
    slot: usize,
}

impl Incremental {
    pub fn new() -> Self {
        Self::default()
    }

    /// [`crate::lint_with`]'s report for `source`, reusing what earlier
    /// calls found for unchanged groups of functions.
    pub fn lint(
        &mut self,
        source: &SourceFile,
        filter: &RuleFilter,
        shaders: &ShaderLibrary,
    ) -> FileReport {
        self.last = None;
        if source.language == Language::Wgsl {
            return self.lint_shader(source, filter, shaders);
        }
        self.shader = None;
        let report = match self.lint_parts(source, filter) {
            Some(report) => report,
            None => {
                self.last = None;
                self.settings = None;
                self.groups.clear();
                crate::lint_with(source, filter, shaders)
            }
        };
        if source.language == Language::Rust {
            proc_macro2::extra::invalidate_current_thread_spans();
        }
        report
    }

    /// How much of the last lint was reused; `None` when it linted the
    /// text whole.
    pub fn reuse(&self) -> Option<Reuse> {
        self.last
    }

    /// `None` when the text must be linted whole.
    fn lint_parts(&mut self, source: &SourceFile, filter: &RuleFilter) -> Option<FileReport> {
        // Only a Rust front end reads embedded shaders, and only in calls
        // of a path ending in `Wgsl`.
        if source.language != Language::Rust || source.text.contains("Wgsl") {
            return None;
        }
        let (offset, content) = frontend::rust::strip_prelude(&source.text);
        let mut parts: Vec<Part> = Vec::new();
        let mut line = 0;
        for span in split(content) {
            let text = &content[span.start..span.end];
            parts.push(Part {
                span: span.shifted(offset),
                line,
                text,
                file: None,
                flow: None,
                first_fn: 0,
                slot: 0,
            });
            line += text.bytes().filter(|&b| b == b'\n').count();
        }
        // Each new text parsed once; its names and `use`s read.
        let mut infos: Vec<(Rc<str>, PartInfo)> = Vec::new();
        let mut index: HashMap<&str, usize> = HashMap::with_capacity(parts.len());
        for (i, p) in parts.iter_mut().enumerate() {
            if let Some(&slot) = index.get(p.text) {
                p.slot = slot;
                continue;
            }
            let info = match self.parts.remove_entry(p.text) {
                Some(kept) => kept,
                None => {
                    let file = syn::parse_str::<syn::File>(p.text).ok()?;
                    let info = PartInfo {
                        fn_names: rust_ir::fn_names(&file),
                        uses: rust_ir::use_entries(&file),
                        tables: rust_ir::tables(&file),
                        inner_attributes: !file.attrs.is_empty(),
                        looked_up: Vec::new(),
                    };
                    p.file = Some(file);
                    (Rc::from(p.text), info)
                }
            };
            // Inner attributes parse alone but not after items.
            if i > 0 && info.1.inner_attributes {
                self.parts.insert(info.0, info.1);
                return None;
            }
            p.slot = infos.len();
            index.insert(p.text, p.slot);
            infos.push(info);
        }
        let mut functions = 0;
        for p in &mut parts {
            p.first_fn = functions;
            functions += infos[p.slot].1.fn_names.len();
        }
        let names = || {
            parts
                .iter()
                .flat_map(|p| infos[p.slot].1.fn_names.iter().map(String::as_str))
        };
        let uses = || parts.iter().flat_map(|p| infos[p.slot].1.uses.iter());
        let tables = || parts.iter().flat_map(|p| infos[p.slot].1.tables.iter());
        let same_scope = self.scope.as_ref().is_some_and(|kept| {
            kept.names.iter().map(String::as_str).eq(names())
                && kept.uses.iter().eq(uses())
                && kept.tables.iter().eq(tables())
        });
        if !same_scope {
            let names: Vec<String> = names().map(str::to_string).collect();
            let uses: Vec<(String, String)> = uses().cloned().collect();
            let tables: Vec<(String, bool)> = tables().cloned().collect();
            let mut canonical: Vec<(String, String)> = uses
                .iter()
                .cloned()
                .collect::<HashMap<_, _>>()
                .into_iter()
                .collect();
            canonical.sort();
            self.scope = Some(KeptScope {
                scope: rust_ir::FileScope::new(uses.iter().cloned(), &names)
                    .with_tables(tables.iter().filter(|(_, p)| *p).map(|(n, _)| n.clone())),
                names,
                uses,
                tables,
                canonical,
            });
        }
        let kept_scope = self.scope.take()?;
        let scope = &kept_scope.scope;
        let marked =
            frontend::wants_statements(content).then(|| frontend::rust::marked_lines(content));
        let settings = Settings {
            filter: format!("{filter:?}"),
            uses: kept_scope.canonical.clone(),
            statements: marked.is_some(),
        };
        if self.settings.as_ref() != Some(&settings) {
            self.groups.clear();
            self.settings = Some(settings);
        }
        // New parts' IR, which tells what they call.
        for p in &mut parts {
            if let Some(file) = &p.file {
                p.flow = Some(lower_flow(file, p.text, p.span.start, scope));
                infos[p.slot].1.looked_up = scope.take_looked_up();
            }
        }
        let owner = |fid: usize| parts.partition_point(|p| p.first_fn <= fid) - 1;
        // A `const` or `static` by name: the last part that declares it.
        let declared: HashMap<&str, usize> = parts
            .iter()
            .enumerate()
            .flat_map(|(i, p)| {
                infos[p.slot]
                    .1
                    .tables
                    .iter()
                    .map(move |(n, _)| (n.as_str(), i))
            })
            .collect();
        let mut groups = UnionFind::new(parts.len());
        for (i, p) in parts.iter().enumerate() {
            for name in &infos[p.slot].1.looked_up {
                if let Some(fid) = scope.function(name) {
                    groups.union(i, owner(fid));
                } else if let Some(&j) = name
                    .strip_prefix(rust_ir::STATIC)
                    .and_then(|n| declared.get(n))
                {
                    groups.union(i, j);
                }
            }
        }
        let mut members: HashMap<usize, Vec<usize>> = HashMap::new();
        for i in 0..parts.len() {
            members.entry(groups.find(i)).or_default().push(i);
        }
        let mut members: Vec<Vec<usize>> = members.into_values().collect();
        members.sort();

        let mut diagnostics = Vec::new();
        let mut statements = Vec::new();
        let mut kept_groups = HashMap::with_capacity(members.len());
        let mut reuse = Reuse::default();
        for group in members {
            let key: GroupKey = group
                .iter()
                .map(|&i| {
                    let p = &parts[i];
                    let text = Text(infos[p.slot].0.clone());
                    Some((text, relative_lines(marked.as_ref(), p)))
                })
                .collect::<Option<_>>()?;
            let ranges: Vec<Span> = group.iter().map(|&i| parts[i].span).collect();
            let result = match self.groups.remove(&key) {
                Some(kept) => {
                    reuse.kept += 1;
                    kept
                }
                None => {
                    reuse.linted += 1;
                    let (d, s) = lint_group(source, filter, &mut parts, &group, scope, &marked)?;
                    GroupResult {
                        ranges: ranges.clone(),
                        diagnostics: d,
                        statements: s,
                    }
                }
            };
            let moved = Relocation::new(&result.ranges, &ranges);
            diagnostics.extend(result.diagnostics.iter().map(|d| moved.diagnostic(d)));
            statements.extend(result.statements.iter().map(|&s| moved.span(s)));
            kept_groups.insert(key, result);
        }
        // What this text does not use is dropped: the cache holds one text.
        self.parts = infos.into_iter().collect();
        self.scope = Some(kept_scope);
        self.groups = kept_groups;
        self.last = Some(reuse);
        let lowered = frontend::Lowered {
            analysed: true,
            statements,
            ..Default::default()
        };
        Some(crate::report(source, filter, diagnostics, lowered))
    }
}

/// What is kept of a shader's last lint: the text outside its functions
/// and what naga parsed around it, and each group's findings keyed by its
/// functions' texts.
struct KeptShader {
    skeleton: Skeleton,
    /// The functions' spans and texts, in order.
    spans: Vec<Span>,
    texts: Vec<Rc<str>>,
    groups: HashMap<Vec<Rc<str>>, Vec<Diagnostic>>,
    /// What lets an edit inside one function re-lower only its group
    /// ([`Incremental::relower_shader_group`]); `None` for a shader with
    /// `#ifdef`/`#if` branches.
    layout: Option<ShaderLayout>,
}

/// A shader linted by groups, as the last lint read it.
struct ShaderLayout {
    text: String,
    /// The functions' names, in order.
    names: Vec<String>,
    /// The groups of functions (indexes in text order), sorted.
    members: Vec<Vec<usize>>,
}

/// Everything a shader's function lowers against besides its own text:
/// the text between the functions (declarations, attributes, directives,
/// comments), the naga context ([`frontend::Lowered::context`]) and the
/// filter.
#[derive(PartialEq)]
struct Skeleton {
    gaps: Vec<String>,
    context: String,
    filter: String,
}

impl Incremental {
    /// A shader is parsed, validated and lowered whole (naga reads whole
    /// modules), unless the edit lies inside one function
    /// ([`Self::relower_shader_group`]); the analysis and rules are redone
    /// only for the groups of functions (joined by calls) whose texts
    /// changed, when nothing else did: the text between the functions and
    /// what naga parsed around the file (imported items, stubs). Shaders
    /// linted from several configurations, or not fully, are analysed
    /// whole.
    fn lint_shader(
        &mut self,
        source: &SourceFile,
        filter: &RuleFilter,
        shaders: &ShaderLibrary,
    ) -> FileReport {
        self.settings = None;
        self.groups.clear();
        self.parts.clear();
        self.scope = None;
        if let Some(report) = self.relower_shader_group(source, filter, shaders) {
            return report;
        }
        let lowered = crate::lower(source, shaders);
        let Some((skeleton, order)) = shader_skeleton(source, filter, &lowered) else {
            self.shader = None;
            let diagnostics = crate::diagnose(source, filter, &lowered.embedded, &lowered.flow);
            return crate::report(source, filter, diagnostics, lowered);
        };
        let text = source.text.as_str();
        let flow = &lowered.flow;
        let spans: Vec<Span> = order
            .iter()
            .map(|&f| Span::new(flow.functions[f].span.start, flow.functions[f].span.end))
            .collect();
        let texts: Vec<Rc<str>> = spans
            .iter()
            .map(|s| Rc::from(&text[s.start..s.end]))
            .collect();
        let mut kept = match self.shader.take() {
            Some(k) if k.skeleton == skeleton => Some(k),
            _ => None,
        };
        // Position in `order` of each function of the module.
        let mut rank = vec![0; flow.functions.len()];
        for (r, &f) in order.iter().enumerate() {
            rank[f] = r;
        }
        let mut groups = UnionFind::new(order.len());
        for (f, fun) in flow.functions.iter().enumerate() {
            if let Some(parent) = fun.parent {
                groups.union(rank[f], rank[parent]);
            }
            for v in &fun.values {
                if let Op::Call(Callee::Local(callee), _) = &v.op {
                    groups.union(rank[f], rank[*callee]);
                }
            }
        }
        let mut members: HashMap<usize, Vec<usize>> = HashMap::new();
        for r in 0..order.len() {
            members.entry(groups.find(r)).or_default().push(r);
        }
        let mut members: Vec<Vec<usize>> = members.into_values().collect();
        members.sort();
        let layout = (lowered.lines.conditional == 0).then(|| ShaderLayout {
            text: source.text.clone(),
            names: order
                .iter()
                .map(|&f| flow.functions[f].name.clone())
                .collect(),
            members: members.clone(),
        });
        let moved = kept
            .as_ref()
            .map(|k| ShaderRelocation::new(&k.spans, &k.texts, &spans, &texts));
        let mut diagnostics = Vec::new();
        let mut kept_groups = HashMap::with_capacity(members.len());
        let mut reuse = Reuse::default();
        for group in members {
            let key: Vec<Rc<str>> = group.iter().map(|&r| texts[r].clone()).collect();
            let reused = kept
                .as_mut()
                .and_then(|k| k.groups.remove(&key))
                .and_then(|old| {
                    let moved = moved.as_ref()?;
                    old.iter()
                        .map(|d| moved.diagnostic(d))
                        .collect::<Option<Vec<_>>>()
                });
            let found = match reused {
                Some(found) => {
                    reuse.kept += 1;
                    found
                }
                None => {
                    reuse.linted += 1;
                    let fns: Vec<usize> = group.iter().map(|&r| order[r]).collect();
                    diagnose_shader_group(source, filter, &lowered, &fns)
                }
            };
            diagnostics.extend(found.iter().cloned());
            kept_groups.insert(key, found);
        }
        reuse.lowered = flow.functions.len();
        self.shader = Some(KeptShader {
            skeleton,
            spans,
            texts,
            groups: kept_groups,
            layout,
        });
        self.last = Some(reuse);
        crate::report(source, filter, diagnostics, lowered)
    }
}

impl Incremental {
    /// The lint of a shader whose last lint was by groups when the edit
    /// since lies inside one function (its first and last bytes kept): the
    /// text with every function outside that function's group blanked
    /// (spaces, line breaks kept, so every offset stays the file's) is
    /// lowered in place of the whole file, and only that group is
    /// analysed again. The group's callers and callees are all in it, and
    /// nothing between the functions can name a function, so naga reads
    /// the group as it reads it in the whole file; what it finds is taken
    /// only when it is what the whole file would give: the same context
    /// (imports, stubs) and depth, no problem, the group's functions with
    /// their names and spans, none calling a blanked function. The other
    /// functions were validated by an earlier lint, and nothing of theirs
    /// changed. `None` when the file must be lowered whole.
    fn relower_shader_group(
        &mut self,
        source: &SourceFile,
        filter: &RuleFilter,
        shaders: &ShaderLibrary,
    ) -> Option<FileReport> {
        let kept = self.shader.as_ref()?;
        let layout = kept.layout.as_ref()?;
        if kept.skeleton.filter != format!("{filter:?}") {
            return None;
        }
        let (old, new) = (layout.text.as_bytes(), source.text.as_bytes());
        let prefix = old.iter().zip(new).take_while(|(a, b)| a == b).count();
        let room = old.len().min(new.len()) - prefix;
        let suffix = old
            .iter()
            .rev()
            .zip(new.iter().rev())
            .take(room)
            .take_while(|(a, b)| a == b)
            .count();
        let old_end = old.len() - suffix;
        // The function the edit lies in, strictly.
        let changed = kept.spans.partition_point(|s| s.end <= prefix);
        let span = *kept.spans.get(changed)?;
        if !(span.start < prefix && old_end < span.end) || old == new {
            return None;
        }
        let delta = new.len() as isize - old.len() as isize;
        let shift = |s: Span| Span::new(s.start, (s.end as isize + delta) as usize);
        let spans: Vec<Span> = kept
            .spans
            .iter()
            .enumerate()
            .map(|(i, &s)| match i.cmp(&changed) {
                std::cmp::Ordering::Less => s,
                std::cmp::Ordering::Equal => shift(s),
                std::cmp::Ordering::Greater => {
                    let at = |p: usize| (p as isize + delta) as usize;
                    Span::new(at(s.start), at(s.end))
                }
            })
            .collect();
        let text = source.text.as_str();
        let body = text.get(spans[changed].start..spans[changed].end)?;
        // No directive, no block comment (which could reach past the
        // function), no other `fn` (the first `fn name` of the file gives
        // a function its span).
        let fn_at = |t: &str| {
            let b = t.as_bytes();
            t.match_indices("fn")
                .filter(|&(i, _)| {
                    let before = i > 0 && is_word_byte(b[i - 1]);
                    let after = b.get(i + 2).is_some_and(|&c| is_word_byte(c));
                    !before && !after
                })
                .count()
        };
        let old_body = &*kept.texts[changed];
        if body.contains(['#'])
            || old_body.contains('#')
            || body.contains("/*")
            || body.contains("*/")
        {
            return None;
        }
        if !body.starts_with("fn") || fn_at(body) != 1 {
            return None;
        }
        let g = layout.members.iter().position(|m| m.contains(&changed))?;
        let group = &layout.members[g];
        // A call of a function outside the group would join groups.
        let outside: std::collections::HashSet<&str> = layout
            .names
            .iter()
            .enumerate()
            .filter(|(i, _)| group.binary_search(i).is_err())
            .map(|(_, n)| n.as_str())
            .collect();
        if words(body).any(|w| outside.contains(w)) {
            return None;
        }
        let mut blanked = text.as_bytes().to_vec();
        for (i, s) in spans.iter().enumerate() {
            if group.binary_search(&i).is_err() {
                // With the attributes before it (`@compute`, …).
                let gap = if i == 0 { 0 } else { spans[i - 1].end };
                let start = gap + attributes_start(&text[gap..s.start]);
                for b in &mut blanked[start..s.end] {
                    if *b != b'\n' && *b != b'\r' {
                        *b = b' ';
                    }
                }
            }
        }
        let reduced = SourceFile::new(
            source.path.clone(),
            Language::Wgsl,
            String::from_utf8(blanked).ok()?,
        );
        let lowered = crate::lower(&reduced, shaders);
        if !lowered.analysed
            || !lowered.problems.is_empty()
            || lowered.depth != frontend::Depth::Full
            || lowered.invalid_shaders > 0
            || lowered.lines.configurations != 1
            || lowered.lines.conditional != 0
            || lowered.context.as_ref() != Some(&kept.skeleton.context)
        {
            return None;
        }
        // The group's functions, in text order, as the file has them.
        let flow = &lowered.flow.functions;
        let mut order: Vec<usize> = (0..flow.len()).collect();
        order.sort_by_key(|&f| flow[f].span.start);
        let same = order.len() == group.len()
            && order.iter().zip(group).all(|(&f, &r)| {
                let s = flow[f].span;
                Span::new(s.start, s.end) == spans[r] && flow[f].name == layout.names[r]
            });
        if !same {
            return None;
        }
        let texts: Vec<Rc<str>> = kept
            .texts
            .iter()
            .enumerate()
            .map(|(i, t)| {
                if i == changed {
                    Rc::from(body)
                } else {
                    t.clone()
                }
            })
            .collect();
        // Everything else moves with its functions.
        let moved = ShaderRelocation::new(&kept.spans, &kept.texts, &spans, &texts);
        let mut groups = HashMap::with_capacity(kept.groups.len() + 1);
        let mut diagnostics = Vec::new();
        let mut reuse = Reuse {
            lowered: group.len(),
            ..Reuse::default()
        };
        for (i, m) in layout.members.iter().enumerate() {
            if i == g {
                continue;
            }
            let key: Vec<Rc<str>> = m.iter().map(|&r| texts[r].clone()).collect();
            let found = kept
                .groups
                .get(&key)?
                .iter()
                .map(|d| moved.diagnostic(d))
                .collect::<Option<Vec<_>>>()?;
            diagnostics.extend(found.iter().cloned());
            groups.insert(key, found);
            reuse.kept += 1;
        }
        // The group again, split where the edit removed calls.
        let rank: HashMap<usize, usize> = order.iter().enumerate().map(|(k, &f)| (f, k)).collect();
        let mut split = UnionFind::new(order.len());
        for (f, fun) in flow.iter().enumerate() {
            if let Some(parent) = fun.parent {
                split.union(rank[&f], rank[&parent]);
            }
            for v in &fun.values {
                if let Op::Call(Callee::Local(callee), _) = &v.op {
                    split.union(rank[&f], rank[callee]);
                }
            }
        }
        let mut parts: HashMap<usize, Vec<usize>> = HashMap::new();
        for k in 0..order.len() {
            parts.entry(split.find(k)).or_default().push(k);
        }
        let mut members: Vec<Vec<usize>> = layout
            .members
            .iter()
            .enumerate()
            .filter(|&(i, _)| i != g)
            .map(|(_, m)| m.clone())
            .collect();
        for part in parts.into_values() {
            let fns: Vec<usize> = part.iter().map(|&k| order[k]).collect();
            let found = diagnose_shader_group(source, filter, &lowered, &fns);
            let ranks: Vec<usize> = part.iter().map(|&k| group[k]).collect();
            let key: Vec<Rc<str>> = ranks.iter().map(|&r| texts[r].clone()).collect();
            diagnostics.extend(found.iter().cloned());
            groups.insert(key, found);
            members.push(ranks);
            reuse.linted += 1;
        }
        members.sort();
        let kept = self.shader.as_mut()?;
        kept.spans = spans;
        kept.texts = texts;
        kept.groups = groups;
        let layout = kept.layout.as_mut()?;
        layout.text.clone_from(&source.text);
        layout.members = members;
        self.last = Some(reuse);
        let whole = frontend::Lowered {
            analysed: true,
            statements: frontend::wgsl::statement_spans(text),
            lines: frontend::wgsl::unconditional_lines(text),
            ..Default::default()
        };
        Some(crate::report(source, filter, diagnostics, whole))
    }
}

/// Where the attributes at the end of `gap` (the text before a shader
/// function) start: `@name` or `@name(…)`, with only blanks and comments
/// after them; `gap.len()` when there are none.
fn attributes_start(gap: &str) -> usize {
    let b = gap.as_bytes();
    let mut run = None;
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            c if c.is_ascii_whitespace() => i += 1,
            b'/' if b.get(i + 1) == Some(&b'/') => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                let mut level = 1;
                i += 2;
                while i < b.len() && level > 0 {
                    if b[i..].starts_with(b"/*") {
                        level += 1;
                        i += 2;
                    } else if b[i..].starts_with(b"*/") {
                        level -= 1;
                        i += 2;
                    } else {
                        i += 1;
                    }
                }
            }
            b'@' => {
                run.get_or_insert(i);
                i += 1;
                while i < b.len() && (is_word_byte(b[i]) || b[i].is_ascii_whitespace()) {
                    i += 1;
                }
                if b.get(i) == Some(&b'(') {
                    let mut depth = 0;
                    while i < b.len() {
                        match b[i] {
                            b'(' => depth += 1,
                            b')' => depth -= 1,
                            _ => {}
                        }
                        i += 1;
                        if depth == 0 {
                            break;
                        }
                    }
                }
            }
            _ => {
                run = None;
                i += 1;
            }
        }
    }
    run.unwrap_or(gap.len())
}

fn is_word_byte(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

/// The identifiers (and numbers) of a text.
fn words(text: &str) -> impl Iterator<Item = &str> {
    text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .filter(|w| !w.is_empty())
}

/// The findings of the functions `fns` (indexes into `lowered.flow`, in
/// text order) analysed as a module of their own.
fn diagnose_shader_group(
    source: &SourceFile,
    filter: &RuleFilter,
    lowered: &frontend::Lowered,
    fns: &[usize],
) -> Vec<Diagnostic> {
    let flow = &lowered.flow;
    let mut sub = ir::Module::default();
    let mut sub_ids = HashMap::new();
    for &f in fns {
        sub_ids.insert(f, sub.functions.len());
        sub.functions.push(flow.functions[f].clone());
    }
    for f in &mut sub.functions {
        if let Some(parent) = &mut f.parent {
            *parent = sub_ids[parent];
        }
        for v in &mut f.values {
            if let Op::Call(Callee::Local(id), _) = &mut v.op {
                *id = sub_ids[id];
            }
        }
    }
    crate::diagnose(source, filter, &lowered.embedded, &sub)
}

/// The skeleton of a shader linted fully from one configuration, and its
/// functions (indexes into `lowered.flow`) in text order; `None` when it
/// must be analysed whole: several configurations, problems, partial or
/// unvalidated analysis, functions without their own span of the text or
/// two functions of one name.
fn shader_skeleton(
    source: &SourceFile,
    filter: &RuleFilter,
    lowered: &frontend::Lowered,
) -> Option<(Skeleton, Vec<usize>)> {
    let context = lowered.context.clone()?;
    if !lowered.analysed
        || !lowered.problems.is_empty()
        || lowered.depth != frontend::Depth::Full
        || lowered.invalid_shaders > 0
        || lowered.lines.configurations > 1
    {
        return None;
    }
    let text = source.text.as_str();
    let flow = &lowered.flow.functions;
    let mut order: Vec<usize> = (0..flow.len()).collect();
    order.sort_by_key(|&f| flow[f].span.start);
    let mut gaps = Vec::with_capacity(order.len() + 1);
    let mut at = 0;
    for &f in &order {
        let s = flow[f].span;
        if s.start < at || s.end <= s.start || s.end > text.len() {
            return None;
        }
        gaps.push(text.get(at..s.start)?.to_string());
        at = s.end;
    }
    gaps.push(text.get(at..)?.to_string());
    let mut names: Vec<&str> = flow.iter().map(|f| f.name.as_str()).collect();
    names.sort_unstable();
    let unique = names.windows(2).all(|w| w[0] != w[1]);
    if !unique {
        return None;
    }
    let skeleton = Skeleton {
        gaps,
        context,
        filter: format!("{filter:?}"),
    };
    Some((skeleton, order))
}

/// Where the spans of a shader's last lint are in its new text, which has
/// the same text between its functions (so as many functions): a span in
/// a gap or in unchanged functions moves with them; one that touches a
/// changed function has no place.
struct ShaderRelocation {
    /// Per function, in order: its old span, its shift, and whether its
    /// text is unchanged.
    functions: Vec<(Span, isize, bool)>,
    /// The shift of the text after the last function.
    tail: isize,
}

impl ShaderRelocation {
    fn new(old: &[Span], old_texts: &[Rc<str>], new: &[Span], new_texts: &[Rc<str>]) -> Self {
        let functions: Vec<(Span, isize, bool)> = old
            .iter()
            .zip(new)
            .zip(old_texts.iter().zip(new_texts))
            .map(|((o, n), (a, b))| (*o, n.start as isize - o.start as isize, a == b))
            .collect();
        let tail = match (old.last(), new.last()) {
            (Some(o), Some(n)) => n.end as isize - o.end as isize,
            _ => 0,
        };
        ShaderRelocation { functions, tail }
    }

    fn span(&self, s: Span) -> Option<Span> {
        let first = self.functions.partition_point(|(o, _, _)| o.end <= s.start);
        let mut shift = None;
        for &(o, d, same) in &self.functions[first..] {
            if o.start >= s.end.max(s.start + 1) {
                break;
            }
            // The span touches this function.
            if !same || shift.is_some_and(|x| x != d) {
                return None;
            }
            shift = Some(d);
        }
        // In a gap: it moves with the function after it, or with the end.
        let gap = |i: usize| self.functions.get(i).map_or(self.tail, |f| f.1);
        let d = match shift {
            Some(d) => d,
            None => gap(first),
        };
        if gap(first) != d {
            return None;
        }
        let at = |p: usize| (p as isize + d) as usize;
        Some(Span::new(at(s.start), at(s.end)))
    }

    fn diagnostic(&self, d: &Diagnostic) -> Option<Diagnostic> {
        let mut d = d.clone();
        d.primary.span = self.span(d.primary.span)?;
        for l in &mut d.secondary {
            l.span = self.span(l.span)?;
        }
        if let Some(fix) = &mut d.fix {
            for e in &mut fix.edits {
                e.span = self.span(e.span)?;
            }
        }
        Some(d)
    }
}

fn lower_flow(
    file: &syn::File,
    text: &str,
    offset: usize,
    scope: &rust_ir::FileScope,
) -> Vec<ir::Function> {
    let mut module = ir::Module::default();
    rust_ir::lower_into(file, text, offset, scope, &mut module);
    module.functions
}

/// The lines near `halfpixel` comments in a part, relative to its start.
fn relative_lines(marked: Option<&BTreeSet<usize>>, p: &Part) -> Vec<usize> {
    let Some(marked) = marked else {
        return Vec::new();
    };
    let last = p.line + p.text.bytes().filter(|&b| b == b'\n').count() + 1;
    marked
        .range(p.line + 1..=last)
        .map(|l| l - p.line)
        .collect()
}

/// Lowers and lints the parts `group` (indexes into `parts`) as a module of
/// their own; `None` when a call leaves the group (never, by construction).
fn lint_group(
    source: &SourceFile,
    filter: &RuleFilter,
    parts: &mut [Part],
    group: &[usize],
    scope: &rust_ir::FileScope,
    marked: &Option<BTreeSet<usize>>,
) -> Option<(Vec<Diagnostic>, Vec<Span>)> {
    let mut flow = ir::Module::default();
    let mut statements = Vec::new();
    let mut sub_ids = HashMap::new();
    for &i in group {
        let p = &mut parts[i];
        if p.file.is_none() {
            p.file = Some(syn::parse_str::<syn::File>(p.text).ok()?);
        }
        let file = p.file.as_ref()?;
        if p.flow.is_none() {
            p.flow = Some(lower_flow(file, p.text, p.span.start, scope));
            scope.take_looked_up();
        }
        statements.extend(frontend::rust::lower_part(
            file,
            p.span.start,
            p.line,
            marked.as_ref(),
        ));
        for (j, f) in p.flow.as_ref()?.iter().enumerate() {
            sub_ids.insert(p.first_fn + j, flow.functions.len());
            flow.functions.push(f.clone());
        }
    }
    for f in &mut flow.functions {
        if let Some(parent) = &mut f.parent {
            *parent = *sub_ids.get(parent)?;
        }
        for v in &mut f.values {
            if let Op::Call(Callee::Local(id), _) = &mut v.op {
                *id = *sub_ids.get(id)?;
            }
        }
        for (_, id) in &mut f.method_targets {
            *id = *sub_ids.get(id)?;
        }
    }
    // Embedded WGSL is linted whole, never in groups.
    let diagnostics = crate::diagnose(source, filter, &[], &flow);
    Some((diagnostics, statements))
}

/// Where the spans of a kept group's parts are now.
struct Relocation<'a> {
    from: &'a [Span],
    to: &'a [Span],
}

impl<'a> Relocation<'a> {
    fn new(from: &'a [Span], to: &'a [Span]) -> Self {
        Relocation { from, to }
    }

    fn span(&self, s: Span) -> Span {
        let i = self
            .from
            .partition_point(|r| r.end < s.start)
            .min(self.from.len() - 1);
        let (from, to) = (self.from[i].start, self.to[i].start);
        if from == to {
            return s;
        }
        Span::new(s.start + to - from, s.end + to - from)
    }

    fn diagnostic(&self, d: &Diagnostic) -> Diagnostic {
        let mut d = d.clone();
        if self.from == self.to {
            return d;
        }
        d.primary.span = self.span(d.primary.span);
        for l in &mut d.secondary {
            l.span = self.span(l.span);
        }
        if let Some(fix) = &mut d.fix {
            for e in &mut fix.edits {
                e.span = self.span(e.span);
            }
        }
        d
    }
}

struct UnionFind(Vec<usize>);

impl UnionFind {
    fn new(n: usize) -> Self {
        UnionFind((0..n).collect())
    }
    fn find(&mut self, mut i: usize) -> usize {
        while self.0[i] != i {
            self.0[i] = self.0[self.0[i]];
            i = self.0[i];
        }
        i
    }
    fn union(&mut self, a: usize, b: usize) {
        let (a, b) = (self.find(a), self.find(b));
        if a != b {
            self.0[a.max(b)] = a.min(b);
        }
    }
}

/// Cuts Rust text into runs of whole lines that each end with a top-level
/// item: after a `;` or a closing `}` at nesting depth 0, at the end of its
/// line when nothing but comments follows on it. A cut this scan gets wrong
/// (it skips comments, strings, raw strings and char literals, but is no
/// parser) leaves a part that does not parse alone, and the file is linted
/// whole.
pub fn split(text: &str) -> Vec<Span> {
    let b = text.as_bytes();
    let n = b.len();
    let mut out = Vec::new();
    let mut start = 0;
    let mut depth = 0usize;
    // The last token at depth 0 ended an item.
    let mut ended = false;
    let is_ident = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let mut i = 0;
    while i < n {
        let c = b[i];
        match c {
            b'\n' => {
                if ended && depth == 0 {
                    out.push(Span::new(start, i + 1));
                    start = i + 1;
                    ended = false;
                }
                i += 1;
            }
            b'/' if b.get(i + 1) == Some(&b'/') => {
                while i < n && b[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                let mut level = 1;
                i += 2;
                while i < n && level > 0 {
                    if b[i] == b'/' && b.get(i + 1) == Some(&b'*') {
                        level += 1;
                        i += 2;
                    } else if b[i] == b'*' && b.get(i + 1) == Some(&b'/') {
                        level -= 1;
                        i += 2;
                    } else {
                        i += 1;
                    }
                }
            }
            b'"' => {
                i = skip_quoted(b, i + 1);
                ended = false;
            }
            b'r' | b'b' | b'c' if i == 0 || !is_ident(b[i - 1]) => {
                let mut j = i + 1;
                if c != b'r' && b.get(j) == Some(&b'r') {
                    j += 1;
                }
                let raw = c == b'r' || j == i + 2;
                let mut hashes = 0;
                while raw && j < n && b[j] == b'#' {
                    hashes += 1;
                    j += 1;
                }
                if raw && b.get(j) == Some(&b'"') {
                    i = skip_raw(b, j + 1, hashes);
                } else {
                    i += 1;
                    while i < n && is_ident(b[i]) {
                        i += 1;
                    }
                }
                ended = false;
            }
            b'\'' => {
                if b.get(i + 1) == Some(&b'\\') {
                    // '\n', '\'', '\u{..}'
                    let mut j = i + 3;
                    while j < n && b[j] != b'\'' && b[j] != b'\n' {
                        j += 1;
                    }
                    i = j + 1;
                } else {
                    let len = text[i + 1..].chars().next().map_or(1, char::len_utf8);
                    if b.get(i + 1 + len) == Some(&b'\'') {
                        i += 2 + len;
                    } else {
                        // A lifetime or label.
                        i += 1;
                    }
                }
                ended = false;
            }
            b'(' | b'[' | b'{' => {
                depth += 1;
                ended = false;
                i += 1;
            }
            b')' | b']' | b'}' => {
                depth = depth.saturating_sub(1);
                ended = c == b'}' && depth == 0;
                i += 1;
            }
            b';' => {
                ended = depth == 0;
                i += 1;
            }
            c if c.is_ascii_whitespace() => i += 1,
            _ => {
                ended = false;
                i += 1;
            }
        }
    }
    if start < n || out.is_empty() {
        out.push(Span::new(start, n));
    }
    out
}

/// After a `"`: the index after the closing quote.
fn skip_quoted(b: &[u8], mut i: usize) -> usize {
    while i < b.len() {
        match b[i] {
            b'\\' => i += 2,
            b'"' => return i + 1,
            _ => i += 1,
        }
    }
    b.len()
}

/// After a raw string's opening quote: the index after its closing `"#…`.
fn skip_raw(b: &[u8], mut i: usize, hashes: usize) -> usize {
    while i < b.len() {
        if b[i] == b'"'
            && b[i + 1..]
                .iter()
                .take(hashes)
                .filter(|&&h| h == b'#')
                .count()
                == hashes
        {
            return i + 1 + hashes;
        }
        i += 1;
    }
    b.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parts(text: &str) -> Vec<&str> {
        split(text).iter().map(|s| &text[s.start..s.end]).collect()
    }

    #[test]
    fn parts_end_with_items_at_line_ends() {
        let text = "use a::b;\n\n/// doc\nfn f() {\n    let s = \"}\";\n}\nstruct S; struct T;\nfn g() { '}'; } // c\nconst C: S = S {};\n";
        assert_eq!(
            parts(text),
            [
                "use a::b;\n",
                "\n/// doc\nfn f() {\n    let s = \"}\";\n}\n",
                "struct S; struct T;\n",
                "fn g() { '}'; } // c\n",
                "const C: S = S {};\n",
            ]
        );
        assert_eq!(parts("fn f() {}"), ["fn f() {}"]);
        assert_eq!(parts(""), [""]);
        assert_eq!(
            parts(
                "fn f<'a>(x: &'a str) { r#\"}\"#; '\\''; }\n/* a\n*/ fn g() {} /* b\n*/\nfn h() {}"
            ),
            [
                "fn f<'a>(x: &'a str) { r#\"}\"#; '\\''; }\n",
                "/* a\n*/ fn g() {} /* b\n*/\n",
                "fn h() {}"
            ]
        );
    }
}
