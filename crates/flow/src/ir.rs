//! The IR: per function, basic blocks of SSA values ending in a terminator.
//!
//! Locals, `let mut`, `+=`, shadowing and WGSL `var` stores all become SSA
//! values (and `Phi`s where control flow joins); aggregates built locally are
//! `Construct`s read back with `Field`, so they are field-sensitive. Every
//! value keeps the span of the syntax it came from.

use std::fmt;

pub type ValueId = usize;
pub type BlockId = usize;
pub type FunctionId = usize;

/// A byte range of the original file.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Span {
    pub start: usize,
    pub end: usize,
}

impl Span {
    pub fn new(start: usize, end: usize) -> Self {
        Span { start, end }
    }
    pub fn contains(self, other: Span) -> bool {
        self.start <= other.start && other.end <= self.end
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Scalar {
    Int { signed: bool },
    Float,
    Bool,
    Unknown,
}

/// A scalar, or a vector of `width` components (0: shape unknown).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Ty {
    pub scalar: Scalar,
    pub width: u8,
}

impl Ty {
    pub const UNKNOWN: Ty = Ty {
        scalar: Scalar::Unknown,
        width: 0,
    };
    pub const FLOAT: Ty = Ty {
        scalar: Scalar::Float,
        width: 1,
    };
    pub const BOOL: Ty = Ty {
        scalar: Scalar::Bool,
        width: 1,
    };
    pub fn int(signed: bool) -> Ty {
        Ty {
            scalar: Scalar::Int { signed },
            width: 1,
        }
    }
    pub fn vector(self, width: u8) -> Ty {
        Ty { width, ..self }
    }
    pub fn is_int(self) -> bool {
        matches!(self.scalar, Scalar::Int { .. })
    }
    pub fn is_unsigned(self) -> bool {
        self.scalar == Scalar::Int { signed: false }
    }
    pub fn is_float(self) -> bool {
        self.scalar == Scalar::Float
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
    And,
    Or,
    BitAnd,
    BitOr,
    BitXor,
    Shl,
    Shr,
}

impl BinOp {
    pub fn symbol(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Rem => "%",
            BinOp::Lt => "<",
            BinOp::Le => "<=",
            BinOp::Gt => ">",
            BinOp::Ge => ">=",
            BinOp::Eq => "==",
            BinOp::Ne => "!=",
            BinOp::And => "&&",
            BinOp::Or => "||",
            BinOp::BitAnd => "&",
            BinOp::BitOr => "|",
            BinOp::BitXor => "^",
            BinOp::Shl => "<<",
            BinOp::Shr => ">>",
        }
    }
    pub fn is_comparison(self) -> bool {
        matches!(
            self,
            BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge | BinOp::Eq | BinOp::Ne
        )
    }
    /// `a op b` ⇔ `b op.swapped() a`.
    pub fn swapped(self) -> BinOp {
        match self {
            BinOp::Lt => BinOp::Gt,
            BinOp::Le => BinOp::Ge,
            BinOp::Gt => BinOp::Lt,
            BinOp::Ge => BinOp::Le,
            other => other,
        }
    }
    /// `!(a op b)` ⇔ `a op.negated() b`, for comparisons.
    pub fn negated(self) -> BinOp {
        match self {
            BinOp::Lt => BinOp::Ge,
            BinOp::Le => BinOp::Gt,
            BinOp::Gt => BinOp::Le,
            BinOp::Ge => BinOp::Lt,
            BinOp::Eq => BinOp::Ne,
            BinOp::Ne => BinOp::Eq,
            other => other,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum UnOp {
    Neg,
    Not,
    /// `*x`: kept apart from the value it reads so fixes never drop it.
    Deref,
    /// `&x`, `&mut x`.
    Ref,
}

/// What a call calls, as the front end could resolve it.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Callee {
    /// A path resolved through `use` items (`image::ImageBuffer::from_fn`,
    /// `f32::floor`, `textureDimensions`); [`crate::api`] says what it does.
    Path(String),
    /// A method call `recv.name(args)`; the receiver is the first argument.
    Method(String),
    /// A function of the same file (its index in [`Module::functions`]).
    Local(FunctionId),
    /// A closure value: the callee is the first argument.
    Dynamic,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Op {
    /// A numeric (or boolean: 0/1) literal.
    Const(f64),
    /// The function's parameter number `n`.
    Param(usize),
    /// A name declared outside the function: a const, static, uniform or
    /// a path the front end could not resolve (its text).
    Global(String),
    /// A local read before anything was stored to it (WGSL `var x: u32;`
    /// is zero there: the front end gives `Const(0)` instead when it knows).
    Undef,
    Phi(Vec<(BlockId, ValueId)>),
    Unary(UnOp, ValueId),
    Binary(BinOp, ValueId, ValueId),
    /// A numeric conversion to the value's type (`as f32`, `f32(x)`,
    /// `vec2<f32>(v)`, `v.as_vec2()`, `f32::from(x)`).
    Cast(ValueId),
    /// A struct field, tuple index (`"0"`) or vector swizzle (`"xy"`).
    Field(ValueId, String),
    Index(ValueId, ValueId),
    /// A vector, tuple, array or struct literal, fields in order.
    Construct(Vec<ValueId>),
    Call(Callee, Vec<ValueId>),
    /// A read of a local where it is written: the same value as its
    /// operand, with the span of the read (for labels and fixes).
    Use(ValueId),
    /// The element a loop takes from `iterable` each iteration.
    Next(ValueId),
    /// A range `start..end` (`inclusive`: `..=`).
    Range {
        start: Option<ValueId>,
        end: Option<ValueId>,
        inclusive: bool,
    },
    /// A closure, lowered inline where it is written: its parameter values
    /// (`LambdaParam`s) and, last, the value of its body.
    Lambda(Vec<ValueId>),
    /// Parameter number `n` of the closure whose body this value is in.
    LambdaParam(usize),
    /// Anything else, with its operands.
    Opaque(Vec<ValueId>),
}

impl Op {
    /// The values the op reads, in order (a phi's inputs by predecessor),
    /// without allocating: every walk over a function calls this per value.
    pub fn operands(&self) -> Operands<'_> {
        let none = Operands {
            fixed: [0; 2],
            next: 0,
            len: 0,
            list: [].iter(),
            phi: [].iter(),
        };
        let fixed = |fixed: [ValueId; 2], len: u8| Operands {
            fixed,
            len,
            ..none.clone()
        };
        match self {
            Op::Const(_) | Op::Param(_) | Op::Global(_) | Op::Undef | Op::LambdaParam(_) => none,
            Op::Phi(ins) => Operands {
                phi: ins.iter(),
                ..none
            },
            Op::Unary(_, v) | Op::Cast(v) | Op::Field(v, _) | Op::Next(v) | Op::Use(v) => {
                fixed([*v, 0], 1)
            }
            Op::Binary(_, a, b) | Op::Index(a, b) => fixed([*a, *b], 2),
            Op::Construct(vs) | Op::Call(_, vs) | Op::Opaque(vs) | Op::Lambda(vs) => Operands {
                list: vs.iter(),
                ..none
            },
            Op::Range { start, end, .. } => match (start, end) {
                (Some(s), Some(e)) => fixed([*s, *e], 2),
                (Some(v), None) | (None, Some(v)) => fixed([*v, 0], 1),
                (None, None) => none,
            },
        }
    }
}

/// The iterator [`Op::operands`] returns.
#[derive(Clone, Debug)]
pub struct Operands<'a> {
    fixed: [ValueId; 2],
    next: u8,
    len: u8,
    list: std::slice::Iter<'a, ValueId>,
    phi: std::slice::Iter<'a, (BlockId, ValueId)>,
}

impl Iterator for Operands<'_> {
    type Item = ValueId;
    #[inline]
    fn next(&mut self) -> Option<ValueId> {
        if self.next < self.len {
            self.next += 1;
            return Some(self.fixed[self.next as usize - 1]);
        }
        if let Some(v) = self.list.next() {
            return Some(*v);
        }
        self.phi.next().map(|(_, v)| *v)
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Value {
    pub op: Op,
    pub ty: Ty,
    pub span: Span,
    /// The block the value is computed in.
    pub block: BlockId,
    /// The local name it was bound to, for dumps and messages (`let x = …`).
    pub name: Option<String>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Terminator {
    Jump(BlockId),
    Branch {
        cond: ValueId,
        then: BlockId,
        otherwise: BlockId,
    },
    Return(Option<ValueId>),
    /// The end of a block control never leaves normally (a panic, a
    /// shader `discard`), or one still being built.
    Unreachable,
}

impl Terminator {
    /// The blocks control goes to next, in order, without allocating.
    pub fn successors(&self) -> std::iter::Take<std::array::IntoIter<BlockId, 2>> {
        let (blocks, n) = match self {
            Terminator::Jump(b) => ([*b, 0], 1),
            Terminator::Branch {
                then, otherwise, ..
            } => ([*then, *otherwise], 2),
            Terminator::Return(_) | Terminator::Unreachable => ([0, 0], 0),
        };
        blocks.into_iter().take(n)
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Block {
    pub values: Vec<ValueId>,
    pub terminator: Terminator,
    pub preds: Vec<BlockId>,
}

/// What a shader entry point's parameter is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Builtin {
    /// Fragment `@builtin(position)`: already at pixel centers.
    FragPosition,
    /// `global_invocation_id`, `local_invocation_id`, `workgroup_id`.
    InvocationId,
    /// `num_workgroups`.
    NumWorkgroups,
    VertexIndex,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Stage {
    Vertex,
    Fragment,
    Compute,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Param {
    pub name: String,
    pub ty: Ty,
    pub span: Span,
    pub builtin: Option<Builtin>,
    /// The type was written in the source.
    pub annotated: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Function {
    pub name: String,
    pub span: Span,
    pub stage: Option<Stage>,
    pub params: Vec<Param>,
    pub values: Vec<Value>,
    pub blocks: Vec<Block>,
    /// Closures: the enclosing function.
    pub parent: Option<FunctionId>,
    /// The function of the file each method call calls, where the front
    /// end resolved it: (call value, callee), sorted by call value. A
    /// `self.m(…)` through the `impl` it is in; any other receiver
    /// (`renderer.rectangle(…)` with `R: Renderer`) when one method of the
    /// file's inherent `impl`s and trait declarations (a bodiless one too)
    /// has the name, and the receiver's known type (an annotation, a
    /// constructor) is none or that method's own. The call stays a
    /// [`Callee::Method`] (the API table still reads its name); only
    /// queries that ask about the callee's parameters follow it.
    pub method_targets: Vec<(ValueId, FunctionId)>,
    /// Reads of a `const` or `static` of the file whose initializer is a
    /// permutation table (sorted): a literal array of distinct integers
    /// in shuffled order, or one such run written twice (Perlin's
    /// doubled table). What such a table maps a subscript to is a hash.
    pub permutations: Vec<ValueId>,
    /// Reads of a struct field (directly, or through a getter method
    /// whose body is the field) that a function of another part of the
    /// crate (or of this file, as the crate's summary saw it) writes with
    /// a value that can be negative, sorted, with that write said in words
    /// (a `{text}` in it is the read's text).
    pub negative_elsewhere: Vec<(ValueId, String)>,
    /// Calls of a library's bounding-box method
    /// ([`crate::api::is_float_bounds_method`]) that the front end says
    /// are the library's (sorted): the file brings the library in, and
    /// no function of the file or crate has the name.
    pub library_boxes: Vec<ValueId>,
    /// A method of another file of the crate: where it is declared
    /// (`src/render.rs:13`). Only its signature is known: the body is
    /// empty, and its parameters' spans are no place in this file.
    pub declared_in: Option<String>,
}

impl Function {
    pub const ENTRY: BlockId = 0;

    /// The function of the file a method call `v` calls, if known
    /// ([`Function::method_targets`]).
    pub fn method_target(&self, v: ValueId) -> Option<FunctionId> {
        self.method_targets
            .binary_search_by_key(&v, |(c, _)| *c)
            .ok()
            .map(|i| self.method_targets[i].1)
    }

    /// `v` calls a library's bounding-box method ([`Function::library_boxes`]).
    pub fn library_box(&self, v: ValueId) -> bool {
        self.library_boxes.binary_search(&v).is_ok()
    }

    /// Why another function of the crate says the field read `v` can be
    /// negative ([`Function::negative_elsewhere`]).
    pub fn negative_elsewhere(&self, v: ValueId) -> Option<&str> {
        self.negative_elsewhere
            .binary_search_by_key(&v, |(r, _)| *r)
            .ok()
            .map(|i| self.negative_elsewhere[i].1.as_str())
    }

    /// `v` reads a permutation table (see [`Function::permutations`]).
    pub fn reads_permutation(&self, v: ValueId) -> bool {
        self.permutations.binary_search(&v).is_ok()
    }

    pub fn value(&self, v: ValueId) -> &Value {
        &self.values[v]
    }
    pub fn op(&self, v: ValueId) -> &Op {
        &self.values[v].op
    }
    /// Blocks in reverse post-order from the entry (unreachable ones last).
    pub fn reverse_postorder(&self) -> Vec<BlockId> {
        let n = self.blocks.len();
        let mut seen = vec![false; n];
        let mut post = Vec::with_capacity(n);
        let mut stack: Vec<(BlockId, usize)> = Vec::new();
        if n > 0 {
            seen[0] = true;
            stack.push((0, 0));
        }
        while let Some((b, i)) = stack.pop() {
            if let Some(s) = self.blocks[b].terminator.successors().nth(i) {
                stack.push((b, i + 1));
                if !seen[s] {
                    seen[s] = true;
                    stack.push((s, 0));
                }
            } else {
                post.push(b);
            }
        }
        post.reverse();
        post.extend((0..n).filter(|b| !seen[*b]));
        post
    }
}

/// Every function of one file, closures included.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Module {
    pub functions: Vec<Function>,
}

impl fmt::Display for Module {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&crate::dump::module(self))
    }
}
