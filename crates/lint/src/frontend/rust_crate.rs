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
    /// The returned type's last segment, when it is a plain path (`Self`:
    /// the owner).
    pub returns: Option<String>,
    /// 1-based line of the signature in its file.
    pub line: usize,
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

/// What a file declares that other files of its crate can use.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Declarations {
    pub methods: Vec<Method>,
    /// `impl Iterator for T { type Item = U; }`: `(T, U)`, last segments.
    pub items: Vec<(String, String)>,
    /// `(struct, field, type)` of each named field of the file's structs.
    pub fields: Vec<(String, String, Ty)>,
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
    collect(&file.items, &type_of, &mut out);
    out
}

fn collect(items: &[syn::Item], type_of: &dyn Fn(&syn::Type) -> Ty, out: &mut Declarations) {
    for item in items {
        match item {
            syn::Item::Struct(s) => {
                for f in &s.fields {
                    if let Some(name) = &f.ident {
                        out.fields
                            .push((s.ident.to_string(), name.to_string(), type_of(&f.ty)));
                    }
                }
            }
            syn::Item::Trait(t) => {
                let owner = t.ident.to_string();
                for item in &t.items {
                    if let syn::TraitItem::Fn(f) = item {
                        out.methods.extend(method(&owner, &f.sig, type_of));
                    }
                }
            }
            syn::Item::Impl(i) => impl_items(i, type_of, out),
            syn::Item::Mod(m) => {
                if let Some((_, items)) = &m.content {
                    collect(items, type_of, out);
                }
            }
            _ => {}
        }
    }
}

fn impl_items(i: &syn::ItemImpl, type_of: &dyn Fn(&syn::Type) -> Ty, out: &mut Declarations) {
    let Some(owner) = last_segment(&i.self_ty) else {
        return;
    };
    match &i.trait_ {
        None => {
            for item in &i.items {
                if let syn::ImplItem::Fn(f) = item {
                    out.methods.extend(method(&owner, &f.sig, type_of));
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

fn method(owner: &str, sig: &syn::Signature, type_of: &dyn Fn(&syn::Type) -> Ty) -> Option<Method> {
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
        syn::ReturnType::Type(_, t) => last_segment(t).map(|r| match r.as_str() {
            "Self" => owner.to_string(),
            _ => r,
        }),
        syn::ReturnType::Default => None,
    };
    Some(Method {
        owner: owner.to_string(),
        name: sig.ident.to_string(),
        params,
        returns,
        line: sig.ident.span().start().line,
    })
}

/// What the files of one crate declare and write, gathered.
#[derive(Debug, Default)]
pub struct CrateScope {
    /// By name: the file's index and the method.
    methods: HashMap<String, Vec<(usize, Method)>>,
    items: HashMap<String, String>,
    /// By field name: the structs that declare it, and its type there.
    fields: HashMap<String, Vec<(String, Ty)>>,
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
        for (i, (path, summary)) in files.into_iter().enumerate() {
            scope.paths.push(path.to_string());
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
            for (s, f, ty) in &summary.declarations.fields {
                let structs = scope.fields.entry(f.clone()).or_default();
                if !structs.iter().any(|(t, _)| t == s) {
                    structs.push((s.clone(), *ty));
                }
            }
            negative.extend(summary.negative_fields.iter().cloned().map(|n| (i, n)));
        }
        // A float field: what truncation to a pixel can go wrong on.
        for (i, n) in negative {
            if scope
                .field_type(Some(&n.strukt), &n.field)
                .is_none_or(|t| !t.is_float())
            {
                continue;
            }
            let path = &scope.paths[i];
            let why = format!("`{{text}}` can be negative: {path}:{} {}", n.line, n.why);
            scope.negative_names.insert(n.field.clone());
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

    /// The crate declares a struct (with named fields) or an iterator
    /// named `ty`.
    pub fn declares_type(&self, ty: &str) -> bool {
        self.items.contains_key(ty) || self.fields.values().any(|s| s.iter().any(|(s, _)| s == ty))
    }

    /// What iterating over a value of type `ty` yields.
    pub fn item(&self, ty: &str) -> Option<&str> {
        self.items.get(ty).map(String::as_str)
    }

    /// The struct of the crate whose field `field` a value of type `ty`
    /// reads (of unknown type: the one struct of the crate that declares
    /// it, if one alone does), and the field's type.
    fn field_of<'s>(&'s self, ty: Option<&'s str>, field: &str) -> Option<(&'s str, Ty)> {
        let structs = self.fields.get(field)?;
        match ty {
            Some(t) => structs
                .iter()
                .find(|(s, _)| s == t)
                .map(|(s, ty)| (s.as_str(), *ty)),
            None => match structs.as_slice() {
                [(one, ty)] => Some((one.as_str(), *ty)),
                _ => None,
            },
        }
    }

    /// The type of the field `field` of a value of type `ty`
    /// ([`CrateScope::field_of`]).
    pub fn field_type(&self, ty: Option<&str>, field: &str) -> Option<Ty> {
        self.field_of(ty, field).map(|(_, t)| t)
    }

    /// Why the field `field` of a value of type `ty` can be negative
    /// ([`CrateScope::field_of`]).
    pub fn negative_field(&self, ty: Option<&str>, field: &str) -> Option<&str> {
        let (strukt, _) = self.field_of(ty, field)?;
        self.negative
            .get(&(strukt.to_string(), field.to_string()))
            .map(String::as_str)
    }
}
