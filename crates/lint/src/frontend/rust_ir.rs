//! syn → the dataflow IR of `halfpixel-flow`.
//!
//! Every `fn` item, method and trait default method becomes an IR function,
//! and so does a trait method declared without a body (its parameters
//! only, named `Trait::m`: what its callers pass is all it says); closures
//! are lowered inline where they are written. Locals are SSA
//! variables (`let mut`, `+=`, shadowing and assignments in branches all
//! become values and phis); local tuple and struct literals are read back
//! field by field; paths are resolved through the file's `use` items, so
//! `use image::ImageBuffer as Buf; Buf::from_fn(…)` calls
//! `image::ImageBuffer::from_fn`. What a call does is not decided here but
//! by `halfpixel_flow::api`.

use halfpixel_flow::hash::HashMap;

use super::rust_crate::{CrateScope, FieldWrite, Method};
use halfpixel_flow::ir::{
    BinOp, Builtin, Callee, Module, Op, Param, Scalar, Span, Terminator, Ty, UnOp, ValueId,
};
use halfpixel_flow::ssa::{Builder, Var};
use syn::spanned::Spanned;
use syn::visit::Visit;

/// Lowers a parsed file whose text starts `offset` bytes into the source.
pub fn lower_file(file: &syn::File, text: &str, offset: usize) -> Module {
    lower_file_in(file, text, offset, None).0
}

/// [`lower_file`], as file number `file` of the crate `krate` when given,
/// and what lowering found for the crate's summary.
pub fn lower_file_in(
    file: &syn::File,
    text: &str,
    offset: usize,
    krate: Option<(std::sync::Arc<CrateScope>, usize)>,
) -> (Module, CrateUse) {
    let mut scope = FileScope::new(use_entries(file), &fn_names(file))
        .with_tables(tables(file).into_iter().filter_map(|(n, p)| p.then_some(n)));
    if let Some((k, i)) = krate {
        scope = scope.in_crate(k, i);
    }
    let mut module = Module::default();
    lower_into(file, text, offset, &scope, &mut module);
    (module, scope.take_crate_use())
}

/// The byte offsets of a parsed text's line and column positions, which
/// is what a span's byte range is: `proc_macro2::Span::byte_range` counts
/// characters from the nearest position it was asked before and caches
/// every answer in an ordered map, which cost about a tenth of a lint;
/// this is a table of line starts built once per text.
pub(crate) struct Positions<'t> {
    text: &'t str,
    /// The byte offset of each line's start (lines end with `\n`, as
    /// proc_macro2 counts them), and whether the line is ASCII (a column is
    /// then a byte count).
    lines: Vec<(usize, bool)>,
}

impl<'t> Positions<'t> {
    pub(crate) fn new(text: &'t str) -> Self {
        let mut lines = Vec::new();
        let mut start = 0;
        for line in text.split_inclusive('\n') {
            lines.push((start, line.is_ascii()));
            start += line.len();
        }
        if text.is_empty() || text.ends_with('\n') {
            lines.push((start, true));
        }
        Positions { text, lines }
    }

    /// The byte offset of a 1-based line and 0-based column (in
    /// characters); line 0 (a span made by a macro, not read from the
    /// text) is offset 0, as `byte_range` gives.
    fn byte(&self, at: proc_macro2::LineColumn) -> usize {
        let Some(&(start, ascii)) = at.line.checked_sub(1).and_then(|l| self.lines.get(l)) else {
            return 0;
        };
        if ascii {
            return (start + at.column).min(self.text.len());
        }
        let rest = &self.text[start..];
        rest.char_indices()
            .nth(at.column)
            .map_or(self.text.len(), |(b, _)| start + b)
    }

    /// A span's byte range in the text, shifted by `offset`.
    pub(crate) fn span(&self, s: proc_macro2::Span, offset: usize) -> Span {
        Span::new(self.byte(s.start()) + offset, self.byte(s.end()) + offset)
    }
}

/// What a function sees of the rest of its file: the paths `use` items
/// name, and the file's functions by name (the last of a name wins; a
/// function of an inherent `impl T` is named `T::f`, a trait method
/// declared without a body `Trait::f`).
#[derive(Default)]
pub struct FileScope {
    uses: HashMap<String, String>,
    fns: HashMap<String, usize>,
    /// The functions named `T::m` by `m`, when one alone has that name.
    methods: HashMap<String, Option<usize>>,
    /// The `const`s and `static`s that are permutation tables
    /// ([`halfpixel_flow::ir::Function::permutations`]).
    permutations: std::collections::HashSet<String>,
    /// The names looked up among `fns`, in order.
    looked_up: std::cell::RefCell<Vec<String>>,
    /// The crate the file is part of, and the file's index in it.
    krate: Option<(std::sync::Arc<CrateScope>, usize)>,
    /// What lowering found for the crate's summary and took from it.
    crate_use: std::cell::RefCell<CrateUse>,
    /// A `use` item brings in a crate whose bounding-box methods the
    /// library table knows ([`halfpixel_flow::api::is_float_bounds_crate`]).
    bounds_library: bool,
}

/// What lowering a file found for its crate's summary
/// ([`super::rust_crate::FileSummary`]) and took from the crate.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CrateUse {
    /// The methods of other files its calls call, in order of first call.
    pub externals: Vec<(String, Method)>,
    pub writes: Vec<FieldWrite>,
}

impl FileScope {
    /// `uses` as [`use_entries`] lists them (later ones win), `fns` in the
    /// order of the module's functions.
    pub fn new(uses: impl IntoIterator<Item = (String, String)>, fns: &[String]) -> Self {
        let mut methods: HashMap<String, Option<usize>> = HashMap::default();
        for (i, n) in fns.iter().enumerate() {
            if let Some((_, m)) = n.rsplit_once("::") {
                methods
                    .entry(m.to_string())
                    .and_modify(|found| *found = None)
                    .or_insert(Some(i));
            }
        }
        let mut uses: HashMap<String, String> = uses.into_iter().collect();
        // A path that starts with a name the file brings in goes through
        // it: `use gfx::Canvas` of the file's own `mod gfx` is
        // `crate::gfx::Canvas`, and `type Target = Sk;` after `use
        // skia::Surface as Sk;` is `skia::Surface`.
        let local: HashMap<String, String> = uses
            .iter()
            .filter(|(name, path)| !name.starts_with(GLOB) && path.as_str() != name.as_str())
            .map(|(name, path)| (name.clone(), path.clone()))
            .collect();
        for (name, path) in uses.iter_mut() {
            if name.starts_with(GLOB) {
                continue;
            }
            let first = path.split("::").next().unwrap_or_default();
            if let Some(full) = local.get(first).filter(|full| *full != path) {
                *path = format!("{full}{}", &path[first.len()..]);
            }
        }
        let bounds_library = uses.values().any(|path| {
            halfpixel_flow::api::is_float_bounds_crate(path.split("::").next().unwrap_or(path))
        });
        FileScope {
            bounds_library,
            uses,
            fns: fns
                .iter()
                .enumerate()
                .map(|(i, n)| (n.clone(), i))
                .collect(),
            methods,
            permutations: Default::default(),
            looked_up: Default::default(),
            krate: None,
            crate_use: Default::default(),
        }
    }

    /// The same scope, for file number `file` of the crate `krate`.
    pub fn in_crate(mut self, krate: std::sync::Arc<CrateScope>, file: usize) -> Self {
        self.krate = Some((krate, file));
        self
    }

    /// What lowering found for the crate and took from it so far, emptied.
    pub fn take_crate_use(&self) -> CrateUse {
        std::mem::take(&mut self.crate_use.borrow_mut())
    }

    /// The method of another file of the crate a call of `name` on a
    /// receiver of type `receiver` calls: its index among the file's
    /// external methods ([`CrateUse::externals`]).
    fn crate_method(&self, name: &str, receiver: Option<&str>) -> Option<usize> {
        let (krate, file) = self.krate.as_ref()?;
        let mut used = self.crate_use.borrow_mut();
        let (path, m) = krate.method(*file, name, receiver)?;
        let at = format!("{path}:{}", m.line);
        if let Some(i) = used
            .externals
            .iter()
            .position(|(p, e)| *p == at && e.name == m.name && e.owner == m.owner)
        {
            return Some(i);
        }
        used.externals.push((at, m.clone()));
        Some(used.externals.len() - 1)
    }

    fn crate_scope(&self) -> Option<&CrateScope> {
        self.krate.as_ref().map(|(k, _)| &**k)
    }

    /// The same scope, where the items named `permutations` are
    /// permutation tables ([`tables`]).
    pub fn with_tables(mut self, permutations: impl IntoIterator<Item = String>) -> Self {
        self.permutations = permutations.into_iter().collect();
        self
    }

    /// A name read as a path is a permutation table of the file (the
    /// lookup is recorded as `static NAME`, so the incremental lint
    /// groups the reader with the part that declares `NAME`).
    fn permutation(&self, name: &str) -> bool {
        self.looked_up.borrow_mut().push(format!("{STATIC}{name}"));
        self.permutations.contains(name)
    }

    /// The function a call of `name` calls, without recording the lookup
    /// (`.m`: the method [`FileScope::method`] finds).
    pub fn function(&self, name: &str) -> Option<usize> {
        match name.strip_prefix('.') {
            Some(m) => self.methods.get(m).copied().flatten(),
            None => self.fns.get(name).copied(),
        }
    }

    /// `recv.m(…)` of a receiver of unknown type: the one method of the
    /// file's inherent `impl`s and trait declarations named `m`, if there
    /// is one (the lookup is recorded, so the incremental lint groups the
    /// caller with it).
    fn method(&self, name: &str) -> Option<usize> {
        self.looked_up.borrow_mut().push(format!(".{name}"));
        self.methods.get(name).copied().flatten()
    }

    /// A method of the file's `impl`s or trait declarations is named `name`.
    fn declares_method(&self, name: &str) -> bool {
        self.methods.contains_key(name)
    }

    fn local_fn(&self, name: &str) -> Option<usize> {
        self.looked_up.borrow_mut().push(name.to_string());
        self.fns.get(name).copied()
    }

    /// The names lowering looked up among the file's functions so far
    /// (what a function's IR depends on besides its own text), emptied.
    pub fn take_looked_up(&self) -> Vec<String> {
        std::mem::take(&mut self.looked_up.borrow_mut())
    }
}

/// The `(name, path)` of each name the file's top-level `use` items, type
/// aliases, types and inline modules bring into scope, in order.
pub fn use_entries(file: &syn::File) -> Vec<(String, String)> {
    let mut uses = Vec::new();
    for item in &file.items {
        match item {
            syn::Item::Use(u) => collect_use(&u.tree, &mut Vec::new(), &mut uses),
            // The file's own types and inline modules: `crate::Canvas`,
            // whatever a glob import brings.
            syn::Item::Struct(syn::ItemStruct { ident, .. })
            | syn::Item::Enum(syn::ItemEnum { ident, .. })
            | syn::Item::Union(syn::ItemUnion { ident, .. }) => {
                uses.push((ident.to_string(), format!("crate::{ident}")));
            }
            syn::Item::Mod(m) if m.content.is_some() => {
                uses.push((m.ident.to_string(), format!("crate::{}", m.ident)));
            }
            // `mod layout;` then `use layout::Run;`: a module of this crate.
            syn::Item::Mod(m) => {
                uses.push((m.ident.to_string(), format!("self::{}", m.ident)));
            }
            // `type Surface = skia::Canvas;` names a type as a `use` would.
            syn::Item::Type(t) => {
                if let syn::Type::Path(p) = &*t.ty {
                    if p.qself.is_none() && p.path.leading_colon.is_none() {
                        let path: Vec<String> = p
                            .path
                            .segments
                            .iter()
                            .map(|s| s.ident.to_string())
                            .collect();
                        uses.push((t.ident.to_string(), path.join("::")));
                    }
                }
            }
            _ => {}
        }
    }
    uses
}

/// A type whose methods are those of the one value it wraps (`Box<T>`,
/// `Arc<T>`, bevy's `Res<T>`, `Option<T>` once unwrapped): its annotation
/// and its `new(x)` have the wrapped value's type.
fn is_wrapper(name: &str) -> bool {
    matches!(
        name,
        "Res" | "ResMut" | "Mut" | "Ref" | "RefMut" | "Box" | "Rc" | "Arc" | "Option"
    )
}

/// The names of the `const` and `static` items declared in a function's
/// body (not in functions nested in it).
fn local_items(body: &syn::Block) -> Vec<String> {
    #[derive(Default)]
    struct Items(Vec<String>);
    impl<'a> Visit<'a> for Items {
        fn visit_item_const(&mut self, c: &'a syn::ItemConst) {
            self.0.push(c.ident.to_string());
        }
        fn visit_item_static(&mut self, s: &'a syn::ItemStatic) {
            self.0.push(s.ident.to_string());
        }
        fn visit_item_fn(&mut self, _: &'a syn::ItemFn) {}
    }
    let mut items = Items::default();
    items.visit_block(body);
    items.0
}

/// The trait bounds of a signature's type parameters, inline and in its
/// `where` clause: `(parameter, trait)`.
fn trait_bounds(sig: &syn::Signature) -> impl Iterator<Item = (&syn::Ident, &syn::Path)> + '_ {
    fn trait_path(b: &syn::TypeParamBound) -> Option<&syn::Path> {
        match b {
            syn::TypeParamBound::Trait(t) => Some(&t.path),
            _ => None,
        }
    }
    let inline = sig.generics.type_params().flat_map(move |t| {
        t.bounds
            .iter()
            .filter_map(trait_path)
            .map(move |b| (&t.ident, b))
    });
    let clause = sig.generics.where_clause.iter().flat_map(move |w| {
        w.predicates.iter().flat_map(move |p| match p {
            syn::WherePredicate::Type(pt) => match &pt.bounded_ty {
                syn::Type::Path(tp) if tp.path.segments.len() == 1 => {
                    let ident = &tp.path.segments[0].ident;
                    pt.bounds
                        .iter()
                        .filter_map(trait_path)
                        .map(move |b| (ident, b))
                        .collect::<Vec<_>>()
                }
                _ => Vec::new(),
            },
            _ => Vec::new(),
        })
    });
    inline.chain(clause)
}

/// A method name of std's collections, slices, iterators, options and
/// results: on a receiver of unknown type, no evidence the receiver is
/// the crate's.
fn is_std_method(name: &str) -> bool {
    matches!(
        name,
        "first"
            | "first_mut"
            | "last"
            | "last_mut"
            | "get"
            | "get_mut"
            | "pop"
            | "pop_front"
            | "pop_back"
            | "push"
            | "remove"
            | "swap_remove"
            | "insert"
            | "take"
            | "replace"
            | "iter"
            | "iter_mut"
            | "into_iter"
            | "chunks"
            | "chunks_mut"
            | "windows"
            | "split"
            | "split_at"
            | "next"
            | "next_back"
            | "nth"
            | "peek"
            | "find"
            | "map"
            | "filter"
            | "min"
            | "max"
            | "min_by"
            | "max_by"
            | "unwrap"
            | "expect"
            | "unwrap_or"
            | "cloned"
            | "copied"
            | "clone"
            | "as_ref"
            | "as_mut"
            | "borrow"
            | "borrow_mut"
            | "lock"
            | "read"
            | "write"
            | "len"
            | "is_empty"
            | "contains"
            | "values"
            | "values_mut"
            | "keys"
            | "entry"
            | "drain"
            | "collect"
            | "rev"
            | "skip"
            | "step_by"
            | "zip"
            | "enumerate"
            | "sum"
            | "fold"
            | "to_vec"
            | "to_owned"
            | "reduce"
            | "split_first"
            | "split_last"
            | "pop_first"
            | "pop_last"
            | "front"
            | "front_mut"
            | "back"
            | "back_mut"
            | "or_insert"
            | "or_insert_with"
            | "or_default"
            | "rfind"
            | "recv"
            | "try_recv"
            | "min_by_key"
            | "max_by_key"
            | "last_key_value"
            | "first_key_value"
            | "get_key_value"
            | "nth_back"
            | "scan"
            | "try_fold"
            | "unwrap_or_default"
            | "unwrap_or_else"
            | "ok"
            | "err"
            | "and_then"
            | "flatten"
            | "chain"
            | "cycle"
            | "last_entry"
            | "first_entry"
            | "range"
            | "range_mut"
    )
}

/// A method of an iterator or container whose closure takes an element
/// as its first parameter (not `fold`'s or `scan`'s accumulator).
fn takes_element_first(name: &str) -> bool {
    matches!(
        name,
        "for_each"
            | "map"
            | "filter"
            | "filter_map"
            | "flat_map"
            | "any"
            | "all"
            | "find"
            | "find_map"
            | "position"
            | "inspect"
            | "take_while"
            | "skip_while"
            | "map_while"
            | "retain"
            | "retain_mut"
            | "max_by_key"
            | "min_by_key"
            | "partition"
            | "sort_by_key"
    )
}

/// `Option<T>` or `Result<T, ..>`.
fn is_option(t: &str) -> bool {
    let base = t.split('<').next().unwrap_or(t);
    matches!(
        base.rsplit("::").next().unwrap_or(base),
        "Option" | "Result"
    )
}

/// The element type of a container type (`Vec<T>`, `[T]`, `Option<T>`,
/// `VecDeque<T>`, `HashSet<T>`, `BTreeSet<T>`).
fn element(t: &str) -> Option<&str> {
    if let Some(inner) = t.strip_prefix('[').and_then(|t| t.strip_suffix(']')) {
        return Some(inner);
    }
    let (base, rest) = t.split_once('<')?;
    let base = base.rsplit("::").next().unwrap_or(base);
    matches!(
        base,
        "Vec"
            | "VecDeque"
            | "Option"
            | "Result"
            | "HashSet"
            | "BTreeSet"
            | "Iterator"
            | "Enumerate"
    )
    .then(|| rest.strip_suffix('>'))
    .flatten()
}

/// A type of the crate (`crate::Name`, or a single name, generics
/// dropped): its last segment; `None` for another crate's or std's.
fn crate_type(t: &str) -> Option<&str> {
    let base = t.split('<').next().unwrap_or(t).trim();
    if is_foreign_type(base) {
        return None;
    }
    base.rsplit("::").next()
}

/// A type named by another crate's path (`ext::Sink`; not `crate::`,
/// `self::`, `super::`), a std container or a slice: no type of the file.
/// A wrapper ([`is_wrapper`]) is none: it calls what it wraps.
fn is_foreign_type(base: &str) -> bool {
    const STD: &[&str] = &[
        "Vec", "VecDeque", "HashMap", "HashSet", "BTreeMap", "BTreeSet", "String", "str", "Option",
        "Result", "RefCell", "Cell",
    ];
    let mut segments = base.split("::");
    let first = segments.next().unwrap_or("");
    let pathed = segments.next().is_some() && !matches!(first, "crate" | "self" | "super");
    pathed || base.starts_with('[') || STD.contains(&base)
}

/// What a recorded lookup of a `const` or `static` starts with
/// ([`FileScope::take_looked_up`]).
pub const STATIC: &str = "static ";

/// The file's top-level `const` and `static` items, in order, and whether
/// each is a permutation table: its initializer is a literal array of the
/// integers `0..n` (n at least 16) in shuffled order (neighbouring
/// entries at least n / 4 apart on average: no ramp, rotated ramp, bell
/// or pair swap of them), or one such run written twice. A table of data
/// (a palette, a profile, a tile map with repeated entries, a lookup ramp)
/// is none: what it maps a cell to still depends on where the cell lies.
pub fn tables(file: &syn::File) -> Vec<(String, bool)> {
    file.items
        .iter()
        .filter_map(|item| match item {
            syn::Item::Const(c) => Some((c.ident.to_string(), is_permutation(&c.expr))),
            syn::Item::Static(st) => Some((st.ident.to_string(), is_permutation(&st.expr))),
            _ => None,
        })
        .collect()
}

fn is_permutation(e: &syn::Expr) -> bool {
    let syn::Expr::Array(a) = e else {
        return false;
    };
    let entries: Option<Vec<u128>> = a
        .elems
        .iter()
        .map(|e| match e {
            syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Int(i),
                ..
            }) => i.base10_parse().ok(),
            _ => None,
        })
        .collect();
    let Some(entries) = entries else {
        return false;
    };
    let half = entries.len() / 2;
    let run = if entries.len() % 2 == 0 && entries[..half] == entries[half..] {
        &entries[..half]
    } else {
        &entries[..]
    };
    let mut sorted = run.to_vec();
    sorted.sort_unstable();
    let of_its_indices = sorted.iter().zip(0u128..).all(|(v, i)| *v == i);
    // How far apart neighbouring entries are: about n / 3 on average in a
    // shuffle of 0..n; a ramp, a rotated ramp, a bell or swapped pairs of
    // the same numbers keep neighbours near (a mean of 1 or 2), and so
    // does a table shuffled only in part.
    let n = run.len() as u128;
    let spread: u128 = run.windows(2).map(|w| w[0].abs_diff(w[1])).sum();
    n >= 16 && of_its_indices && 4 * spread >= n * (n - 1)
}

/// The names of the functions [`lower_into`] lowers, in its order.
pub fn fn_names(file: &syn::File) -> Vec<String> {
    let mut names = Collector::default();
    names.visit_file(file);
    names
        .items
        .into_iter()
        .map(|item| match item.owner {
            Some(t) => format!("{t}::{}", item.name),
            None => item.name,
        })
        .collect()
}

/// Lowers the functions of `file` (a whole file, or the items of a part of
/// one, starting `offset` bytes into the source) into `module`, resolving
/// names in `scope`.
pub fn lower_into(
    file: &syn::File,
    text: &str,
    offset: usize,
    scope: &FileScope,
    module: &mut Module,
) {
    let positions = Positions::new(text);
    let mut names = Collector::default();
    names.visit_file(file);
    // Methods of other files of the crate follow the file's functions.
    let externals = module.functions.len() + names.items.len();
    for Item {
        name,
        owner,
        sig,
        generics,
        body,
        test,
        self_ty,
    } in &names.items
    {
        let mut l = Lowerer {
            b: Builder::new(name.clone(), positions.span(sig.span(), offset), None),
            fid: module.functions.len(),
            closure_param: None,
            test: *test,
            local_items: body.map(local_items).unwrap_or_default(),
            externals,
            offset,
            positions: &positions,
            scope,
            owner: owner.clone(),
            generics,
            sig,
            scopes: vec![HashMap::default()],
            loops: Vec::new(),
            aggregates: HashMap::default(),
            block: 0,
            lambda_depth: 0,
            nominal: HashMap::default(),
            var_nominal: HashMap::default(),
        };
        for (i, input) in sig.inputs.iter().enumerate() {
            match input {
                syn::FnArg::Typed(pt) => {
                    let ty = l.type_of(&pt.ty);
                    let pspan = l.span(&pt.pat);
                    let name = pat_name(&pt.pat).unwrap_or_else(|| format!("arg{i}"));
                    let n = l.b.add_param(Param {
                        name: name.clone(),
                        ty,
                        span: pspan,
                        builtin: spirv_builtin(&pt.attrs),
                        annotated: true,
                    });
                    let v = l.b.push(0, Op::Param(n), ty, pspan);
                    if let Some(t) = l.type_path(&pt.ty) {
                        l.nominal.insert(v, t);
                    }
                    l.b.set_name(v, &name);
                    l.bind_pat(&pt.pat, v);
                }
                syn::FnArg::Receiver(r) => {
                    let rspan = l.span(r);
                    let n = l.b.add_param(Param {
                        name: "self".into(),
                        ty: Ty::UNKNOWN,
                        span: rspan,
                        builtin: None,
                        annotated: true,
                    });
                    let v = l.b.push(0, Op::Param(n), Ty::UNKNOWN, rspan);
                    // `self` of an `impl` of the file's or crate's type.
                    if let Some(t) = self_ty.as_ref() {
                        l.nominal.insert(v, format!("crate::{t}"));
                    }
                    l.declare("self", v);
                }
            }
        }
        let result = body.and_then(|body| l.block_expr(body));
        let end = l.block;
        l.b.terminate(end, Terminator::Return(result));
        module.functions.push(l.b.finish());
    }
    let used = scope.crate_use.borrow();
    for (at, m) in used.externals.iter() {
        let mut b = Builder::new(format!("{}::{}", m.owner, m.name), Span::default(), None);
        b.declared_in(at.clone());
        for p in &m.params {
            let n = b.add_param(p.clone());
            let v = b.push(0, Op::Param(n), p.ty, Span::default());
            b.set_name(v, &p.name);
        }
        b.terminate(0, Terminator::Return(None));
        module.functions.push(b.finish());
    }
}

struct Item<'a> {
    name: String,
    /// The type of the inherent `impl` the function is in, or the trait
    /// that declares it without a body.
    owner: Option<String>,
    sig: &'a syn::Signature,
    /// The type parameters in scope: the function's and its `impl`'s or
    /// trait's (`Self` too).
    generics: Vec<String>,
    /// `None`: a trait method declared without a body.
    body: Option<&'a syn::Block>,
    /// The self type of the `impl` the function is in (inherent or of a
    /// trait), last segment.
    self_ty: Option<String>,
    /// In test code: a `#[test]` or `#[cfg(test)]` function, or in a
    /// `#[cfg(test)]` module.
    test: bool,
}

#[derive(Default)]
struct Collector<'f> {
    items: Vec<Item<'f>>,
    /// The self type of the inherent `impl` being visited.
    owner: Option<String>,
    /// The trait being visited.
    in_trait: Option<String>,
    /// The type parameters of the `impl` or trait being visited.
    outer_generics: Vec<String>,
    /// In a `#[cfg(test)]` module.
    in_test: bool,
    /// The self type of the `impl` being visited.
    self_ty: Option<String>,
}

/// `#[test]`, `#[cfg(test)]` or `#[cfg(all(test, ..))]`.
pub(crate) fn is_test(attrs: &[syn::Attribute]) -> bool {
    fn test_only(meta: &syn::Meta) -> bool {
        match meta {
            syn::Meta::Path(p) => p.is_ident("test"),
            syn::Meta::List(l) if l.path.is_ident("all") => l
                .parse_args_with(
                    syn::punctuated::Punctuated::<syn::Meta, syn::Token![,]>::parse_terminated,
                )
                .is_ok_and(|ms| ms.iter().any(test_only)),
            _ => false,
        }
    }
    attrs.iter().any(|a| {
        a.path().is_ident("test")
            || (a.path().is_ident("cfg")
                && a.parse_args::<syn::Meta>().is_ok_and(|m| test_only(&m)))
    })
}

/// The names of the type parameters `g` declares.
fn type_params(g: &syn::Generics) -> impl Iterator<Item = String> + '_ {
    g.type_params().map(|t| t.ident.to_string())
}

impl<'f> Collector<'f> {
    fn push(
        &mut self,
        sig: &'f syn::Signature,
        body: Option<&'f syn::Block>,
        owner: Option<String>,
        attrs: &[syn::Attribute],
    ) {
        let mut generics = self.outer_generics.clone();
        generics.extend(type_params(&sig.generics));
        self.items.push(Item {
            name: sig.ident.to_string(),
            owner,
            sig,
            generics,
            body,
            test: self.in_test || is_test(attrs),
            self_ty: self.self_ty.clone(),
        });
    }
}

impl<'f> Visit<'f> for Collector<'f> {
    fn visit_item_mod(&mut self, m: &'f syn::ItemMod) {
        let outer = self.in_test;
        self.in_test |= is_test(&m.attrs);
        syn::visit::visit_item_mod(self, m);
        self.in_test = outer;
    }
    fn visit_item_fn(&mut self, f: &'f syn::ItemFn) {
        let outer_generics = std::mem::take(&mut self.outer_generics);
        self.push(&f.sig, Some(&f.block), None, &f.attrs);
        let owner = self.owner.take();
        let in_trait = self.in_trait.take();
        syn::visit::visit_item_fn(self, f);
        self.owner = owner;
        self.in_trait = in_trait;
        self.outer_generics = outer_generics;
    }
    fn visit_item_trait(&mut self, t: &'f syn::ItemTrait) {
        let outer = self.in_trait.replace(t.ident.to_string());
        let generics = type_params(&t.generics)
            .chain(["Self".to_string()])
            .collect();
        let outer_generics = std::mem::replace(&mut self.outer_generics, generics);
        syn::visit::visit_item_trait(self, t);
        self.in_trait = outer;
        self.outer_generics = outer_generics;
    }
    fn visit_item_impl(&mut self, i: &'f syn::ItemImpl) {
        let owner = match (&i.trait_, &*i.self_ty) {
            (None, syn::Type::Path(p)) if p.qself.is_none() => {
                p.path.segments.last().map(|s| s.ident.to_string())
            }
            _ => None,
        };
        let outer = std::mem::replace(&mut self.owner, owner);
        let self_ty = match &*i.self_ty {
            syn::Type::Path(p) if p.qself.is_none() => {
                p.path.segments.last().map(|s| s.ident.to_string())
            }
            _ => None,
        };
        let outer_self = std::mem::replace(&mut self.self_ty, self_ty);
        let generics = type_params(&i.generics)
            .chain(["Self".to_string()])
            .collect();
        let outer_generics = std::mem::replace(&mut self.outer_generics, generics);
        let outer_test = self.in_test;
        self.in_test |= is_test(&i.attrs);
        syn::visit::visit_item_impl(self, i);
        self.in_test = outer_test;
        self.self_ty = outer_self;
        self.owner = outer;
        self.outer_generics = outer_generics;
    }
    fn visit_impl_item_fn(&mut self, f: &'f syn::ImplItemFn) {
        self.push(&f.sig, Some(&f.block), self.owner.clone(), &f.attrs);
        let owner = self.owner.take();
        let in_trait = self.in_trait.take();
        syn::visit::visit_impl_item_fn(self, f);
        self.owner = owner;
        self.in_trait = in_trait;
    }
    fn visit_trait_item_fn(&mut self, f: &'f syn::TraitItemFn) {
        match &f.default {
            Some(b) => self.push(&f.sig, Some(b), None, &f.attrs),
            // Only a method: a bodiless `fn` with no receiver is no
            // function anything resolves a method call to.
            None if matches!(f.sig.inputs.first(), Some(syn::FnArg::Receiver(_))) => {
                let owner = self.in_trait.clone();
                self.push(&f.sig, None, owner, &f.attrs);
            }
            None => {}
        }
        let in_trait = self.in_trait.take();
        syn::visit::visit_trait_item_fn(self, f);
        self.in_trait = in_trait;
    }
}

fn collect_use(tree: &syn::UseTree, prefix: &mut Vec<String>, out: &mut Vec<(String, String)>) {
    match tree {
        syn::UseTree::Path(p) => {
            prefix.push(p.ident.to_string());
            collect_use(&p.tree, prefix, out);
            prefix.pop();
        }
        syn::UseTree::Name(n) => {
            let name = n.ident.to_string();
            if name != "self" {
                let mut full = prefix.clone();
                full.push(name.clone());
                out.push((name, full.join("::")));
            } else if let Some(last) = prefix.last() {
                out.push((last.clone(), prefix.join("::")));
            }
        }
        syn::UseTree::Rename(r) => {
            let mut full = prefix.clone();
            full.push(r.ident.to_string());
            out.push((r.rename.to_string(), full.join("::")));
        }
        syn::UseTree::Group(g) => {
            for t in &g.items {
                collect_use(t, prefix, out);
            }
        }
        // `use bevy::prelude::*`: under a key no identifier has, for
        // the types a glob may bring in (see `Lowerer::type_path`).
        syn::UseTree::Glob(_) => {
            let path = prefix.join("::");
            out.push((format!("{GLOB}{path}"), path));
        }
    }
}

/// The prefix of a glob import's key among the `use` entries.
const GLOB: &str = "*";

fn pat_name(p: &syn::Pat) -> Option<String> {
    match p {
        syn::Pat::Ident(i) => Some(i.ident.to_string()),
        syn::Pat::Type(t) => pat_name(&t.pat),
        syn::Pat::Reference(r) => pat_name(&r.pat),
        _ => None,
    }
}

/// rust-gpu entry-point parameters: `#[spirv(frag_coord)]`,
/// `#[spirv(global_invocation_id)]`, `#[spirv(vertex_index)]`.
pub(crate) fn spirv_builtin(attrs: &[syn::Attribute]) -> Option<Builtin> {
    for attr in attrs {
        if !attr.path().is_ident("spirv") {
            continue;
        }
        let tokens = attr.meta.require_list().ok()?.tokens.to_string();
        for word in tokens.split(|c: char| !c.is_alphanumeric() && c != '_') {
            match word {
                "frag_coord" => return Some(Builtin::FragPosition),
                "global_invocation_id" | "local_invocation_id" | "workgroup_id" => {
                    return Some(Builtin::InvocationId)
                }
                "num_workgroups" => return Some(Builtin::NumWorkgroups),
                "vertex_index" | "instance_index" => return Some(Builtin::VertexIndex),
                _ => {}
            }
        }
    }
    None
}

/// The IR type of a written Rust type.
pub fn type_of(ty: &syn::Type) -> Ty {
    match ty {
        syn::Type::Path(p) => match p.path.segments.last() {
            Some(seg) => type_named(&seg.ident.to_string()),
            None => Ty::UNKNOWN,
        },
        syn::Type::Reference(r) => type_of(&r.elem),
        syn::Type::Paren(p) => type_of(&p.elem),
        syn::Type::Group(g) => type_of(&g.elem),
        _ => Ty::UNKNOWN,
    }
}

pub fn type_named(name: &str) -> Ty {
    halfpixel_flow::api::type_named(name)
}

struct Loop {
    header: usize,
    exit: usize,
    label: Option<String>,
    /// The value `break value` gives a `loop`.
    result: Option<Var>,
}

struct Lowerer<'a> {
    b: Builder,
    /// The function's index in the module.
    fid: usize,
    /// The element type a closure being lowered takes as its first
    /// parameter, when the call it is passed to iterates a container.
    closure_param: Option<String>,
    /// The function is test code ([`Item::test`]): its writes say nothing
    /// of what the crate's fields hold.
    test: bool,
    /// The `const` and `static` items declared in the function's body:
    /// they shadow the file's of the same name.
    local_items: Vec<String>,
    /// The index of the first method of another file ([`CrateUse::externals`]).
    externals: usize,
    offset: usize,
    /// Byte offsets of the parsed text's positions.
    positions: &'a Positions<'a>,
    scope: &'a FileScope,
    /// The type of the inherent `impl` the function is in (what `Self`
    /// names).
    owner: Option<String>,
    /// The type parameters in scope (`Self` too): no type a value is
    /// known to have.
    generics: &'a [String],
    /// The function's signature (its type parameters' bounds).
    sig: &'a syn::Signature,
    scopes: Vec<HashMap<String, Var>>,
    loops: Vec<Loop>,
    /// Tuples and struct literals built here, by field name, so reading a
    /// field back gives the value stored in it.
    aggregates: HashMap<ValueId, Vec<(String, ValueId)>>,
    /// The block being filled.
    block: usize,
    lambda_depth: usize,
    /// The type some values are known to have, as a path resolved through
    /// the `use` items with its type argument (`bevy::prelude::Image`,
    /// `bevy::prelude::Assets<bevy::prelude::Image>`): from annotations,
    /// constructors `T::new(…)` and the getters of a container. Only
    /// methods of one library type ask it (`api::typed_method`).
    nominal: HashMap<ValueId, String>,
    /// The same for locals, by variable: a read in a loop is a phi until
    /// the loop's blocks are sealed.
    var_nominal: HashMap<Var, String>,
}

impl Lowerer<'_> {
    fn span(&self, node: &impl Spanned) -> Span {
        self.positions.span(node.span(), self.offset)
    }

    fn push(&mut self, op: Op, ty: Ty, span: Span) -> ValueId {
        self.b.push(self.block, op, ty, span)
    }

    fn ty(&self, v: ValueId) -> Ty {
        self.b.value(v).ty
    }

    fn lookup(&self, name: &str) -> Option<Var> {
        self.scopes.iter().rev().find_map(|s| s.get(name).copied())
    }

    fn declare(&mut self, name: &str, value: ValueId) {
        let ty = self.ty(value);
        let var = self.b.new_var(ty, Some(name.to_string()));
        if let Some(t) = self.nominal_of(value).cloned() {
            self.var_nominal.insert(var, t);
        }
        self.b.def(self.block, var, value);
        self.b.set_name(value, name);
        self.scopes
            .last_mut()
            .expect("a scope")
            .insert(name.to_string(), var);
    }

    fn scoped<T>(&mut self, f: impl FnOnce(&mut Self) -> T) -> T {
        self.scopes.push(HashMap::default());
        let r = f(self);
        self.scopes.pop();
        r
    }

    fn opaque(&mut self, operands: Vec<ValueId>, span: Span) -> ValueId {
        self.push(Op::Opaque(operands), Ty::UNKNOWN, span)
    }

    /// A type as a resolved path with its first type argument
    /// (`Assets<Image>`), through references and the wrappers that deref
    /// or unwrap to it (`ResMut<T>`, `&mut T`, `Option<T>`).
    fn type_path(&self, ty: &syn::Type) -> Option<String> {
        match ty {
            syn::Type::Reference(r) => self.type_path(&r.elem),
            syn::Type::Paren(p) => self.type_path(&p.elem),
            syn::Type::Group(g) => self.type_path(&g.elem),
            syn::Type::Path(p) if p.qself.is_none() => {
                let last = p.path.segments.last()?;
                if p.path.segments.len() == 1 && self.generics.iter().any(|g| last.ident == g) {
                    // `C: skia::Draw`: a type of another crate's trait.
                    return trait_bounds(self.sig)
                        .filter(|(param, _)| last.ident == **param)
                        .map(|(_, bound)| self.resolve_type(bound))
                        .find(|t| is_foreign_type(t));
                }
                let arg = match &last.arguments {
                    syn::PathArguments::AngleBracketed(a) => a.args.iter().find_map(|g| match g {
                        syn::GenericArgument::Type(t) => Some(t),
                        _ => None,
                    }),
                    _ => None,
                };
                let inner = arg.and_then(|a| self.type_path(a));
                match last.ident.to_string().as_str() {
                    name if is_wrapper(name) => inner,
                    _ => {
                        let path = self.resolve_type(&p.path);
                        Some(match inner {
                            Some(inner) => format!("{path}<{inner}>"),
                            None => path,
                        })
                    }
                }
            }
            // `dyn skia::Draw`, `impl Draw`: the trait's path.
            syn::Type::TraitObject(syn::TypeTraitObject { bounds, .. })
            | syn::Type::ImplTrait(syn::TypeImplTrait { bounds, .. }) => {
                bounds.iter().find_map(|b| match b {
                    syn::TypeParamBound::Trait(t) => Some(self.resolve_type(&t.path)),
                    _ => None,
                })
            }
            syn::Type::Slice(syn::TypeSlice { elem, .. })
            | syn::Type::Array(syn::TypeArray { elem, .. }) => {
                self.type_path(elem).map(|t| format!("[{t}]"))
            }
            _ => None,
        }
    }

    /// A type's path through the `use` items; a single name no `use`
    /// names, through the file's glob import (the first, when several).
    fn resolve_type(&self, path: &syn::Path) -> String {
        let resolved = self.resolve_path(path);
        let named = path.segments.len() == 1
            && self
                .scope
                .uses
                .contains_key(&path.segments[0].ident.to_string());
        if path.segments.len() != 1 || named {
            return resolved;
        }
        let mut globs: Vec<&String> = self
            .scope
            .uses
            .iter()
            .filter(|(k, _)| k.starts_with(GLOB))
            .map(|(_, v)| v)
            .collect();
        globs.sort();
        match globs.first() {
            Some(g) => format!("{g}::{resolved}"),
            None => resolved,
        }
    }

    /// The type known for the value `v` of the expression `e`: a local's
    /// (through parentheses, references and dereferences), or `v`'s.
    fn expr_nominal(&self, e: &syn::Expr, v: ValueId) -> Option<String> {
        match e {
            syn::Expr::Path(p) if p.qself.is_none() && p.path.segments.len() == 1 => {
                let var = self.lookup(&p.path.segments[0].ident.to_string())?;
                self.var_nominal.get(&var).cloned()
            }
            syn::Expr::Paren(p) => self.expr_nominal(&p.expr, v),
            syn::Expr::Reference(r) => self.expr_nominal(&r.expr, v),
            syn::Expr::Unary(u) if matches!(u.op, syn::UnOp::Deref(_)) => {
                self.expr_nominal(&u.expr, v)
            }
            _ => self.nominal_of(v).cloned(),
        }
    }

    /// The type [`Lowerer::nominal`] knows for `v`, through reads,
    /// references, dereferences and `?` or `if let Some(x)` unwraps.
    fn nominal_of(&self, mut v: ValueId) -> Option<&String> {
        for _ in 0..8 {
            if let Some(t) = self.nominal.get(&v) {
                return Some(t);
            }
            match &self.b.value(v).op {
                Op::Use(x) | Op::Unary(UnOp::Deref | UnOp::Ref, x) => v = *x,
                Op::Opaque(xs) if xs.len() == 1 => v = xs[0],
                _ => return None,
            }
        }
        None
    }

    /// [`type_of`], through the file's aliases of primitive types
    /// (`type Real = f32;`).
    fn type_of(&self, ty: &syn::Type) -> Ty {
        let t = type_of(ty);
        if t.scalar != Scalar::Unknown {
            return t;
        }
        match ty {
            syn::Type::Path(p) if p.qself.is_none() && p.path.segments.len() == 1 => self
                .scope
                .uses
                .get(&p.path.segments[0].ident.to_string())
                .map(|aliased| type_named(aliased.rsplit("::").next().unwrap_or(aliased)))
                .unwrap_or(t),
            syn::Type::Reference(r) => self.type_of(&r.elem),
            syn::Type::Paren(p) => self.type_of(&p.elem),
            syn::Type::Group(g) => self.type_of(&g.elem),
            _ => t,
        }
    }

    fn unit(&mut self, span: Span) -> ValueId {
        self.opaque(vec![], span)
    }

    /// Starts a new block after a terminator, so code after `return` or
    /// `break` still lowers (into a block nothing jumps to).
    fn dead_block(&mut self) {
        let b = self.b.new_block();
        self.b.seal(b);
        self.block = b;
    }

    fn bind_pat(&mut self, pat: &syn::Pat, v: ValueId) {
        match pat {
            syn::Pat::Ident(i) => {
                if let Some((_, sub)) = &i.subpat {
                    self.bind_pat(sub, v);
                }
                self.declare(&i.ident.to_string(), v);
            }
            syn::Pat::Type(t) => {
                let ty = self.type_of(&t.ty);
                if ty.scalar != Scalar::Unknown && self.ty(v).scalar == Scalar::Unknown {
                    self.b.set_ty(v, ty);
                }
                if let Some(t) = self.type_path(&t.ty) {
                    self.nominal.insert(v, t);
                }
                self.bind_pat(&t.pat, v);
            }
            syn::Pat::Reference(r) => {
                let s = self.span(r);
                let ty = self.ty(v);
                let d = self.push(Op::Unary(UnOp::Deref, v), ty, s);
                self.bind_pat(&r.pat, d);
            }
            syn::Pat::Tuple(t) => {
                // `(i, run)` of an enumerated container: `run` is its element.
                let enumerated = self
                    .nominal_of(v)
                    .and_then(|n| n.strip_prefix("(usize, "))
                    .and_then(|n| n.strip_suffix(')'))
                    .map(str::to_string);
                for (i, p) in t.elems.iter().enumerate() {
                    let f = self.field(v, &i.to_string(), self.span(p));
                    if let (1, Some(e)) = (i, &enumerated) {
                        self.nominal.insert(f, e.clone());
                    }
                    self.bind_pat(p, f);
                }
            }
            syn::Pat::Struct(s) => {
                for fp in &s.fields {
                    let name = match &fp.member {
                        syn::Member::Named(n) => n.to_string(),
                        syn::Member::Unnamed(i) => i.index.to_string(),
                    };
                    let f = self.field(v, &name, self.span(fp));
                    self.bind_pat(&fp.pat, f);
                }
            }
            syn::Pat::TupleStruct(ts) => {
                let s = self.span(ts);
                let inner = self.opaque(vec![v], s);
                let some = ts.path.is_ident("Some") || ts.path.is_ident("Ok");
                if let (true, Some(t)) = (some, self.nominal_of(v).and_then(|t| element(t))) {
                    let t = t.to_string();
                    self.nominal.insert(inner, t);
                }
                for (i, p) in ts.elems.iter().enumerate() {
                    let f = if ts.elems.len() == 1 {
                        inner
                    } else {
                        self.field(inner, &i.to_string(), self.span(p))
                    };
                    self.bind_pat(p, f);
                }
            }
            syn::Pat::Paren(p) => self.bind_pat(&p.pat, v),
            syn::Pat::Or(o) => {
                if let Some(first) = o.cases.first() {
                    let s = self.span(first);
                    let inner = self.opaque(vec![v], s);
                    self.bind_pat(first, inner);
                }
            }
            syn::Pat::Slice(sl) => {
                for p in &sl.elems {
                    let s = self.span(p);
                    let inner = self.opaque(vec![v], s);
                    self.bind_pat(p, inner);
                }
            }
            _ => {}
        }
    }

    /// `base.name`, read back from a local aggregate when it is one.
    fn field(&mut self, base: ValueId, name: &str, span: Span) -> ValueId {
        let mut agg = base;
        while let Op::Use(x) = self.b.value(agg).op {
            agg = x;
        }
        if let Some(fields) = self.aggregates.get(&agg) {
            if let Some((_, v)) = fields.iter().find(|(n, _)| n == name) {
                return *v;
            }
        }
        let bt = self.ty(base);
        let ty = if bt.width > 1 && is_swizzle(name) {
            Ty {
                scalar: bt.scalar,
                width: name.len() as u8,
            }
        } else {
            halfpixel_flow::api::field_type(name)
        };
        let v = self.push(Op::Field(base, name.to_string()), ty, span);
        if bt.width <= 1 && name.parse::<usize>().is_err() {
            self.crate_field(base, name, v);
        }
        v
    }

    /// The struct of the crate `v` is a value of, by its known type (`self`
    /// has its `impl`'s).
    fn crate_struct(&self, v: ValueId) -> Option<String> {
        self.nominal_of(v)
            .and_then(|t| crate_type(t))
            .map(str::to_string)
    }

    /// The field read `v` of `base.name` (a field of a struct of the
    /// crate) can be negative by a write elsewhere in the crate.
    fn crate_field(&mut self, base: ValueId, name: &str, v: ValueId) {
        let Some(k) = self.scope.crate_scope() else {
            return;
        };
        let Some(strukt) = self.crate_struct(base) else {
            return;
        };
        if let Some(t) = k.field_nominal(&strukt, name) {
            self.nominal.insert(v, t.to_string());
        }
        let ty = k.field_type(&strukt, name);
        if let Some(why) = k.negative_field(&strukt, name) {
            let why = why.to_string();
            self.b.negative_elsewhere(v, why);
        }
        if let Some(ty) = ty.filter(|t| t.scalar != Scalar::Unknown) {
            if self.ty(v).scalar == Scalar::Unknown {
                self.b.set_ty(v, ty);
            }
        }
    }

    fn block_expr(&mut self, block: &syn::Block) -> Option<ValueId> {
        self.scoped(|l| {
            let mut last = None;
            let n = block.stmts.len();
            for (i, stmt) in block.stmts.iter().enumerate() {
                last = l.stmt(stmt, i + 1 == n);
            }
            last
        })
    }

    fn stmt(&mut self, stmt: &syn::Stmt, is_last: bool) -> Option<ValueId> {
        match stmt {
            syn::Stmt::Local(local) => {
                let init = local.init.as_ref().map(|i| {
                    let v = self.expr(&i.expr);
                    if let Some((_, diverge)) = &i.diverge {
                        // `let … else { … }`: the else block diverges.
                        let s = self.span(diverge);
                        let cond = self.opaque(vec![v], s);
                        let els = self.b.new_block();
                        let cont = self.b.new_block();
                        self.b.terminate(
                            self.block,
                            Terminator::Branch {
                                cond,
                                then: cont,
                                otherwise: els,
                            },
                        );
                        self.b.seal(els);
                        self.block = els;
                        self.expr(diverge);
                        if !self.b.is_terminated(self.block) {
                            self.b.terminate(self.block, Terminator::Unreachable);
                        }
                        self.b.seal(cont);
                        self.block = cont;
                    }
                    v
                });
                let v = match init {
                    Some(v) => v,
                    None => {
                        let s = self.span(&local.pat);
                        self.push(Op::Undef, Ty::UNKNOWN, s)
                    }
                };
                self.bind_pat(&local.pat, v);
                None
            }
            syn::Stmt::Expr(e, semi) => {
                let v = self.expr(e);
                (semi.is_none() && is_last).then_some(v)
            }
            syn::Stmt::Macro(m) => {
                self.mac(&m.mac);
                None
            }
            syn::Stmt::Item(_) => None,
        }
    }

    /// Macros whose arguments are expressions (`assert!`, `println!`,
    /// `vec![…]`) lower their arguments; others are opaque.
    fn mac(&mut self, mac: &syn::Macro) -> ValueId {
        let s = self.span(mac);
        let args = mac
            .parse_body_with(
                syn::punctuated::Punctuated::<syn::Expr, syn::Token![,]>::parse_terminated,
            )
            .ok();
        let mut vs = Vec::new();
        if let Some(args) = args {
            for a in &args {
                vs.push(self.expr(a));
            }
        }
        let name = mac
            .path
            .segments
            .last()
            .map(|s| s.ident.to_string())
            .unwrap_or_default();
        if name == "vec" {
            return self.push(Op::Construct(vs), Ty::UNKNOWN, s);
        }
        self.opaque(vs, s)
    }

    fn resolve_path(&self, path: &syn::Path) -> String {
        let segs: Vec<String> = path.segments.iter().map(|s| s.ident.to_string()).collect();
        let mut out = Vec::new();
        if let Some(first) = segs.first() {
            match self.scope.uses.get(first) {
                Some(full) => out.push(full.clone()),
                None => out.push(first.clone()),
            }
        }
        out.extend(segs.into_iter().skip(1));
        out.join("::")
    }

    fn lvalue_var(&self, e: &syn::Expr) -> Option<Var> {
        match e {
            syn::Expr::Path(p) if p.path.segments.len() == 1 && p.qself.is_none() => {
                self.lookup(&p.path.segments[0].ident.to_string())
            }
            syn::Expr::Paren(p) => self.lvalue_var(&p.expr),
            syn::Expr::Unary(u) if matches!(u.op, syn::UnOp::Deref(_)) => self.lvalue_var(&u.expr),
            _ => None,
        }
    }

    fn assign(&mut self, target: &syn::Expr, value: ValueId) {
        match self.lvalue_var(target) {
            Some(var) => {
                if let Some(name) = pat_like_name(target) {
                    self.b.set_name(value, &name);
                }
                self.b.def(self.block, var, value)
            }
            None => {
                // A store through a field, index or pointer: its operands
                // are still evaluated.
                let t = self.expr(target);
                // `self.top = …` in the struct's `impl`, `run.top -= dy` of
                // a value of a type of the crate.
                if let Op::Field(base, field) = &self.b.value(t).op {
                    let (base, field) = (*base, field.clone());
                    let strukt = self.crate_struct(base);
                    if let (Some(strukt), false) = (strukt, self.test) {
                        self.scope.crate_use.borrow_mut().writes.push(FieldWrite {
                            strukt,
                            field,
                            function: self.fid,
                            value,
                        });
                    }
                }
                let s = self.span(target);
                self.opaque(vec![t, value], s);
            }
        }
    }

    fn tok(&self, s: proc_macro2::Span) -> Span {
        self.positions.span(s, self.offset)
    }

    fn at(&self, v: ValueId) -> Span {
        self.b.value(v).span
    }

    /// The span of operand `e` lowered to `v`, with its parentheses: a
    /// parenthesized expression is its inner value, but `(a - b) as i32`
    /// starts at the `(`.
    /// From `if` to the last brace of its `else if` chain.
    fn if_span(&self, i: &syn::ExprIf) -> Span {
        let mut span = join(
            self.tok(i.if_token.span),
            self.tok(i.then_branch.brace_token.span.join()),
        );
        let mut next = i.else_branch.as_ref().map(|(_, e)| &**e);
        while let Some(e) = next {
            next = None;
            match e {
                syn::Expr::If(elif) => {
                    span = join(span, self.tok(elif.then_branch.brace_token.span.join()));
                    next = elif.else_branch.as_ref().map(|(_, e)| &**e);
                }
                other => span = join(span, self.head_span(other)),
            }
        }
        span
    }

    /// `v`, as the value of the expression at `span` when the value has
    /// no text of its own (a merge of branches): labels and fixes land on
    /// the expression, never at the start of the file.
    fn spanned(&mut self, v: ValueId, span: Span) -> ValueId {
        if self.b.value(v).span != Span::default() || span == Span::default() {
            return v;
        }
        let ty = self.ty(v);
        self.push(Op::Use(v), ty, span)
    }

    fn outer(&self, e: &syn::Expr, v: ValueId) -> Span {
        match e {
            syn::Expr::Paren(p) => self.tok(p.paren_token.span.join()),
            _ => self.at(v),
        }
    }

    /// The span of an expression without walking it: `Spanned::span`
    /// turns the whole subtree into tokens, which is quadratic over nested
    /// expressions. Composite spans are joined from their parts after the
    /// parts are lowered.
    fn head_span(&self, e: &syn::Expr) -> Span {
        match e {
            syn::Expr::Lit(l) => self.tok(l.lit.span()),
            syn::Expr::Path(p) => self.span(&p.path),
            syn::Expr::Paren(p) => self.tok(p.paren_token.span.join()),
            syn::Expr::Tuple(t) => self.tok(t.paren_token.span.join()),
            syn::Expr::Array(a) => self.tok(a.bracket_token.span.join()),
            syn::Expr::Block(b) => self.tok(b.block.brace_token.span.join()),
            syn::Expr::Unsafe(u) => join(
                self.tok(u.unsafe_token.span),
                self.tok(u.block.brace_token.span.join()),
            ),
            syn::Expr::Const(c) => self.tok(c.block.brace_token.span.join()),
            syn::Expr::While(w) => join(
                self.tok(w.while_token.span),
                self.tok(w.body.brace_token.span.join()),
            ),
            syn::Expr::ForLoop(f) => join(
                self.tok(f.for_token.span),
                self.tok(f.body.brace_token.span.join()),
            ),
            syn::Expr::Loop(l) => join(
                self.tok(l.loop_token.span),
                self.tok(l.body.brace_token.span.join()),
            ),
            syn::Expr::Match(m) => join(
                self.tok(m.match_token.span),
                self.tok(m.brace_token.span.join()),
            ),
            syn::Expr::If(i) => self.tok(i.if_token.span),
            syn::Expr::Macro(m) => self.span(&m.mac),
            syn::Expr::Range(r) => match (&r.start, &r.end) {
                (None, None) => self.span(&r.limits),
                _ => Span::default(),
            },
            _ => Span::default(),
        }
    }

    fn expr(&mut self, e: &syn::Expr) -> ValueId {
        let span = self.head_span(e);
        self.expr_at(e, span)
    }

    fn expr_at(&mut self, e: &syn::Expr, span: Span) -> ValueId {
        match e {
            syn::Expr::Lit(l) => self.lit(&l.lit, span),
            syn::Expr::Path(p) => {
                if p.qself.is_none() && p.path.segments.len() == 1 {
                    let name = p.path.segments[0].ident.to_string();
                    if let Some(var) = self.lookup(&name) {
                        let v = self.b.read(self.block, var);
                        let ty = self.ty(v);
                        return self.push(Op::Use(v), ty, span);
                    }
                }
                let name = self.resolve_path(&p.path);
                let item = p.path.segments[0].ident.to_string();
                let table = p.qself.is_none()
                    && p.path.segments.len() == 1
                    && !self.local_items.contains(&item)
                    && self.scope.permutation(&item);
                let v = self.push(Op::Global(name), Ty::UNKNOWN, span);
                if table {
                    self.b.reads_permutation(v);
                }
                v
            }
            syn::Expr::Paren(p) => self.expr(&p.expr),
            syn::Expr::Group(g) => self.expr(&g.expr),
            syn::Expr::Binary(bin) => self.binary(bin),
            syn::Expr::Unary(u) => {
                let v = self.expr(&u.expr);
                let span = join(self.span(&u.op), self.outer(&u.expr, v));
                let ty = self.ty(v);
                let op = match u.op {
                    syn::UnOp::Neg(_) => UnOp::Neg,
                    syn::UnOp::Not(_) => UnOp::Not,
                    _ => UnOp::Deref,
                };
                self.push(Op::Unary(op, v), ty, span)
            }
            syn::Expr::Reference(r) => {
                let v = self.expr(&r.expr);
                let span = join(self.tok(r.and_token.span), self.outer(&r.expr, v));
                let ty = self.ty(v);
                self.push(Op::Unary(UnOp::Ref, v), ty, span)
            }
            syn::Expr::Cast(c) => {
                let v = self.expr(&c.expr);
                let span = join(self.outer(&c.expr, v), self.span(&*c.ty));
                let ty = self.type_of(&c.ty);
                self.push(Op::Cast(v), ty, span)
            }
            syn::Expr::Assign(a) => {
                let v = self.expr(&a.right);
                let span = self.at(v);
                self.assign(&a.left, v);
                self.unit(span)
            }
            syn::Expr::Field(f) => {
                let base = self.expr(&f.base);
                let span = join(self.outer(&f.base, base), self.span(&f.member));
                let name = match &f.member {
                    syn::Member::Named(n) => n.to_string(),
                    syn::Member::Unnamed(i) => i.index.to_string(),
                };
                self.field(base, &name, span)
            }
            syn::Expr::Index(i) => {
                let base = self.expr(&i.expr);
                let idx = self.expr(&i.index);
                let span = join(
                    self.outer(&i.expr, base),
                    self.tok(i.bracket_token.span.join()),
                );
                let bt = self.ty(base);
                let ty = if bt.width > 1 {
                    Ty { width: 1, ..bt }
                } else {
                    Ty::UNKNOWN
                };
                let v = self.push(Op::Index(base, idx), ty, span);
                if let Some(e) = self.nominal_of(base).and_then(|t| element(t)) {
                    let e = e.to_string();
                    self.nominal.insert(v, e);
                }
                v
            }
            syn::Expr::Call(c) => self.call(c),
            syn::Expr::MethodCall(m) => self.method(m),
            syn::Expr::Tuple(t) => {
                let vs: Vec<ValueId> = t.elems.iter().map(|x| self.expr(x)).collect();
                let v = self.push(Op::Construct(vs.clone()), Ty::UNKNOWN, span);
                let fields = vs
                    .into_iter()
                    .enumerate()
                    .map(|(i, x)| (i.to_string(), x))
                    .collect();
                self.aggregates.insert(v, fields);
                v
            }
            syn::Expr::Array(a) => {
                let vs: Vec<ValueId> = a.elems.iter().map(|x| self.expr(x)).collect();
                let ty = vs
                    .first()
                    .map(|v| self.ty(*v))
                    .filter(|t| t.width == 1 && (2..=4).contains(&vs.len()))
                    .map(|t| t.vector(vs.len() as u8))
                    .unwrap_or(Ty::UNKNOWN);
                self.push(Op::Construct(vs), ty, span)
            }
            syn::Expr::Struct(s) => {
                let span = join(self.span(&s.path), self.tok(s.brace_token.span.join()));
                let mut fields = Vec::new();
                let mut vs = Vec::new();
                let path = self.resolve_path(&s.path);
                let hue = halfpixel_flow::api::hue_field(&path);
                for f in &s.fields {
                    let name = match &f.member {
                        syn::Member::Named(n) => n.to_string(),
                        syn::Member::Unnamed(i) => i.index.to_string(),
                    };
                    let mut v = self.expr(&f.expr);
                    if hue == Some(name.as_str()) {
                        let callee = Callee::Path(halfpixel_flow::api::HUE_FIELD.into());
                        v = self.push(Op::Call(callee, vec![v]), Ty::FLOAT, self.span(&f.expr));
                    }
                    fields.push((name, v));
                    vs.push(v);
                }
                if let Some(rest) = &s.rest {
                    vs.push(self.expr(rest));
                }
                let strukt = path.rsplit("::").next().unwrap_or(&path);
                let strukt = match strukt {
                    "Self" => self.owner.clone().unwrap_or_default(),
                    s => s.to_string(),
                };
                let ty = type_named(&strukt);
                // `textlib::Run { .. }`, `TRun { .. }` after `use textlib::Run
                // as TRun`: another crate's struct, no write of the crate's.
                let own = crate_type(&self.resolve_type(&s.path)).is_some();
                if !self.test && own {
                    let mut used = self.scope.crate_use.borrow_mut();
                    for (field, value) in &fields {
                        if field.parse::<usize>().is_err() {
                            used.writes.push(FieldWrite {
                                strukt: strukt.clone(),
                                field: field.clone(),
                                function: self.fid,
                                value: *value,
                            });
                        }
                    }
                }
                let v = self.push(Op::Construct(vs), ty, span);
                self.aggregates.insert(v, fields);
                v
            }
            syn::Expr::Range(r) => {
                let start = r.start.as_ref().map(|x| self.expr(x));
                let end = r.end.as_ref().map(|x| self.expr(x));
                let mut span = span;
                for part in start.iter().chain(end.iter()) {
                    span = join_nonempty(span, self.at(*part));
                }
                span = join_nonempty(span, self.span(&r.limits));
                let inclusive = matches!(r.limits, syn::RangeLimits::Closed(_));
                self.push(
                    Op::Range {
                        start,
                        end,
                        inclusive,
                    },
                    Ty::UNKNOWN,
                    span,
                )
            }
            syn::Expr::Block(b) => self.block_value(&b.block, span),
            syn::Expr::Unsafe(u) => self.block_value(&u.block, span),
            syn::Expr::Const(c) => self.block_value(&c.block, span),
            syn::Expr::If(i) => {
                let span = join(span, self.if_span(i));
                let v = self.if_expr(i, span);
                self.spanned(v, span)
            }
            syn::Expr::While(w) => self.while_expr(w, span),
            syn::Expr::ForLoop(f) => self.for_expr(f, span),
            syn::Expr::Loop(l) => self.loop_expr(l, span),
            syn::Expr::Match(m) => {
                let v = self.match_expr(m, span);
                self.spanned(v, span)
            }
            syn::Expr::Break(b) => {
                let v = b.expr.as_ref().map(|x| self.expr(x));
                let span = self.tok(b.break_token.span);
                let label = b.label.as_ref().map(|l| l.ident.to_string());
                if let Some(target) = self.loop_target(label.as_deref()) {
                    let (exit, result) = (self.loops[target].exit, self.loops[target].result);
                    if let (Some(v), Some(var)) = (v, result) {
                        self.b.def(self.block, var, v);
                    }
                    self.b.terminate(self.block, Terminator::Jump(exit));
                    self.dead_block();
                }
                self.unit(span)
            }
            syn::Expr::Continue(c) => {
                let span = self.tok(c.continue_token.span);
                let label = c.label.as_ref().map(|l| l.ident.to_string());
                if let Some(target) = self.loop_target(label.as_deref()) {
                    let header = self.loops[target].header;
                    self.b.terminate(self.block, Terminator::Jump(header));
                    self.dead_block();
                }
                self.unit(span)
            }
            syn::Expr::Return(r) => {
                let v = r.expr.as_ref().map(|x| self.expr(x));
                let span = self.tok(r.return_token.span);
                if self.lambda_depth == 0 {
                    self.b.terminate(self.block, Terminator::Return(v));
                    self.dead_block();
                }
                self.unit(span)
            }
            syn::Expr::Try(t) => {
                let v = self.expr(&t.expr);
                let span = join(self.outer(&t.expr, v), self.tok(t.question_token.span));
                if self.lambda_depth > 0 {
                    return self.opaque(vec![v], span);
                }
                let cond = self.opaque(vec![v], span);
                let ret = self.b.new_block();
                let cont = self.b.new_block();
                self.b.terminate(
                    self.block,
                    Terminator::Branch {
                        cond,
                        then: cont,
                        otherwise: ret,
                    },
                );
                self.b.seal(ret);
                self.b.terminate(ret, Terminator::Return(None));
                self.b.seal(cont);
                self.block = cont;
                self.opaque(vec![v], span)
            }
            syn::Expr::Closure(c) => self.closure(c),
            syn::Expr::Let(l) => {
                // `if let PAT = e`: the pattern binds in the then branch
                // (the caller's scope is the branch's).
                let v = self.expr(&l.expr);
                let span = join(self.tok(l.let_token.span), self.at(v));
                let inner = self.opaque(vec![v], span);
                self.bind_pat(&l.pat, inner);
                self.opaque(vec![v], span)
            }
            syn::Expr::Macro(m) => self.mac(&m.mac),
            syn::Expr::Repeat(r) => {
                let span = self.tok(r.bracket_token.span.join());
                let v = self.expr(&r.expr);
                let n = self.expr(&r.len);
                self.opaque(vec![v, n], span)
            }
            syn::Expr::Await(a) => {
                let v = self.expr(&a.base);
                let span = join(self.outer(&a.base, v), self.tok(a.await_token.span));
                self.opaque(vec![v], span)
            }
            _ => {
                let span = self.span(e);
                self.unit(span)
            }
        }
    }

    fn loop_target(&self, label: Option<&str>) -> Option<usize> {
        match label {
            None => self.loops.len().checked_sub(1),
            Some(l) => self
                .loops
                .iter()
                .rposition(|x| x.label.as_deref() == Some(l)),
        }
    }

    fn block_value(&mut self, b: &syn::Block, span: Span) -> ValueId {
        match self.block_expr(b) {
            Some(v) => v,
            None => self.unit(span),
        }
    }

    fn lit(&mut self, lit: &syn::Lit, span: Span) -> ValueId {
        let (value, ty) = match lit {
            syn::Lit::Int(i) => {
                let ty = match i.suffix() {
                    "" => Ty {
                        scalar: Scalar::Int { signed: true },
                        width: 1,
                    },
                    s => type_named(s),
                };
                (i.base10_parse::<f64>().unwrap_or(f64::NAN), ty)
            }
            syn::Lit::Float(f) => (f.base10_parse::<f64>().unwrap_or(f64::NAN), Ty::FLOAT),
            syn::Lit::Bool(b) => (if b.value { 1.0 } else { 0.0 }, Ty::BOOL),
            _ => return self.unit(span),
        };
        self.push(Op::Const(value), ty, span)
    }

    fn binary(&mut self, bin: &syn::ExprBinary) -> ValueId {
        use syn::BinOp as B;
        let compound = match bin.op {
            B::AddAssign(_) => Some(BinOp::Add),
            B::SubAssign(_) => Some(BinOp::Sub),
            B::MulAssign(_) => Some(BinOp::Mul),
            B::DivAssign(_) => Some(BinOp::Div),
            B::RemAssign(_) => Some(BinOp::Rem),
            B::BitAndAssign(_) => Some(BinOp::BitAnd),
            B::BitOrAssign(_) => Some(BinOp::BitOr),
            B::BitXorAssign(_) => Some(BinOp::BitXor),
            B::ShlAssign(_) => Some(BinOp::Shl),
            B::ShrAssign(_) => Some(BinOp::Shr),
            _ => None,
        };
        if let Some(op) = compound {
            let l = self.expr(&bin.left);
            let r = self.expr(&bin.right);
            let span = join(self.outer(&bin.left, l), self.outer(&bin.right, r));
            let ty = self.arith(l, r);
            let v = self.push(Op::Binary(op, l, r), ty, span);
            self.assign(&bin.left, v);
            return self.unit(span);
        }
        let op = match bin.op {
            B::Add(_) => BinOp::Add,
            B::Sub(_) => BinOp::Sub,
            B::Mul(_) => BinOp::Mul,
            B::Div(_) => BinOp::Div,
            B::Rem(_) => BinOp::Rem,
            B::Lt(_) => BinOp::Lt,
            B::Le(_) => BinOp::Le,
            B::Gt(_) => BinOp::Gt,
            B::Ge(_) => BinOp::Ge,
            B::Eq(_) => BinOp::Eq,
            B::Ne(_) => BinOp::Ne,
            B::And(_) => BinOp::And,
            B::Or(_) => BinOp::Or,
            B::BitAnd(_) => BinOp::BitAnd,
            B::BitOr(_) => BinOp::BitOr,
            B::BitXor(_) => BinOp::BitXor,
            B::Shl(_) => BinOp::Shl,
            B::Shr(_) => BinOp::Shr,
            _ => BinOp::BitOr,
        };
        if matches!(op, BinOp::And | BinOp::Or) {
            // Short-circuit: the right operand runs in a block of its own,
            // guarded by the left one.
            let l = self.expr(&bin.left);
            let rhs = self.b.new_block();
            let join_block = self.b.new_block();
            let (then, otherwise) = if op == BinOp::And {
                (rhs, join_block)
            } else {
                (join_block, rhs)
            };
            self.b.terminate(
                self.block,
                Terminator::Branch {
                    cond: l,
                    then,
                    otherwise,
                },
            );
            self.b.seal(rhs);
            self.block = rhs;
            let r = self.expr(&bin.right);
            self.b.terminate(self.block, Terminator::Jump(join_block));
            self.b.seal(join_block);
            self.block = join_block;
            let span = join(self.outer(&bin.left, l), self.outer(&bin.right, r));
            return self.push(Op::Binary(op, l, r), Ty::BOOL, span);
        }
        let l = self.expr(&bin.left);
        let r = self.expr(&bin.right);
        let span = join(self.outer(&bin.left, l), self.outer(&bin.right, r));
        let ty = if op.is_comparison() {
            Ty::BOOL
        } else {
            self.arith(l, r)
        };
        self.push(Op::Binary(op, l, r), ty, span)
    }

    /// The type of `l op r`: a literal takes the other side's type.
    fn arith(&self, l: ValueId, r: ValueId) -> Ty {
        let lit = |v: ValueId| matches!(self.b.value(v).op, Op::Const(_));
        match (lit(l), lit(r)) {
            (true, false) if self.ty(r).scalar != Scalar::Unknown => self.ty(r),
            (false, true) if self.ty(l).scalar != Scalar::Unknown => self.ty(l),
            _ => arith_type(self.ty(l), self.ty(r)),
        }
    }

    /// `T::f(…)` or `Self::f(…)` of a function of the file's inherent
    /// `impl T`.
    fn associated_fn(&self, path: &syn::Path) -> Option<usize> {
        let [ty, f] = [path.segments.first()?, path.segments.last()?];
        if path.segments.len() != 2 || path.leading_colon.is_some() {
            return None;
        }
        let ty = match ty.ident.to_string() {
            s if s == "Self" => self.owner.clone()?,
            s => s,
        };
        self.scope.local_fn(&format!("{ty}::{}", f.ident))
    }

    fn call(&mut self, c: &syn::ExprCall) -> ValueId {
        let callee = match &*c.func {
            syn::Expr::Path(p) if p.qself.is_none() => {
                let single = p.path.segments.len() == 1;
                let name = p.path.segments[0].ident.to_string();
                if single && self.lookup(&name).is_some() {
                    None
                } else if let Some(id) = single.then(|| self.scope.local_fn(&name)).flatten() {
                    Some(Callee::Local(id))
                } else if let Some(id) = self.associated_fn(&p.path) {
                    Some(Callee::Local(id))
                } else {
                    Some(Callee::Path(self.resolve_path(&p.path)))
                }
            }
            // `<R as NumCast>::from(y)`: the trait's function.
            syn::Expr::Path(p) => Some(Callee::Path(self.resolve_path(&p.path))),
            _ => None,
        };
        let mut args = Vec::new();
        let callee = match callee {
            Some(c) => c,
            None => {
                args.push(self.expr(&c.func));
                Callee::Dynamic
            }
        };
        for a in &c.args {
            args.push(self.expr(a));
        }
        let head = match &*c.func {
            syn::Expr::Path(p) => self.span(&p.path),
            _ => args.first().map(|a| self.at(*a)).unwrap_or_default(),
        };
        let span = join_nonempty(head, self.tok(c.paren_token.span.join()));
        let arg_tys: Vec<Ty> = args.iter().map(|a| self.ty(*a)).collect();
        let ty = match &callee {
            Callee::Path(p) => halfpixel_flow::api::call_type(p, &arg_tys),
            _ => Ty::UNKNOWN,
        };
        // `Image::new_fill(…)`, `T::default()`: a value of the type `T`.
        let constructed = match (&callee, &*c.func) {
            (Callee::Path(_) | Callee::Local(_), syn::Expr::Path(p))
                if p.path.segments.len() >= 2 =>
            {
                let f = p.path.segments.last().map(|s| s.ident.to_string());
                let constructor = f.is_some_and(|f| {
                    f == "new" || f == "default" || f.starts_with("new_") || f.starts_with("from_")
                });
                let mut ty_path = p.path.clone();
                ty_path.segments.pop();
                ty_path.segments.pop_punct();
                constructor.then(|| self.resolve_type(&ty_path))
            }
            _ => None,
        };
        // `Box::new(x)`, `Rc::new(x)`: a wrapper of a value of `x`'s type,
        // when that is known.
        let pointer = constructed
            .as_deref()
            .is_some_and(|t| t.rsplit("::").next().is_some_and(is_wrapper));
        let constructed = match pointer && args.len() == 1 {
            true => self.nominal_of(args[0]).cloned().or(constructed),
            false => constructed,
        };
        // What a function of another crate returns is no type of this one
        // (`let c = skia::surface();`).
        let foreign = match (&constructed, &callee) {
            (None, Callee::Path(p)) if is_foreign_type(p) => Some(format!("{p}::<result>")),
            _ => None,
        };
        // A free function of the crate (`crate::layout::run(…)`, or one a
        // `use` brings in): what the crate's functions of that name return.
        let own = match (&constructed, &callee, self.scope.crate_scope()) {
            (None, Callee::Path(p), Some(k)) if !is_foreign_type(p) => k
                .function_returns(p.rsplit("::").next().unwrap_or(p))
                .filter(|t| k.returns_own(t))
                .map(str::to_string),
            _ => None,
        };
        let call = self.push(Op::Call(callee, args), ty, span);
        if let Some(t) = constructed.or(foreign).or(own) {
            self.nominal.insert(call, t);
        }
        call
    }

    fn method(&mut self, m: &syn::ExprMethodCall) -> ValueId {
        let recv = self.expr(&m.receiver);
        let span = join(
            self.outer(&m.receiver, recv),
            self.tok(m.paren_token.span.join()),
        );
        let name = m.method.to_string();
        // `v.iter_mut().for_each(|c| ..)`: the closure takes the
        // container's element.
        let element_of_receiver = self
            .expr_nominal(&m.receiver, recv)
            .and_then(|t| element(&t).map(str::to_string));
        let mut args = vec![recv];
        for a in &m.args {
            let hint = match a {
                syn::Expr::Closure(_) if takes_element_first(&name) => element_of_receiver.clone(),
                _ => None,
            };
            let outer = std::mem::replace(&mut self.closure_param, hint);
            args.push(self.expr(a));
            self.closure_param = outer;
        }
        let turbofish = m.turbofish.as_ref().and_then(|t| match t.args.first() {
            Some(syn::GenericArgument::Type(t)) => Some(self.type_of(t)),
            _ => None,
        });
        let recv_ty = self.ty(recv);
        // glam's swizzle methods: `gid.xy()` is the field `gid.xy`.
        if args.len() == 1 && name.len() >= 2 && recv_ty.width > 1 && is_swizzle(&name) {
            return self.field(recv, &name, span);
        }
        let ty = halfpixel_flow::api::method_type(&name, recv_ty, turbofish);
        let target =
            self.self_method(&m.receiver, &name).or_else(
                || match halfpixel_flow::api::method_effect(&name) {
                    None => self.scope.method(&name),
                    Some(_) => None,
                },
            );
        let recv_type = self.expr_nominal(&m.receiver, recv);
        // A receiver of another crate's type (`sink: &mut ext::Sink`,
        // `use skia::Canvas`, `row: Vec<i32>` beside `Canvas::fill`) calls
        // that type's method, not the file's. A type of the file may call
        // a trait's declaration it implements, or its own method through
        // an alias.
        let target = target.filter(|_| {
            recv_type
                .as_deref()
                .is_none_or(|t| !is_foreign_type(t.split('<').next().unwrap_or(t).trim()))
        });
        // A getter of a container gives its element (`images.get_mut(&h)`
        // of `Assets<Image>`), an unwrap the value itself.
        let inner = |t: &String| {
            t.split_once('<')
                .and_then(|(_, inner)| inner.strip_suffix('>'))
                .map(str::to_string)
        };
        let result_type = recv_type.as_ref().and_then(|t| match name.as_str() {
            "get" | "get_mut" => inner(t),
            // A lock's or a cell's guard derefs to what it holds.
            "lock" | "try_lock" | "read" | "write" | "borrow" | "borrow_mut"
                if ["Mutex", "RwLock", "RefCell"].contains(
                    &t.split('<')
                        .next()
                        .unwrap_or(t)
                        .rsplit("::")
                        .next()
                        .unwrap_or(t),
                ) =>
            {
                inner(t)
            }
            "unwrap" | "expect" => {
                Some(element(t).filter(|_| is_option(t)).unwrap_or(t).to_string())
            }
            // A container's first or last element, perhaps.
            "first" | "first_mut" | "last" | "last_mut" | "pop" if element(t).is_some() => {
                element(t).map(|e| format!("Option<{e}>"))
            }
            // Iterating a container: what the loop takes is its element.
            "iter" | "iter_mut" | "into_iter" | "drain" | "rev" | "skip" | "take" | "filter"
            | "cloned" | "copied" | "step_by" | "skip_while" | "take_while" | "inspect"
            | "peekable" | "by_ref"
                if element(t).is_some() =>
            {
                Some(t.clone())
            }
            "enumerate" if element(t).is_some() => Some(format!("Enumerate<{t}>")),
            _ => None,
        });
        // A method of one library type (bevy's `Image::get_color_at`)
        // only on a receiver of that type, never on a type of the file's.
        let callee = recv_type
            .as_deref()
            .and_then(|t| {
                let typed = halfpixel_flow::api::typed_method(t, &name)?;
                let own = t.rsplit("::").next().unwrap_or(t);
                let defined = self.scope.local_fn(&format!("{own}::{name}")).is_some();
                (!defined).then_some(typed)
            })
            .unwrap_or(name);
        // A library type's method is no function of the file.
        let target = target.filter(|_| !callee.contains("::"));
        // A method no function of the file declares: another file's of
        // the crate, when one alone has the name (for the receiver's
        // type, when known), and what it returns.
        let from_crate = !callee.contains("::")
            && halfpixel_flow::api::method_effect(&callee).is_none()
            && !self.scope.declares_method(&callee);
        let receiver = recv_type.as_deref().and_then(crate_type);
        let foreign = recv_type.is_some() && receiver.is_none();
        // A receiver of unknown type calling a name std's collections,
        // slices, iterators and options have (`v.first()`, `pop()`) may
        // be one of them: no method of the crate by the name alone.
        let std_name = recv_type.is_none() && is_std_method(&callee);
        let external = match from_crate && !foreign && !std_name {
            true => self.scope.crate_method(&callee, receiver),
            false => None,
        };
        // What it returns, by the crate's declarations (the file's too).
        let typed = !callee.contains("::")
            && halfpixel_flow::api::method_effect(&callee).is_none()
            && !foreign
            && !std_name;
        let returned = match (typed, &result_type, self.scope.crate_scope()) {
            // `iter.next()` of a container's iterator: its element.
            (_, None, _)
                if callee == "next" && recv_type.as_deref().and_then(element).is_some() =>
            {
                recv_type.as_deref().and_then(element).map(str::to_string)
            }
            // `iter.next()` of an iterator of the crate: what it yields.
            (_, None, Some(k))
                if callee == "next" && receiver.is_some_and(|r| k.item(r).is_some()) =>
            {
                receiver
                    .and_then(|r| k.item(r))
                    .map(|t| format!("crate::{t}"))
            }
            (true, None, Some(k)) => k
                .returns(&callee, receiver)
                .filter(|t| k.returns_own(t))
                .map(str::to_string),
            _ => None,
        };
        // A getter of a struct of the crate reads its field.
        let got = match (receiver, self.scope.crate_scope()) {
            (Some(r), Some(k)) if args.len() == 1 => {
                k.getter(r, &callee).map(|f| (r.to_string(), f.to_string()))
            }
            _ => None,
        };
        let target = target.or(external.map(|k| self.externals + k));
        // `node.abs_bounding_box()`: the library's, when the receiver's
        // type or the file's `use` items bring the library in and nothing
        // of the file or crate has the name.
        let from_library = recv_type.as_deref().is_some_and(|t| {
            halfpixel_flow::api::is_float_bounds_crate(t.split("::").next().unwrap_or(t))
        });
        // A receiver typed by the library's path is the library's
        // whatever else has the name.
        let unclaimed = || {
            !self.scope.declares_method(&callee)
                && self
                    .scope
                    .crate_scope()
                    .is_none_or(|k| !k.declares_method(&callee))
        };
        let library_box = target.is_none()
            && halfpixel_flow::api::is_float_bounds_method(&callee)
            && (from_library || (self.scope.bounds_library && unclaimed()));
        let call = self.push(Op::Call(Callee::Method(callee), args), ty, span);
        if library_box {
            self.b.library_box(call);
        }
        if let (Some((strukt, field)), Some(k)) = (&got, self.scope.crate_scope()) {
            if let Some(t) = k
                .field_type(strukt, field)
                .filter(|t| t.scalar != Scalar::Unknown)
            {
                if self.ty(call).scalar == Scalar::Unknown {
                    self.b.set_ty(call, t);
                }
            }
            if let Some(why) = k.negative_field(strukt, field) {
                let why = why.to_string();
                self.b.negative_elsewhere(call, why);
            }
        }
        if let Some(t) = result_type.or(returned) {
            self.nominal.insert(call, t);
        }
        if let Some(target) = target {
            self.b.resolve_method(call, target);
        }
        call
    }

    /// `self.m(…)` of a method of the file: the inherent `impl`'s `T::m`,
    /// or in a trait or trait `impl`, a default method `m` (the lookup is
    /// recorded, so the incremental lint groups the caller with it).
    fn self_method(&self, receiver: &syn::Expr, name: &str) -> Option<usize> {
        let syn::Expr::Path(p) = receiver else {
            return None;
        };
        if !p.path.is_ident("self") || halfpixel_flow::api::method_effect(name).is_some() {
            return None;
        }
        match &self.owner {
            Some(t) => self.scope.local_fn(&format!("{t}::{name}")),
            None => self.scope.local_fn(name),
        }
    }

    fn closure(&mut self, c: &syn::ExprClosure) -> ValueId {
        let head = self.tok(c.capture.map(|m| m.span).unwrap_or(c.inputs_begin.span));
        self.lambda_depth += 1;
        let mut hint = self.closure_param.take();
        let v = self.scoped(|l| {
            let mut params = Vec::new();
            for (i, p) in c.inputs.iter().enumerate() {
                let s = l.span(p);
                let ty = match p {
                    syn::Pat::Type(t) => l.type_of(&t.ty),
                    _ => Ty::UNKNOWN,
                };
                let v = l.push(Op::LambdaParam(i), ty, s);
                if let (0, Some(t)) = (i, hint.take()) {
                    l.nominal.insert(v, t);
                }
                l.bind_pat(p, v);
                params.push(v);
            }
            let body = l.expr(&c.body);
            let span = join(head, l.at(body));
            params.push(body);
            l.push(Op::Lambda(params), Ty::UNKNOWN, span)
        });
        self.lambda_depth -= 1;
        v
    }

    fn if_expr(&mut self, i: &syn::ExprIf, span: Span) -> ValueId {
        self.scoped(|l| {
            let cond = l.expr(&i.cond);
            let then = l.b.new_block();
            let otherwise = l.b.new_block();
            let join = l.b.new_block();
            l.b.terminate(
                l.block,
                Terminator::Branch {
                    cond,
                    then,
                    otherwise,
                },
            );
            l.b.seal(then);
            l.b.seal(otherwise);
            let result = l.b.new_var(Ty::UNKNOWN, None);
            l.block = then;
            let tv = l.block_expr(&i.then_branch);
            if let Some(tv) = tv {
                let ty = l.ty(tv);
                l.b.set_var_ty(result, ty);
                l.b.def(l.block, result, tv);
            }
            l.b.terminate(l.block, Terminator::Jump(join));
            l.scopes.pop();
            l.scopes.push(HashMap::default());
            l.block = otherwise;
            let ev = i.else_branch.as_ref().map(|(_, e)| l.expr(e));
            if let (Some(ev), Some(_)) = (ev, tv) {
                l.b.def(l.block, result, ev);
            }
            l.b.terminate(l.block, Terminator::Jump(join));
            l.b.seal(join);
            l.block = join;
            if tv.is_some() && ev.is_some() {
                l.b.read(join, result)
            } else {
                l.unit(span)
            }
        })
    }

    fn loop_header(&mut self, label: Option<&syn::Label>, result: Option<Var>) -> (usize, usize) {
        let header = self.b.new_block();
        let exit = self.b.new_block();
        self.b.terminate(self.block, Terminator::Jump(header));
        self.loops.push(Loop {
            header,
            exit,
            label: label.map(|l| l.name.ident.to_string()),
            result,
        });
        (header, exit)
    }

    fn loop_end(&mut self, header: usize, exit: usize) {
        self.b.terminate(self.block, Terminator::Jump(header));
        self.b.seal(header);
        self.b.seal(exit);
        self.loops.pop();
        self.block = exit;
    }

    fn while_expr(&mut self, w: &syn::ExprWhile, span: Span) -> ValueId {
        let (header, exit) = self.loop_header(w.label.as_ref(), None);
        self.block = header;
        self.scoped(|l| {
            let cond = l.expr(&w.cond);
            let body = l.b.new_block();
            l.b.terminate(
                l.block,
                Terminator::Branch {
                    cond,
                    then: body,
                    otherwise: exit,
                },
            );
            l.b.seal(body);
            l.block = body;
            l.block_expr(&w.body);
        });
        self.loop_end(header, exit);
        self.unit(span)
    }

    fn for_expr(&mut self, f: &syn::ExprForLoop, span: Span) -> ValueId {
        let iter = self.expr(&f.expr);
        let (header, exit) = self.loop_header(f.label.as_ref(), None);
        self.block = header;
        let has_next = self.opaque(vec![iter], span);
        let body = self.b.new_block();
        self.b.terminate(
            header,
            Terminator::Branch {
                cond: has_next,
                then: body,
                otherwise: exit,
            },
        );
        self.b.seal(body);
        self.block = body;
        self.scoped(|l| {
            let ps = l.span(&f.pat);
            let item = l.push(Op::Next(iter), Ty::UNKNOWN, ps);
            // What an iterator of the crate yields (`impl Iterator for
            // LayoutRunIter { type Item = LayoutRun; }`).
            let yields = l.nominal_of(iter).and_then(|t| match element(t) {
                // `enumerate()` of a container: index and element.
                Some(e) if t.starts_with("Enumerate<") => {
                    element(e).map(|e| format!("(usize, {e})"))
                }
                Some(e) => Some(e.to_string()),
                None => {
                    let k = l.scope.crate_scope()?;
                    Some(format!("crate::{}", k.item(crate_type(t)?)?))
                }
            });
            if let Some(t) = yields {
                l.nominal.insert(item, t);
            }
            l.bind_pat(&f.pat, item);
            l.block_expr(&f.body);
        });
        self.loop_end(header, exit);
        self.unit(span)
    }

    fn loop_expr(&mut self, lp: &syn::ExprLoop, span: Span) -> ValueId {
        let result = self.b.new_var(Ty::UNKNOWN, None);
        let (header, exit) = self.loop_header(lp.label.as_ref(), Some(result));
        self.block = header;
        self.scoped(|l| {
            l.block_expr(&lp.body);
        });
        self.loop_end(header, exit);
        let v = self.b.read(exit, result);
        if matches!(self.b.value(v).op, Op::Undef) {
            self.unit(span)
        } else {
            v
        }
    }

    fn match_expr(&mut self, m: &syn::ExprMatch, span: Span) -> ValueId {
        let scrutinee = self.expr(&m.expr);
        let join = self.b.new_block();
        let result = self.b.new_var(Ty::UNKNOWN, None);
        let mut all_values = true;
        for arm in &m.arms {
            let s = self.span(&arm.pat);
            let cond = self.opaque(vec![scrutinee], s);
            let body = self.b.new_block();
            let next = self.b.new_block();
            self.b.terminate(
                self.block,
                Terminator::Branch {
                    cond,
                    then: body,
                    otherwise: next,
                },
            );
            self.b.seal(body);
            self.b.seal(next);
            self.block = body;
            self.scoped(|l| {
                let bound = l.opaque(vec![scrutinee], s);
                l.bind_pat(&arm.pat, bound);
                let v = l.expr(&arm.body);
                if matches!(l.b.value(v).op, Op::Opaque(ref o) if o.is_empty()) {
                    all_values = false;
                }
                // The match's value has its arms' type, as an `if`'s has.
                let ty = l.ty(v);
                if ty.scalar != Scalar::Unknown && l.b.var_ty(result).scalar == Scalar::Unknown {
                    l.b.set_var_ty(result, ty);
                }
                l.b.def(l.block, result, v);
            });
            self.b.terminate(self.block, Terminator::Jump(join));
            self.block = next;
        }
        self.b.terminate(self.block, Terminator::Unreachable);
        self.b.seal(join);
        self.block = join;
        if all_values && !m.arms.is_empty() {
            self.b.read(join, result)
        } else {
            self.unit(span)
        }
    }
}

fn join(a: Span, b: Span) -> Span {
    Span::new(a.start.min(b.start), a.end.max(b.end))
}

/// [`join`], where an empty default span is no part.
fn join_nonempty(a: Span, b: Span) -> Span {
    match (a == Span::default(), b == Span::default()) {
        (true, _) => b,
        (_, true) => a,
        _ => join(a, b),
    }
}

fn pat_like_name(e: &syn::Expr) -> Option<String> {
    match e {
        syn::Expr::Path(p) if p.path.segments.len() == 1 => {
            Some(p.path.segments[0].ident.to_string())
        }
        _ => None,
    }
}

fn is_swizzle(name: &str) -> bool {
    !name.is_empty() && name.len() <= 4 && name.chars().all(|c| matches!(c, 'x' | 'y' | 'z' | 'w'))
}

fn arith_type(a: Ty, b: Ty) -> Ty {
    let known = |t: Ty| t.scalar != Scalar::Unknown;
    match (known(a), known(b)) {
        (true, true) => {
            if a.width >= b.width {
                a
            } else {
                b
            }
        }
        (true, false) => a,
        (false, true) => b,
        _ => Ty::UNKNOWN,
    }
}

#[cfg(test)]
mod tests {
    use super::Positions;

    /// [`Positions`] gives every token's byte range as proc_macro2 does,
    /// on lines of ASCII, of wider characters, with tabs and CRLF endings,
    /// and at the end of the text.
    #[test]
    fn positions_are_byte_ranges() {
        let text =
            "fn f() {\r\n\tlet é = \"ß😀\"; // ü\n    let b = é + 1;\n}\n/* 😀 */ const C: u8 = 0;";
        let tokens: proc_macro2::TokenStream = text.parse().unwrap();
        let positions = Positions::new(text);
        fn walk(ts: proc_macro2::TokenStream, out: &mut Vec<proc_macro2::Span>) {
            for t in ts {
                out.push(t.span());
                if let proc_macro2::TokenTree::Group(g) = t {
                    out.push(g.span_open());
                    out.push(g.span_close());
                    walk(g.stream(), out);
                }
            }
        }
        let mut spans = Vec::new();
        walk(tokens, &mut spans);
        assert!(spans.len() > 20);
        for s in spans {
            let r = s.byte_range();
            let p = positions.span(s, 3);
            assert_eq!((p.start, p.end), (r.start + 3, r.end + 3), "{s:?}");
        }
        proc_macro2::extra::invalidate_current_thread_spans();
    }
}
