//! naga [`Module`] → the control-flow IR ([`halfpixel_flow::ir`]).
//!
//! naga's IR is already structured and typed, so the lowering is a walk
//! over each function's statements that follows naga's evaluation rules:
//!
//! - An expression is evaluated where it is `Emit`ted, so a `Load` of a
//!   `var` reads the SSA value current at that point of the statement list
//!   (a load before a store sees the old value). Expressions naga never
//!   emits (literals, constants, globals, arguments) are lowered where they
//!   are first used, once per block.
//! - A `var` is an SSA variable ([`Builder::new_var`]); a `var` of struct
//!   type is one variable per member, so its fields are tracked apart.
//!   naga zero-initializes a `var` without initializer (`var x: u32;`
//!   reads as `0`), and hoists a constant initializer outside loops to the
//!   variable itself: both are defined in the entry block.
//! - Pointers are followed to their root (a `var`, a global, a pointer
//!   argument) when they are loaded or stored; they are never values.
//! - A struct built in the function (`S(a, b)`, a struct-typed entry-point
//!   argument split into its members) is a `Construct` whose fields are
//!   read back as the member values themselves: `in.position` is the
//!   fragment-position parameter.
//! - `If`, `Switch` and `Loop` become blocks and branches; an `if` branch
//!   that is empty, or only `break`s or `continue`s, branches straight to
//!   its target, so naga's `for` condition `if !(i <= n) { break; }` is a
//!   header block branching on `i <= n`.
//!
//! Spans are naga's, converted to the user's text (`text[lo..limit]`).

use std::collections::HashMap;

use halfpixel_flow::ir::{
    self, BinOp, BlockId, Builtin, Callee, FunctionId, Op, Param, Scalar, Span, Stage, Terminator,
    Ty, UnOp, ValueId,
};
use halfpixel_flow::ssa::{Builder, Var};
use naga::{Expression as E, Handle, Module, Statement, TypeInner};

/// Lowers the functions and entry points of `module` whose code lies in the
/// user's part of the composed text, `text[lo..limit]` (what follows
/// `limit` is appended by the import resolver; what precedes `lo` is a
/// prefix of `enable` directives). Calls of functions that are not lowered
/// (imported ones) are `Callee::Path` of their import path, from
/// `imported` (naga's name of the appended function → `module::item`:
/// `bevy_pbr::utils::rand_f` however the file names it), else of their
/// name as written (`texel`, `u::texel`).
pub fn lower_module(
    module: &Module,
    info: Option<&naga::valid::ModuleInfo>,
    text: &str,
    lo: usize,
    limit: usize,
    imported: &HashMap<String, String>,
) -> ir::Module {
    let fn_spans = FnSpans::new(text, lo, limit);
    let user = |fun: &naga::Function, name: &str| match fun
        .expressions
        .iter()
        .find_map(|(h, _)| fun.expressions.get_span(h).to_range())
    {
        Some(r) => r.start >= lo && r.end <= limit,
        None => fn_spans.get(name).is_some(),
    };
    let mut ids = HashMap::new();
    let mut work = Vec::new();
    for (handle, fun) in module.functions.iter() {
        let name = fun.name.clone().unwrap_or_default();
        if user(fun, &name) {
            ids.insert(handle, work.len());
            work.push((fun, info.map(|i| &i[handle]), name, None));
        }
    }
    for (index, ep) in module.entry_points.iter().enumerate() {
        if user(&ep.function, &ep.name) {
            let stage = match ep.stage {
                naga::ShaderStage::Vertex => Some(Stage::Vertex),
                naga::ShaderStage::Fragment => Some(Stage::Fragment),
                naga::ShaderStage::Compute => Some(Stage::Compute),
                _ => None,
            };
            let fun_info = info.map(|i| i.get_entry_point(index));
            work.push((&ep.function, fun_info, ep.name.clone(), stage));
        }
    }
    let functions = work
        .into_iter()
        .map(|(fun, fun_info, name, stage)| {
            let ctx = Ctx {
                module,
                text,
                lo,
                limit,
                ids: &ids,
                fn_spans: &fn_spans,
                imported,
            };
            Lowerer::run(&ctx, fun, fun_info, name, stage)
        })
        .collect();
    ir::Module { functions }
}

/// `fn name … { … }` in `text[lo..limit]`, as a span of the composed text.
fn fn_span(text: &str, lo: usize, limit: usize, name: &str) -> Option<(usize, usize)> {
    let hay = text.get(lo..limit)?;
    let bytes = hay.as_bytes();
    let mut from = 0;
    while let Some(pos) = hay[from..].find("fn") {
        let start = from + pos;
        from = start + 2;
        if start > 0 && is_ident_byte(bytes[start - 1]) {
            continue;
        }
        let rest = hay[start + 2..].trim_start();
        if rest.len() == hay[start + 2..].len() || !rest.starts_with(name) {
            continue;
        }
        let after = hay.len() - rest.len() + name.len();
        if after < bytes.len() && is_ident_byte(bytes[after]) {
            continue;
        }
        return fn_extent(hay, lo, start, after);
    }
    None
}

/// The `fn` at `start` of `hay` (`text[lo..]`), its name ending at
/// `after`: to its body's closing brace.
fn fn_extent(hay: &str, lo: usize, start: usize, after: usize) -> Option<(usize, usize)> {
    let bytes = hay.as_bytes();
    let open = after + hay[after..].find('{')?;
    let mut depth = 0usize;
    for (i, &b) in bytes.iter().enumerate().skip(open) {
        match b {
            b'{' => depth += 1,
            b'}' => {
                depth -= 1;
                if depth == 0 {
                    return Some((lo + start, lo + i + 1));
                }
            }
            _ => {}
        }
    }
    Some((lo + start, lo + after))
}

/// What [`fn_span`] finds for every name, from one pass over the text (a
/// search per function made lowering quadratic in the file's length).
struct FnSpans<'t> {
    text: &'t str,
    lo: usize,
    limit: usize,
    first: HashMap<&'t str, Option<(usize, usize)>>,
}

impl<'t> FnSpans<'t> {
    fn new(text: &'t str, lo: usize, limit: usize) -> Self {
        let mut first = HashMap::new();
        if let Some(hay) = text.get(lo..limit) {
            let bytes = hay.as_bytes();
            let mut from = 0;
            while let Some(pos) = hay[from..].find("fn") {
                let start = from + pos;
                from = start + 2;
                if start > 0 && is_ident_byte(bytes[start - 1]) {
                    continue;
                }
                let rest = hay[start + 2..].trim_start();
                if rest.len() == hay[start + 2..].len() {
                    continue;
                }
                let at = hay.len() - rest.len();
                let end = at + rest.bytes().take_while(|&b| is_ident_byte(b)).count();
                first
                    .entry(&hay[at..end])
                    .or_insert_with(|| fn_extent(hay, lo, start, end));
            }
        }
        FnSpans {
            text,
            lo,
            limit,
            first,
        }
    }

    fn get(&self, name: &str) -> Option<(usize, usize)> {
        if name.bytes().all(is_ident_byte) {
            self.first.get(name).copied().flatten()
        } else {
            fn_span(self.text, self.lo, self.limit, name)
        }
    }
}

struct Ctx<'a> {
    module: &'a Module,
    text: &'a str,
    lo: usize,
    limit: usize,
    ids: &'a HashMap<Handle<naga::Function>, FunctionId>,
    fn_spans: &'a FnSpans<'a>,
    imported: &'a HashMap<String, String>,
}

fn scalar_of(kind: naga::ScalarKind) -> Scalar {
    use naga::ScalarKind as K;
    match kind {
        K::Sint | K::AbstractInt => Scalar::Int { signed: true },
        K::Uint => Scalar::Int { signed: false },
        K::Float | K::AbstractFloat => Scalar::Float,
        K::Bool => Scalar::Bool,
    }
}

/// The IR type of a naga type; pointers are seen through.
fn ty_of(inner: &TypeInner, types: &naga::UniqueArena<naga::Type>) -> Ty {
    match *inner {
        TypeInner::Scalar(s) | TypeInner::Atomic(s) => Ty {
            scalar: scalar_of(s.kind),
            width: 1,
        },
        TypeInner::Vector { size, scalar } => Ty {
            scalar: scalar_of(scalar.kind),
            width: size as u8,
        },
        TypeInner::ValuePointer { size, scalar, .. } => Ty {
            scalar: scalar_of(scalar.kind),
            width: size.map_or(1, |s| s as u8),
        },
        TypeInner::Pointer { base, .. } => ty_of(&types[base].inner, types),
        _ => Ty::UNKNOWN,
    }
}

/// The WGSL spelling of a naga math function.
fn math_name(fun: naga::MathFunction) -> String {
    use naga::MathFunction as M;
    match fun {
        M::SmoothStep => return "smoothstep".into(),
        M::Atan2 => return "atan2".into(),
        M::Exp2 => return "exp2".into(),
        M::Log2 => return "log2".into(),
        _ => {}
    }
    let debug = format!("{fun:?}");
    let mut chars = debug.chars();
    match chars.next() {
        Some(c) => c.to_ascii_lowercase().to_string() + chars.as_str(),
        None => debug,
    }
}

/// naga spans a builtin call by its name only: extends `floor` to
/// `floor(p.x)` (byte offsets into `text`).
fn extend_to_args(text: &str, start: usize, end: usize) -> (usize, usize) {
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

/// What field access needs to know of a naga type.
#[derive(Clone, Copy, PartialEq)]
enum Shape {
    Vector(u8),
    Struct(Handle<naga::Type>),
    Other,
}

fn shape_of(inner: &TypeInner, types: &naga::UniqueArena<naga::Type>) -> Shape {
    match *inner {
        TypeInner::Vector { size, .. } => Shape::Vector(size as u8),
        TypeInner::ValuePointer { size: Some(s), .. } => Shape::Vector(s as u8),
        TypeInner::Pointer { base, .. } => match types[base].inner {
            TypeInner::Struct { .. } => Shape::Struct(base),
            ref other => shape_of(other, types),
        },
        _ => Shape::Other,
    }
}

const LETTERS: [&str; 4] = ["x", "y", "z", "w"];

fn bin_op(op: naga::BinaryOperator) -> BinOp {
    use naga::BinaryOperator as B;
    match op {
        B::Add => BinOp::Add,
        B::Subtract => BinOp::Sub,
        B::Multiply => BinOp::Mul,
        B::Divide => BinOp::Div,
        B::Modulo => BinOp::Rem,
        B::Less => BinOp::Lt,
        B::LessEqual => BinOp::Le,
        B::Greater => BinOp::Gt,
        B::GreaterEqual => BinOp::Ge,
        B::Equal => BinOp::Eq,
        B::NotEqual => BinOp::Ne,
        B::LogicalAnd => BinOp::And,
        B::LogicalOr => BinOp::Or,
        B::And => BinOp::BitAnd,
        B::InclusiveOr => BinOp::BitOr,
        B::ExclusiveOr => BinOp::BitXor,
        B::ShiftLeft => BinOp::Shl,
        B::ShiftRight => BinOp::Shr,
    }
}

fn builtin_of(b: naga::BuiltIn, stage: Option<Stage>) -> Option<Builtin> {
    use naga::BuiltIn as B;
    match (b, stage) {
        (B::Position { .. }, Some(Stage::Fragment)) => Some(Builtin::FragPosition),
        (B::GlobalInvocationId | B::LocalInvocationId | B::WorkGroupId, Some(Stage::Compute)) => {
            Some(Builtin::InvocationId)
        }
        (B::NumWorkGroups, Some(Stage::Compute)) => Some(Builtin::NumWorkgroups),
        (B::VertexIndex, Some(Stage::Vertex)) => Some(Builtin::VertexIndex),
        _ => None,
    }
}

/// A `var`, or one member of a struct-typed `var`.
#[derive(Clone)]
enum Slot {
    Leaf(Var),
    Struct(Handle<naga::Type>, Vec<Slot>),
}

/// Where a pointer points.
#[derive(Clone, Copy)]
enum Root {
    Local(Handle<naga::LocalVariable>),
    /// A global or a pointer argument: its value.
    Value(ValueId),
}

/// One `AccessIndex` / `Access` of a pointer chain.
#[derive(Clone, Copy)]
struct Step {
    /// The access expression (its span and type).
    expr: Handle<E>,
    /// The shape of what is indexed.
    shape: Shape,
    index: Index,
}

#[derive(Clone, Copy)]
enum Index {
    Const(u32),
    Dyn(Handle<E>),
}

/// A `break` / `continue` target.
struct Target {
    brk: BlockId,
    is_loop: bool,
    cont: Option<BlockId>,
}

struct Lowerer<'a> {
    ctx: &'a Ctx<'a>,
    fun: &'a naga::Function,
    b: Builder,
    /// The block being filled; `None` after a jump or return.
    cur: Option<BlockId>,
    tys: Vec<Ty>,
    shapes: Vec<Shape>,
    /// Emitted expressions (and arguments, call results).
    vals: HashMap<Handle<E>, ValueId>,
    /// Expressions naga does not emit, per block.
    consts: HashMap<(Handle<E>, BlockId), ValueId>,
    /// Struct `Construct`s built here: their member values.
    structs: HashMap<ValueId, Vec<ValueId>>,
    locals: HashMap<Handle<naga::LocalVariable>, Slot>,
    targets: Vec<Target>,
    /// The statement being lowered: the span of what naga left unspanned
    /// (the `1` of `i++`).
    stmt_span: Span,
}

impl<'a> Lowerer<'a> {
    fn run(
        ctx: &'a Ctx<'a>,
        fun: &'a naga::Function,
        info: Option<&naga::valid::FunctionInfo>,
        name: String,
        stage: Option<Stage>,
    ) -> ir::Function {
        let span = ctx
            .fn_spans
            .get(&name)
            .map(|(s, e)| Span::new(s - ctx.lo, e - ctx.lo))
            .unwrap_or_default();
        let (tys, shapes) = types(ctx.module, fun, info);
        let mut l = Lowerer {
            ctx,
            fun,
            b: Builder::new(name, span, stage),
            cur: Some(ir::Function::ENTRY),
            tys,
            shapes,
            vals: HashMap::new(),
            consts: HashMap::new(),
            structs: HashMap::new(),
            locals: HashMap::new(),
            targets: Vec::new(),
            stmt_span: Span::default(),
        };
        l.params(stage);
        l.locals();
        l.block(&fun.body);
        if let Some(bb) = l.cur {
            l.b.terminate(bb, Terminator::Return(None));
        }
        l.b.finish()
    }

    fn types(&self) -> &naga::UniqueArena<naga::Type> {
        &self.ctx.module.types
    }

    /// A naga span as a span of the user's text.
    fn convert(&self, s: naga::Span, call: bool) -> Option<Span> {
        let r = s.to_range()?;
        if r.end > self.ctx.text.len() || r.start > r.end {
            return None;
        }
        let (start, end) = if call {
            extend_to_args(self.ctx.text, r.start, r.end)
        } else {
            (r.start, r.end)
        };
        let (lo, limit) = (self.ctx.lo, self.ctx.limit - self.ctx.lo);
        let s = Span::new(start.saturating_sub(lo), end.saturating_sub(lo));
        Some(if s.end > limit {
            Span::new(limit, limit)
        } else {
            s
        })
    }

    fn span(&self, h: Handle<E>) -> Span {
        let call = matches!(
            self.fun.expressions[h],
            E::Math { .. }
                | E::ImageQuery { .. }
                | E::ImageLoad { .. }
                | E::ImageSample { .. }
                | E::Select { .. }
                | E::Relational { .. }
                | E::Derivative { .. }
                | E::ArrayLength(_)
        );
        self.convert(self.fun.expressions.get_span(h), call)
            .unwrap_or(self.stmt_span)
    }

    fn ty(&self, h: Handle<E>) -> Ty {
        self.tys.get(h.index()).copied().unwrap_or(Ty::UNKNOWN)
    }

    fn shape(&self, h: Handle<E>) -> Shape {
        self.shapes.get(h.index()).copied().unwrap_or(Shape::Other)
    }

    /// The current block; code after a jump goes to a fresh, unreachable one.
    fn bb(&mut self) -> BlockId {
        match self.cur {
            Some(b) => b,
            None => {
                let b = self.b.new_block();
                self.b.seal(b);
                self.cur = Some(b);
                b
            }
        }
    }

    fn push(&mut self, op: Op, ty: Ty, span: Span) -> ValueId {
        let bb = self.bb();
        self.b.push(bb, op, ty, span)
    }

    fn terminate(&mut self, t: Terminator) {
        let bb = self.bb();
        self.b.terminate(bb, t);
        self.cur = None;
    }

    fn params(&mut self, stage: Option<Stage>) {
        let spans: HashMap<u32, Span> = self
            .fun
            .expressions
            .iter()
            .filter_map(|(h, e)| match *e {
                E::FunctionArgument(i) => Some((i, self.span(h))),
                _ => None,
            })
            .collect();
        for (i, arg) in self.fun.arguments.iter().enumerate() {
            let i = i as u32;
            let name = arg.name.clone().unwrap_or_default();
            let span = spans.get(&i).copied().unwrap_or_default();
            let inner = &self.types()[arg.ty].inner;
            let value = match (inner, &arg.binding, stage) {
                (TypeInner::Struct { members, .. }, None, Some(_)) => {
                    let members = members.clone();
                    let comps: Vec<ValueId> = members
                        .iter()
                        .map(|m| {
                            let builtin = match m.binding {
                                Some(naga::Binding::BuiltIn(b)) => builtin_of(b, stage),
                                _ => None,
                            };
                            let member = m.name.clone().unwrap_or_default();
                            self.param(format!("{name}.{member}"), m.ty, span, builtin)
                        })
                        .collect();
                    let v = self.push(Op::Construct(comps.clone()), Ty::UNKNOWN, span);
                    self.b.set_name(v, &name);
                    self.structs.insert(v, comps);
                    v
                }
                _ => {
                    let builtin = match arg.binding {
                        Some(naga::Binding::BuiltIn(b)) => builtin_of(b, stage),
                        _ => None,
                    };
                    self.param(name, arg.ty, span, builtin)
                }
            };
            if let Some((h, _)) = self
                .fun
                .expressions
                .iter()
                .find(|(_, e)| **e == E::FunctionArgument(i))
            {
                self.vals.insert(h, value);
            }
        }
    }

    fn param(
        &mut self,
        name: String,
        ty: Handle<naga::Type>,
        span: Span,
        builtin: Option<Builtin>,
    ) -> ValueId {
        let ty = ty_of(&self.types()[ty].inner, self.types());
        let n = self.b.add_param(Param {
            name: name.clone(),
            ty,
            span,
            builtin,
            annotated: true,
        });
        let v = self.push(Op::Param(n), ty, span);
        self.b.set_name(v, &name);
        v
    }

    /// A variable per `var` (per member of a struct-typed one), defined in
    /// the entry block by its hoisted initializer, or as zero when it is
    /// loaded somewhere and not initialized where it is declared (WGSL
    /// allows no use before the declaration).
    fn locals(&mut self) {
        let mut loaded = std::collections::HashSet::new();
        for (_, e) in self.fun.expressions.iter() {
            if let E::Load { pointer } = *e {
                if let (Root::Local(v), _) = self.root_of(pointer) {
                    loaded.insert(v);
                }
            }
        }
        let mut declared = std::collections::HashSet::new();
        self.initialized(&self.fun.body, &mut declared);
        for (v, var) in self.fun.local_variables.iter() {
            let name = var.name.clone().unwrap_or_default();
            let slot = self.slot(var.ty, &name);
            self.locals.insert(v, slot.clone());
            if !loaded.contains(&v) || (var.init.is_none() && declared.contains(&v)) {
                continue;
            }
            let span = self
                .convert(self.fun.local_variables.get_span(v), false)
                .unwrap_or_default();
            let init = match var.init {
                Some(h) => self.value(h),
                None => self.zero(var.ty, span),
            };
            if let Slot::Leaf(_) = slot {
                self.b.set_name(init, &name);
            }
            self.assign(&slot, init, span);
        }
    }

    /// The `var`s stored to by their declaration (`var s = f(x);`).
    fn initialized(
        &self,
        block: &naga::Block,
        out: &mut std::collections::HashSet<Handle<naga::LocalVariable>>,
    ) {
        for (stmt, span) in block.span_iter() {
            match stmt {
                Statement::Store { pointer, .. } => {
                    if let E::LocalVariable(v) = self.fun.expressions[*pointer] {
                        if self.fun.local_variables.get_span(v) == *span {
                            out.insert(v);
                        }
                    }
                }
                Statement::Block(b) => self.initialized(b, out),
                Statement::If { accept, reject, .. } => {
                    self.initialized(accept, out);
                    self.initialized(reject, out);
                }
                Statement::Switch { cases, .. } => {
                    for c in cases {
                        self.initialized(&c.body, out);
                    }
                }
                Statement::Loop {
                    body, continuing, ..
                } => {
                    self.initialized(body, out);
                    self.initialized(continuing, out);
                }
                _ => {}
            }
        }
    }

    fn slot(&mut self, ty: Handle<naga::Type>, name: &str) -> Slot {
        match &self.types()[ty].inner {
            TypeInner::Struct { members, .. } => {
                let members = members.clone();
                let slots = members
                    .iter()
                    .map(|m| {
                        let n = format!("{name}.{}", m.name.as_deref().unwrap_or_default());
                        self.slot(m.ty, &n)
                    })
                    .collect();
                Slot::Struct(ty, slots)
            }
            inner => {
                let t = ty_of(inner, self.types());
                Slot::Leaf(self.b.new_var(t, Some(name.to_string())))
            }
        }
    }

    /// naga's zero value of a type: `0`, or a struct of zeros.
    fn zero(&mut self, ty: Handle<naga::Type>, span: Span) -> ValueId {
        match &self.types()[ty].inner {
            TypeInner::Struct { members, .. } => {
                let members = members.clone();
                let comps: Vec<ValueId> = members.iter().map(|m| self.zero(m.ty, span)).collect();
                let v = self.push(Op::Construct(comps.clone()), Ty::UNKNOWN, span);
                self.structs.insert(v, comps);
                v
            }
            inner => {
                let t = ty_of(inner, self.types());
                self.push(Op::Const(0.0), t, span)
            }
        }
    }

    /// Stores `v` in every variable of `slot`.
    fn assign(&mut self, slot: &Slot, v: ValueId, span: Span) {
        match slot {
            Slot::Leaf(var) => {
                let bb = self.bb();
                self.b.def(bb, *var, v);
            }
            Slot::Struct(st, slots) => {
                for (i, s) in slots.iter().enumerate() {
                    let m = self.member(v, *st, i as u32, span);
                    self.assign(s, m, span);
                }
            }
        }
    }

    /// Member `i` of the struct value `v`.
    fn member(&mut self, v: ValueId, st: Handle<naga::Type>, i: u32, span: Span) -> ValueId {
        if let Some(m) = self.structs.get(&v).and_then(|c| c.get(i as usize)) {
            return *m;
        }
        let (name, ty) = match &self.types()[st].inner {
            TypeInner::Struct { members, .. } => match members.get(i as usize) {
                Some(m) => (
                    m.name.clone().unwrap_or_default(),
                    ty_of(&self.types()[m.ty].inner, self.types()),
                ),
                None => (i.to_string(), Ty::UNKNOWN),
            },
            _ => (i.to_string(), Ty::UNKNOWN),
        };
        self.push(Op::Field(v, name), ty, span)
    }

    fn read_slot(&mut self, slot: &Slot, span: Span) -> ValueId {
        match slot {
            Slot::Leaf(var) => {
                let bb = self.bb();
                self.b.read(bb, *var)
            }
            Slot::Struct(_, slots) => {
                let comps: Vec<ValueId> = slots.iter().map(|s| self.read_slot(s, span)).collect();
                let v = self.push(Op::Construct(comps.clone()), Ty::UNKNOWN, span);
                self.structs.insert(v, comps);
                v
            }
        }
    }

    fn is_pointer(&self, h: Handle<E>) -> bool {
        match self.fun.expressions[h] {
            E::LocalVariable(_) => true,
            E::GlobalVariable(g) => {
                self.ctx.module.global_variables[g].space != naga::AddressSpace::Handle
            }
            E::Access { base, .. } | E::AccessIndex { base, .. } => self.is_pointer(base),
            E::FunctionArgument(i) => matches!(
                self.types()[self.fun.arguments[i as usize].ty].inner,
                TypeInner::Pointer { .. }
            ),
            _ => false,
        }
    }

    /// The root of a pointer chain and the steps from it, without lowering.
    fn root_of(&self, h: Handle<E>) -> (Root, Vec<Step>) {
        let mut steps = Vec::new();
        let mut p = h;
        loop {
            match self.fun.expressions[p] {
                E::LocalVariable(v) => {
                    steps.reverse();
                    return (Root::Local(v), steps);
                }
                E::AccessIndex { base, index } if self.is_pointer(base) => {
                    steps.push(Step {
                        expr: p,
                        shape: self.shape(base),
                        index: Index::Const(index),
                    });
                    p = base;
                }
                E::Access { base, index } if self.is_pointer(base) => {
                    steps.push(Step {
                        expr: p,
                        shape: self.shape(base),
                        index: Index::Dyn(index),
                    });
                    p = base;
                }
                _ => {
                    steps.reverse();
                    // Filled in by `path`.
                    return (Root::Value(usize::MAX), steps);
                }
            }
        }
    }

    /// Like `root_of`, with a global or pointer argument root lowered.
    fn path(&mut self, h: Handle<E>) -> (Root, Vec<Step>) {
        let (root, steps) = self.root_of(h);
        match root {
            Root::Local(_) => (root, steps),
            Root::Value(_) => {
                let mut p = h;
                while let E::AccessIndex { base, .. } | E::Access { base, .. } =
                    self.fun.expressions[p]
                {
                    if !self.is_pointer(base) {
                        break;
                    }
                    p = base;
                }
                (Root::Value(self.value_of_root(p)), steps)
            }
        }
    }

    fn value_of_root(&mut self, h: Handle<E>) -> ValueId {
        if let Some(&v) = self.vals.get(&h) {
            return v;
        }
        self.constant(h)
    }

    /// One step applied to a value: a field, swizzle letter or index.
    fn apply(&mut self, v: ValueId, step: Step) -> ValueId {
        let span = self.span(step.expr);
        let ty = self.ty(step.expr);
        match (step.shape, step.index) {
            (Shape::Vector(_), Index::Const(i)) => {
                self.push(Op::Field(v, LETTERS[i.min(3) as usize].into()), ty, span)
            }
            (Shape::Struct(st), Index::Const(i)) => self.member(v, st, i, span),
            (_, Index::Const(i)) => {
                let c = self.push(Op::Const(i as f64), Ty::int(false), span);
                self.push(Op::Index(v, c), ty, span)
            }
            (_, Index::Dyn(i)) => {
                let i = self.value(i);
                self.push(Op::Index(v, i), ty, span)
            }
        }
    }

    /// Follows the leading constant steps into a struct `var`'s members.
    fn descend(&self, var: Handle<naga::LocalVariable>, steps: &[Step]) -> (Slot, usize) {
        let mut slot = self.locals[&var].clone();
        let mut used = 0;
        while let (
            Slot::Struct(_, slots),
            Some(Step {
                index: Index::Const(i),
                ..
            }),
        ) = (&slot, steps.get(used))
        {
            let Some(s) = slots.get(*i as usize) else {
                break;
            };
            slot = s.clone();
            used += 1;
        }
        (slot, used)
    }

    /// The value a pointer points to, now.
    fn load(&mut self, pointer: Handle<E>, span: Span) -> ValueId {
        let (root, steps) = self.path(pointer);
        let (mut v, rest) = match root {
            Root::Local(var) => {
                let (slot, used) = self.descend(var, &steps);
                (self.read_slot(&slot, span), &steps[used..])
            }
            Root::Value(v) => (v, &steps[..]),
        };
        for &step in rest {
            v = self.apply(v, step);
        }
        v
    }

    fn store(&mut self, pointer: Handle<E>, value: Handle<E>, span: Span) {
        let v = self.value(value);
        let (root, steps) = self.path(pointer);
        match root {
            Root::Local(var) => {
                let (slot, used) = self.descend(var, &steps);
                let rest = &steps[used..];
                if rest.is_empty() {
                    if let Some(n) = self.fun.local_variables[var].name.clone() {
                        if steps.is_empty() {
                            self.b.set_name(v, &n);
                        }
                    }
                    self.assign(&slot, v, span);
                    return;
                }
                let old = self.read_slot(&slot, span);
                let new = self.update(old, rest, v, span);
                self.assign(&slot, new, span);
            }
            Root::Value(base) => {
                let mut target = base;
                for &step in &steps {
                    target = self.apply(target, step);
                }
                self.push(Op::Opaque(vec![target, v]), Ty::UNKNOWN, span);
            }
        }
    }

    /// `old` with the part at `steps` replaced by `v`: a vector is rebuilt
    /// from its components (`p.x = e` is `vec2(e, p.y)`).
    fn update(&mut self, old: ValueId, steps: &[Step], v: ValueId, span: Span) -> ValueId {
        let Some((&step, rest)) = steps.split_first() else {
            return v;
        };
        let ty = self.b.value(old).ty;
        match (step.shape, step.index) {
            (Shape::Vector(n), Index::Const(i)) if rest.is_empty() => {
                let elem = Ty { width: 1, ..ty };
                let comps = (0..n.min(4))
                    .map(|k| {
                        if u32::from(k) == i {
                            v
                        } else {
                            self.push(Op::Field(old, LETTERS[k as usize].into()), elem, span)
                        }
                    })
                    .collect();
                self.push(Op::Construct(comps), ty, span)
            }
            (Shape::Struct(st), Index::Const(i)) => {
                let n = match &self.types()[st].inner {
                    TypeInner::Struct { members, .. } => members.len() as u32,
                    _ => 0,
                };
                let comps: Vec<ValueId> = (0..n)
                    .map(|k| {
                        let m = self.member(old, st, k, span);
                        if k == i {
                            self.update(m, rest, v, span)
                        } else {
                            m
                        }
                    })
                    .collect();
                let c = self.push(Op::Construct(comps.clone()), ty, span);
                self.structs.insert(c, comps);
                c
            }
            (_, index) => {
                let mut ops = vec![old];
                if let Index::Dyn(i) = index {
                    ops.push(self.value(i));
                }
                ops.push(v);
                self.push(Op::Opaque(ops), ty, span)
            }
        }
    }

    /// The value of an expression at this point.
    fn value(&mut self, h: Handle<E>) -> ValueId {
        if let Some(&v) = self.vals.get(&h) {
            return v;
        }
        if self.is_pointer(h) {
            let span = self.span(h);
            return self.load(h, span);
        }
        if matches!(
            self.fun.expressions[h],
            E::Literal(_)
                | E::Constant(_)
                | E::Override(_)
                | E::ZeroValue(_)
                | E::GlobalVariable(_)
        ) {
            return self.constant(h);
        }
        let v = self.lower(h);
        self.vals.insert(h, v);
        v
    }

    /// An expression naga does not emit, lowered once per block.
    fn constant(&mut self, h: Handle<E>) -> ValueId {
        let bb = self.bb();
        if let Some(&v) = self.consts.get(&(h, bb)) {
            return v;
        }
        let v = self.lower(h);
        self.consts.insert((h, bb), v);
        v
    }

    fn global(&self, h: Handle<E>) -> Option<String> {
        let m = self.ctx.module;
        match self.fun.expressions[h] {
            E::Constant(c) => m.constants[c].name.clone(),
            E::Override(o) => m.overrides[o].name.clone(),
            E::GlobalVariable(g) => m.global_variables[g].name.clone(),
            _ => None,
        }
    }

    fn call(&mut self, name: &str, ops: &[Handle<E>], h: Handle<E>) -> ValueId {
        let args = ops.iter().map(|&o| self.value(o)).collect();
        let (ty, span) = (self.ty(h), self.span(h));
        self.push(Op::Call(Callee::Path(name.into()), args), ty, span)
    }

    /// Lowers `h` itself, its operands first.
    fn lower(&mut self, h: Handle<E>) -> ValueId {
        let (ty, span) = (self.ty(h), self.span(h));
        let v = match self.fun.expressions[h] {
            E::Literal(lit) => {
                use naga::Literal as L;
                let c = match lit {
                    L::F64(v) | L::AbstractFloat(v) => v,
                    L::F32(v) => f64::from(v),
                    L::F16(v) => f64::from(f32::from(v)),
                    L::U32(v) => f64::from(v),
                    L::I32(v) => f64::from(v),
                    L::U16(v) => f64::from(v),
                    L::I16(v) => f64::from(v),
                    L::U64(v) => v as f64,
                    L::I64(v) | L::AbstractInt(v) => v as f64,
                    L::Bool(b) => f64::from(u8::from(b)),
                };
                self.push(Op::Const(c), ty, span)
            }
            E::Constant(_) | E::Override(_) | E::GlobalVariable(_) => {
                let name = self.global(h).unwrap_or_default();
                self.push(Op::Global(name), ty, span)
            }
            E::ZeroValue(t) => self.zero(t, span),
            E::Compose {
                ty: t,
                ref components,
            } => {
                let comps: Vec<ValueId> = components.iter().map(|&c| self.value(c)).collect();
                let v = self.push(Op::Construct(comps.clone()), ty, span);
                if matches!(self.types()[t].inner, TypeInner::Struct { .. }) {
                    self.structs.insert(v, comps);
                }
                v
            }
            E::Splat { size, value } => {
                let x = self.value(value);
                self.push(Op::Construct(vec![x; size as usize]), ty, span)
            }
            E::Access { base, index } => {
                let (b, i) = (self.value(base), self.value(index));
                self.push(Op::Index(b, i), ty, span)
            }
            E::AccessIndex { base, index } => {
                let b = self.value(base);
                let step = Step {
                    expr: h,
                    shape: self.shape(base),
                    index: Index::Const(index),
                };
                self.apply(b, step)
            }
            E::Swizzle {
                size,
                vector,
                pattern,
            } => {
                let x = self.value(vector);
                let name: String = pattern[..size as usize]
                    .iter()
                    .map(|c| LETTERS[*c as usize])
                    .collect();
                self.push(Op::Field(x, name), ty, span)
            }
            E::FunctionArgument(_) => self.push(Op::Opaque(vec![]), ty, span),
            E::LocalVariable(_) => self.load(h, span),
            E::Load { pointer } => {
                if self.is_pointer(pointer) {
                    self.load(pointer, span)
                } else {
                    self.value(pointer)
                }
            }
            E::Unary { op, expr } => {
                let x = self.value(expr);
                let u = match op {
                    naga::UnaryOperator::Negate => UnOp::Neg,
                    naga::UnaryOperator::LogicalNot | naga::UnaryOperator::BitwiseNot => UnOp::Not,
                };
                self.push(Op::Unary(u, x), ty, span)
            }
            E::Binary { op, left, right } => {
                let (a, b) = (self.value(left), self.value(right));
                self.push(Op::Binary(bin_op(op), a, b), ty, span)
            }
            E::Select {
                condition,
                accept,
                reject,
            } => self.call("select", &[reject, accept, condition], h),
            E::As { expr, convert, .. } => {
                let x = self.value(expr);
                match convert {
                    Some(_) => self.push(Op::Cast(x), ty, span),
                    None => self.push(Op::Call(Callee::Path("bitcast".into()), vec![x]), ty, span),
                }
            }
            E::Math {
                fun,
                arg,
                arg1,
                arg2,
                arg3,
            } => {
                let ops: Vec<Handle<E>> = std::iter::once(arg)
                    .chain(arg1)
                    .chain(arg2)
                    .chain(arg3)
                    .collect();
                self.call(&math_name(fun), &ops, h)
            }
            E::ImageQuery { image, query } => {
                let (name, level) = match query {
                    naga::ImageQuery::Size { level } => ("textureDimensions", level),
                    naga::ImageQuery::NumLevels => ("textureNumLevels", None),
                    naga::ImageQuery::NumLayers => ("textureNumLayers", None),
                    naga::ImageQuery::NumSamples => ("textureNumSamples", None),
                };
                let ops: Vec<Handle<E>> = std::iter::once(image).chain(level).collect();
                self.call(name, &ops, h)
            }
            E::ImageLoad {
                image,
                coordinate,
                array_index,
                sample,
                level,
            } => {
                let ops: Vec<Handle<E>> = [image, coordinate]
                    .into_iter()
                    .chain(array_index)
                    .chain(sample)
                    .chain(level)
                    .collect();
                self.call("textureLoad", &ops, h)
            }
            E::ImageSample {
                image,
                sampler,
                gather,
                coordinate,
                array_index,
                offset,
                level,
                depth_ref,
                ..
            } => {
                use naga::SampleLevel as S;
                let name = match (gather, level, depth_ref.is_some()) {
                    (Some(_), _, false) => "textureGather",
                    (Some(_), _, true) => "textureGatherCompare",
                    (None, S::Auto, false) => "textureSample",
                    (None, S::Auto, true) => "textureSampleCompare",
                    (None, S::Zero, true) => "textureSampleCompareLevel",
                    (None, S::Zero | S::Exact(_), _) => "textureSampleLevel",
                    (None, S::Bias(_), _) => "textureSampleBias",
                    (None, S::Gradient { .. }, _) => "textureSampleGrad",
                };
                let mut ops = vec![image, sampler, coordinate];
                ops.extend(array_index);
                match level {
                    S::Exact(x) | S::Bias(x) => ops.push(x),
                    S::Gradient { x, y } => ops.extend([x, y]),
                    S::Auto | S::Zero => {}
                }
                ops.extend(depth_ref);
                ops.extend(offset);
                self.call(name, &ops, h)
            }
            E::Relational { fun, argument } => {
                let name = match fun {
                    naga::RelationalFunction::All => "all",
                    naga::RelationalFunction::Any => "any",
                    naga::RelationalFunction::IsNan => "isNan",
                    naga::RelationalFunction::IsInf => "isInf",
                };
                self.call(name, &[argument], h)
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
                self.call(&format!("{base}{suffix}"), &[expr], h)
            }
            E::ArrayLength(x) => self.call("arrayLength", &[x], h),
            E::CooperativeMultiplyAdd { a, b, c } => {
                let ops = vec![self.value(a), self.value(b), self.value(c)];
                self.push(Op::Opaque(ops), ty, span)
            }
            E::RayQueryVertexPositions { query, .. } | E::RayQueryGetIntersection { query, .. } => {
                let q = self.value(query);
                self.push(Op::Opaque(vec![q]), ty, span)
            }
            // Results of statements are defined by them; anything else is
            // opaque.
            E::CallResult(_)
            | E::AtomicResult { .. }
            | E::WorkGroupUniformLoadResult { .. }
            | E::RayQueryProceedResult
            | E::SubgroupBallotResult
            | E::SubgroupOperationResult { .. }
            | E::CooperativeLoad { .. } => self.push(Op::Opaque(vec![]), ty, span),
        };
        if let Some(name) = self.fun.named_expressions.get(&h) {
            self.b.set_name(v, name);
        }
        v
    }

    fn block(&mut self, block: &naga::Block) {
        for (stmt, span) in block.span_iter() {
            // What follows a jump is dead code: not lowered, so no phi
            // gets an input from it.
            if self.cur.is_none() {
                break;
            }
            let span = self.convert(*span, false).unwrap_or(self.stmt_span);
            self.stmt_span = span;
            self.statement(stmt, span);
        }
    }

    /// Where a branch whose body is `block` may go without a block of its
    /// own: the join when it is empty, the loop's exit or continuing block
    /// when it only breaks or continues.
    fn shortcut(&mut self, block: &naga::Block, join: BlockId) -> Option<BlockId> {
        let mut stmts = block
            .iter()
            .filter(|s| !matches!(s, Statement::Emit(r) if r.clone().next().is_none()));
        match (stmts.next(), stmts.next()) {
            (None, _) => Some(join),
            (Some(Statement::Break), None) => self.targets.last().map(|t| t.brk),
            (Some(Statement::Continue), None) => self.continue_target(),
            _ => None,
        }
    }

    /// Continues in `block` once all its predecessors are known; with none,
    /// what follows is dead.
    fn resume(&mut self, block: BlockId) {
        self.b.seal(block);
        let live = !self.b.function().blocks[block].preds.is_empty();
        self.cur = live.then_some(block);
    }

    fn continue_target(&mut self) -> Option<BlockId> {
        let i = self.targets.iter().rposition(|t| t.is_loop)?;
        if let Some(c) = self.targets[i].cont {
            return Some(c);
        }
        let c = self.b.new_block();
        self.targets[i].cont = Some(c);
        Some(c)
    }

    fn statement(&mut self, stmt: &Statement, span: Span) {
        match stmt {
            Statement::Emit(range) => {
                for h in range.clone() {
                    if !self.is_pointer(h) && !self.vals.contains_key(&h) {
                        let v = self.lower(h);
                        self.vals.insert(h, v);
                    }
                }
            }
            Statement::Block(b) => self.block(b),
            Statement::If {
                condition,
                accept,
                reject,
            } => {
                let c = self.value(*condition);
                let join = self.b.new_block();
                let then_short = self.shortcut(accept, join);
                let else_short = self.shortcut(reject, join);
                if then_short == Some(join) && else_short == Some(join) {
                    self.terminate(Terminator::Jump(join));
                } else {
                    let then = then_short.unwrap_or_else(|| self.b.new_block());
                    let otherwise = else_short.unwrap_or_else(|| self.b.new_block());
                    self.terminate(Terminator::Branch {
                        cond: c,
                        then,
                        otherwise,
                    });
                    for (short, target, body) in
                        [(then_short, then, accept), (else_short, otherwise, reject)]
                    {
                        if short.is_none() {
                            self.b.seal(target);
                            self.cur = Some(target);
                            self.block(body);
                            if self.cur.is_some() {
                                self.terminate(Terminator::Jump(join));
                            }
                        }
                    }
                }
                self.resume(join);
            }
            Statement::Switch { selector, cases } => {
                let sel = self.value(*selector);
                let sel_ty = self.ty(*selector);
                let exit = self.b.new_block();
                let blocks: Vec<BlockId> = cases.iter().map(|_| self.b.new_block()).collect();
                let at = self.span(*selector);
                let mut default = exit;
                let mut tests = Vec::new();
                for (case, &blk) in cases.iter().zip(&blocks) {
                    match case.value {
                        naga::SwitchValue::I32(v) => tests.push((f64::from(v), blk)),
                        naga::SwitchValue::U32(v) => tests.push((f64::from(v), blk)),
                        naga::SwitchValue::Default => default = blk,
                    }
                }
                // `k == a`, else `k == b`, …, else the default case.
                for (i, &(value, blk)) in tests.iter().enumerate() {
                    let k = self.push(Op::Const(value), sel_ty, at);
                    let eq = self.push(Op::Binary(BinOp::Eq, sel, k), Ty::BOOL, at);
                    let next = if i + 1 == tests.len() {
                        default
                    } else {
                        self.b.new_block()
                    };
                    self.terminate(Terminator::Branch {
                        cond: eq,
                        then: blk,
                        otherwise: next,
                    });
                    if next != default {
                        self.b.seal(next);
                        self.cur = Some(next);
                    }
                }
                if tests.is_empty() {
                    self.terminate(Terminator::Jump(default));
                }
                self.targets.push(Target {
                    brk: exit,
                    is_loop: false,
                    cont: None,
                });
                for (i, case) in cases.iter().enumerate() {
                    self.b.seal(blocks[i]);
                    self.cur = Some(blocks[i]);
                    self.block(&case.body);
                    if self.cur.is_some() {
                        let to = match blocks.get(i + 1) {
                            Some(&next) if case.fall_through => next,
                            _ => exit,
                        };
                        self.terminate(Terminator::Jump(to));
                    }
                }
                self.targets.pop();
                self.resume(exit);
            }
            Statement::Loop {
                body,
                continuing,
                break_if,
            } => {
                let header = self.b.new_block();
                let exit = self.b.new_block();
                self.terminate(Terminator::Jump(header));
                self.cur = Some(header);
                self.targets.push(Target {
                    brk: exit,
                    is_loop: true,
                    cont: None,
                });
                self.block(body);
                let target = self.targets.pop().expect("pushed above");
                if let Some(c) = target.cont {
                    if self.cur.is_some() {
                        self.terminate(Terminator::Jump(c));
                    }
                    self.b.seal(c);
                    self.cur = Some(c);
                }
                if self.cur.is_none() {
                    // The body never reaches the continuing block: no back
                    // edge (nor phi inputs from dead code).
                    self.b.seal(header);
                    self.resume(exit);
                    return;
                }
                self.block(continuing);
                match break_if {
                    Some(cond) => {
                        let c = self.value(*cond);
                        self.terminate(Terminator::Branch {
                            cond: c,
                            then: exit,
                            otherwise: header,
                        });
                    }
                    None => self.terminate(Terminator::Jump(header)),
                }
                self.b.seal(header);
                self.resume(exit);
            }
            Statement::Break => {
                if let Some(t) = self.targets.last() {
                    let to = t.brk;
                    self.terminate(Terminator::Jump(to));
                }
            }
            Statement::Continue => {
                if let Some(c) = self.continue_target() {
                    self.terminate(Terminator::Jump(c));
                }
            }
            Statement::Return { value } => {
                let v = value.map(|v| self.value(v));
                self.terminate(Terminator::Return(v));
            }
            Statement::Kill => {
                self.bb();
                self.cur = None;
            }
            Statement::Store { pointer, value } => self.store(*pointer, *value, span),
            Statement::ImageStore {
                image,
                coordinate,
                array_index,
                value,
            } => {
                let mut args = vec![self.value(*image), self.value(*coordinate)];
                args.extend(array_index.map(|a| self.value(a)));
                args.push(self.value(*value));
                let callee = Callee::Path("textureStore".into());
                self.push(Op::Call(callee, args), Ty::UNKNOWN, span);
            }
            Statement::Call {
                function,
                arguments,
                result,
            } => {
                let args: Vec<ValueId> = arguments.iter().map(|&a| self.value(a)).collect();
                let callee = match self.ctx.ids.get(function) {
                    Some(&id) => Callee::Local(id),
                    None => {
                        let name = self.ctx.module.functions[*function]
                            .name
                            .as_deref()
                            .unwrap_or_default();
                        // The import resolver names `a::f` `a__f`.
                        Callee::Path(match self.ctx.imported.get(name) {
                            Some(path) => path.clone(),
                            None => name.replace("__", "::"),
                        })
                    }
                };
                let ty = result.map_or(Ty::UNKNOWN, |r| self.ty(r));
                let v = self.push(Op::Call(callee, args), ty, span);
                if let Some(r) = result {
                    self.vals.insert(*r, v);
                }
                // What a callee may write through a pointer to a `var`.
                for &a in arguments {
                    if self.is_pointer(a) {
                        if let (Root::Local(var), _) = self.root_of(a) {
                            let slot = self.locals[&var].clone();
                            let ty = self.b.value(v).ty;
                            let clobbered = self.push(Op::Opaque(vec![v]), ty, span);
                            self.assign(&slot, clobbered, span);
                        }
                    }
                }
            }
            Statement::Atomic {
                pointer,
                fun,
                value,
                result,
            } => {
                use naga::AtomicFunction as A;
                let name = match fun {
                    A::Add => "atomicAdd",
                    A::Subtract => "atomicSub",
                    A::And => "atomicAnd",
                    A::ExclusiveOr => "atomicXor",
                    A::InclusiveOr => "atomicOr",
                    A::Min => "atomicMin",
                    A::Max => "atomicMax",
                    A::Exchange { compare: None } => "atomicExchange",
                    A::Exchange { compare: Some(_) } => "atomicCompareExchangeWeak",
                };
                let mut args = vec![self.value(*pointer)];
                if let A::Exchange { compare: Some(c) } = fun {
                    args.push(self.value(*c));
                }
                args.push(self.value(*value));
                let ty = result.map_or(Ty::UNKNOWN, |r| self.ty(r));
                let v = self.push(Op::Call(Callee::Path(name.into()), args), ty, span);
                if let Some(r) = result {
                    self.vals.insert(*r, v);
                }
            }
            Statement::WorkGroupUniformLoad { pointer, result } => {
                let v = self.load(*pointer, span);
                self.vals.insert(*result, v);
            }
            Statement::SubgroupBallot { result, predicate } => {
                let ops = predicate.iter().map(|&p| self.value(p)).collect();
                let v = self.push(Op::Opaque(ops), self.ty(*result), span);
                self.vals.insert(*result, v);
            }
            Statement::SubgroupGather {
                argument, result, ..
            }
            | Statement::SubgroupCollectiveOperation {
                argument, result, ..
            } => {
                let a = self.value(*argument);
                let v = self.push(Op::Opaque(vec![a]), self.ty(*result), span);
                self.vals.insert(*result, v);
            }
            Statement::RayQuery {
                fun: naga::RayQueryFunction::Proceed { result },
                ..
            } => {
                let v = self.push(Op::Opaque(vec![]), Ty::BOOL, span);
                self.vals.insert(*result, v);
            }
            Statement::ImageAtomic {
                image,
                coordinate,
                array_index,
                value,
                ..
            } => {
                let mut args = vec![self.value(*image), self.value(*coordinate)];
                args.extend(array_index.map(|a| self.value(a)));
                args.push(self.value(*value));
                self.push(Op::Opaque(args), Ty::UNKNOWN, span);
            }
            Statement::ControlBarrier(_)
            | Statement::MemoryBarrier(_)
            | Statement::RayQuery { .. }
            | Statement::RayPipelineFunction(_)
            | Statement::CooperativeStore { .. } => {}
        }
    }
}

/// The IR type and shape of every expression: from the validator's
/// `info`, or from naga's type resolution when validation failed: an
/// expression it cannot type, and every expression typed from it, stays
/// unknown.
fn types(
    module: &Module,
    fun: &naga::Function,
    info: Option<&naga::valid::FunctionInfo>,
) -> (Vec<Ty>, Vec<Shape>) {
    let n = fun.expressions.len();
    let mut tys = vec![Ty::UNKNOWN; n];
    let mut shapes = vec![Shape::Other; n];
    let mut record = |h: Handle<E>, res: &naga::proc::TypeResolution| {
        let inner = res.inner_with(&module.types);
        tys[h.index()] = ty_of(inner, &module.types);
        shapes[h.index()] = match *res {
            naga::proc::TypeResolution::Handle(th)
                if matches!(module.types[th].inner, TypeInner::Struct { .. }) =>
            {
                Shape::Struct(th)
            }
            _ => shape_of(inner, &module.types),
        };
    };
    if let Some(info) = info {
        for (h, _) in fun.expressions.iter() {
            record(h, &info[h].ty);
        }
        return (tys, shapes);
    }
    let mut resolved: Vec<Option<naga::proc::TypeResolution>> = Vec::with_capacity(n);
    for (h, e) in fun.expressions.iter() {
        let r = {
            let ctx = naga::proc::ResolveContext::with_locals(
                module,
                &fun.local_variables,
                &fun.arguments,
            );
            ctx.resolve(e, |past| {
                resolved
                    .get(past.index())
                    .and_then(Option::as_ref)
                    .ok_or(naga::proc::ResolveError::InvalidScalar(past))
            })
            .ok()
        };
        if let Some(r) = &r {
            record(h, r);
        }
        resolved.push(r);
    }
    (tys, shapes)
}
