//! Rust front end: syn → the dataflow IR (`super::rust_ir`), the
//! statement extents suppressions need, and the WGSL embedded in string
//! literals (lowered by the WGSL front end).

use super::Lowered;
use crate::source::{Edition, SourceFile, Span};
use crate::Problem;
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
    lower_in(source, shaders, &super::rust_crate::InCrate::Alone)
}

/// [`lower_with_library`], as `krate` says: as a member of a crate, calls
/// and field reads take what the crate's other files declare and write;
/// summarized, the result has the file's declarations and writes
/// ([`Lowered::krate`]).
pub fn lower_in(
    source: &SourceFile,
    shaders: &super::wgsl::ShaderLibrary,
    krate: &super::rust_crate::InCrate,
) -> Lowered {
    let (offset, content) = strip_prelude(&source.text);
    let mut parsed = syn::parse_str::<syn::File>(content);
    // The text syn parsed: `content`, or its older-edition rewrite (same
    // length, so spans point into `content` alike).
    let mut parsed_text = std::borrow::Cow::Borrowed(content);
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
            let rewritten = super::edition::rewrite(content, edition).and_then(|text| {
                let file = syn::parse_str::<syn::File>(&text).ok()?;
                Some((file, text))
            });
            match rewritten {
                Some((file, text)) => {
                    parsed = Ok(file);
                    parsed_text = std::borrow::Cow::Owned(text);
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
            let mut statements = Statements::new(offset, content);
            if super::wants_statements(content) {
                statements.visit_file(&file);
            }
            let member = match krate {
                super::rust_crate::InCrate::Member(scope, i) => Some((scope.clone(), *i)),
                _ => None,
            };
            let (flow, used) = super::rust_ir::lower_file_in(&file, &parsed_text, offset, member);
            let summarized = matches!(krate, super::rust_crate::InCrate::Summarized);
            let mut lowered = Lowered {
                problems: Vec::new(),
                analysed: true,
                statements: statements.spans,
                depth,
                flow,
                krate: summarized.then(|| (super::rust_crate::declarations(&file), used)),
                ..Default::default()
            };
            for (start, text) in embedded_wgsl(&file, &source.text, offset) {
                let shader = super::wgsl::lower_embedded(text, start, shaders);
                lowered.embedded.push(Span::new(start, start + text.len()));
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

/// The statement extents of `file`, a part of a source text (whole items) starting `offset` bytes and `line` lines into
/// it; `marked` holds the source's [`marked_lines`], `None` when it
/// mentions no `halfpixel`. The same as lowering the whole text gives for
/// those items.
pub(crate) fn lower_part(
    file: &syn::File,
    offset: usize,
    line: usize,
    marked: Option<&std::collections::BTreeSet<usize>>,
) -> Vec<Span> {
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
    spans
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
