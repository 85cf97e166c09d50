//! naga [`Module`] → [`Model`].
//!
//! Every naga expression of a function becomes an [`Expr`] whose span is the
//! byte range naga recorded for it. naga shares one handle between a `let`
//! initializer (or a function argument) and all its uses, so a use of a
//! named value is lowered to a fresh [`ExprKind::Var`] whose span is found
//! textually inside the parent expression's span.
//!
//! [`Expr`]: crate::model::Expr

use std::collections::{HashMap, HashSet};

use naga::{
    BinaryOperator, Expression, Handle, MathFunction, Module, ShaderStage, Statement, TypeInner,
};

use super::ir::Shape;
use crate::model::{
    BinOp, Binding, BindingId, Builtin, ExprId, ExprKind, Function, FunctionBuilder, Origin, Stage,
    Ty,
};
use crate::source::Span;

/// Lowers the functions of `module` whose code lies in `text[..limit]`
/// (everything after `limit` is declarations appended by the import
/// resolver, which are not the user's code).
pub fn lower_module(
    module: &Module,
    info: Option<&naga::valid::ModuleInfo>,
    text: &str,
    lo: usize,
    limit: usize,
) -> Vec<Function> {
    let mut out = Vec::new();
    for (handle, fun) in module.functions.iter() {
        let fun_info = info.map(|i| &i[handle]);
        let name = fun.name.clone().unwrap_or_default();
        if let Some(f) = Lowerer::run(module, fun, fun_info, name, None, text, lo, limit) {
            out.push(f);
        }
    }
    for (index, ep) in module.entry_points.iter().enumerate() {
        let fun_info = info.map(|i| i.get_entry_point(index));
        let stage = match ep.stage {
            ShaderStage::Vertex => Some(Stage::Vertex),
            ShaderStage::Fragment => Some(Stage::Fragment),
            ShaderStage::Compute => Some(Stage::Compute),
            _ => None,
        };
        if let Some(f) = Lowerer::run(
            module,
            &ep.function,
            fun_info,
            ep.name.clone(),
            stage,
            text,
            lo,
            limit,
        ) {
            out.push(f);
        }
    }
    out
}

fn span_of(s: naga::Span) -> Option<Span> {
    s.to_range().map(|r| Span::new(r.start, r.end))
}

/// The model type of a naga type (read by the IR's lowering); pointers
/// are seen through.
fn ty_of(inner: &TypeInner, types: &naga::UniqueArena<naga::Type>) -> Ty {
    super::ir::ty_of(inner, types).into()
}

fn bin_op(op: BinaryOperator) -> BinOp {
    match op {
        BinaryOperator::Add => BinOp::Add,
        BinaryOperator::Subtract => BinOp::Sub,
        BinaryOperator::Multiply => BinOp::Mul,
        BinaryOperator::Divide => BinOp::Div,
        BinaryOperator::Modulo => BinOp::Rem,
        BinaryOperator::Less => BinOp::Lt,
        BinaryOperator::LessEqual => BinOp::Le,
        BinaryOperator::Greater => BinOp::Gt,
        BinaryOperator::GreaterEqual => BinOp::Ge,
        BinaryOperator::Equal => BinOp::Eq,
        BinaryOperator::NotEqual => BinOp::Ne,
        _ => BinOp::Other,
    }
}

/// The WGSL spelling of a naga math function.
pub(super) fn math_name(fun: MathFunction) -> String {
    match fun {
        MathFunction::SmoothStep => return "smoothstep".into(),
        MathFunction::Atan2 => return "atan2".into(),
        MathFunction::Exp2 => return "exp2".into(),
        MathFunction::Log2 => return "log2".into(),
        _ => {}
    }
    let debug = format!("{fun:?}");
    let mut chars = debug.chars();
    match chars.next() {
        Some(c) => c.to_ascii_lowercase().to_string() + chars.as_str(),
        None => debug,
    }
}

fn builtin_of(b: naga::BuiltIn, stage: Option<Stage>) -> Option<Builtin> {
    use naga::BuiltIn as B;
    match (b, stage) {
        (B::Position { .. }, Some(Stage::Fragment)) => Some(Builtin::FragPosition),
        (
            B::GlobalInvocationId
            | B::LocalInvocationId
            | B::LocalInvocationIndex
            | B::WorkGroupId
            | B::NumWorkGroups,
            Some(Stage::Compute),
        ) => Some(Builtin::InvocationId),
        (B::VertexIndex | B::InstanceIndex, Some(Stage::Vertex)) => Some(Builtin::VertexIndex),
        _ => None,
    }
}

/// naga spans a builtin call by its name only: extends `floor` to
/// `floor(p.x)` (byte offsets into `text`).
pub(super) fn extend_to_args(text: &str, start: usize, end: usize) -> (usize, usize) {
    let bytes = text.as_bytes();
    if !bytes[start..end].iter().all(|&b| is_ident_byte(b)) {
        return (start, end);
    }
    let mut i = end;
    while i < bytes.len() && bytes[i].is_ascii_whitespace() {
        i += 1;
    }
    if i >= bytes.len() || bytes[i] != b'(' {
        return (start, end);
    }
    let mut depth = 0usize;
    while i < bytes.len() {
        match bytes[i] {
            b'(' => depth += 1,
            b')' => {
                depth -= 1;
                if depth == 0 {
                    return (start, i + 1);
                }
            }
            _ => {}
        }
        i += 1;
    }
    (start, end)
}

pub(super) fn is_ident_byte(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

struct Lowerer<'a> {
    module: &'a Module,
    fun: &'a naga::Function,
    text: &'a str,
    stage: Option<Stage>,
    b: FunctionBuilder,
    types: Vec<Ty>,
    shapes: Vec<Shape>,
    /// Bindings of named expressions (`let`s and arguments).
    named: HashMap<Handle<Expression>, BindingId>,
    locals: HashMap<Handle<naga::LocalVariable>, BindingId>,
    /// Synthetic bindings for builtin members of struct arguments.
    members: HashMap<(u32, u32), BindingId>,
    /// `CallResult` handle → (callee name, arguments).
    calls: HashMap<Handle<Expression>, (String, Vec<Handle<Expression>>)>,
    /// Call statements without a result: (callee, arguments, span).
    pending_void: Vec<(String, Vec<Handle<Expression>>, naga::Span)>,
    /// `textureStore` statements: (arguments, span).
    stores: Vec<(Vec<Handle<Expression>>, naga::Span)>,
    /// The first model expression lowered for each handle.
    first: HashMap<Handle<Expression>, ExprId>,
}

impl<'a> Lowerer<'a> {
    #[allow(clippy::too_many_arguments)]
    fn run(
        module: &'a Module,
        fun: &'a naga::Function,
        info: Option<&naga::valid::FunctionInfo>,
        name: String,
        stage: Option<Stage>,
        text: &'a str,
        lo: usize,
        limit: usize,
    ) -> Option<Function> {
        // Only the user's functions: the first located expression decides.
        let first_span = fun
            .expressions
            .iter()
            .find_map(|(h, _)| span_of(fun.expressions.get_span(h)))?;
        if first_span.start < lo || first_span.end > limit || first_span.end > text.len() {
            return None;
        }
        let (types, shapes) = super::ir::types(module, fun, info);
        let types: Vec<Ty> = types.into_iter().map(Ty::from).collect();
        let mut l = Lowerer {
            module,
            fun,
            text,
            stage,
            b: FunctionBuilder::new(name, crate::source::Language::Wgsl, stage),
            types,
            shapes,
            named: HashMap::new(),
            locals: HashMap::new(),
            members: HashMap::new(),
            calls: HashMap::new(),
            pending_void: Vec::new(),
            stores: Vec::new(),
            first: HashMap::new(),
        };
        l.collect_calls(&fun.body);
        l.bind_locals();
        l.lower_all(limit);
        Some(l.b.finish())
    }

    fn collect_calls(&mut self, block: &naga::Block) {
        for (stmt, span) in block.span_iter() {
            match stmt {
                Statement::Call {
                    function,
                    arguments,
                    result,
                } => {
                    let name = self.module.functions[*function]
                        .name
                        .clone()
                        .unwrap_or_default();
                    match result {
                        Some(r) => {
                            self.calls.insert(*r, (name, arguments.clone()));
                        }
                        None => {
                            // A call statement without a value: keep it as a
                            // root call so its arguments have a parent.
                            self.pending_void.push((name, arguments.clone(), *span));
                        }
                    }
                }
                Statement::ImageStore {
                    image,
                    coordinate,
                    array_index,
                    value,
                } => {
                    let mut args = vec![*image, *coordinate];
                    args.extend(array_index.iter().copied());
                    args.push(*value);
                    self.stores.push((args, *span));
                }
                Statement::Block(b) => self.collect_calls(b),
                Statement::If { accept, reject, .. } => {
                    self.collect_calls(accept);
                    self.collect_calls(reject);
                }
                Statement::Switch { cases, .. } => {
                    for c in cases {
                        self.collect_calls(&c.body);
                    }
                }
                Statement::Loop {
                    body, continuing, ..
                } => {
                    self.collect_calls(body);
                    self.collect_calls(continuing);
                }
                _ => {}
            }
        }
    }
}

/// A `for (var i = a; i < n; i++)` loop (see `Lowerer::for_loops`).
struct ForLoop {
    var: Handle<naga::LocalVariable>,
    condition: Handle<Expression>,
    inclusive: bool,
    step: Handle<Expression>,
}

/// The operands of a naga expression.
fn operands(e: &Expression) -> Vec<Handle<Expression>> {
    use Expression as E;
    let mut v = Vec::new();
    match *e {
        E::Compose { ref components, .. } => v.extend(components.iter().copied()),
        E::Access { base, index } => v.extend([base, index]),
        E::AccessIndex { base, .. } => v.push(base),
        E::Splat { value, .. } => v.push(value),
        E::Swizzle { vector, .. } => v.push(vector),
        E::Load { pointer } => v.push(pointer),
        E::ImageSample {
            image,
            sampler,
            coordinate,
            array_index,
            offset,
            level,
            depth_ref,
            ..
        } => {
            v.extend([image, sampler, coordinate]);
            v.extend(array_index);
            v.extend(offset);
            match level {
                naga::SampleLevel::Exact(h) | naga::SampleLevel::Bias(h) => v.push(h),
                naga::SampleLevel::Gradient { x, y } => v.extend([x, y]),
                _ => {}
            }
            v.extend(depth_ref);
        }
        E::ImageLoad {
            image,
            coordinate,
            array_index,
            sample,
            level,
        } => {
            v.extend([image, coordinate]);
            v.extend(array_index);
            v.extend(sample);
            v.extend(level);
        }
        E::ImageQuery { image, query } => {
            v.push(image);
            if let naga::ImageQuery::Size { level: Some(l) } = query {
                v.push(l);
            }
        }
        E::Unary { expr, .. } => v.push(expr),
        E::Binary { left, right, .. } => v.extend([left, right]),
        E::Select {
            condition,
            accept,
            reject,
        } => v.extend([reject, accept, condition]),
        E::Derivative { expr, .. } => v.push(expr),
        E::Relational { argument, .. } => v.push(argument),
        E::Math {
            arg,
            arg1,
            arg2,
            arg3,
            ..
        } => {
            v.push(arg);
            v.extend(arg1);
            v.extend(arg2);
            v.extend(arg3);
        }
        E::As { expr, .. } => v.push(expr),
        E::ArrayLength(e) => v.push(e),
        E::RayQueryVertexPositions { query, .. } | E::RayQueryGetIntersection { query, .. } => {
            v.push(query)
        }
        E::CooperativeMultiplyAdd { a, b, c } => v.extend([a, b, c]),
        _ => {}
    }
    v
}

/// Per-parent bookkeeping for finding the text of named-value uses.
struct UseSite {
    span: Span,
    /// Spans already claimed by other operands.
    taken: Vec<Span>,
}

impl<'a> Lowerer<'a> {
    fn naga_span(&self, h: Handle<Expression>) -> Option<Span> {
        span_of(self.fun.expressions.get_span(h)).filter(|s| s.end <= self.text.len())
    }

    fn names_of(&self, h: Handle<Expression>) -> Vec<String> {
        let mut names = Vec::new();
        if let Expression::FunctionArgument(i) = self.fun.expressions[h] {
            if let Some(n) = &self.fun.arguments[i as usize].name {
                names.push(n.clone());
            }
        }
        if let Some(n) = self.fun.named_expressions.get(&h) {
            if !names.contains(n) {
                names.push(n.clone());
            }
        }
        names
    }

    /// Finds an unclaimed whole-word occurrence of one of `names` in the
    /// site's text.
    fn find_use(&self, names: &[String], site: &mut UseSite) -> Option<Span> {
        let bytes = self.text.as_bytes();
        for name in names.iter().filter(|n| !n.is_empty()) {
            let hay = &self.text[site.span.start..site.span.end];
            let mut from = 0;
            while let Some(pos) = hay[from..].find(name.as_str()) {
                let start = site.span.start + from + pos;
                let end = start + name.len();
                from += pos + name.len();
                let before_ok = start == 0 || {
                    let b = bytes[start - 1];
                    !is_ident_byte(b) && b != b'.'
                };
                let after_ok = end >= bytes.len() || !is_ident_byte(bytes[end]);
                let span = Span::new(start, end);
                if before_ok && after_ok && !site.taken.iter().any(|t| t.contains(span)) {
                    site.taken.push(span);
                    return Some(span);
                }
            }
        }
        None
    }

    fn push(
        &mut self,
        h: Option<Handle<Expression>>,
        kind: ExprKind,
        span: Span,
        ty: Ty,
    ) -> ExprId {
        let span = match kind {
            ExprKind::Call(..) => self.extend_to_args(span),
            _ => span,
        };
        let id = self.b.push(kind, span, ty);
        if let Some(h) = h {
            self.first.entry(h).or_insert(id);
        }
        id
    }

    fn extend_to_args(&self, span: Span) -> Span {
        let (start, end) = extend_to_args(self.text, span.start, span.end);
        Span::new(start, end)
    }

    fn ty(&self, h: Handle<Expression>) -> Ty {
        self.types.get(h.index()).copied().unwrap_or(Ty::UNKNOWN)
    }

    /// Lowers the operands of `h`, in order, under a parent spanning `span`.
    fn lower_children(
        &mut self,
        hs: &[Handle<Expression>],
        span: Span,
        parens: bool,
    ) -> Vec<ExprId> {
        let mut site = UseSite {
            span,
            taken: hs
                .iter()
                .filter(|c| !self.named.contains_key(c))
                .filter_map(|&c| self.naga_span(c))
                .filter(|s| *s != span)
                .collect(),
        };
        hs.iter()
            .map(|&c| {
                let id = self.lower_child(c, &mut site);
                if parens {
                    self.wrap_parens(id, span)
                } else {
                    id
                }
            })
            .collect()
    }

    fn lower_child(&mut self, h: Handle<Expression>, site: &mut UseSite) -> ExprId {
        if let Some(&binding) = self.named.get(&h) {
            let names = self.names_of(h);
            let span = self
                .find_use(&names, site)
                .unwrap_or(Span::new(site.span.start, site.span.start));
            return self.push(None, ExprKind::Var(binding), span, self.ty(h));
        }
        if let Expression::Load { pointer } = self.fun.expressions[h] {
            if let Expression::LocalVariable(v) = self.fun.expressions[pointer] {
                if let Some(&binding) = self.locals.get(&v) {
                    let name = self.fun.local_variables[v].name.clone().unwrap_or_default();
                    let load = self.naga_span(h).unwrap_or(site.span);
                    let mut sub = UseSite {
                        span: load,
                        taken: site.taken.clone(),
                    };
                    let span = match self.find_use(&[name], &mut sub) {
                        Some(s) => {
                            site.taken.push(s);
                            s
                        }
                        None => load,
                    };
                    return self.push(Some(h), ExprKind::Var(binding), span, self.ty(h));
                }
            }
        }
        self.lower_full(h, site.span)
    }

    /// Wraps `id` in `Paren`s for every pair of parentheses around it that
    /// lies inside `outer`.
    fn wrap_parens(&mut self, mut id: ExprId, outer: Span) -> ExprId {
        let bytes = self.text.as_bytes();
        loop {
            let s = self.b.function.exprs[id].span;
            if s.is_empty() {
                return id;
            }
            let mut a = s.start;
            while a > outer.start && bytes[a - 1].is_ascii_whitespace() {
                a -= 1;
            }
            let mut z = s.end;
            while z < outer.end && bytes[z].is_ascii_whitespace() {
                z += 1;
            }
            if a > outer.start && bytes[a - 1] == b'(' && z < outer.end && bytes[z] == b')' {
                let ty = self.b.function.exprs[id].ty;
                id = self
                    .b
                    .push(ExprKind::Paren(id), Span::new(a - 1, z + 1), ty);
            } else {
                return id;
            }
        }
    }

    /// The constructor name as written at `span` (`vec2<f32>(…)` → `vec2`).
    fn ctor_name(&self, span: Span, ty: Handle<naga::Type>) -> String {
        let rest = &self.text[span.start..span.end];
        let ident: String = rest
            .bytes()
            .take_while(|&b| is_ident_byte(b))
            .map(char::from)
            .collect();
        if !ident.is_empty() && !ident.as_bytes()[0].is_ascii_digit() {
            return without_alias_suffix(ident);
        }
        let t = &self.module.types[ty];
        if let Some(n) = &t.name {
            return n.clone();
        }
        match t.inner {
            TypeInner::Vector { size, .. } => format!("vec{}", size as u8),
            TypeInner::Matrix { columns, rows, .. } => {
                format!("mat{}x{}", columns as u8, rows as u8)
            }
            TypeInner::Array { .. } => "array".into(),
            _ => String::new(),
        }
    }

    fn shape(&self, h: Handle<Expression>) -> Shape {
        self.shapes.get(h.index()).copied().unwrap_or(Shape::Other)
    }
}

/// How a `var` is written to.
#[derive(Default)]
struct Stores {
    /// Values stored to the whole variable (its initializer included).
    values: Vec<Handle<Expression>>,
    /// Stores to a part of it (`v.x = …`).
    partial: bool,
}

impl<'a> Lowerer<'a> {
    fn decl_span(&self, name: &str, within: Option<Span>, before: Option<usize>) -> Span {
        let bytes = self.text.as_bytes();
        if name.is_empty() {
            return Span::default();
        }
        let (lo, hi) = match (within, before) {
            (Some(w), _) => (w.start, w.end),
            (None, Some(b)) => {
                let mut lo = b.saturating_sub(4096);
                while !self.text.is_char_boundary(lo) {
                    lo += 1;
                }
                (lo, b)
            }
            (None, None) => return Span::default(),
        };
        let hay = &self.text[lo..hi];
        let whole_word = |start: usize| {
            let end = start + name.len();
            (start == 0 || !is_ident_byte(bytes[start - 1]))
                && (end >= bytes.len() || !is_ident_byte(bytes[end]))
        };
        // Inside the declaration: its first whole-word occurrence; before
        // a use: the last one, searched backwards (whole-word occurrences
        // of an ASCII identifier never overlap, so both ways find them all).
        let found = if within.is_some() {
            hay.match_indices(name)
                .map(|(pos, _)| lo + pos)
                .find(|&start| whole_word(start))
        } else {
            hay.rmatch_indices(name)
                .map(|(pos, _)| lo + pos)
                .find(|&start| whole_word(start))
        };
        found.map_or(Span::new(hi, hi), |start| {
            Span::new(start, start + name.len())
        })
    }

    /// Whether `name` at `span` is followed by a `:` type annotation.
    fn annotated_at(&self, span: Span) -> bool {
        self.text[span.end.min(self.text.len())..]
            .trim_start()
            .starts_with(':')
    }

    fn bind_locals(&mut self) {
        // Arguments.
        for (h, e) in self.fun.expressions.iter() {
            let Expression::FunctionArgument(i) = *e else {
                continue;
            };
            let arg = &self.fun.arguments[i as usize];
            let origin = match &arg.binding {
                Some(naga::Binding::BuiltIn(b)) => builtin_of(*b, self.stage)
                    .map(Origin::Builtin)
                    .unwrap_or(Origin::Param),
                _ => Origin::Param,
            };
            let span = self.naga_span(h).unwrap_or_default();
            let binding = self.b.bind(Binding {
                name: arg.name.clone().unwrap_or_default(),
                span,
                ty: ty_of(&self.module.types[arg.ty].inner, &self.module.types),
                origin,
                mutated: false,
                annotated: true,
            });
            self.named.insert(h, binding);
        }
        // `var`s.
        for (v, var) in self.fun.local_variables.iter() {
            let name = var.name.clone().unwrap_or_default();
            let within =
                span_of(self.fun.local_variables.get_span(v)).filter(|s| s.end <= self.text.len());
            let span = self.decl_span(&name, within, None);
            let binding = self.b.bind(Binding {
                name,
                span,
                ty: ty_of(&self.module.types[var.ty].inner, &self.module.types),
                origin: Origin::Let { init: None },
                mutated: false,
                annotated: self.annotated_at(span),
            });
            self.locals.insert(v, binding);
        }
    }

    fn collect_stores(
        &self,
        block: &naga::Block,
        out: &mut HashMap<Handle<naga::LocalVariable>, Stores>,
    ) {
        for stmt in block.iter() {
            match stmt {
                Statement::Store { pointer, value } => {
                    let mut p = *pointer;
                    let mut whole = true;
                    loop {
                        match self.fun.expressions[p] {
                            Expression::LocalVariable(v) => {
                                let s = out.entry(v).or_default();
                                if whole {
                                    s.values.push(*value);
                                } else {
                                    s.partial = true;
                                }
                                break;
                            }
                            Expression::AccessIndex { base, .. }
                            | Expression::Access { base, .. } => {
                                whole = false;
                                p = base;
                            }
                            _ => break,
                        }
                    }
                }
                Statement::Block(b) => self.collect_stores(b, out),
                Statement::If { accept, reject, .. } => {
                    self.collect_stores(accept, out);
                    self.collect_stores(reject, out);
                }
                Statement::Switch { cases, .. } => {
                    for c in cases {
                        self.collect_stores(&c.body, out);
                    }
                }
                Statement::Loop {
                    body, continuing, ..
                } => {
                    self.collect_stores(body, out);
                    self.collect_stores(continuing, out);
                }
                _ => {}
            }
        }
    }

    fn lower_all(&mut self, limit: usize) {
        let _ = limit;
        let mut children: HashSet<Handle<Expression>> = HashSet::new();
        for (_, e) in self.fun.expressions.iter() {
            children.extend(operands(e));
        }
        for (_, args) in self.calls.values() {
            children.extend(args.iter().copied());
        }
        for (_, args, _) in &self.pending_void {
            children.extend(args.iter().copied());
        }
        for (args, _) in &self.stores {
            children.extend(args.iter().copied());
        }
        let lets: HashSet<Handle<Expression>> = self
            .fun
            .named_expressions
            .keys()
            .copied()
            .filter(|h| !matches!(self.fun.expressions[*h], Expression::FunctionArgument(_)))
            .collect();
        for (h, e) in self.fun.expressions.iter() {
            if lets.contains(&h) {
                let Some(span) = self.naga_span(h) else {
                    continue;
                };
                let id = self.lower_full(h, span);
                let name = self.fun.named_expressions[&h].clone();
                let decl = self.decl_span(&name, None, Some(span.start));
                let binding = self.b.bind(Binding {
                    name,
                    span: decl,
                    ty: self.ty(h),
                    origin: Origin::Let { init: Some(id) },
                    mutated: false,
                    annotated: self.annotated_at(decl),
                });
                self.named.insert(h, binding);
                continue;
            }
            if children.contains(&h) {
                continue;
            }
            let trivial = matches!(
                e,
                Expression::FunctionArgument(_)
                    | Expression::LocalVariable(_)
                    | Expression::GlobalVariable(_)
                    | Expression::Constant(_)
                    | Expression::Override(_)
                    | Expression::Literal(_)
                    | Expression::ZeroValue(_)
                    | Expression::CallResult(_)
                    | Expression::AtomicResult { .. }
                    | Expression::WorkGroupUniformLoadResult { .. }
                    | Expression::SubgroupBallotResult
                    | Expression::SubgroupOperationResult { .. }
                    | Expression::RayQueryProceedResult
            );
            if trivial && !self.calls.contains_key(&h) {
                continue;
            }
            if let Some(span) = self.naga_span(h) {
                self.lower_full(h, span);
            }
        }
        for (name, args, span) in std::mem::take(&mut self.pending_void) {
            if let Some(span) = span_of(span).filter(|s| s.end <= self.text.len()) {
                let kids = self.lower_children(&args, span, false);
                self.push(None, ExprKind::Call(name, kids), span, Ty::UNKNOWN);
            }
        }
        for (args, span) in std::mem::take(&mut self.stores) {
            if let Some(span) = span_of(span).filter(|s| s.end <= self.text.len()) {
                let kids = self.lower_children(&args, span, false);
                self.push(
                    None,
                    ExprKind::Call("textureStore".into(), kids),
                    span,
                    Ty::UNKNOWN,
                );
            }
        }
        // Initializers and mutation of `var`s.
        let mut stores = HashMap::new();
        self.collect_stores(&self.fun.body, &mut stores);
        for (v, var) in self.fun.local_variables.iter() {
            let s = stores.entry(v).or_default();
            if let Some(init) = var.init {
                s.values.insert(0, init);
            }
        }
        let mut loops = Vec::new();
        self.for_loops(&self.fun.body, &mut loops);
        for (v, s) in stores {
            let Some(&binding) = self.locals.get(&v) else {
                continue;
            };
            if let Some(range) = self.for_range(v, &s, &loops) {
                let b = &mut self.b.function.bindings[binding];
                b.origin = Origin::RangeIndex { range };
                b.mutated = false;
                continue;
            }
            let init = match s.values.as_slice() {
                [one] => self.first.get(one).copied(),
                _ => None,
            };
            let b = &mut self.b.function.bindings[binding];
            b.origin = Origin::Let { init };
            b.mutated = s.values.len() > 1 || s.partial;
        }
    }

    /// `for (var i = a; i < n; i++)` loops, as naga lowers them: a `Loop`
    /// whose body starts with `if (i < n) {} else { break; }` and whose
    /// continuing block is the single store `i = i + 1`.
    fn for_loops(&self, block: &naga::Block, out: &mut Vec<ForLoop>) {
        use Expression as E;
        let local = |p: Handle<Expression>| match self.fun.expressions[p] {
            E::LocalVariable(v) => Some(v),
            _ => None,
        };
        let loaded = |h: Handle<Expression>| match self.fun.expressions[h] {
            E::Load { pointer } => local(pointer),
            _ => None,
        };
        for stmt in block.iter() {
            match stmt {
                Statement::Block(b) => self.for_loops(b, out),
                Statement::If { accept, reject, .. } => {
                    self.for_loops(accept, out);
                    self.for_loops(reject, out);
                }
                Statement::Switch { cases, .. } => {
                    for c in cases {
                        self.for_loops(&c.body, out);
                    }
                }
                Statement::Loop {
                    body, continuing, ..
                } => {
                    self.for_loops(body, out);
                    let found = (|| {
                        let mut cont = continuing
                            .iter()
                            .filter(|s| !matches!(s, Statement::Emit(_)));
                        let Some(Statement::Store { pointer, value }) = cont.next() else {
                            return None;
                        };
                        if cont.next().is_some() {
                            return None;
                        }
                        let v = local(*pointer)?;
                        let E::Binary {
                            op: naga::BinaryOperator::Add,
                            left,
                            right,
                        } = self.fun.expressions[*value]
                        else {
                            return None;
                        };
                        let one = matches!(
                            self.fun.expressions[right],
                            E::Literal(
                                naga::Literal::U32(1)
                                    | naga::Literal::I32(1)
                                    | naga::Literal::AbstractInt(1)
                            )
                        );
                        if loaded(left) != Some(v) || !one {
                            return None;
                        }
                        let first = body.iter().find(|s| !matches!(s, Statement::Emit(_)))?;
                        let Statement::If {
                            condition,
                            accept,
                            reject,
                        } = first
                        else {
                            return None;
                        };
                        if !accept.is_empty()
                            || !matches!(reject.iter().next(), Some(Statement::Break))
                            || reject.len() != 1
                        {
                            return None;
                        }
                        let E::Binary { op, left, .. } = self.fun.expressions[*condition] else {
                            return None;
                        };
                        let inclusive = match op {
                            naga::BinaryOperator::Less => false,
                            naga::BinaryOperator::LessEqual => true,
                            _ => return None,
                        };
                        if loaded(left) != Some(v) {
                            return None;
                        }
                        Some(ForLoop {
                            var: v,
                            condition: *condition,
                            inclusive,
                            step: *value,
                        })
                    })();
                    out.extend(found);
                }
                _ => {}
            }
        }
    }

    /// The synthesized `start..end` of a `for` loop variable that nothing
    /// but the loop's own `i++` assigns; spanned by the loop's condition.
    fn for_range(
        &mut self,
        v: Handle<naga::LocalVariable>,
        s: &Stores,
        loops: &[ForLoop],
    ) -> Option<ExprId> {
        let l = loops.iter().find(|l| l.var == v)?;
        let init = self.fun.local_variables[v].init?;
        if s.partial || s.values.as_slice() != [init, l.step] {
            return None;
        }
        let cond = *self.first.get(&l.condition)?;
        let ExprKind::Binary(_, _, end) = self.b.function.exprs[cond].kind else {
            return None;
        };
        let span = self.naga_span(l.condition)?;
        let start = match self.first.get(&init) {
            Some(&id) => id,
            None => {
                let at = self.naga_span(init)?;
                self.lower_full(init, at)
            }
        };
        let range = self.b.push(
            ExprKind::Range {
                start: Some(start),
                end: Some(end),
                inclusive: l.inclusive,
            },
            span,
            Ty::UNKNOWN,
        );
        Some(range)
    }

    /// Lowers `h` itself (not as a use of a named value).
    fn lower_full(&mut self, h: Handle<Expression>, fallback: Span) -> ExprId {
        use Expression as E;
        let span = self.naga_span(h).unwrap_or(fallback);
        let ty = self.ty(h);
        let e = &self.fun.expressions[h];
        let kind = match *e {
            E::Literal(lit) => {
                use naga::Literal as L;
                let (value, is_float) = match lit {
                    L::F64(v) | L::AbstractFloat(v) => (v, true),
                    L::F32(v) => (v as f64, true),
                    L::F16(v) => (f64::from(f32::from(v)), true),
                    L::U32(v) => (v as f64, false),
                    L::U16(v) => (v as f64, false),
                    L::I16(v) => (v as f64, false),
                    L::I32(v) => (v as f64, false),
                    L::U64(v) => (v as f64, false),
                    L::I64(v) | L::AbstractInt(v) => (v as f64, false),
                    L::Bool(_) => return self.push(Some(h), ExprKind::Other(vec![]), span, ty),
                };
                ExprKind::Lit { value, is_float }
            }
            E::Constant(c) => {
                ExprKind::Name(self.module.constants[c].name.clone().unwrap_or_default())
            }
            E::Override(o) => {
                ExprKind::Name(self.module.overrides[o].name.clone().unwrap_or_default())
            }
            E::GlobalVariable(g) => ExprKind::Name(
                self.module.global_variables[g]
                    .name
                    .clone()
                    .unwrap_or_default(),
            ),
            E::FunctionArgument(_) => match self.named.get(&h) {
                Some(&b) => ExprKind::Var(b),
                None => ExprKind::Other(vec![]),
            },
            E::LocalVariable(v) => match self.locals.get(&v) {
                Some(&b) => ExprKind::Var(b),
                None => ExprKind::Other(vec![]),
            },
            E::Load { pointer } => {
                if let E::LocalVariable(v) = self.fun.expressions[pointer] {
                    if let Some(&b) = self.locals.get(&v) {
                        return self.push(Some(h), ExprKind::Var(b), span, ty);
                    }
                }
                let id = self.lower_full(pointer, span);
                self.first.entry(h).or_insert(id);
                return id;
            }
            E::ZeroValue(t) => ExprKind::Call(self.ctor_name(span, t), vec![]),
            E::Compose {
                ty: t,
                ref components,
            } => {
                let comps = components.clone();
                let name = self.ctor_name(span, t);
                ExprKind::Call(name, self.lower_children(&comps, span, false))
            }
            E::Splat { value, size } => {
                if self.naga_span(value) == Some(span) && !self.named.contains_key(&value) {
                    let id = self.lower_full(value, span);
                    self.first.entry(h).or_insert(id);
                    return id;
                }
                let rest = &self.text[span.start..span.end];
                let name: String = rest
                    .bytes()
                    .take_while(|&b| is_ident_byte(b))
                    .map(char::from)
                    .collect();
                let name = if name.starts_with("vec") {
                    without_alias_suffix(name)
                } else {
                    format!("vec{}", size as u8)
                };
                ExprKind::Call(name, self.lower_children(&[value], span, false))
            }
            E::Access { base, index } => {
                let k = self.lower_children(&[base, index], span, true);
                ExprKind::Index(k[0], k[1])
            }
            E::AccessIndex { base, index } => {
                let shape = self.shape(base);
                if let (E::FunctionArgument(arg), Shape::Struct(st)) =
                    (&self.fun.expressions[base], shape)
                {
                    if let Some(b) = self.member_builtin(*arg, st, index) {
                        return self.push(Some(h), ExprKind::Var(b), span, ty);
                    }
                }
                let k = self.lower_children(&[base], span, true)[0];
                match shape {
                    Shape::Vector(_) => {
                        ExprKind::Field(k, ["x", "y", "z", "w"][index.min(3) as usize].into())
                    }
                    Shape::Struct(st) => match &self.module.types[st].inner {
                        TypeInner::Struct { members, .. } => ExprKind::Field(
                            k,
                            members
                                .get(index as usize)
                                .and_then(|m| m.name.clone())
                                .unwrap_or_default(),
                        ),
                        _ => ExprKind::Other(vec![k]),
                    },
                    Shape::Other => ExprKind::Other(vec![k]),
                }
            }
            E::Swizzle {
                size,
                vector,
                pattern,
            } => {
                let k = self.lower_children(&[vector], span, true)[0];
                let name: String = pattern[..size as usize]
                    .iter()
                    .map(|c| ['x', 'y', 'z', 'w'][*c as usize])
                    .collect();
                ExprKind::Field(k, name)
            }
            E::Unary { op, expr } => {
                let k = self.lower_children(&[expr], span, true)[0];
                match op {
                    naga::UnaryOperator::Negate => ExprKind::Neg(k),
                    _ => ExprKind::Other(vec![k]),
                }
            }
            E::Binary { op, left, right } => {
                let k = self.lower_children(&[left, right], span, true);
                let (l, r) = (
                    self.b.function.exprs[k[0]].span,
                    self.b.function.exprs[k[1]].span,
                );
                let between = if l.end <= r.start {
                    self.text[l.end..r.start].trim()
                } else {
                    ""
                };
                if between.len() == 2
                    && between.ends_with('=')
                    && matches!(self.fun.expressions[left], E::Load { .. })
                {
                    ExprKind::Assign(bin_op(op), k[0], k[1])
                } else {
                    ExprKind::Binary(bin_op(op), k[0], k[1])
                }
            }
            E::As { expr, convert, .. } => {
                let k = self.lower_children(&[expr], span, false)[0];
                if convert.is_some() {
                    ExprKind::Cast(k)
                } else {
                    ExprKind::Call("bitcast".into(), vec![k])
                }
            }
            E::Math { fun, .. } => {
                let ops = operands(e);
                ExprKind::Call(math_name(fun), self.lower_children(&ops, span, false))
            }
            E::CallResult(_) => {
                let (name, args) = self.calls.get(&h).cloned().unwrap_or_default();
                ExprKind::Call(name, self.lower_children(&args, span, false))
            }
            E::ImageQuery { query, .. } => {
                let name = match query {
                    naga::ImageQuery::Size { .. } => "textureDimensions",
                    naga::ImageQuery::NumLevels => "textureNumLevels",
                    naga::ImageQuery::NumLayers => "textureNumLayers",
                    naga::ImageQuery::NumSamples => "textureNumSamples",
                };
                let ops = operands(e);
                ExprKind::Call(name.into(), self.lower_children(&ops, span, false))
            }
            E::ImageLoad { .. } => {
                let ops = operands(e);
                ExprKind::Call("textureLoad".into(), self.lower_children(&ops, span, false))
            }
            E::ImageSample {
                level,
                gather,
                depth_ref,
                ..
            } => {
                let name = match (gather, level, depth_ref.is_some()) {
                    (Some(_), _, false) => "textureGather",
                    (Some(_), _, true) => "textureGatherCompare",
                    (None, naga::SampleLevel::Auto, false) => "textureSample",
                    (None, naga::SampleLevel::Auto, true) => "textureSampleCompare",
                    (None, naga::SampleLevel::Zero, true) => "textureSampleCompareLevel",
                    (None, naga::SampleLevel::Zero | naga::SampleLevel::Exact(_), _) => {
                        "textureSampleLevel"
                    }
                    (None, naga::SampleLevel::Bias(_), _) => "textureSampleBias",
                    (None, naga::SampleLevel::Gradient { .. }, _) => "textureSampleGrad",
                };
                let ops = operands(e);
                ExprKind::Call(name.into(), self.lower_children(&ops, span, false))
            }
            E::Select { .. } => {
                let ops = operands(e);
                ExprKind::Call("select".into(), self.lower_children(&ops, span, false))
            }
            E::Relational { fun, argument } => {
                let name = match fun {
                    naga::RelationalFunction::All => "all",
                    naga::RelationalFunction::Any => "any",
                    naga::RelationalFunction::IsNan => "isNan",
                    naga::RelationalFunction::IsInf => "isInf",
                };
                ExprKind::Call(name.into(), self.lower_children(&[argument], span, false))
            }
            E::Derivative { axis, ctrl, expr } => {
                let base = match axis {
                    naga::DerivativeAxis::X => "dpdx",
                    naga::DerivativeAxis::Y => "dpdy",
                    naga::DerivativeAxis::Width => "fwidth",
                };
                let suffix = match ctrl {
                    naga::DerivativeControl::Coarse => "Coarse",
                    naga::DerivativeControl::Fine => "Fine",
                    naga::DerivativeControl::None => "",
                };
                ExprKind::Call(
                    format!("{base}{suffix}"),
                    self.lower_children(&[expr], span, false),
                )
            }
            E::ArrayLength(x) => {
                ExprKind::Call("arrayLength".into(), self.lower_children(&[x], span, false))
            }
            _ => {
                let ops = operands(e);
                ExprKind::Other(self.lower_children(&ops, span, false))
            }
        };
        self.push(Some(h), kind, span, ty)
    }

    /// A synthetic binding for a builtin member of a struct argument
    /// (`in.position` where the member has `@builtin(position)`).
    fn member_builtin(
        &mut self,
        arg: u32,
        st: Handle<naga::Type>,
        index: u32,
    ) -> Option<BindingId> {
        if let Some(&b) = self.members.get(&(arg, index)) {
            return Some(b);
        }
        let TypeInner::Struct { members, .. } = &self.module.types[st].inner else {
            return None;
        };
        let m = members.get(index as usize)?;
        let Some(naga::Binding::BuiltIn(bi)) = m.binding else {
            return None;
        };
        let builtin = builtin_of(bi, self.stage)?;
        let a = &self.fun.arguments[arg as usize];
        let arg_name = a.name.clone().unwrap_or_default();
        let span = self
            .fun
            .expressions
            .iter()
            .find(|(_, e)| **e == Expression::FunctionArgument(arg))
            .and_then(|(h, _)| self.naga_span(h))
            .unwrap_or_default();
        let b = self.b.bind(Binding {
            name: format!("{arg_name}.{}", m.name.clone().unwrap_or_default()),
            span,
            ty: ty_of(&self.module.types[m.ty].inner, &self.module.types),
            origin: Origin::Builtin(builtin),
            mutated: false,
            annotated: true,
        });
        self.members.insert((arg, index), b);
        Some(b)
    }
}

/// WGSL's predeclared aliases name the same constructors: `vec2f(…)` is
/// `vec2<f32>(…)`, so both lower to `vec2`.
fn without_alias_suffix(name: String) -> String {
    let b = name.as_bytes();
    let alias = b.len() == 5
        && name.starts_with("vec")
        && matches!(b[3], b'2'..=b'4')
        && matches!(b[4], b'f' | b'i' | b'u' | b'h');
    if alias {
        name[..4].to_string()
    } else {
        name
    }
}
