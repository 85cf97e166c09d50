//! Rust front end: syn → [`Model`].
//!
//! Every `fn` (free, in `impl` and `trait` blocks, nested) becomes one
//! [`Function`]; closures are lowered into the function that contains them,
//! with their parameters as bindings. Names are resolved lexically to the
//! nearest binding in scope; what is not a binding stays a `Name`.
//! Types come from annotations, literals, casts and a few well-known methods
//! and constructors (glam, image); what cannot be told stays unknown.

use super::Lowered;
use crate::model::{
    BinOp, Binding, BindingId, Builtin, ExprId, ExprKind, FunctionBuilder, Model, Origin, Scalar,
    Ty,
};
use crate::source::{Edition, SourceFile, Span};
use crate::Problem;
use std::collections::HashMap;
use syn::spanned::Spanned;
use syn::visit::Visit;

/// Lowers a `.rs` file; WGSL embedded in it resolves `#import`s against
/// nothing.
pub fn lower(source: &SourceFile) -> Lowered {
    lower_with_library(source, &super::wgsl::ShaderLibrary::new())
}

/// Lowers a `.rs` file; WGSL embedded in it resolves `#import`s against
/// `shaders`.
pub fn lower_with_library(source: &SourceFile, shaders: &super::wgsl::ShaderLibrary) -> Lowered {
    let (offset, content) = strip_prelude(&source.text);
    let mut parsed = syn::parse_str::<syn::File>(content);
    let mut depth = super::Depth::Full;
    // syn parses the newest grammar: what an older edition allows and syn
    // rejects is rewritten in place (see `super::edition`), and what is
    // still rejected is skipped, not called a parse error.
    if let (Err(err), Some(edition)) = (&parsed, source.edition) {
        if edition <= Edition::E2018 {
            let year = edition.year();
            let at = source.line_col(byte_span(err.span(), offset).start);
            let why = format!(
                "{year}-edition syntax the parser does not read ({}:{}: {err})",
                at.line, at.column
            );
            let rewritten = super::edition::rewrite(content, edition)
                .and_then(|text| syn::parse_str::<syn::File>(&text).ok());
            match rewritten {
                Some(file) => {
                    parsed = Ok(file);
                    depth = super::Depth::Partial(format!(
                        "{year}-edition syntax rewritten for the parser"
                    ));
                }
                None => {
                    proc_macro2::extra::invalidate_current_thread_spans();
                    return Lowered {
                        depth: super::Depth::Skipped(why),
                        ..Default::default()
                    };
                }
            }
        }
    }
    let lowered = match parsed {
        Ok(file) => {
            let mut collector = Collector {
                offset,
                functions: Vec::new(),
            };
            collector.visit_file(&file);
            let mut statements = Statements::new(offset, content);
            if super::wants_statements(content) {
                statements.visit_file(&file);
            }
            let mut lowered = Lowered {
                model: Model {
                    functions: collector.functions,
                },
                problems: Vec::new(),
                analysed: true,
                statements: statements.spans,
                depth,
                flow: super::rust_ir::lower_file(&file, offset),
                ..Default::default()
            };
            for (start, text) in embedded_wgsl(&file, &source.text, offset) {
                let shader = super::wgsl::lower_embedded(text, start, shaders);
                lowered.model.functions.extend(shader.model.functions);
                lowered.invalid_shaders += shader.invalid_shaders;
                if let super::Depth::Partial(why) | super::Depth::Skipped(why) = shader.depth {
                    if lowered.depth == super::Depth::Full {
                        lowered.depth = super::Depth::Partial(format!("embedded WGSL: {why}"));
                    }
                }
                lowered.statements.extend(shader.statements);
                // The shader's function ids are its own: after the file's.
                let base = lowered.flow.functions.len();
                let mut shader_flow = shader.flow.functions;
                for f in &mut shader_flow {
                    f.parent = f.parent.map(|p| p + base);
                    for v in &mut f.values {
                        if let halfpixel_flow::ir::Op::Call(
                            halfpixel_flow::ir::Callee::Local(id),
                            _,
                        ) = &mut v.op
                        {
                            *id += base;
                        }
                    }
                }
                lowered.flow.functions.extend(shader_flow);
                lowered
                    .problems
                    .extend(shader.problems.into_iter().map(|p| Problem {
                        message: format!("embedded WGSL: {}", p.message),
                        span: p.span,
                    }));
            }
            lowered
        }
        Err(err) => {
            let span = byte_span(err.span(), offset);
            Lowered {
                model: Model::default(),
                problems: vec![Problem {
                    message: format!("could not parse Rust: {err}"),
                    span: Some(Span::new(span.start, span.start.max(span.end))),
                }],
                analysed: false,
                ..Default::default()
            }
        }
    };
    proc_macro2::extra::invalidate_current_thread_spans();
    lowered
}

/// WGSL shader sources written inline in Rust: string literals passed to
/// `ShaderSource::Wgsl(…)` (directly, through `Cow::Borrowed`, `.into()`,
/// `Cow::from`), or `const`/`static` strings passed to it by name. Returns
/// the byte offset of each literal's content in the file and the content.
/// Literals with escapes are skipped: their content does not map 1:1 onto
/// the file's bytes.
fn embedded_wgsl<'t>(file: &syn::File, text: &'t str, offset: usize) -> Vec<(usize, &'t str)> {
    #[derive(Default)]
    struct Finder {
        used_literals: Vec<syn::LitStr>,
        used_names: Vec<String>,
        named_literals: Vec<(String, syn::LitStr)>,
        in_wgsl: usize,
    }
    impl<'ast> Visit<'ast> for Finder {
        fn visit_expr_call(&mut self, call: &'ast syn::ExprCall) {
            let is_wgsl = matches!(&*call.func, syn::Expr::Path(p)
                if p.path.segments.last().is_some_and(|s| s.ident == "Wgsl"));
            self.in_wgsl += is_wgsl as usize;
            syn::visit::visit_expr_call(self, call);
            self.in_wgsl -= is_wgsl as usize;
        }
        fn visit_lit_str(&mut self, lit: &'ast syn::LitStr) {
            if self.in_wgsl > 0 {
                self.used_literals.push(lit.clone());
            }
        }
        fn visit_expr_path(&mut self, p: &'ast syn::ExprPath) {
            if self.in_wgsl > 0 {
                if let Some(seg) = p.path.segments.last() {
                    self.used_names.push(seg.ident.to_string());
                }
            }
        }
        fn visit_item_const(&mut self, c: &'ast syn::ItemConst) {
            if let syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Str(lit),
                ..
            }) = &*c.expr
            {
                self.named_literals.push((c.ident.to_string(), lit.clone()));
            }
            syn::visit::visit_item_const(self, c);
        }
        fn visit_item_static(&mut self, st: &'ast syn::ItemStatic) {
            if let syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Str(lit),
                ..
            }) = &*st.expr
            {
                self.named_literals
                    .push((st.ident.to_string(), lit.clone()));
            }
            syn::visit::visit_item_static(self, st);
        }
    }
    let mut finder = Finder::default();
    finder.visit_file(file);
    let mut literals = finder.used_literals;
    for (name, lit) in finder.named_literals {
        if finder.used_names.contains(&name) {
            literals.push(lit);
        }
    }
    let mut out: Vec<(usize, &str)> = literals
        .iter()
        .filter_map(|lit| {
            let span = byte_span(lit.span(), offset);
            let token = text.get(span.start..span.end)?;
            let (open, close) = literal_delimiters(token)?;
            let start = span.start + open;
            let end = span.end - close;
            Some((start, text.get(start..end)?))
        })
        .collect();
    out.sort();
    out.dedup();
    out
}

/// The lengths of a string literal token's opening and closing delimiters
/// (`r#"` and `"#`), or `None` when its content has escapes.
fn literal_delimiters(token: &str) -> Option<(usize, usize)> {
    if let Some(raw) = token.strip_prefix('r') {
        let hashes = raw.bytes().take_while(|&b| b == b'#').count();
        return Some((1 + hashes + 1, 1 + hashes));
    }
    let body = token.strip_prefix('"')?.strip_suffix('"')?;
    (!body.contains('\\')).then_some((1, 1))
}

/// What `syn::parse_file` strips before parsing: a byte-order mark and a
/// shebang line. Returns the offset of the rest and the rest.
pub(crate) fn strip_prelude(text: &str) -> (usize, &str) {
    let mut offset = 0;
    if text.starts_with('\u{feff}') {
        offset = '\u{feff}'.len_utf8();
    }
    let rest = &text[offset..];
    if let Some(after) = rest.strip_prefix("#!") {
        if !after.trim_start().starts_with('[') {
            let line_end = rest.find('\n').unwrap_or(rest.len());
            offset += line_end;
        }
    }
    (offset, &text[offset..])
}

fn byte_span(span: proc_macro2::Span, offset: usize) -> Span {
    let range = span.byte_range();
    Span::new(range.start + offset, range.end + offset)
}

/// The 1-based lines of `content` near a `halfpixel` comment, where
/// statement extents are wanted: such a line, the rest of a block comment
/// opened on it, the comment lines below, and the code line after them.
pub(crate) fn marked_lines(content: &str) -> std::collections::BTreeSet<usize> {
    let text: Vec<&str> = content.lines().collect();
    let mut lines = std::collections::BTreeSet::new();
    for (i, line) in text.iter().enumerate() {
        if line.contains("halfpixel") {
            let mut next = i;
            if line.rfind("/*") > line.rfind("*/") {
                while next + 1 < text.len() && !text[next].contains("*/") {
                    next += 1;
                }
            }
            next += 1;
            while next < text.len() && text[next].trim_start().starts_with("//") {
                next += 1;
            }
            lines.extend(i + 1..=next + 1);
        }
    }
    lines
}

/// The model's functions and the statement extents of `file`, a part of a
/// source text (whole items) starting `offset` bytes and `line` lines into
/// it; `marked` holds the source's [`marked_lines`], `None` when it
/// mentions no `halfpixel`. The same as lowering the whole text gives for
/// those items.
pub(crate) fn lower_part(
    file: &syn::File,
    offset: usize,
    line: usize,
    marked: Option<&std::collections::BTreeSet<usize>>,
) -> (Vec<crate::model::Function>, Vec<Span>) {
    let mut collector = Collector {
        offset,
        functions: Vec::new(),
    };
    collector.visit_file(file);
    let mut spans = Vec::new();
    if let Some(marked) = marked {
        let mut statements = Statements {
            offset,
            line_base: line,
            spans: Vec::new(),
            lines: marked.clone(),
        };
        statements.visit_file(file);
        spans = statements.spans;
    }
    (collector.functions, spans)
}

/// The byte ranges of statements, items, impl and trait items and match
/// arms, for suppression comments. Only near the lines that mention
/// `halfpixel`: a node's exact span costs a walk over its tokens, so blocks
/// and functions that hold none of those lines are not entered.
struct Statements {
    offset: usize,
    /// Lines of the parsed text before its first (part of a file).
    line_base: usize,
    spans: Vec<Span>,
    /// 1-based lines of `halfpixel` comments and the code lines after them.
    lines: std::collections::BTreeSet<usize>,
}

impl Statements {
    fn new(offset: usize, content: &str) -> Self {
        Statements {
            offset,
            line_base: 0,
            spans: Vec::new(),
            lines: marked_lines(content),
        }
    }

    fn near(&self, from: proc_macro2::Span, to: proc_macro2::Span) -> bool {
        let (a, b) = (
            from.start().line + self.line_base,
            to.end().line + self.line_base,
        );
        a <= b && self.lines.range(a..=b).next().is_some()
    }

    /// Records `node` if it lies near a `halfpixel` line; returns whether.
    fn push(&mut self, node: &impl Spanned) -> bool {
        let span = node.span();
        if !self.near(span, span) {
            return false;
        }
        self.spans.push(byte_span(span, self.offset));
        true
    }

    /// The cheap bounds of a function: its first attribute (or signature)
    /// to the end of its body.
    fn fn_near(&self, attrs: &[syn::Attribute], sig: &syn::Signature, body: &syn::Block) -> bool {
        let first = attrs
            .first()
            .map_or(sig.fn_token.span, |a| a.pound_token.span);
        self.near(first, body.brace_token.span.close())
    }
}

impl<'ast> Visit<'ast> for Statements {
    fn visit_block(&mut self, b: &'ast syn::Block) {
        let braces = b.brace_token.span;
        if self.near(braces.open(), braces.close()) {
            syn::visit::visit_block(self, b);
        }
    }

    fn visit_stmt(&mut self, s: &'ast syn::Stmt) {
        if self.push(s) {
            syn::visit::visit_stmt(self, s);
        }
    }

    fn visit_item(&mut self, i: &'ast syn::Item) {
        if let syn::Item::Fn(f) = i {
            if !self.fn_near(&f.attrs, &f.sig, &f.block) {
                return;
            }
        }
        if self.push(i) {
            syn::visit::visit_item(self, i);
        }
    }

    fn visit_impl_item(&mut self, i: &'ast syn::ImplItem) {
        if let syn::ImplItem::Fn(f) = i {
            if !self.fn_near(&f.attrs, &f.sig, &f.block) {
                return;
            }
        }
        if self.push(i) {
            syn::visit::visit_impl_item(self, i);
        }
    }

    fn visit_trait_item(&mut self, i: &'ast syn::TraitItem) {
        if self.push(i) {
            syn::visit::visit_trait_item(self, i);
        }
    }

    fn visit_foreign_item(&mut self, i: &'ast syn::ForeignItem) {
        if self.push(i) {
            syn::visit::visit_foreign_item(self, i);
        }
    }

    fn visit_arm(&mut self, a: &'ast syn::Arm) {
        if self.push(a) {
            syn::visit::visit_arm(self, a);
        }
    }
}

struct Collector {
    offset: usize,
    functions: Vec<crate::model::Function>,
}

impl Collector {
    fn lower_fn(&mut self, name: String, sig: &syn::Signature, body: &syn::Block) {
        let mut lowerer = Lowerer {
            b: FunctionBuilder::new(name, crate::source::Language::Rust, None),
            scopes: vec![Vec::new()],
            visible: HashMap::new(),
            offset: self.offset,
        };
        for input in &sig.inputs {
            if let syn::FnArg::Typed(pt) = input {
                let builtin = spirv_builtin(&pt.attrs);
                let origin = builtin.map(Origin::Builtin).unwrap_or(Origin::Param);
                let ty = type_of(&pt.ty);
                lowerer.bind_pat(&pt.pat, Some(ty), true, &|_| origin.clone());
            }
        }
        lowerer.block(body);
        self.functions.push(lowerer.b.finish());
    }
}

impl<'ast> Visit<'ast> for Collector {
    fn visit_item_fn(&mut self, f: &'ast syn::ItemFn) {
        self.lower_fn(f.sig.ident.to_string(), &f.sig, &f.block);
        syn::visit::visit_item_fn(self, f);
    }

    fn visit_impl_item_fn(&mut self, f: &'ast syn::ImplItemFn) {
        self.lower_fn(f.sig.ident.to_string(), &f.sig, &f.block);
        syn::visit::visit_impl_item_fn(self, f);
    }

    fn visit_trait_item_fn(&mut self, f: &'ast syn::TraitItemFn) {
        if let Some(block) = &f.default {
            self.lower_fn(f.sig.ident.to_string(), &f.sig, block);
        }
        syn::visit::visit_trait_item_fn(self, f);
    }
}

/// rust-gpu entry-point parameters, as the dataflow front end reads them
/// (`num_workgroups` is no binding origin of this model).
fn spirv_builtin(attrs: &[syn::Attribute]) -> Option<Builtin> {
    use halfpixel_flow::ir::Builtin as B;
    match super::rust_ir::spirv_builtin(attrs)? {
        B::FragPosition => Some(Builtin::FragPosition),
        B::InvocationId => Some(Builtin::InvocationId),
        B::VertexIndex => Some(Builtin::VertexIndex),
        B::NumWorkgroups => None,
    }
}

/// The model type of a written Rust type (read once, by the dataflow front
/// end).
pub fn type_of(ty: &syn::Type) -> Ty {
    super::rust_ir::type_of(ty).into()
}

pub fn type_named(name: &str) -> Ty {
    halfpixel_flow::api::type_named(name).into()
}

struct Lowerer {
    b: FunctionBuilder,
    /// The names each open scope declared, innermost last.
    scopes: Vec<Vec<String>>,
    /// Every name in scope, with the bindings it refers to, latest last
    /// (a map, so a function with thousands of `let`s looks names up in
    /// constant time).
    visible: HashMap<String, Vec<BindingId>>,
    offset: usize,
}

impl Lowerer {
    fn span(&self, node: &impl Spanned) -> Span {
        byte_span(node.span(), self.offset)
    }

    fn tok(&self, span: proc_macro2::Span) -> Span {
        byte_span(span, self.offset)
    }

    /// The span of an already lowered expression.
    fn at(&self, id: ExprId) -> Span {
        self.b.function.exprs[id].span
    }

    fn join(&self, a: Span, b: Span) -> Span {
        Span::new(a.start.min(b.start), a.end.max(b.end))
    }

    fn join_all(&self, first: Span, ids: &[ExprId]) -> Span {
        ids.iter().fold(first, |s, &id| self.join(s, self.at(id)))
    }

    fn lookup(&self, name: &str) -> Option<BindingId> {
        self.visible.get(name).and_then(|ids| ids.last()).copied()
    }

    fn declare(&mut self, name: String, binding: BindingId) {
        self.visible.entry(name.clone()).or_default().push(binding);
        self.scopes.last_mut().expect("a scope").push(name);
    }

    fn push(&mut self, kind: ExprKind, span: Span, ty: Ty) -> ExprId {
        self.b.push(kind, span, ty)
    }

    fn ty(&self, id: ExprId) -> Ty {
        self.b.function.exprs[id].ty
    }

    fn with_scope<T>(&mut self, f: impl FnOnce(&mut Self) -> T) -> T {
        self.scopes.push(Vec::new());
        let out = f(self);
        for name in self.scopes.pop().expect("a scope") {
            if let Some(ids) = self.visible.get_mut(&name) {
                ids.pop();
                if ids.is_empty() {
                    self.visible.remove(&name);
                }
            }
        }
        out
    }

    /// Binds every identifier in `pat`. `origin_of(i)` gives the origin of the
    /// `i`-th identifier in a tuple pattern (0 for a plain identifier).
    fn bind_pat(
        &mut self,
        pat: &syn::Pat,
        ty: Option<Ty>,
        annotated: bool,
        origin_of: &dyn Fn(usize) -> Origin,
    ) {
        match pat {
            syn::Pat::Ident(pi) => {
                let origin = origin_of(0);
                let index_like = matches!(
                    origin,
                    Origin::RangeIndex { .. }
                        | Origin::Enumerate { .. }
                        | Origin::PixelCoord { .. }
                        | Origin::FromFn { .. }
                );
                let ty = match ty {
                    Some(t) if t.is_known() => t,
                    _ if index_like => Ty::int(false),
                    _ => Ty::UNKNOWN,
                };
                let name = pi.ident.to_string();
                let id = self.b.bind(Binding {
                    name: name.clone(),
                    span: self.span(&pi.ident),
                    ty,
                    origin,
                    mutated: false,
                    annotated: annotated && ty.is_known(),
                });
                self.declare(name, id);
                if let Some((_, sub)) = &pi.subpat {
                    self.bind_pat(sub, None, false, &|_| Origin::Opaque);
                }
            }
            syn::Pat::Type(pt) => match &*pt.pat {
                syn::Pat::Tuple(t) => {
                    let tys = tuple_types(&pt.ty, t.elems.len());
                    for (i, elem) in t.elems.iter().enumerate() {
                        let origin = origin_of(i);
                        self.bind_pat(elem, tys[i], true, &|_| origin.clone());
                    }
                }
                _ => self.bind_pat(&pt.pat, Some(type_of(&pt.ty)), true, origin_of),
            },
            syn::Pat::Tuple(t) => {
                for (i, elem) in t.elems.iter().enumerate() {
                    let origin = origin_of(i);
                    self.bind_pat(elem, None, annotated, &|_| origin.clone());
                }
            }
            syn::Pat::Paren(p) => self.bind_pat(&p.pat, ty, annotated, origin_of),
            syn::Pat::Reference(r) => self.bind_pat(&r.pat, ty, annotated, origin_of),
            _ => self.bind_opaque(pat),
        }
    }

    fn bind_opaque(&mut self, pat: &syn::Pat) {
        struct Idents<'a>(&'a mut Vec<syn::Ident>);
        impl<'ast> Visit<'ast> for Idents<'_> {
            fn visit_pat_ident(&mut self, pi: &'ast syn::PatIdent) {
                self.0.push(pi.ident.clone());
                syn::visit::visit_pat_ident(self, pi);
            }
        }
        let mut idents = Vec::new();
        Idents(&mut idents).visit_pat(pat);
        for ident in idents {
            let name = ident.to_string();
            let id = self.b.bind(Binding {
                name: name.clone(),
                span: self.span(&ident),
                ty: Ty::UNKNOWN,
                origin: Origin::Opaque,
                mutated: false,
                annotated: false,
            });
            self.declare(name, id);
        }
    }

    fn block(&mut self, block: &syn::Block) -> Vec<ExprId> {
        self.with_scope(|this| {
            let mut ids = Vec::new();
            for stmt in &block.stmts {
                ids.extend(this.stmt(stmt));
            }
            ids
        })
    }

    fn stmt(&mut self, stmt: &syn::Stmt) -> Option<ExprId> {
        match stmt {
            syn::Stmt::Local(local) => {
                let init = local.init.as_ref().map(|i| {
                    let id = self.expr(&i.expr);
                    if let Some((_, diverge)) = &i.diverge {
                        self.expr(diverge);
                    }
                    id
                });
                self.bind_let(&local.pat, init);
                init
            }
            syn::Stmt::Expr(e, _) => Some(self.expr(e)),
            syn::Stmt::Macro(m) => self.mac(&m.mac),
            syn::Stmt::Item(_) => None,
        }
    }

    fn bind_let(&mut self, pat: &syn::Pat, init: Option<ExprId>) {
        let (pat, syn_ty) = match pat {
            syn::Pat::Type(pt) => (&*pt.pat, Some(&*pt.ty)),
            other => (other, None),
        };
        let annotated = syn_ty.is_some();
        let ty = syn_ty.map(type_of);
        match (pat, init) {
            (syn::Pat::Tuple(t), Some(init)) => {
                let parts = self.tuple_parts(init, t.elems.len());
                let tys = match syn_ty {
                    Some(syn_ty) => tuple_types(syn_ty, t.elems.len()),
                    None => vec![None; t.elems.len()],
                };
                for (i, elem) in t.elems.iter().enumerate() {
                    let part = parts.as_ref().map(|p| p[i]);
                    let elem_ty = known_or(tys[i], part.map(|p| self.ty(p)));
                    let origin = match part {
                        Some(p) => Origin::Let { init: Some(p) },
                        None => Origin::Opaque,
                    };
                    self.bind_pat(elem, elem_ty, annotated, &|_| origin.clone());
                }
            }
            (syn::Pat::Ident(_), _) => {
                let ty = known_or(ty, init.map(|i| self.ty(i)));
                self.bind_pat(pat, ty, annotated, &|_| Origin::Let { init });
            }
            _ => self.bind_opaque(pat),
        }
    }

    /// The elements of a tuple expression, looking through parentheses.
    fn tuple_parts(&self, id: ExprId, n: usize) -> Option<Vec<ExprId>> {
        match &self.b.function.exprs[id].kind {
            ExprKind::Paren(inner) => self.tuple_parts(*inner, n),
            ExprKind::Call(name, args) if name == "(tuple)" && args.len() == n => {
                Some(args.clone())
            }
            _ => None,
        }
    }

    fn exprs<'a>(&mut self, es: impl IntoIterator<Item = &'a syn::Expr>) -> Vec<ExprId> {
        es.into_iter().map(|e| self.expr(e)).collect()
    }

    fn mac(&mut self, mac: &syn::Macro) -> Option<ExprId> {
        use syn::parse::Parser;
        let parser = syn::punctuated::Punctuated::<syn::Expr, syn::Token![,]>::parse_terminated;
        let args = parser.parse2(mac.tokens.clone()).ok()?;
        let ids = self.exprs(args.iter());
        Some(self.push(ExprKind::Other(ids), self.span(mac), Ty::UNKNOWN))
    }

    fn expr(&mut self, e: &syn::Expr) -> ExprId {
        use syn::Expr as E;
        // Spans are joined from the children's spans and the node's own
        // tokens: `Spanned::span` walks the whole subtree, which is
        // quadratic on long operator chains.
        match e {
            E::Lit(l) => {
                let span = self.tok(l.lit.span());
                self.lit(&l.lit, span)
            }
            E::Path(p) => {
                let span = self.span(p);
                if p.qself.is_none() && p.path.segments.len() == 1 {
                    let name = p.path.segments[0].ident.to_string();
                    if let Some(b) = self.lookup(&name) {
                        let ty = self.b.function.bindings[b].ty;
                        return self.push(ExprKind::Var(b), span, ty);
                    }
                }
                let name = path_name(&p.path);
                self.push(ExprKind::Name(name), span, Ty::UNKNOWN)
            }
            E::Paren(p) => {
                let inner = self.expr(&p.expr);
                let span = self.tok(p.paren_token.span.join());
                let ty = self.ty(inner);
                self.push(ExprKind::Paren(inner), span, ty)
            }
            E::Group(g) => self.expr(&g.expr),
            E::Binary(bin) => self.binary(bin),
            E::Unary(u) => {
                let inner = self.expr(&u.expr);
                let ty = self.ty(inner);
                let span = self.join(self.span(&u.op), self.at(inner));
                match u.op {
                    syn::UnOp::Neg(_) => {
                        let ty = match ty.scalar {
                            Scalar::Int { .. } => Ty {
                                scalar: Scalar::Int { signed: true },
                                ..ty
                            },
                            _ => ty,
                        };
                        self.push(ExprKind::Neg(inner), span, ty)
                    }
                    syn::UnOp::Deref(_) => self.push(ExprKind::Deref(inner), span, ty),
                    _ => self.push(ExprKind::Other(vec![inner]), span, Ty::UNKNOWN),
                }
            }
            E::Cast(c) => {
                let inner = self.expr(&c.expr);
                let ty = type_of(&c.ty);
                let span = self.join(self.at(inner), self.span(&*c.ty));
                self.push(ExprKind::Cast(inner), span, ty)
            }
            E::Field(f) => {
                let base = self.expr(&f.base);
                let span = self.join(self.at(base), self.span(&f.member));
                let name = match &f.member {
                    syn::Member::Named(i) => i.to_string(),
                    syn::Member::Unnamed(i) => i.index.to_string(),
                };
                let base_ty = self.ty(base);
                let ty = if base_ty.width > 1 && is_swizzle(&name) {
                    Ty {
                        scalar: base_ty.scalar,
                        width: name.len() as u8,
                    }
                } else {
                    Ty::UNKNOWN
                };
                self.push(ExprKind::Field(base, name), span, ty)
            }
            E::MethodCall(m) => self.method(m),
            E::Call(c) => {
                let span = self.join(self.span(&*c.func), self.tok(c.paren_token.span.join()));
                let name = match &*c.func {
                    E::Path(p) => path_name(&p.path),
                    _ => String::new(),
                };
                if name.is_empty() {
                    let mut ids = vec![self.expr(&c.func)];
                    ids.extend(self.exprs(c.args.iter()));
                    return self.push(ExprKind::Other(ids), span, Ty::UNKNOWN);
                }
                let args = match (
                    crate::model::last_segment(&name),
                    c.args.iter().collect::<Vec<_>>().as_slice(),
                ) {
                    // `ImageBuffer::from_fn(w, h, |x, y| …)`: pixel coordinates.
                    ("from_fn", [w, h, syn::Expr::Closure(f)]) if is_image_type(&name) => {
                        let extents = [self.expr(w), self.expr(h)];
                        let closure = self.image_fn_closure(f, extents);
                        vec![extents[0], extents[1], closure]
                    }
                    _ => self.exprs(c.args.iter()),
                };
                let ty = call_type(&name);
                if let Some(target) = conversion_target(&name) {
                    if args.len() == 1 {
                        return self.push(ExprKind::Cast(args[0]), span, target);
                    }
                }
                self.push(ExprKind::Call(name, args), span, ty)
            }
            E::Index(i) => {
                let base = self.expr(&i.expr);
                let index = self.expr(&i.index);
                let span = self.join(self.at(base), self.tok(i.bracket_token.span.join()));
                self.push(ExprKind::Index(base, index), span, Ty::UNKNOWN)
            }
            E::Range(r) => {
                let start = r.start.as_ref().map(|s| self.expr(s));
                let end = r.end.as_ref().map(|s| self.expr(s));
                let inclusive = matches!(r.limits, syn::RangeLimits::Closed(_));
                let mut span = self.span(&r.limits);
                for part in start.iter().chain(end.iter()) {
                    span = self.join(span, self.at(*part));
                }
                let ty = start.or(end).map(|i| self.ty(i)).unwrap_or(Ty::UNKNOWN);
                self.push(
                    ExprKind::Range {
                        start,
                        end,
                        inclusive,
                    },
                    span,
                    ty,
                )
            }
            E::Assign(a) => {
                let lhs = self.expr(&a.left);
                let rhs = self.expr(&a.right);
                let span = self.join(self.at(lhs), self.at(rhs));
                self.mark_mutated(lhs);
                self.push(ExprKind::Assign(BinOp::Other, lhs, rhs), span, Ty::UNKNOWN)
            }
            E::Tuple(t) => {
                let ids = self.exprs(t.elems.iter());
                let span = self.tok(t.paren_token.span.join());
                self.push(ExprKind::Call("(tuple)".into(), ids), span, Ty::UNKNOWN)
            }
            E::Array(a) => {
                let ids = self.exprs(a.elems.iter());
                let span = self.tok(a.bracket_token.span.join());
                self.push(ExprKind::Other(ids), span, Ty::UNKNOWN)
            }
            E::Reference(r) => {
                let inner = self.expr(&r.expr);
                let span = self.join(self.tok(r.and_token.span), self.at(inner));
                if r.mutability.is_some() {
                    self.mark_mutated(inner);
                }
                let ty = self.ty(inner);
                self.push(ExprKind::Ref(inner), span, ty)
            }
            E::Block(b) => {
                let ids = self.block(&b.block);
                let span = self.tok(b.block.brace_token.span.join());
                let ty = ids.last().map(|&i| self.ty(i)).unwrap_or(Ty::UNKNOWN);
                self.push(ExprKind::Other(ids), span, ty)
            }
            E::Unsafe(b) => {
                let ids = self.block(&b.block);
                let span = self.join(
                    self.tok(b.unsafe_token.span),
                    self.tok(b.block.brace_token.span.join()),
                );
                self.push(ExprKind::Other(ids), span, Ty::UNKNOWN)
            }
            E::If(i) => {
                let mut ids = vec![self.expr(&i.cond)];
                ids.extend(self.block(&i.then_branch));
                let mut span = self.join(
                    self.tok(i.if_token.span),
                    self.tok(i.then_branch.brace_token.span.join()),
                );
                if let Some((_, els)) = &i.else_branch {
                    let els = self.expr(els);
                    span = self.join(span, self.at(els));
                    ids.push(els);
                }
                self.push(ExprKind::Other(ids), span, Ty::UNKNOWN)
            }
            E::Let(l) => {
                let init = self.expr(&l.expr);
                let span = self.join(self.tok(l.let_token.span), self.at(init));
                self.bind_opaque(&l.pat);
                self.push(ExprKind::Other(vec![init]), span, Ty::UNKNOWN)
            }
            E::While(w) => self.with_scope(|this| {
                let span = this.join(
                    this.tok(w.while_token.span),
                    this.tok(w.body.brace_token.span.join()),
                );
                let mut ids = vec![this.expr(&w.cond)];
                ids.extend(this.block(&w.body));
                this.push(ExprKind::Other(ids), span, Ty::UNKNOWN)
            }),
            E::Loop(l) => {
                let ids = self.block(&l.body);
                let span = self.join(
                    self.tok(l.loop_token.span),
                    self.tok(l.body.brace_token.span.join()),
                );
                self.push(ExprKind::Other(ids), span, Ty::UNKNOWN)
            }
            E::ForLoop(f) => {
                let iter = self.expr(&f.expr);
                let span = self.join(
                    self.tok(f.for_token.span),
                    self.tok(f.body.brace_token.span.join()),
                );
                self.with_scope(|this| {
                    let origins = this.iteration_origins(iter);
                    let elem_ty = this.iteration_type(iter);
                    this.bind_pat(&f.pat, elem_ty, false, &|i| origins(i));
                    let mut ids = vec![iter];
                    ids.extend(this.block(&f.body));
                    this.push(ExprKind::Other(ids), span, Ty::UNKNOWN)
                })
            }
            E::Match(m) => {
                let span = self.join(
                    self.tok(m.match_token.span),
                    self.tok(m.brace_token.span.join()),
                );
                let mut ids = vec![self.expr(&m.expr)];
                for arm in &m.arms {
                    self.with_scope(|this| {
                        this.bind_opaque(&arm.pat);
                        ids.push(this.expr(&arm.body));
                    });
                }
                self.push(ExprKind::Other(ids), span, Ty::UNKNOWN)
            }
            E::Closure(c) => self.closure(c, None),
            E::Return(r) => {
                let ids: Vec<ExprId> = r.expr.iter().map(|e| self.expr(e)).collect();
                let span = self.join_all(self.tok(r.return_token.span), &ids);
                self.push(ExprKind::Other(ids), span, Ty::UNKNOWN)
            }
            E::Break(b) => {
                let ids: Vec<ExprId> = b.expr.iter().map(|e| self.expr(e)).collect();
                let span = self.join_all(self.tok(b.break_token.span), &ids);
                self.push(ExprKind::Other(ids), span, Ty::UNKNOWN)
            }
            E::Try(t) => {
                let inner = self.expr(&t.expr);
                let span = self.join(self.at(inner), self.tok(t.question_token.span));
                self.push(ExprKind::Other(vec![inner]), span, Ty::UNKNOWN)
            }
            E::Await(a) => {
                let inner = self.expr(&a.base);
                let span = self.join(self.at(inner), self.tok(a.await_token.span));
                self.push(ExprKind::Other(vec![inner]), span, Ty::UNKNOWN)
            }
            E::Struct(s) => {
                let span = self.join(self.span(&s.path), self.tok(s.brace_token.span.join()));
                let mut ids: Vec<ExprId> = s.fields.iter().map(|f| self.expr(&f.expr)).collect();
                if let Some(rest) = &s.rest {
                    ids.push(self.expr(rest));
                }
                self.push(ExprKind::Other(ids), span, Ty::UNKNOWN)
            }
            E::Repeat(r) => {
                let ids = vec![self.expr(&r.expr), self.expr(&r.len)];
                let span = self.tok(r.bracket_token.span.join());
                self.push(ExprKind::Other(ids), span, Ty::UNKNOWN)
            }
            E::Macro(m) => match self.mac(&m.mac) {
                Some(id) => id,
                None => {
                    let span = self.span(&m.mac);
                    self.push(ExprKind::Other(vec![]), span, Ty::UNKNOWN)
                }
            },
            _ => {
                let span = self.span(e);
                self.push(ExprKind::Other(vec![]), span, Ty::UNKNOWN)
            }
        }
    }

    fn lit(&mut self, lit: &syn::Lit, span: Span) -> ExprId {
        match lit {
            syn::Lit::Int(i) => {
                let value = i.base10_digits().parse::<f64>().unwrap_or(f64::NAN);
                let ty = match i.suffix() {
                    "" => Ty::int(false),
                    s => type_named(s),
                };
                self.push(
                    ExprKind::Lit {
                        value,
                        is_float: false,
                    },
                    span,
                    ty,
                )
            }
            syn::Lit::Float(f) => {
                let value = f.base10_digits().parse::<f64>().unwrap_or(f64::NAN);
                self.push(
                    ExprKind::Lit {
                        value,
                        is_float: true,
                    },
                    span,
                    Ty::FLOAT,
                )
            }
            _ => self.push(ExprKind::Other(vec![]), span, Ty::UNKNOWN),
        }
    }

    fn binary(&mut self, bin: &syn::ExprBinary) -> ExprId {
        use syn::BinOp as B;
        let lhs = self.expr(&bin.left);
        let rhs = self.expr(&bin.right);
        let span = self.join(self.at(lhs), self.at(rhs));
        let (op, assign) = match bin.op {
            B::Add(_) => (BinOp::Add, false),
            B::Sub(_) => (BinOp::Sub, false),
            B::Mul(_) => (BinOp::Mul, false),
            B::Div(_) => (BinOp::Div, false),
            B::Rem(_) => (BinOp::Rem, false),
            B::Lt(_) => (BinOp::Lt, false),
            B::Le(_) => (BinOp::Le, false),
            B::Gt(_) => (BinOp::Gt, false),
            B::Ge(_) => (BinOp::Ge, false),
            B::Eq(_) => (BinOp::Eq, false),
            B::Ne(_) => (BinOp::Ne, false),
            B::AddAssign(_) => (BinOp::Add, true),
            B::SubAssign(_) => (BinOp::Sub, true),
            B::MulAssign(_) => (BinOp::Mul, true),
            B::DivAssign(_) => (BinOp::Div, true),
            B::RemAssign(_) => (BinOp::Rem, true),
            _ => (BinOp::Other, false),
        };
        if assign
            || matches!(
                bin.op,
                B::BitAndAssign(_)
                    | B::BitOrAssign(_)
                    | B::BitXorAssign(_)
                    | B::ShlAssign(_)
                    | B::ShrAssign(_)
            )
        {
            self.mark_mutated(lhs);
            return self.push(ExprKind::Assign(op, lhs, rhs), span, Ty::UNKNOWN);
        }
        let ty = if op.is_comparison() {
            Ty {
                scalar: Scalar::Bool,
                width: 1,
            }
        } else {
            // An unsuffixed literal takes the type of the other operand.
            let is_lit =
                |id: ExprId| matches!(self.b.function.exprs[id].kind, ExprKind::Lit { .. });
            match (is_lit(lhs), is_lit(rhs)) {
                (true, false) => arith_type(self.ty(rhs), self.ty(lhs)),
                _ => arith_type(self.ty(lhs), self.ty(rhs)),
            }
        };
        self.push(ExprKind::Binary(op, lhs, rhs), span, ty)
    }

    fn method(&mut self, m: &syn::ExprMethodCall) -> ExprId {
        if let Some((value, ty)) = fallible_numeric_cast(m) {
            let inner = self.expr(value);
            let span = self.join(self.at(inner), self.tok(m.paren_token.span.join()));
            let span = match &*m.receiver {
                syn::Expr::Call(c) => self.join(self.span(&*c.func), span),
                _ => span,
            };
            return self.push(ExprKind::Cast(inner), span, ty);
        }
        let recv = self.expr(&m.receiver);
        let span = self.join(self.at(recv), self.tok(m.paren_token.span.join()));
        let name = m.method.to_string();
        let recv_ty = self.ty(recv);
        let mut args = Vec::new();
        for arg in &m.args {
            let id = match arg {
                syn::Expr::Closure(c) => {
                    let source = self.closure_source(recv, &name);
                    self.closure(c, source)
                }
                other => self.expr(other),
            };
            args.push(id);
        }
        let ty = method_type(&name, recv_ty, m.turbofish.as_ref());
        if matches!(
            name.as_str(),
            "as_vec2"
                | "as_vec3"
                | "as_vec4"
                | "as_dvec2"
                | "as_dvec3"
                | "as_uvec2"
                | "as_uvec3"
                | "as_ivec2"
                | "as_ivec3"
        ) && args.is_empty()
        {
            return self.push(ExprKind::Cast(recv), span, ty);
        }
        self.push(ExprKind::Method(recv, name, args), span, ty)
    }

    /// For a closure passed to `recv.method(|…| …)`, the iterator whose items
    /// the closure receives: `(0..w).map(|x| …)`, `.enumerate().for_each(|(i, v)| …)`.
    fn closure_source(&self, recv: ExprId, method: &str) -> Option<ExprId> {
        const ITEM_METHODS: &[&str] = &[
            "map",
            "for_each",
            "flat_map",
            "filter_map",
            "try_for_each",
            "map_init",
            "for_each_init",
            "for_each_with",
            "map_with",
            "filter",
            "any",
            "all",
            "find",
        ];
        ITEM_METHODS.contains(&method).then_some(recv)
    }

    fn closure(&mut self, c: &syn::ExprClosure, source: Option<ExprId>) -> ExprId {
        self.with_scope(|this| {
            let first = this.b.function.bindings.len();
            // `map_init`/`for_each_with` closures take an extra leading argument.
            let item_param = c.inputs.len().saturating_sub(1);
            for (i, input) in c.inputs.iter().enumerate() {
                match source {
                    Some(iter) if i == item_param => {
                        let origins = this.iteration_origins(iter);
                        let elem_ty = this.iteration_type(iter);
                        this.bind_pat(input, elem_ty, false, &|k| origins(k));
                    }
                    _ => this.bind_pat(input, None, false, &|_| Origin::Param),
                }
            }
            this.closure_body(c, first)
        })
    }

    /// The closure of `from_fn(w, h, |x, y| …)`: `x` runs over `0..w`, `y`
    /// over `0..h`.
    fn image_fn_closure(&mut self, c: &syn::ExprClosure, extents: [ExprId; 2]) -> ExprId {
        self.with_scope(|this| {
            let first = this.b.function.bindings.len();
            for (i, input) in c.inputs.iter().enumerate() {
                // Only a plain `x` names the coordinate; `(x, y)` would not.
                let origin = match (i, input) {
                    (0 | 1, syn::Pat::Ident(_) | syn::Pat::Type(_)) => Origin::FromFn {
                        extent: extents[i],
                        axis: i as u8,
                    },
                    _ => Origin::Opaque,
                };
                this.bind_pat(input, None, false, &|_| origin.clone());
            }
            this.closure_body(c, first)
        })
    }

    /// The closure expression, once its parameters (from binding `first`
    /// on) are bound.
    fn closure_body(&mut self, c: &syn::ExprClosure, first: BindingId) -> ExprId {
        let params = (first..self.b.function.bindings.len()).collect();
        let body = self.expr(&c.body);
        let start = c.capture.map(|m| m.span).unwrap_or(c.inputs_begin.span);
        let span = self.join(self.tok(start), self.at(body));
        self.push(ExprKind::Closure(params, body), span, Ty::UNKNOWN)
    }

    /// The origin of the bindings of a pattern iterating over `iter`, by
    /// position in a tuple pattern.
    fn iteration_origins(&self, iter: ExprId) -> Box<dyn Fn(usize) -> Origin> {
        let f = &self.b.function;
        let iter = strip_adapters(f, iter);
        match &f.exprs[iter].kind {
            ExprKind::Range { .. } => Box::new(move |i| {
                if i == 0 {
                    Origin::RangeIndex { range: iter }
                } else {
                    Origin::Opaque
                }
            }),
            ExprKind::Method(recv, name, args) if name == "enumerate" && args.is_empty() => {
                let recv = *recv;
                Box::new(move |i| {
                    if i == 0 {
                        Origin::Enumerate { iterable: recv }
                    } else {
                        Origin::Opaque
                    }
                })
            }
            ExprKind::Method(image, name, args)
                if args.is_empty()
                    && matches!(name.as_str(), "enumerate_pixels" | "enumerate_pixels_mut") =>
            {
                let image = *image;
                Box::new(move |i| match i {
                    0 | 1 => Origin::PixelCoord {
                        image,
                        axis: i as u8,
                    },
                    _ => Origin::Opaque,
                })
            }
            _ => Box::new(|_| Origin::Opaque),
        }
    }

    /// The type of the items of `iter` for a plain (non-tuple) pattern.
    fn iteration_type(&self, iter: ExprId) -> Option<Ty> {
        let f = &self.b.function;
        let iter = strip_adapters(f, iter);
        match &f.exprs[iter].kind {
            ExprKind::Range { .. } if f.exprs[iter].ty.is_int() => Some(f.exprs[iter].ty),
            _ => None,
        }
    }

    fn mark_mutated(&mut self, target: ExprId) {
        let f = &self.b.function;
        let mut id = target;
        loop {
            match &f.exprs[id].kind {
                ExprKind::Var(b) => {
                    let b = *b;
                    self.b.function.bindings[b].mutated = true;
                    return;
                }
                ExprKind::Paren(inner)
                | ExprKind::Deref(inner)
                | ExprKind::Field(inner, _)
                | ExprKind::Index(inner, _) => id = *inner,
                _ => return,
            }
        }
    }
}

/// Looks through iterator adapters that keep the item: `.rev()`,
/// `.step_by(n)`, `.into_iter()`, `.into_par_iter()`, `.skip(n)`, `.take(n)`, parentheses.
pub fn strip_adapters(f: &crate::model::Function, mut id: ExprId) -> ExprId {
    loop {
        match &f.exprs[id].kind {
            ExprKind::Paren(inner) => id = *inner,
            ExprKind::Method(recv, name, _)
                if matches!(
                    name.as_str(),
                    "rev"
                        | "step_by"
                        | "into_iter"
                        | "into_par_iter"
                        | "par_iter"
                        | "iter"
                        | "skip"
                        | "take"
                        | "par_bridge"
                        | "with_min_len"
                        | "with_max_len"
                ) =>
            {
                id = *recv
            }
            _ => return id,
        }
    }
}

/// The element types of a tuple type written in the source, `(u32, u32)`.
fn tuple_types(ty: &syn::Type, n: usize) -> Vec<Option<Ty>> {
    match ty {
        syn::Type::Tuple(t) if t.elems.len() == n => {
            t.elems.iter().map(|e| Some(type_of(e))).collect()
        }
        _ => vec![None; n],
    }
}

/// The first of two types that is known.
fn known_or(a: Option<Ty>, b: Option<Ty>) -> Option<Ty> {
    a.filter(|t| t.is_known()).or(b)
}

fn is_swizzle(name: &str) -> bool {
    !name.is_empty() && name.len() <= 4 && name.chars().all(|c| matches!(c, 'x' | 'y' | 'z' | 'w'))
}

fn path_name(path: &syn::Path) -> String {
    let segs: Vec<String> = path.segments.iter().map(|s| s.ident.to_string()).collect();
    let n = segs.len();
    segs[n.saturating_sub(2)..].join("::")
}

fn arith_type(a: Ty, b: Ty) -> Ty {
    match (a.is_known(), b.is_known()) {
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

/// `f32::from(x)`, `f64::from(x)`: conversions.
/// num-traits' conversions, `NumCast::from(v).unwrap()`,
/// `num_traits::cast(v).unwrap()` and `v.to_f32().unwrap()`: the value
/// converted, and the target type when the call names it.
fn fallible_numeric_cast(m: &syn::ExprMethodCall) -> Option<(&syn::Expr, Ty)> {
    if !matches!(m.method.to_string().as_str(), "unwrap" | "expect") {
        return None;
    }
    match &*m.receiver {
        syn::Expr::Call(c) if c.args.len() == 1 => {
            let syn::Expr::Path(p) = &*c.func else {
                return None;
            };
            let name = path_name(&p.path);
            let last = name.rsplit("::").next().unwrap_or(&name);
            (last == "from" || name == "cast" || name == "num_traits::cast")
                .then(|| (&c.args[0], Ty::UNKNOWN))
        }
        syn::Expr::MethodCall(inner) if inner.args.is_empty() => {
            matches!(inner.method.to_string().as_str(), "to_f32" | "to_f64")
                .then(|| (&*inner.receiver, Ty::FLOAT))
        }
        _ => None,
    }
}

fn conversion_target(name: &str) -> Option<Ty> {
    match name {
        "f32::from" | "f64::from" => Some(Ty::FLOAT),
        _ => None,
    }
}

fn call_type(name: &str) -> Ty {
    let last = name.rsplit("::").next().unwrap_or(name);
    let head = name.split("::").next().unwrap_or(name);
    match last {
        "new" | "splat" => {
            let t = type_named(head);
            if t.width > 1 {
                t
            } else {
                Ty::UNKNOWN
            }
        }
        "vec2" | "vec3" | "vec4" | "dvec2" | "dvec3" => Ty {
            scalar: Scalar::Float,
            width: last.as_bytes()[last.len() - 1] - b'0',
        },
        "uvec2" | "uvec3" | "uvec4" => Ty {
            scalar: Scalar::Int { signed: false },
            width: last.as_bytes()[last.len() - 1] - b'0',
        },
        "ivec2" | "ivec3" | "ivec4" => Ty {
            scalar: Scalar::Int { signed: true },
            width: last.as_bytes()[last.len() - 1] - b'0',
        },
        _ => Ty::UNKNOWN,
    }
}

fn method_type(
    name: &str,
    recv: Ty,
    turbofish: Option<&syn::AngleBracketedGenericArguments>,
) -> Ty {
    match name {
        "floor" | "ceil" | "round" | "trunc" | "fract" | "abs" | "sqrt" | "min" | "max"
        | "clamp" | "rem_euclid" | "div_euclid" | "powi" | "powf" | "sin" | "cos" | "signum"
        | "saturating_sub" | "saturating_add" | "wrapping_sub" | "wrapping_add" | "clone"
        | "to_owned" => recv,
        "width" | "height" | "len" | "count" => Ty::int(false),
        "as_vec2" | "as_dvec2" => Ty {
            scalar: Scalar::Float,
            width: 2,
        },
        "as_vec3" | "as_dvec3" => Ty {
            scalar: Scalar::Float,
            width: 3,
        },
        "as_vec4" => Ty {
            scalar: Scalar::Float,
            width: 4,
        },
        "as_uvec2" => Ty {
            scalar: Scalar::Int { signed: false },
            width: 2,
        },
        "as_uvec3" => Ty {
            scalar: Scalar::Int { signed: false },
            width: 3,
        },
        "as_ivec2" => Ty {
            scalar: Scalar::Int { signed: true },
            width: 2,
        },
        "as_ivec3" => Ty {
            scalar: Scalar::Int { signed: true },
            width: 3,
        },
        "gen" | "random" | "r#gen" => match turbofish.and_then(|t| t.args.first()) {
            Some(syn::GenericArgument::Type(t)) => type_of(t),
            _ => Ty::UNKNOWN,
        },
        _ => Ty::UNKNOWN,
    }
}

/// `ImageBuffer::from_fn`, `RgbImage::from_fn`: image's buffers, whose
/// closure takes `(x, y)` (nalgebra's `from_fn` takes `(row, column)`).
fn is_image_type(call: &str) -> bool {
    let ty = call.rsplit("::").nth(1).unwrap_or("");
    ty == "ImageBuffer" || ty.ends_with("Image")
}
