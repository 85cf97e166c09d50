//! Random samples (`rand()`, `gen_range(-0.5..0.5)`) and the additive
//! terms of a sum.

use super::*;

/// A random sample in a known interval: `rand()` in `[0, 1)`,
/// `rng.gen_range(-0.5..0.5)`.
#[derive(Clone, Copy, Debug)]
pub struct RandomSample {
    pub expr: ExprId,
    pub lo: f64,
    pub hi: f64,
    /// The literal range argument (`-0.5..0.5`) of a ranged call.
    pub range: Option<ExprId>,
}

impl RandomSample {
    pub fn mean(&self) -> f64 {
        (self.lo + self.hi) / 2.0
    }
}

/// One term of a flattened sum, with its sign.
#[derive(Clone, Copy, Debug)]
pub struct Term {
    pub expr: ExprId,
    pub sign: f64,
    /// The `let` binding this term was reached through, if any.
    pub via: Option<BindingId>,
}

impl<'a> Analysis<'a> {
    /// `extent_matches` and the plausibility check of `mapping()`: is
    /// `extent` the extent the pixel index `index` runs over?
    pub fn extent_fits_index(&self, index: &Index, extent: &Extent) -> bool {
        self.extent_matches(index, extent) && self.grid_plausible(index, extent)
    }

    /// Is `id` a uniform random float in a literal interval? Recognizes
    /// `rand()`, `random_double()`, `fastrand::f32()`, `rand::random::<f32>()`,
    /// `rng.gen::<f32>()`, `rng.random()`, `rng.f32()`,
    /// `rng.gen_range(a..b)`, `random_double_range(a, b)`.
    pub fn random_sample(&self, id: ExprId) -> Option<RandomSample> {
        let id = self.unparen(id);
        if self.f.exprs[id].ty.is_int() {
            return None;
        }
        let unit = Some(RandomSample {
            expr: id,
            lo: 0.0,
            hi: 1.0,
            range: None,
        });
        match self.kind(id) {
            ExprKind::Call(name, args) => {
                let last = last_segment(name);
                if args.is_empty() {
                    let unit_fn = matches!(
                        last,
                        "rand"
                            | "random"
                            | "random_double"
                            | "random_float"
                            | "random_f32"
                            | "random_f64"
                            | "rand_f32"
                            | "rand_f64"
                            | "randf"
                            | "frand"
                            | "drand48"
                            | "random_unit"
                    ) || matches!(name.as_str(), "fastrand::f32" | "fastrand::f64");
                    return if unit_fn { unit } else { None };
                }
                if args.len() == 2
                    && matches!(
                        last,
                        "random_double_range"
                            | "random_range"
                            | "rand_range"
                            | "random_f32_range"
                            | "random_float_range"
                    )
                {
                    let lo = self.literal(args[0])?;
                    let hi = self.literal(args[1])?;
                    return Some(RandomSample {
                        expr: id,
                        lo,
                        hi,
                        range: None,
                    });
                }
                None
            }
            ExprKind::Method(recv, name, args) => match (name.as_str(), args.len()) {
                (
                    "gen" | "r#gen" | "random" | "next_f32" | "next_f64" | "gen_f32" | "gen_f64",
                    0,
                ) => unit,
                ("f32" | "f64", 0) => {
                    let t = self.text(*recv).to_ascii_lowercase();
                    (t.contains("rng") || t.contains("rand")).then_some(unit?)
                }
                ("gen_range" | "random_range", 1) => {
                    let ExprKind::Range {
                        start: Some(s),
                        end: Some(e),
                        ..
                    } = self.kind(self.unparen(args[0]))
                    else {
                        return None;
                    };
                    Some(RandomSample {
                        expr: id,
                        lo: self.literal(*s)?,
                        hi: self.literal(*e)?,
                        range: Some(self.unparen(args[0])),
                    })
                }
                ("gen_range" | "random_range", 2) => Some(RandomSample {
                    expr: id,
                    lo: self.literal(args[0])?,
                    hi: self.literal(args[1])?,
                    range: None,
                }),
                _ => None,
            },
            _ => None,
        }
    }

    /// Flattens a (non-integer) sum into signed terms, through parentheses,
    /// negation and immutable `let`s that hold sums. Literal terms are kept
    /// whole (`-0.5` is one term).
    pub fn additive_terms(&self, id: ExprId) -> Vec<Term> {
        let mut out = Vec::new();
        self.collect_terms(id, 1.0, None, 0, &mut out);
        out
    }

    pub(super) fn collect_terms(
        &self,
        id: ExprId,
        sign: f64,
        via: Option<BindingId>,
        depth: usize,
        out: &mut Vec<Term>,
    ) {
        let inner = self.unparen(id);
        if depth < MAX_DEPTH && self.literal(inner).is_none() {
            match self.kind(inner) {
                ExprKind::Binary(op @ (BinOp::Add | BinOp::Sub), l, r)
                    if !self.f.exprs[inner].ty.is_int() =>
                {
                    self.collect_terms(*l, sign, via, depth + 1, out);
                    let rs = if *op == BinOp::Sub { -sign } else { sign };
                    self.collect_terms(*r, rs, via, depth + 1, out);
                    return;
                }
                ExprKind::Neg(e) => {
                    self.collect_terms(*e, -sign, via, depth + 1, out);
                    return;
                }
                ExprKind::Var(b) => {
                    if let Some(init) = self.let_init(*b) {
                        let init_inner = self.unparen(init);
                        if matches!(
                            self.kind(init_inner),
                            ExprKind::Binary(BinOp::Add | BinOp::Sub, ..)
                        ) && !self.f.exprs[init_inner].ty.is_int()
                        {
                            self.collect_terms(init, sign, Some(*b), depth + 1, out);
                            return;
                        }
                    }
                }
                _ => {}
            }
        }
        out.push(Term {
            expr: id,
            sign,
            via,
        });
    }
}
