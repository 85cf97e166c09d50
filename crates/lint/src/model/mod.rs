//! The language-neutral pixel-math model that every rule reads.
//!
//! A front end lowers each function (Rust `fn`, closure bodies included; WGSL
//! entry points and helpers) into a [`Function`]: an arena of expressions with
//! parent links, spans into the original file and a best-known type, plus the
//! bindings (parameters, `let`s, loop variables, shader builtins) that
//! expressions refer to. Rules never see syn or naga types.

use crate::source::{Language, Span};

pub type ExprId = usize;
pub type BindingId = usize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Scalar {
    Int { signed: bool },
    Float,
    Bool,
    Unknown,
}

/// A scalar, or a vector of `width` components.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Ty {
    pub scalar: Scalar,
    /// 1 for scalars, 2..=4 for vectors, 0 when the shape is unknown.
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
    pub fn int(signed: bool) -> Ty {
        Ty {
            scalar: Scalar::Int { signed },
            width: 1,
        }
    }
    pub fn is_int(self) -> bool {
        matches!(self.scalar, Scalar::Int { .. })
    }
    pub fn is_float(self) -> bool {
        self.scalar == Scalar::Float
    }
    pub fn is_signed_int(self) -> bool {
        self.scalar == Scalar::Int { signed: true }
    }
    pub fn is_unsigned_int(self) -> bool {
        self.scalar == Scalar::Int { signed: false }
    }
    pub fn is_known(self) -> bool {
        self.scalar != Scalar::Unknown
    }
}

/// The dataflow IR reads types once for both models.
impl From<halfpixel_flow::ir::Ty> for Ty {
    fn from(t: halfpixel_flow::ir::Ty) -> Ty {
        use halfpixel_flow::ir::Scalar as S;
        Ty {
            scalar: match t.scalar {
                S::Int { signed } => Scalar::Int { signed },
                S::Float => Scalar::Float,
                S::Bool => Scalar::Bool,
                S::Unknown => Scalar::Unknown,
            },
            width: t.width,
        }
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
    Other,
}

impl BinOp {
    pub fn is_comparison(self) -> bool {
        matches!(
            self,
            BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge | BinOp::Eq | BinOp::Ne
        )
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    /// A numeric literal.
    Lit {
        value: f64,
        is_float: bool,
    },
    /// A reference to a binding of this function.
    Var(BindingId),
    /// A name the front end could not resolve to a binding (a const, a
    /// global, a uniform, a free path). The last path segment.
    Name(String),
    /// `base.name`; vector swizzles are fields too (`gid.x`, `p.xy`).
    Field(ExprId, String),
    Binary(BinOp, ExprId, ExprId),
    /// `a op= b`, with `op` the arithmetic operator (`Other` for plain `=`).
    Assign(BinOp, ExprId, ExprId),
    Neg(ExprId),
    /// `*x`: what a reference points to. Not parentheses: a fix that
    /// rewrote `*x` as `x` would change its type.
    Deref(ExprId),
    /// `&x`, `&mut x`: a reference (a range check `(a..b).contains(&u)`
    /// tests `u`).
    Ref(ExprId),
    /// Parentheses; analysis looks through them, fixes keep them.
    Paren(ExprId),
    /// A numeric conversion to `Expr::ty` (`x as f32`, `f32(x)`,
    /// `vec2<f32>(v)`, `v.as_vec2()`).
    Cast(ExprId),
    /// A call of a free function or constructor, named by its path's last
    /// segments joined by `::` (`floor`, `Vec2::new`, `vec2`, `textureDimensions`).
    Call(String, Vec<ExprId>),
    /// `recv.name(args)`.
    Method(ExprId, String, Vec<ExprId>),
    Index(ExprId, ExprId),
    Range {
        start: Option<ExprId>,
        end: Option<ExprId>,
        inclusive: bool,
    },
    /// A closure: its parameters are bindings, its body an expression.
    Closure(Vec<BindingId>, ExprId),
    /// Anything else; the children are still lowered and visited.
    Other(Vec<ExprId>),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
    pub ty: Ty,
    pub parent: Option<ExprId>,
}

/// What a shader builtin input is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Builtin {
    /// Fragment `@builtin(position)`, `gl_FragCoord`, rust-gpu `frag_coord`:
    /// already at pixel centers.
    FragPosition,
    /// Compute `global_invocation_id` and the like: integer indices.
    InvocationId,
    /// `vertex_index`, `instance_index`.
    VertexIndex,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Origin {
    /// `let name = init;` (`init` is the last value assigned when the front
    /// end can tell; `None` for `let x;`).
    Let { init: Option<ExprId> },
    /// A function or closure parameter.
    Param,
    /// A loop or iterator variable ranging over `range` (an `ExprKind::Range`),
    /// from `for x in 0..w`, `(0..w).map(|x| …)`, `.rev()`, `.step_by()`.
    RangeIndex { range: ExprId },
    /// The index of `.enumerate()` over `iterable`.
    Enumerate { iterable: ExprId },
    /// A coordinate from image's `enumerate_pixels()` on `image`; axis 0 = x.
    PixelCoord { image: ExprId, axis: u8 },
    /// A coordinate image's `ImageBuffer::from_fn(width, height, |x, y| …)`
    /// passes its closure: it runs over `0..extent`; axis 0 = x.
    FromFn { extent: ExprId, axis: u8 },
    /// A shader builtin input.
    Builtin(Builtin),
    /// A pattern binding whose value the front end does not follow.
    Opaque,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Binding {
    pub name: String,
    /// Where the name is declared.
    pub span: Span,
    pub ty: Ty,
    pub origin: Origin,
    /// Assigned to after its declaration (`x += 1`, `x = …`).
    pub mutated: bool,
    /// The declared type was written in the source (`x: u32`, not inferred).
    pub annotated: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Stage {
    Vertex,
    Fragment,
    Compute,
}

#[derive(Clone, Debug)]
pub struct Function {
    pub name: String,
    /// The language the function is written in: WGSL embedded in a Rust
    /// string literal lowers to WGSL functions of a Rust file.
    pub language: Language,
    pub stage: Option<Stage>,
    pub exprs: Vec<Expr>,
    pub bindings: Vec<Binding>,
    /// The `Var` expressions reading each binding, filled in by
    /// [`FunctionBuilder::finish`].
    uses: Vec<Vec<ExprId>>,
}

impl Function {
    pub fn expr(&self, id: ExprId) -> &Expr {
        &self.exprs[id]
    }

    pub fn binding(&self, id: BindingId) -> &Binding {
        &self.bindings[id]
    }

    pub fn parent(&self, id: ExprId) -> Option<ExprId> {
        self.exprs[id].parent
    }

    pub fn ids(&self) -> impl Iterator<Item = ExprId> {
        0..self.exprs.len()
    }

    /// The children of an expression, in source order.
    pub fn children(&self, id: ExprId) -> Vec<ExprId> {
        match &self.exprs[id].kind {
            ExprKind::Lit { .. } | ExprKind::Var(_) | ExprKind::Name(_) => vec![],
            ExprKind::Field(b, _) => vec![*b],
            ExprKind::Binary(_, l, r) | ExprKind::Assign(_, l, r) | ExprKind::Index(l, r) => {
                vec![*l, *r]
            }
            ExprKind::Neg(e)
            | ExprKind::Paren(e)
            | ExprKind::Cast(e)
            | ExprKind::Deref(e)
            | ExprKind::Ref(e) => vec![*e],
            ExprKind::Call(_, args) | ExprKind::Other(args) => args.clone(),
            ExprKind::Method(r, _, args) => {
                std::iter::once(*r).chain(args.iter().copied()).collect()
            }
            ExprKind::Range { start, end, .. } => start.iter().chain(end.iter()).copied().collect(),
            ExprKind::Closure(_, body) => vec![*body],
        }
    }

    /// Every `Var` expression that reads `binding`, in order.
    pub fn uses(&self, binding: BindingId) -> impl Iterator<Item = ExprId> + '_ {
        self.uses.get(binding).into_iter().flatten().copied()
    }
}

/// The last `::` segment of a path: `Vec2::new` → `new`.
pub fn last_segment(name: &str) -> &str {
    name.rsplit("::").next().unwrap_or(name)
}

/// Everything a front end learned about one file.
#[derive(Clone, Debug, Default)]
pub struct Model {
    pub functions: Vec<Function>,
}

/// Builds a [`Function`] bottom-up: children are pushed before their parent,
/// and the parent link is filled in when the parent is pushed.
pub struct FunctionBuilder {
    pub function: Function,
}

impl FunctionBuilder {
    pub fn new(name: impl Into<String>, language: Language, stage: Option<Stage>) -> Self {
        FunctionBuilder {
            function: Function {
                name: name.into(),
                language,
                stage,
                exprs: Vec::new(),
                bindings: Vec::new(),
                uses: Vec::new(),
            },
        }
    }

    pub fn push(&mut self, kind: ExprKind, span: Span, ty: Ty) -> ExprId {
        let id = self.function.exprs.len();
        let children = {
            self.function.exprs.push(Expr {
                kind,
                span,
                ty,
                parent: None,
            });
            self.function.children(id)
        };
        for child in children {
            if self.function.exprs[child].parent.is_none() {
                self.function.exprs[child].parent = Some(id);
            }
        }
        id
    }

    pub fn bind(&mut self, binding: Binding) -> BindingId {
        self.function.bindings.push(binding);
        self.function.bindings.len() - 1
    }

    pub fn finish(mut self) -> Function {
        let f = &mut self.function;
        let mut uses = vec![Vec::new(); f.bindings.len()];
        for (id, e) in f.exprs.iter().enumerate() {
            if let ExprKind::Var(b) = e.kind {
                if let Some(u) = uses.get_mut(b) {
                    u.push(id);
                }
            }
        }
        f.uses = uses;
        self.function
    }
}
