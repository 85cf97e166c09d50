//! What the files of one crate tell each other: the methods they declare,
//! what their iterators yield, and the struct fields they write with a
//! value that can be negative. The driver lints each file once
//! ([`Declarations`] come out of its lowering, [`FileSummary`] out of its
//! analysis), gathers the crate's summaries into a [`CrateScope`], and
//! lowers again, with that scope, the files it can tell something
//! ([`CrateScope::informs`]).

use crate::frontend::rust_ir::type_of;
use halfpixel_flow::ir::{Param, Scalar, Ty, ValueId};
use std::collections::HashMap;

/// How a Rust file is linted with respect to its crate.
#[derive(Clone, Debug, Default)]
pub enum InCrate {
    /// Alone: no crate's summary in, none out.
    #[default]
    Alone,
    /// Alone, and its part of its crate's summary made ([`FileSummary`]).
    Summarized,
    /// As file number `.1` of the crate whose summary is `.0`.
    Member(std::sync::Arc<CrateScope>, usize),
}

/// A method of an inherent `impl` or a trait declaration.
#[derive(Clone, Debug, PartialEq)]
pub struct Method {
    /// The type or trait (last segment).
    pub owner: String,
    pub name: String,
    /// `self` first; spans are the declaring file's.
    pub params: Vec<Param>,
    /// The returned type as a path through the file's `use` items
    /// (`crate::RunIter`, `Vec<crate::Run>`; `Self`: the owner's; `impl
    /// Iterator<Item = T>`: `Iterator<T>`).
    pub returns: Option<String>,
    /// 1-based line of the signature in its file.
    pub line: usize,
    /// A getter: the field of `self` its body returns (`fn top(&self) ->
    /// f32 { self.top }`).
    pub getter: Option<String>,
}

/// A write of a struct field found while lowering: a struct literal's
/// field, or an assignment to `self.field` in the struct's `impl`.
#[derive(Clone, Debug, PartialEq)]
pub struct FieldWrite {
    pub strukt: String,
    pub field: String,
    pub function: usize,
    pub value: ValueId,
}

/// A named field of a struct.
#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    pub strukt: String,
    pub name: String,
    pub ty: Ty,
    /// Its type as a path through the declaring file's `use` items
    /// (`skia::Canvas`, `crate::Run`, `Vec<crate::Run>`), when a path.
    pub nominal: Option<String>,
}

/// What a file declares that other files of its crate can use.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Declarations {
    pub methods: Vec<Method>,
    /// `impl Iterator for T { type Item = U; }`: `(T, U)`, last segments.
    pub items: Vec<(String, String)>,
    /// Each named field of the file's structs.
    pub fields: Vec<Field>,
    /// The file's free functions: name and returned type
    /// ([`Method::returns`]).
    pub functions: Vec<(String, Option<String>)>,
    /// The file's `#[cfg(test)] mod name;` items: `name`, or the
    /// `#[path]` they give.
    pub test_modules: Vec<String>,
}

/// A write of a struct field with a value that can be negative.
#[derive(Clone, Debug, PartialEq)]
pub struct NegativeField {
    pub strukt: String,
    pub field: String,
    /// 1-based line of the write.
    pub line: usize,
    /// The write in words (`sets `Run::top` to `y - scroll`, a difference
    /// …`).
    pub why: String,
}

/// A file's part of the crate's summary, made after its analysis.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FileSummary {
    pub declarations: Declarations,
    /// Fields written with a value that can be negative.
    pub negative_fields: Vec<NegativeField>,
    /// The methods the file passes a value converted to a signed integer
    /// (what a crate's signature can make a pixel position).
    pub calls: Vec<String>,
    /// The named fields such values are computed from (what a crate's
    /// writes can make negative).
    pub reads: Vec<String>,
}

/// The declarations of a parsed file (its items and those of its inline
/// modules; nothing inside a function body).
pub fn declarations(file: &syn::File) -> Declarations {
    let mut out = Declarations::default();
    let aliases: HashMap<String, String> = super::rust_ir::use_entries(file).into_iter().collect();
    let type_of = |ty: &syn::Type| {
        let t = type_of(ty);
        match (t.scalar, last_segment(ty).and_then(|n| aliases.get(&n))) {
            (Scalar::Unknown, Some(aliased)) => {
                super::rust_ir::type_named(aliased.rsplit("::").next().unwrap_or(aliased))
            }
            _ => t,
        }
    };
    let nominal = |ty: &syn::Type| nominal(ty, &aliases);
    collect(&file.items, &type_of, &nominal, &mut out);
    out
}

/// A field's type as a path through the file's `use` items, with its
/// first type argument (`Vec<crate::Run>`).
fn nominal(ty: &syn::Type, aliases: &HashMap<String, String>) -> Option<String> {
    match ty {
        syn::Type::Path(p) if p.qself.is_none() => {
            let mut segments: Vec<String> = p
                .path
                .segments
                .iter()
                .map(|s| s.ident.to_string())
                .collect();
            if let Some(through) = aliases.get(&segments[0]) {
                segments[0] = through.clone();
            }
            let path = segments.join("::");
            let arg = match &p.path.segments.last()?.arguments {
                syn::PathArguments::AngleBracketed(a) => a.args.iter().find_map(|g| match g {
                    syn::GenericArgument::Type(t) => nominal(t, aliases),
                    _ => None,
                }),
                _ => None,
            };
            Some(match arg {
                Some(inner) => format!("{path}<{inner}>"),
                None => path,
            })
        }
        syn::Type::Reference(r) => nominal(&r.elem, aliases),
        syn::Type::Paren(p) => nominal(&p.elem, aliases),
        _ => None,
    }
}

fn collect(
    items: &[syn::Item],
    type_of: &dyn Fn(&syn::Type) -> Ty,
    nominal: &dyn Fn(&syn::Type) -> Option<String>,
    out: &mut Declarations,
) {
    for item in items {
        match item {
            syn::Item::Struct(s) => {
                for f in &s.fields {
                    if let Some(name) = &f.ident {
                        out.fields.push(Field {
                            strukt: s.ident.to_string(),
                            name: name.to_string(),
                            ty: type_of(&f.ty),
                            nominal: nominal(&f.ty),
                        });
                    }
                }
            }
            syn::Item::Trait(t) => {
                let owner = t.ident.to_string();
                for item in &t.items {
                    if let syn::TraitItem::Fn(f) = item {
                        out.methods.extend(method(&owner, &f.sig, type_of, nominal));
                    }
                }
            }
            syn::Item::Impl(i) if !super::rust_ir::is_test(&i.attrs) => {
                impl_items(i, type_of, nominal, out)
            }
            syn::Item::Fn(f) if !super::rust_ir::is_test(&f.attrs) => {
                let returns = match &f.sig.output {
                    syn::ReturnType::Type(_, t) => returned(t, "", nominal),
                    syn::ReturnType::Default => None,
                };
                out.functions.push((f.sig.ident.to_string(), returns));
            }
            // Test code is no part of what the crate does.
            syn::Item::Mod(m) if !super::rust_ir::is_test(&m.attrs) => {
                if let Some((_, items)) = &m.content {
                    collect(items, type_of, nominal, out);
                }
            }
            // `#[cfg(test)] mod tests;`: the file `tests.rs` (or the
            // `#[path]` it names) is test code.
            syn::Item::Mod(m) if m.content.is_none() => {
                let path = m.attrs.iter().find_map(|a| match &a.meta {
                    syn::Meta::NameValue(nv) if nv.path.is_ident("path") => match &nv.value {
                        syn::Expr::Lit(syn::ExprLit {
                            lit: syn::Lit::Str(s),
                            ..
                        }) => Some(s.value()),
                        _ => None,
                    },
                    _ => None,
                });
                out.test_modules
                    .push(path.unwrap_or_else(|| m.ident.to_string()));
            }
            _ => {}
        }
    }
}

fn impl_items(
    i: &syn::ItemImpl,
    type_of: &dyn Fn(&syn::Type) -> Ty,
    nominal: &dyn Fn(&syn::Type) -> Option<String>,
    out: &mut Declarations,
) {
    let Some(owner) = last_segment(&i.self_ty) else {
        return;
    };
    match &i.trait_ {
        None => {
            for item in &i.items {
                if let syn::ImplItem::Fn(f) = item {
                    out.methods
                        .extend(method(&owner, &f.sig, type_of, nominal).map(|m| Method {
                            getter: getter(&f.block),
                            ..m
                        }));
                }
            }
        }
        Some((path, _)) if path.segments.last().is_some_and(|s| s.ident == "Iterator") => {
            for item in &i.items {
                if let syn::ImplItem::Type(t) = item {
                    if let (true, Some(u)) = (t.ident == "Item", last_segment(&t.ty)) {
                        out.items.push((owner.clone(), u));
                    }
                }
            }
        }
        Some(_) => {}
    }
}

/// What a method returns as a path ([`Method::returns`]).
fn returned(
    ty: &syn::Type,
    owner: &str,
    nominal: &dyn Fn(&syn::Type) -> Option<String>,
) -> Option<String> {
    if let syn::Type::ImplTrait(t) = ty {
        // `impl Iterator<Item = Run>`: `Iterator<crate::Run>`.
        return t.bounds.iter().find_map(|b| {
            let syn::TypeParamBound::Trait(t) = b else {
                return None;
            };
            let last = t.path.segments.last()?;
            let syn::PathArguments::AngleBracketed(a) = &last.arguments else {
                return None;
            };
            a.args.iter().find_map(|g| match g {
                syn::GenericArgument::AssocType(item) if item.ident == "Item" => {
                    returned(&item.ty, owner, nominal).map(|i| format!("Iterator<{i}>"))
                }
                _ => None,
            })
        });
    }
    let path = nominal(ty)?;
    Some(match path.as_str() {
        "Self" => format!("crate::{owner}"),
        _ => path.replace("<Self>", &format!("<crate::{owner}>")),
    })
}

fn last_segment(ty: &syn::Type) -> Option<String> {
    match ty {
        syn::Type::Path(p) if p.qself.is_none() => {
            p.path.segments.last().map(|s| s.ident.to_string())
        }
        syn::Type::Reference(r) => last_segment(&r.elem),
        syn::Type::Paren(p) => last_segment(&p.elem),
        _ => None,
    }
}

fn method(
    owner: &str,
    sig: &syn::Signature,
    type_of: &dyn Fn(&syn::Type) -> Ty,
    nominal: &dyn Fn(&syn::Type) -> Option<String>,
) -> Option<Method> {
    if !matches!(sig.inputs.first(), Some(syn::FnArg::Receiver(_))) {
        return None;
    }
    let params = sig
        .inputs
        .iter()
        .enumerate()
        .map(|(i, input)| match input {
            syn::FnArg::Receiver(_) => Param {
                name: "self".into(),
                ty: halfpixel_flow::ir::Ty::UNKNOWN,
                span: Default::default(),
                builtin: None,
                annotated: true,
            },
            syn::FnArg::Typed(pt) => Param {
                name: match &*pt.pat {
                    syn::Pat::Ident(p) => p.ident.to_string(),
                    _ => format!("arg{i}"),
                },
                ty: type_of(&pt.ty),
                span: Default::default(),
                builtin: None,
                annotated: true,
            },
        })
        .collect();
    let returns = match &sig.output {
        syn::ReturnType::Type(_, t) => returned(t, owner, nominal),
        syn::ReturnType::Default => None,
    };
    Some(Method {
        owner: owner.to_string(),
        name: sig.ident.to_string(),
        params,
        returns,
        line: sig.ident.span().start().line,
        getter: None,
    })
}

/// The field of `self` a method's body is (`self.top`, `&self.top`), if
/// that is all it is.
fn getter(body: &syn::Block) -> Option<String> {
    let [syn::Stmt::Expr(e, None)] = body.stmts.as_slice() else {
        return None;
    };
    let mut e = e;
    loop {
        match e {
            syn::Expr::Reference(r) => e = &r.expr,
            syn::Expr::Paren(p) => e = &p.expr,
            syn::Expr::Field(f) => {
                let is_self = matches!(&*f.base, syn::Expr::Path(p) if p.path.is_ident("self"));
                return match (&f.member, is_self) {
                    (syn::Member::Named(n), true) => Some(n.to_string()),
                    _ => None,
                };
            }
            _ => return None,
        }
    }
}

/// The files `mod name;` in the file at `path` can be (`name` may be a
/// `#[path]`).
fn module_files(path: &std::path::Path, name: &str) -> Vec<std::path::PathBuf> {
    let dir = path.parent().unwrap_or(std::path::Path::new(""));
    if name.ends_with(".rs") {
        return vec![dir.join(name)];
    }
    let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("");
    let base = match stem {
        "lib" | "main" | "mod" => dir.to_path_buf(),
        _ => dir.join(stem),
    };
    vec![
        base.join(format!("{name}.rs")),
        base.join(name).join("mod.rs"),
    ]
}

/// What the files of one crate declare and write, gathered.
#[derive(Debug, Default)]
pub struct CrateScope {
    /// By name: the file's index and the method.
    methods: HashMap<String, Vec<(usize, Method)>>,
    items: HashMap<String, String>,
    /// By `(struct, field)`: the field's type and path type.
    fields: HashMap<(String, String), (Ty, Option<String>)>,
    /// How many structs of each name the crate declares.
    structs: HashMap<String, usize>,
    /// By name: what the crate's free functions return.
    functions: HashMap<String, Vec<Option<String>>>,
    /// By `(struct, field)`: why it can be negative.
    negative: HashMap<(String, String), String>,
    negative_names: std::collections::HashSet<String>,
    /// The files' paths as messages name them.
    paths: Vec<String>,
}

impl CrateScope {
    /// The scope of the files whose paths (as messages show them) and
    /// summaries are given; a file's index is its place in `files`.
    pub fn new<'s>(files: impl IntoIterator<Item = (&'s str, &'s FileSummary)>) -> CrateScope {
        let mut scope = CrateScope::default();
        let mut negative = Vec::new();
        let mut tests: Vec<std::path::PathBuf> = Vec::new();
        for (i, (path, summary)) in files.into_iter().enumerate() {
            scope.paths.push(path.to_string());
            tests.extend(
                summary
                    .declarations
                    .test_modules
                    .iter()
                    .flat_map(|m| module_files(std::path::Path::new(path), m)),
            );
            for m in &summary.declarations.methods {
                scope
                    .methods
                    .entry(m.name.clone())
                    .or_default()
                    .push((i, m.clone()));
            }
            scope
                .items
                .extend(summary.declarations.items.iter().cloned());
            for (name, returns) in &summary.declarations.functions {
                scope
                    .functions
                    .entry(name.clone())
                    .or_default()
                    .push(returns.clone());
            }
            let mut declared: Vec<&str> = Vec::new();
            for f in &summary.declarations.fields {
                if !declared.contains(&f.strukt.as_str()) {
                    declared.push(&f.strukt);
                    *scope.structs.entry(f.strukt.clone()).or_default() += 1;
                }
                scope.fields.insert(
                    (f.strukt.clone(), f.name.clone()),
                    (f.ty, f.nominal.clone()),
                );
            }
            negative.extend(summary.negative_fields.iter().cloned().map(|n| (i, n)));
        }
        // A float field: what truncation to a pixel can go wrong on; never
        // a write in a file that is a `#[cfg(test)]` module.
        for (i, n) in negative {
            if tests
                .iter()
                .any(|t| *t == std::path::Path::new(&scope.paths[i]))
            {
                continue;
            }
            if scope
                .field_type(&n.strukt, &n.field)
                .is_none_or(|t| !t.is_float())
            {
                continue;
            }
            let path = &scope.paths[i];
            let why = format!("`{{text}}` can be negative: {path}:{} {}", n.line, n.why);
            scope.negative_names.insert(n.field.clone());
            for ms in scope.methods.values() {
                for (_, m) in ms {
                    if m.owner == n.strukt && m.getter.as_deref() == Some(n.field.as_str()) {
                        scope.negative_names.insert(m.name.clone());
                    }
                }
            }
            scope.negative.entry((n.strukt, n.field)).or_insert(why);
        }
        scope
    }

    /// Whether lowering file `file` (its summary `s`) in this scope can
    /// tell more than lowering it alone: it passes a truncated value to a
    /// method another file declares with two signed parameters side by
    /// side, or truncates a field some function of the crate writes with a
    /// value that can be negative.
    pub fn informs(&self, file: usize, s: &FileSummary) -> bool {
        // Two signed integers side by side: a position, perhaps.
        let signed = |m: &Method| {
            let signed =
                |p: &Param| p.ty.width == 1 && p.ty.scalar == (Scalar::Int { signed: true });
            m.params.windows(2).any(|w| signed(&w[0]) && signed(&w[1]))
        };
        s.calls.iter().any(|c| {
            self.methods
                .get(c)
                .is_some_and(|ms| ms.iter().any(|(i, m)| *i != file && signed(m)))
        }) || s.reads.iter().any(|r| self.negative_names.contains(r))
    }

    /// Some method of the crate is named `name`.
    pub fn declares_method(&self, name: &str) -> bool {
        self.methods.contains_key(name)
    }

    /// The one method named `name` another file than `file` declares, for
    /// a receiver of type `receiver` (last segment) when known: the file's
    /// index and the method.
    pub fn method(
        &self,
        file: usize,
        name: &str,
        receiver: Option<&str>,
    ) -> Option<(&str, &Method)> {
        let found: Vec<&(usize, Method)> = self
            .methods
            .get(name)?
            .iter()
            .filter(|(_, m)| receiver.is_none_or(|r| r == m.owner))
            .collect();
        match found.as_slice() {
            [(i, m)] if *i != file => Some((&self.paths[*i], m)),
            _ => None,
        }
    }

    /// The type a call of the method `name` returns, when every method of
    /// the crate with that name (of the receiver's type, when known)
    /// returns the same one.
    pub fn returns(&self, name: &str, receiver: Option<&str>) -> Option<&str> {
        let mut types = self
            .methods
            .get(name)?
            .iter()
            .filter(|(_, m)| receiver.is_none_or(|r| r == m.owner))
            .map(|(_, m)| m.returns.as_deref());
        let first = types.next()??;
        types.all(|t| t == Some(first)).then_some(first)
    }

    /// The field the method `name` of the crate's struct `strukt` returns
    /// (a getter), when one method of that name is declared for it.
    pub fn getter(&self, strukt: &str, name: &str) -> Option<&str> {
        let mut found = self
            .methods
            .get(name)?
            .iter()
            .filter(|(_, m)| m.owner == strukt);
        let (_, m) = found.next()?;
        if found.next().is_some() {
            return None;
        }
        m.getter.as_deref()
    }

    /// What a call of the crate's free function `name` returns, when
    /// every one of that name returns the same type.
    pub fn function_returns(&self, name: &str) -> Option<&str> {
        let mut types = self.functions.get(name)?.iter().map(Option::as_deref);
        let first = types.next()??;
        types.all(|t| t == Some(first)).then_some(first)
    }

    /// A returned type (`Vec<crate::Run>`) whose innermost type is one
    /// the crate declares.
    pub fn returns_own(&self, t: &str) -> bool {
        let mut t = t;
        while let Some((base, rest)) = t.split_once('<') {
            let base = base.rsplit("::").next().unwrap_or(base);
            if ![
                "Vec", "VecDeque", "Option", "HashSet", "BTreeSet", "Iterator",
            ]
            .contains(&base)
            {
                break;
            }
            t = rest.strip_suffix('>').unwrap_or(rest);
        }
        t.strip_prefix("crate::")
            .map(|t| t.rsplit("::").next().unwrap_or(t))
            .is_some_and(|t| self.declares_type(t))
    }

    /// The crate declares a struct (with named fields) or an iterator
    /// named `ty`.
    pub fn declares_type(&self, ty: &str) -> bool {
        self.items.contains_key(ty) || self.structs.contains_key(ty)
    }

    /// What iterating over a value of type `ty` yields.
    pub fn item(&self, ty: &str) -> Option<&str> {
        self.items.get(ty).map(String::as_str)
    }

    /// The field `field` of the crate's struct `strukt`, when the crate
    /// declares one struct of that name: its type and path type.
    fn field_of(&self, strukt: &str, field: &str) -> Option<&(Ty, Option<String>)> {
        if self.structs.get(strukt) != Some(&1) {
            return None;
        }
        self.fields.get(&(strukt.to_string(), field.to_string()))
    }

    /// The type of the field `field` of the crate's struct `strukt`.
    pub fn field_type(&self, strukt: &str, field: &str) -> Option<Ty> {
        self.field_of(strukt, field).map(|(t, _)| *t)
    }

    /// The path type of the field `field` of the crate's struct `strukt`
    /// (`skia::Canvas`).
    pub fn field_nominal(&self, strukt: &str, field: &str) -> Option<&str> {
        self.field_of(strukt, field)?.1.as_deref()
    }

    /// Why the field `field` of the crate's struct `strukt` can be
    /// negative.
    pub fn negative_field(&self, strukt: &str, field: &str) -> Option<&str> {
        self.field_of(strukt, field)?;
        self.negative
            .get(&(strukt.to_string(), field.to_string()))
            .map(String::as_str)
    }
}
