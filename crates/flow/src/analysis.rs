//! One forward abstract interpretation per function: every value gets a
//! [`Fact`] and a [`Key`] (its identity as an extent), in reverse
//! post-order, each value once; branch conditions bound values in the
//! blocks they dominate; calls of the file's own functions use summaries,
//! and their parameters take the facts every caller passes.

use crate::hash::{HashMap, HashSet};

use crate::api::{self, Dim, Effect, Iter};
use crate::facts::{Evidence, Fact, Index, Key, Offset, Pixelness};
use crate::ir::*;

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
enum KeyNode {
    Param(FunctionId, usize),
    Global(String),
    Const(u64),
    Field(Key, String),
    Method(Key, String),
    Call(String, Vec<Key>),
    Binary(BinOp, Key, Key),
    Unique(FunctionId, ValueId),
}

#[derive(Default)]
struct Interner {
    map: HashMap<KeyNode, Key>,
}

impl Interner {
    fn key(&mut self, node: KeyNode) -> Key {
        let n = self.map.len() as Key;
        *self.map.entry(node).or_insert(n)
    }
}

/// A bound learned from a branch: in the blocks it dominates,
/// `value < bound` (both by key).
#[derive(Clone, Debug)]
struct Bound {
    value: Key,
    bound: Key,
    bound_value: ValueId,
}

/// What the analysis knows about one function.
pub struct FunctionFacts {
    pub facts: Vec<Fact>,
    pub keys: Vec<Key>,
    /// The values that use each value as an operand.
    pub users: Users,
    /// Immediate dominator of each block (the entry's is itself).
    pub idom: Vec<BlockId>,
    bounds: HashMap<BlockId, Vec<Bound>>,
    /// Keys that an image or texture API proves to be extents.
    pub api_extents: HashSet<Key>,
    /// Keys of values used as pixel coordinates (a pixel read or write at
    /// them).
    pub pixel_coordinates: HashSet<Key>,
    /// The numeric part of each value's fact: its interval and why it can
    /// be negative.
    pub intervals: crate::interval::Intervals,
    /// What queries ask of the whole function, built on first use.
    pub(crate) tables: crate::query::Tables,
}

impl FunctionFacts {
    /// The fact of `v` where it is used, in `block`: an index whose extent
    /// is unknown takes the bound a dominating branch tested it against.
    pub fn fact_at(&self, f: &Function, v: ValueId, block: BlockId) -> Fact {
        let fact = self.facts[v].clone();
        let Fact::Index(mut index) = fact else {
            return fact;
        };
        if index.extent.is_none() {
            if let Some(b) = self.bound_of(self.keys[v], block) {
                index.extent = Some(b.bound);
                index.evidence.push(Evidence {
                    span: f.values[b.bound_value].span,
                    message: "`{name}` is tested against `{text}` here".to_string(),
                });
            }
        }
        Fact::Index(index)
    }

    /// The interval of `v` where it is used, in `block`.
    pub fn interval_at(&self, v: ValueId, block: BlockId) -> crate::interval::Interval {
        self.intervals.at(&self.keys, &self.idom, v, block)
    }

    fn bound_of(&self, key: Key, block: BlockId) -> Option<&Bound> {
        bound_in(&self.bounds, &self.idom, key, block)
    }

    /// Every `b` such that a branch dominating `block` establishes
    /// `key < b` there: the values of the bounds.
    pub fn bounds_at(&self, key: Key, mut block: BlockId) -> Vec<ValueId> {
        let mut out = Vec::new();
        for _ in 0..10_000 {
            if let Some(bs) = self.bounds.get(&block) {
                out.extend(bs.iter().filter(|b| b.value == key).map(|b| b.bound_value));
            }
            if self.idom[block] == block {
                break;
            }
            block = self.idom[block];
        }
        out
    }
}

/// The bound a branch dominating `block` tested `key` against, walking the
/// dominator tree up from `block`.
fn bound_in<'b>(
    bounds: &'b HashMap<BlockId, Vec<Bound>>,
    idom: &[BlockId],
    key: Key,
    mut block: BlockId,
) -> Option<&'b Bound> {
    for _ in 0..10_000 {
        if let Some(b) = bounds
            .get(&block)
            .and_then(|bs| bs.iter().find(|b| b.value == key))
        {
            return Some(b);
        }
        if idom[block] == block {
            break;
        }
        block = idom[block];
    }
    None
}

/// A function's result in terms of its parameters.
#[derive(Clone, Debug, PartialEq)]
enum Summary {
    /// Returns parameter `param` plus `offset` (converted to float or not).
    Offset {
        param: usize,
        offset: f64,
        float: bool,
    },
    /// Returns a uniform random sample.
    Random { lo: f64, hi: f64 },
}

pub struct ModuleFacts {
    pub functions: Vec<FunctionFacts>,
}

/// Analyses every function of a module.
pub fn analyze(m: &Module) -> ModuleFacts {
    let mut interner = Interner::default();
    let summaries: Vec<Option<Summary>> = m.functions.iter().map(syntactic_summary).collect();
    let mut seeds: Vec<Vec<Option<Fact>>> = m
        .functions
        .iter()
        .map(|f| vec![None; f.params.len()])
        .collect();
    let mut extent_params: Vec<Vec<bool>> = m
        .functions
        .iter()
        .map(|f| vec![false; f.params.len()])
        .collect();
    let mut result = Vec::new();
    // What helpers return as random samples, from their bodies: kept from
    // round to round, so a caller sees its helpers' samples the next round.
    let mut random: Vec<Option<Summary>> = summaries.clone();
    // The local functions each function calls, for what a round changes.
    let callees: Vec<Vec<FunctionId>> = m
        .functions
        .iter()
        .map(|f| {
            let mut c: Vec<FunctionId> = f
                .values
                .iter()
                .filter_map(|v| match &v.op {
                    Op::Call(Callee::Local(g), _) => Some(*g),
                    _ => None,
                })
                .collect();
            c.sort_unstable();
            c.dedup();
            c
        })
        .collect();
    // Per function: its inputs changed since its last analysis (all, at
    // first). What a function's facts take from others is its seeds, its
    // extent parameters and its callees' random summaries; the rest of a
    // round's result is the last round's.
    let mut stale = vec![true; m.functions.len()];
    // Callers' facts seed callees' parameters: a few rounds reach helpers
    // of helpers.
    for round in 0..3 {
        let previous = std::mem::take(&mut result);
        let mut previous = previous.into_iter().map(Some).collect::<Vec<_>>();
        result = m
            .functions
            .iter()
            .enumerate()
            .map(|(id, f)| {
                if let (false, Some(kept)) =
                    (stale[id], previous.get_mut(id).and_then(Option::take))
                {
                    return kept;
                }
                let a = Analyzer {
                    fid: id,
                    f,
                    interner: &mut interner,
                    summaries: &random,
                    seeds: &seeds[id],
                    extent_params: &extent_params[id],
                    facts: vec![Fact::Unknown; f.values.len()],
                    keys: vec![0; f.values.len()],
                    users: users(f),
                    lambda_of: HashMap::default(),
                    api_extents: HashSet::default(),
                    idom: Vec::new(),
                    bounds: HashMap::default(),
                };
                a.run()
            })
            .collect();
        let mut sampled = vec![false; m.functions.len()];
        for (id, facts) in result.iter().enumerate() {
            if random[id].is_none() {
                random[id] = returned_random(&m.functions[id], facts);
                sampled[id] = random[id].is_some();
            }
        }
        let next = call_site_seeds(m, &result);
        let next_extents = call_site_extents(m, &result);
        let any_sampled = sampled.contains(&true);
        if (next == seeds && next_extents == extent_params && !any_sampled) || round == 2 {
            break;
        }
        for id in 0..m.functions.len() {
            stale[id] = next[id] != seeds[id]
                || next_extents[id] != extent_params[id]
                || callees[id].iter().any(|g| sampled[*g]);
        }
        seeds = next;
        extent_params = next_extents;
    }
    ModuleFacts { functions: result }
}

/// The values that use each value as an operand, in block order, all in
/// one array (`users[v]` is a slice): a function of thousands of values
/// allocated a vector per value.
pub struct Users {
    /// `list[starts[v]..starts[v + 1]]` are the users of `v`.
    starts: Vec<usize>,
    list: Vec<ValueId>,
}

impl std::ops::Index<ValueId> for Users {
    type Output = [ValueId];
    fn index(&self, v: ValueId) -> &[ValueId] {
        &self.list[self.starts[v]..self.starts[v + 1]]
    }
}

fn users(f: &Function) -> Users {
    // (operand, user) in block order, then sorted stably by operand.
    let mut pairs = Vec::new();
    let mut counts = vec![0usize; f.values.len() + 1];
    for block in &f.blocks {
        for &v in &block.values {
            for o in f.values[v].op.operands() {
                pairs.push((o, v));
                counts[o + 1] += 1;
            }
        }
    }
    let mut sum = 0;
    for c in &mut counts {
        sum += *c;
        *c = sum;
    }
    let starts = counts.clone();
    let mut list = vec![0; pairs.len()];
    for (o, v) in pairs {
        list[counts[o]] = v;
        counts[o] += 1;
    }
    Users { starts, list }
}

/// `fn center(i: u32) -> f32 { i as f32 + 0.5 }`: the returned value is a
/// parameter plus constants.
fn syntactic_summary(f: &Function) -> Option<Summary> {
    let mut ret = None;
    for b in &f.blocks {
        if let Terminator::Return(Some(v)) = b.terminator {
            if ret.is_some_and(|r| r != v) {
                return None;
            }
            ret = Some(v);
        }
    }
    let mut v = ret?;
    let mut offset = 0.0;
    let mut float = false;
    for _ in 0..16 {
        match &f.values[v].op {
            Op::Param(n) => {
                return Some(Summary::Offset {
                    param: *n,
                    offset,
                    float,
                })
            }
            Op::Cast(x) | Op::Use(x) | Op::Unary(UnOp::Deref, x) => {
                float |= f.values[v].ty.is_float();
                v = *x;
            }
            Op::Binary(op @ (BinOp::Add | BinOp::Sub), a, b) => {
                let (x, c) = match (
                    &f.values[strip_use(f, *a)].op,
                    &f.values[strip_use(f, *b)].op,
                ) {
                    (_, Op::Const(c)) => (*a, *c),
                    (Op::Const(c), _) if *op == BinOp::Add => (*b, *c),
                    _ => return None,
                };
                offset += if *op == BinOp::Add { c } else { -c };
                v = x;
            }
            _ => return None,
        }
    }
    None
}

fn returned_random(f: &Function, facts: &FunctionFacts) -> Option<Summary> {
    let mut found = None;
    for b in &f.blocks {
        if let Terminator::Return(Some(v)) = b.terminator {
            match facts.facts[v] {
                Fact::Random { lo, hi } if found.is_none() => {
                    found = Some(Summary::Random { lo, hi })
                }
                _ => return None,
            }
        }
    }
    found
}

/// What every call site in the module passes each parameter of each local
/// function, as `passed(caller, call, i)` says: the value all callers agree
/// on (`Some`), or `None` where they differ or nothing calls the function.
fn agreed_at_call_sites<T: Clone>(
    m: &Module,
    mut passed: impl FnMut(FunctionId, ValueId, usize) -> T,
    same: impl Fn(&T, &T) -> bool,
) -> Vec<Vec<Option<T>>> {
    let mut seen: Vec<Vec<Option<Option<T>>>> = m
        .functions
        .iter()
        .map(|f| vec![None; f.params.len()])
        .collect();
    for (caller, f) in m.functions.iter().enumerate() {
        for (v, value) in f.values.iter().enumerate() {
            let Op::Call(Callee::Local(callee), _) = &value.op else {
                continue;
            };
            let Some(slots) = seen.get_mut(*callee) else {
                continue;
            };
            for (i, slot) in slots.iter_mut().enumerate() {
                let now = passed(caller, v, i);
                *slot = match slot.take() {
                    None => Some(Some(now)),
                    Some(Some(prev)) if same(&prev, &now) => Some(Some(prev)),
                    Some(_) => Some(None),
                };
            }
        }
    }
    seen.into_iter()
        .map(|s| s.into_iter().map(Option::flatten).collect())
        .collect()
}

/// The fact each parameter of each function gets from its callers: the
/// same at every call site, or nothing. An argument that is an index over
/// the value another argument passes becomes an index over that parameter.
fn call_site_seeds(m: &Module, facts: &[FunctionFacts]) -> Vec<Vec<Option<Fact>>> {
    let passed = |caller: FunctionId, v: ValueId, i: usize| -> Option<Fact> {
        let (f, ff) = (&m.functions[caller], &facts[caller]);
        let Op::Call(Callee::Local(callee), args) = &f.values[v].op else {
            return None;
        };
        let a = args.get(i)?;
        let arg_keys: Vec<Key> = args.iter().map(|a| ff.keys[*a]).collect();
        let Fact::Index(mut index) = ff.fact_at(f, *a, block_of(f, v)) else {
            return None;
        };
        let unpassed = |k: Key| !arg_keys.contains(&k);
        if index.extent.is_some_and(unpassed) {
            // The bound the caller tested it against stays with the caller.
            if let Fact::Index(own) = &ff.facts[*a] {
                index = own.clone();
            }
        }
        // An index over another argument survives the call as an index
        // over that parameter; a pixel index over what the callee cannot
        // see, as a pixel index without an extent.
        let extent = match index.extent {
            Some(k) => match arg_keys.iter().position(|x| *x == k) {
                Some(p) => Some(p),
                None if index.pixel == Pixelness::Proven => None,
                None => return None,
            },
            None => None,
        };
        index.evidence.push(Evidence {
            span: f.values[*a].span,
            message: format!("passed to `{}` here", m.functions[*callee].name),
        });
        index.extent = extent.map(|p| p as Key | PARAM_SLOT);
        Some(Fact::Index(index))
    };
    let same = |a: &Option<Fact>, b: &Option<Fact>| {
        a.as_ref().map(strip_evidence) == b.as_ref().map(strip_evidence)
    };
    agreed_at_call_sites(m, passed, same)
        .into_iter()
        .map(|s| s.into_iter().map(Option::flatten).collect())
        .collect()
}

/// The parameters every caller passes an image or texture dimension
/// (`shade(gid.xy, textureDimensions(t))`): extents in the callee too.
fn call_site_extents(m: &Module, facts: &[FunctionFacts]) -> Vec<Vec<bool>> {
    let passed = |caller: FunctionId, v: ValueId, i: usize| {
        let (f, ff) = (&m.functions[caller], &facts[caller]);
        matches!(&f.values[v].op, Op::Call(_, args)
            if args.get(i).is_some_and(|a| ff.api_extents.contains(&ff.keys[*a])))
    };
    agreed_at_call_sites(m, passed, |a, b| a == b)
        .into_iter()
        .map(|s| s.into_iter().map(|x| x == Some(true)).collect())
        .collect()
}

/// An extent that names a parameter slot of the callee, until the callee's
/// analysis turns it into that parameter's key.
const PARAM_SLOT: Key = 1 << 31;

fn strip_evidence(f: &Fact) -> Fact {
    match f {
        Fact::Index(i) => Fact::Index(Index {
            evidence: Vec::new(),
            root: 0,
            ..i.clone()
        }),
        other => other.clone(),
    }
}

fn block_of(f: &Function, v: ValueId) -> BlockId {
    f.values[v].block
}

struct Analyzer<'a> {
    fid: FunctionId,
    f: &'a Function,
    interner: &'a mut Interner,
    summaries: &'a [Option<Summary>],
    seeds: &'a [Option<Fact>],
    extent_params: &'a [bool],
    facts: Vec<Fact>,
    keys: Vec<Key>,
    users: Users,
    /// LambdaParam → the Lambda listing it.
    lambda_of: HashMap<ValueId, ValueId>,
    api_extents: HashSet<Key>,
    idom: Vec<BlockId>,
    bounds: HashMap<BlockId, Vec<Bound>>,
}

impl Analyzer<'_> {
    fn run(mut self) -> FunctionFacts {
        let f = self.f;
        for (id, v) in f.values.iter().enumerate() {
            if let Op::Lambda(items) = &v.op {
                for &p in &items[..items.len().saturating_sub(1)] {
                    self.lambda_of.insert(p, id);
                }
            }
        }
        let order = f.reverse_postorder();
        self.idom = dominators(f, &order);
        for &b in &order {
            for &v in &f.blocks[b].values {
                self.keys[v] = self.key_of(v);
                self.facts[v] = self.transfer(v);
            }
            self.add_bounds(b);
        }
        let pixel_coordinates = self.pixel_coordinates();
        let intervals = crate::interval::analyze(f, &self.keys, &self.facts, &self.idom, &order);
        FunctionFacts {
            facts: self.facts,
            keys: self.keys,
            users: self.users,
            idom: self.idom,
            bounds: self.bounds,
            api_extents: self.api_extents,
            pixel_coordinates,
            intervals,
            tables: Default::default(),
        }
    }

    fn op(&self, v: ValueId) -> &Op {
        &self.f.values[v].op
    }

    /// A local read where nothing was stored to it: only on a path from a
    /// block control never reaches (code after a `return`), so a phi
    /// is the value its other inputs agree on.
    fn undefined(&self, v: ValueId) -> bool {
        matches!(self.op(v), Op::Undef)
    }

    fn const_of(&self, v: ValueId) -> Option<f64> {
        match self.op(v) {
            Op::Use(x) => self.const_of(*x),
            // A splat of one constant (`vec2<f32>(2.0)`, WGSL's scalar
            // operand of a vector operation).
            Op::Construct(parts) if !parts.is_empty() => {
                let first = self.const_of(parts[0])?;
                parts[1..]
                    .iter()
                    .all(|p| self.const_of(*p) == Some(first))
                    .then_some(first)
            }
            Op::Const(c) => Some(*c),
            Op::Unary(UnOp::Neg, x) => self.const_of(*x).map(|c| -c),
            Op::Cast(x) => self.const_of(*x),
            _ => None,
        }
    }

    fn key_of(&mut self, v: ValueId) -> Key {
        let f = self.f;
        let node = match &f.values[v].op {
            &Op::Param(n) => KeyNode::Param(self.fid, n),
            Op::Global(g) => KeyNode::Global(g.clone()),
            &Op::Const(c) => KeyNode::Const(c.to_bits()),
            // A splat of a constant is that constant (`vec2<f32>(64.0)`).
            Op::Construct(_) if self.const_of(v).is_some() => {
                KeyNode::Const(self.const_of(v).unwrap_or(0.0).to_bits())
            }
            Op::Cast(x) | Op::Use(x) | Op::Unary(UnOp::Deref | UnOp::Ref, x) => {
                return self.keys[*x]
            }
            Op::Field(b, name) => {
                let b = *b;
                // `(w, h) = img.dimensions()`: `.0` is `img.width()`.
                if let Op::Call(Callee::Method(m), args) = &f.values[b].op {
                    if api::method_effect(m) == Some(Effect::Dimension(Dim::Both)) {
                        if let Some(axis) = axis_method(name) {
                            let k = self
                                .interner
                                .key(KeyNode::Method(self.keys[args[0]], axis.into()));
                            self.api_extents.insert(k);
                            return k;
                        }
                    }
                }
                let name = match name.as_str() {
                    "0" => "x".to_string(),
                    "1" => "y".to_string(),
                    _ => name.clone(),
                };
                // `v.zw.x` is `v.z`: one component, whatever the swizzles.
                if let Op::Field(bb, outer) = self.op(b) {
                    let pick = "xyzw".find(name.as_str()).filter(|_| name.len() == 1);
                    if let (true, Some(i)) = (is_swizzle(outer) && outer.len() > 1, pick) {
                        if let Some(c) = outer.chars().nth(i) {
                            let node = KeyNode::Field(self.keys[*bb], c.to_string());
                            let k = self.interner.key(node);
                            if self.api_extents.contains(&self.keys[b]) {
                                self.api_extents.insert(k);
                            }
                            return k;
                        }
                    }
                }
                KeyNode::Field(self.keys[b], name)
            }
            &Op::Index(b, i) => match self.const_of(i) {
                Some(0.0) => KeyNode::Field(self.keys[b], "x".into()),
                Some(1.0) => KeyNode::Field(self.keys[b], "y".into()),
                _ => KeyNode::Unique(self.fid, v),
            },
            Op::Call(Callee::Method(m), args) => match api::method_effect(m) {
                Some(Effect::Convert | Effect::Unwrap) => return self.keys[args[0]],
                Some(Effect::Dimension(d)) if args.len() == 1 => {
                    // The extents of `ImageBuffer::new(w, h)` are `w` and `h`.
                    let recv = strip_use(self.f, args[0]);
                    if let Op::Call(Callee::Path(p), made) = self.op(recv) {
                        if api::path_effect(p) == Some(Effect::NewImage) && made.len() == 2 {
                            let axis = match d {
                                Dim::Width => Some(made[0]),
                                Dim::Height => Some(made[1]),
                                _ => None,
                            };
                            if let Some(a) = axis {
                                let k = self.keys[a];
                                self.api_extents.insert(k);
                                return k;
                            }
                        }
                    }
                    let k = self
                        .interner
                        .key(KeyNode::Method(self.keys[args[0]], m.clone()));
                    if d != Dim::Len {
                        self.api_extents.insert(k);
                    }
                    return k;
                }
                // `bbox.x()` read twice is one value: a test of one
                // bounds the other.
                _ if args.len() == 1 && bounds_corner(f, v).is_some() => {
                    KeyNode::Method(self.keys[args[0]], m.clone())
                }
                _ => KeyNode::Unique(self.fid, v),
            },
            Op::Call(Callee::Path(p), args) => match api::path_effect(p) {
                Some(Effect::Convert) if args.len() == 1 => return self.keys[args[0]],
                Some(Effect::Dimension(_)) => {
                    let ks = args.iter().take(1).map(|a| self.keys[*a]).collect();
                    let k = self.interner.key(KeyNode::Call(p.clone(), ks));
                    self.api_extents.insert(k);
                    return k;
                }
                _ => KeyNode::Unique(self.fid, v),
            },
            &Op::Binary(op, a, b) => KeyNode::Binary(op, self.keys[a], self.keys[b]),
            Op::Phi(ins) => {
                let mut ks = ins
                    .iter()
                    .map(|(_, x)| *x)
                    .filter(|x| *x != v && !self.undefined(*x));
                let first = ks.next();
                match first {
                    Some(x0) if x0 < v && ks.all(|x| x < v && self.keys[x] == self.keys[x0]) => {
                        return self.keys[x0]
                    }
                    _ => KeyNode::Unique(self.fid, v),
                }
            }
            _ => KeyNode::Unique(self.fid, v),
        };
        let k = self.interner.key(node);
        if let Op::Param(n) = self.op(v) {
            if self.extent_params.get(*n) == Some(&true) {
                self.api_extents.insert(k);
            }
        }
        // A field of an API extent (`textureDimensions(t).x`, `size.x`), or
        // one a library's layout makes a size (`view.viewport.zw`).
        if let Op::Field(b, name) = self.op(v) {
            let sized = matches!(self.op(*b), Op::Field(_, f) if api::is_extent_field(f, name));
            if sized || self.api_extents.contains(&self.keys[*b]) {
                self.api_extents.insert(k);
            }
        }
        k
    }

    fn span(&self, v: ValueId) -> Span {
        self.f.values[v].span
    }

    fn name(&self, v: ValueId) -> String {
        self.f.values[v]
            .name
            .clone()
            .unwrap_or_else(|| "the value".to_string())
    }

    fn transfer(&mut self, v: ValueId) -> Fact {
        let f = self.f;
        let value = &f.values[v];
        let ty = value.ty;
        match &value.op {
            &Op::Param(n) => {
                let p = &self.f.params[n];
                if p.builtin == Some(Builtin::InvocationId) {
                    return Fact::Index(Index {
                        extent: None,
                        offset: Offset::Exact(0.0),
                        root: v,
                        float: false,
                        width: p.ty.width.max(2),
                        pixel: Pixelness::Proven,
                        evidence: vec![Evidence {
                            span: p.span,
                            message: format!("`{}` is the invocation id, an integer index", p.name),
                        }],
                    });
                }
                match self.seeds.get(n).cloned().flatten() {
                    Some(Fact::Index(mut index)) => {
                        index.root = v;
                        if let Some(e) = index.extent {
                            if e & PARAM_SLOT != 0 {
                                let slot = (e & !PARAM_SLOT) as usize;
                                index.extent =
                                    Some(self.interner.key(KeyNode::Param(self.fid, slot)));
                            }
                        }
                        Fact::Index(index)
                    }
                    _ => Fact::Unknown,
                }
            }
            &Op::Range {
                start,
                end: Some(end),
                inclusive,
            } => {
                // `for x in x0..x1 { if x < 0 || x >= w { continue } … }`: a
                // span clipped in the body is pixels too, over the extent a
                // dominating test bounds it by ([`Self::extent_of_index_at`]).
                // (`-r..r` is offsets around a centre, not a span.)
                let clipped = start.is_some_and(|s| {
                    self.const_of(s).is_none()
                        && !matches!(self.op(strip_use(self.f, s)), Op::Unary(UnOp::Neg, _))
                        && self.clipped_below(v)
                });
                if let (true, Some(s)) = (clipped, start) {
                    let proven = self.truncated_float(s);
                    let message =
                        "`{name}` iterates over `{text}`, and the loop tests it against 0";
                    return self.span_index(v, None, proven, message);
                }
                // `for x in x0.max(0)..x1.min(w)`: a span clipped in its
                // bounds runs over the extent its end is clipped to.
                if let (Some(s), false) = (start, inclusive) {
                    if let Some(fact) = self.clipped_bounds(v, s, end) {
                        return fact;
                    }
                }
                if start.is_some_and(|s| self.const_of(s).is_none_or(|c| c < 0.0)) {
                    return Fact::Unknown;
                }
                let extent = if inclusive {
                    // `0..=w - 1` covers the pixels; `0..=w` the w + 1 edges.
                    match self.op(end) {
                        Op::Binary(BinOp::Sub, e, one) if self.const_of(*one) == Some(1.0) => {
                            self.keys[*e]
                        }
                        _ => return Fact::Unknown,
                    }
                } else {
                    self.keys[end]
                };
                let pixel = if self.api_extents.contains(&extent) {
                    Pixelness::Proven
                } else {
                    Pixelness::Counter
                };
                let index = Index {
                    extent: Some(extent),
                    offset: Offset::Exact(0.0),
                    root: v,
                    float: false,
                    width: 1,
                    pixel,
                    evidence: vec![Evidence {
                        span: self.span(v),
                        message: "`{name}` iterates over `{text}` here".to_string(),
                    }],
                };
                Fact::Iterable {
                    elem: Box::new(Fact::Index(index)),
                    len: Some(extent),
                }
            }
            &Op::Next(it) => match &self.facts[it] {
                Fact::Iterable { elem, .. } => self.rooted(elem, v),
                _ => Fact::Unknown,
            },
            &Op::LambdaParam(n) => self.lambda_param(v, n),
            Op::Field(b, name) => match &self.facts[*b] {
                Fact::Tuple(parts) => {
                    let i = match name.as_str() {
                        "x" | "0" => 0,
                        "y" | "1" => 1,
                        "z" | "2" => 2,
                        _ => return Fact::Unknown,
                    };
                    parts
                        .get(i)
                        .map(|p| self.rooted(p, v))
                        .unwrap_or(Fact::Unknown)
                }
                // A component of a vector of samples is one sample.
                Fact::Random { lo, hi } if is_swizzle(name) => Fact::Random { lo: *lo, hi: *hi },
                Fact::Index(index) if index.width > 1 && is_swizzle(name) => Fact::Index(Index {
                    extent: None,
                    root: v,
                    width: name.len() as u8,
                    ..index.clone()
                }),
                _ => Fact::Unknown,
            },
            &Op::Cast(x) => self.converted(x, ty),
            &Op::Use(x) => self.facts[x].clone(),
            &Op::Unary(UnOp::Deref | UnOp::Ref, x) => self.facts[x].clone(),
            Op::Construct(parts) => {
                // A vector of samples is a sample; a tuple of them is two
                // samples, read back field by field.
                if ty.width >= 2 {
                    if let Some(r) = self.same_random(parts) {
                        return r;
                    }
                }
                if parts.len() >= 2 && parts.len() <= 4 {
                    Fact::Tuple(parts.iter().map(|p| self.facts[*p].clone()).collect())
                } else {
                    Fact::Unknown
                }
            }
            &Op::Binary(op, a, b) => self.binary(v, op, a, b),
            Op::Phi(ins) => self.phi(v, ins),
            Op::Call(callee, args) => self.call(v, callee, args, ty),
            _ => Fact::Unknown,
        }
    }

    /// An element fact given to a new value: labels point at it.
    fn rooted(&self, fact: &Fact, v: ValueId) -> Fact {
        match fact {
            Fact::Index(i) => Fact::Index(Index {
                root: v,
                ..i.clone()
            }),
            other => other.clone(),
        }
    }

    fn converted(&self, x: ValueId, ty: Ty) -> Fact {
        match &self.facts[x] {
            Fact::Index(i) => {
                let from = self.f.values[x].ty;
                if from.is_float() && !i.float {
                    return Fact::Unknown;
                }
                if i.float && ty.is_int() {
                    // Float back to integer: a different question.
                    return Fact::Unknown;
                }
                Fact::Index(Index {
                    float: i.float || ty.is_float(),
                    ..i.clone()
                })
            }
            Fact::Tuple(parts) if ty.is_float() => Fact::Tuple(
                parts
                    .iter()
                    .map(|p| match p {
                        Fact::Index(i) => Fact::Index(Index {
                            float: true,
                            ..i.clone()
                        }),
                        other => other.clone(),
                    })
                    .collect(),
            ),
            other => other.clone(),
        }
    }

    fn lambda_param(&mut self, v: ValueId, n: usize) -> Fact {
        let Some(&lambda) = self.lambda_of.get(&v) else {
            return Fact::Unknown;
        };
        let Some(&call) = self.users[lambda].first() else {
            return Fact::Unknown;
        };
        let Op::Call(callee, args) = self.op(call).clone() else {
            return Fact::Unknown;
        };
        let effect = match &callee {
            Callee::Method(m) => api::method_effect(m),
            Callee::Path(p) => api::path_effect(p),
            _ => None,
        };
        match effect {
            Some(Effect::Iter(Iter::Visit)) if n == 0 => match &self.facts[args[0]] {
                Fact::Iterable { elem, .. } => self.rooted(elem, v),
                _ => Fact::Unknown,
            },
            Some(Effect::FromFn) if n < 2 && args.len() == 3 => {
                let extent = self.keys[args[n]];
                Fact::Index(Index {
                    extent: Some(extent),
                    offset: Offset::Exact(0.0),
                    root: v,
                    float: false,
                    width: 1,
                    pixel: Pixelness::Proven,
                    evidence: vec![Evidence {
                        span: self.span(v),
                        message: format!(
                            "`{}` is a pixel coordinate `from_fn` passes, over this extent",
                            self.name(v)
                        ),
                    }],
                })
            }
            _ => Fact::Unknown,
        }
    }

    fn binary(&mut self, v: ValueId, op: BinOp, a: ValueId, b: ValueId) -> Fact {
        let fa = self.facts[a].clone();
        let fb = self.facts[b].clone();
        let ca = self.const_of(a);
        let cb = self.const_of(b);
        match op {
            BinOp::Add | BinOp::Sub => {
                // `wid.xy * 8u + lid.xy`: a tile's origin plus the index in it.
                if op == BinOp::Add {
                    for (x, fy) in [(a, &fb), (b, &fa)] {
                        if let (Some(origin), Fact::Index(j)) = (self.tile_origin(x), fy) {
                            if is_invocation_index(j) {
                                let mut evidence = origin.evidence;
                                evidence.extend(j.evidence.iter().cloned());
                                return Fact::Index(Index {
                                    root: v,
                                    evidence,
                                    ..j.clone()
                                });
                            }
                        }
                    }
                }
                let sign = if op == BinOp::Add { 1.0 } else { -1.0 };
                let offset_of = |f: &Fact, c: Option<f64>| -> Option<Offset> {
                    match (f, c) {
                        (_, Some(c)) => Some(Offset::Exact(c)),
                        (Fact::Random { lo, hi }, _) => Some(Offset::Random { lo: *lo, hi: *hi }),
                        _ => None,
                    }
                };
                match (&fa, &fb) {
                    (Fact::Index(i), _) => match offset_of(&fb, cb) {
                        Some(o) => {
                            let o = match o {
                                Offset::Exact(c) => Offset::Exact(sign * c),
                                Offset::Random { lo, hi } if sign > 0.0 => {
                                    Offset::Random { lo, hi }
                                }
                                Offset::Random { lo, hi } => Offset::Random { lo: -hi, hi: -lo },
                            };
                            match i.offset.combined(o) {
                                Some(offset) => Fact::Index(Index {
                                    offset,
                                    root: i.root,
                                    ..i.clone()
                                }),
                                None => Fact::Unknown,
                            }
                        }
                        None => Fact::Unknown,
                    },
                    (_, Fact::Index(i)) if op == BinOp::Add => match offset_of(&fa, ca) {
                        Some(o) => match i.offset.combined(o) {
                            Some(offset) => Fact::Index(Index {
                                offset,
                                ..i.clone()
                            }),
                            None => Fact::Unknown,
                        },
                        None => Fact::Unknown,
                    },
                    (Fact::Random { lo, hi }, _) if cb.is_some() => {
                        let c = sign * cb.unwrap_or(0.0);
                        Fact::Random {
                            lo: lo + c,
                            hi: hi + c,
                        }
                    }
                    // `-0.5 + rand()`, `0.5 - rand()`.
                    (_, Fact::Random { lo, hi }) if ca.is_some() => {
                        let c = ca.unwrap_or(0.0);
                        if op == BinOp::Add {
                            Fact::Random {
                                lo: c + lo,
                                hi: c + hi,
                            }
                        } else {
                            Fact::Random {
                                lo: c - hi,
                                hi: c - lo,
                            }
                        }
                    }
                    _ => Fact::Unknown,
                }
            }
            BinOp::Div => {
                if let (Some(k), Some(d)) = (self.unit_bits(a), cb) {
                    if d == (k as f64).exp2() {
                        return unit_sample(k);
                    }
                }
                if let (Fact::Random { lo, hi }, Some(d)) = (&fa, cb) {
                    if d != 0.0 {
                        return scaled_random(*lo, *hi, 1.0 / d);
                    }
                }
                if cb == Some(2.0) && !matches!(fa, Fact::Index(_)) {
                    return self.center(v, a);
                }
                if let Fact::Index(i) = &fa {
                    let b_key = self.keys[b];
                    let block = self.f.values[v].block;
                    let matches = self.extent_of_index_at(i, a, block) == Some(b_key)
                        || (i.extent.is_none() && self.api_extents.contains(&b_key));
                    if matches && i.float {
                        return Fact::Normalized {
                            index: i.clone(),
                            numerator: a,
                            divisor: self.span(b),
                            scaled: false,
                        };
                    }
                    if !i.float && self.f.values[v].ty.is_int() {
                        // `i / w`: the row of a row-major index.
                        return Fact::Index(Index {
                            extent: None,
                            root: v,
                            ..i.clone()
                        });
                    }
                    return Fact::Unknown;
                }
                // `x * src_w / dst_w`: the index scaled, over its extent.
                if let Op::Binary(BinOp::Mul, p, q) = self.op(a).clone() {
                    for (idx, other) in [(p, q), (q, p)] {
                        if let Fact::Index(i) = self.facts[idx].clone() {
                            let block = self.f.values[v].block;
                            // `2.0 * x / w`: a constant factor is no other grid.
                            let scaled = !(i.float && self.const_of(other).is_some());
                            let over_api = !scaled
                                && i.extent.is_none()
                                && self.api_extents.contains(&self.keys[b]);
                            if over_api
                                || self.extent_of_index_at(&i, idx, block) == Some(self.keys[b])
                            {
                                return Fact::Normalized {
                                    index: i,
                                    numerator: idx,
                                    divisor: self.span(b),
                                    scaled,
                                };
                            }
                        }
                    }
                }
                if !matches!(fb, Fact::Index(_)) {
                    return Fact::PerExtent {
                        extent: self.keys[b],
                        span: self.span(v),
                    };
                }
                Fact::Unknown
            }
            BinOp::Mul => {
                for (x, c) in [(a, cb), (b, ca)] {
                    if let (Some(k), Some(c)) = (self.unit_bits(x), c) {
                        if c == (-(k as f64)).exp2() {
                            return unit_sample(k);
                        }
                    }
                }
                for (f, c) in [(&fa, cb), (&fb, ca)] {
                    if let (Fact::Random { lo, hi }, Some(c)) = (f, c) {
                        return scaled_random(*lo, *hi, c);
                    }
                }
                if cb == Some(0.5) && !matches!(fa, Fact::Index(_)) {
                    return self.center(v, a);
                }
                for (x, y, fx, fy) in [(a, b, &fa, &fb), (b, a, &fb, &fa)] {
                    if let (Fact::Index(i), Fact::PerExtent { extent, span }) = (fx, fy) {
                        let block = self.f.values[v].block;
                        if i.float && self.extent_of_index_at(i, x, block) == Some(*extent) {
                            let scaled = !matches!(self.op(strip_use(self.f, y)), Op::Binary(BinOp::Div, n, _) if self.const_of(*n) == Some(1.0));
                            return Fact::Normalized {
                                index: i.clone(),
                                numerator: x,
                                divisor: *span,
                                scaled,
                            };
                        }
                    }
                }
                Fact::Unknown
            }
            BinOp::Rem => {
                if let Fact::Index(i) = &fa {
                    if self.f.values[v].ty.is_int() || !i.float {
                        let extent = self.keys[b];
                        let mut evidence = i.evidence.clone();
                        evidence.push(Evidence {
                            span: self.span(v),
                            message: "wrapped into a row here".to_string(),
                        });
                        return Fact::Index(Index {
                            extent: Some(extent),
                            root: v,
                            evidence,
                            ..i.clone()
                        });
                    }
                }
                Fact::Unknown
            }
            BinOp::BitAnd => {
                // `x & (size - 1)`: wrapped into a power-of-two extent `size`.
                if let (Fact::Index(i), Op::Binary(BinOp::Sub, e, one)) =
                    (&fa, self.op(strip_use(self.f, b)).clone())
                {
                    if !i.float && self.const_of(one) == Some(1.0) {
                        let mut evidence = i.evidence.clone();
                        evidence.push(Evidence {
                            span: self.span(v),
                            message: "wrapped with a mask here".to_string(),
                        });
                        return Fact::Index(Index {
                            extent: Some(self.keys[e]),
                            root: v,
                            evidence,
                            ..i.clone()
                        });
                    }
                }
                // `x & mask`: an index wrapped into a power-of-two tile.
                if let (Fact::Index(i), Some(m)) = (&fa, cb) {
                    if m >= 1.0 && (m + 1.0).log2().fract() == 0.0 {
                        return Fact::Index(Index {
                            extent: Some(self.interner.key(KeyNode::Const((m + 1.0).to_bits()))),
                            root: v,
                            ..i.clone()
                        });
                    }
                }
                Fact::Unknown
            }
            _ => Fact::Unknown,
        }
    }

    /// `v = e / 2`: the center of extent `e`, by component when `e` is a
    /// vector.
    fn center(&mut self, v: ValueId, e: ValueId) -> Fact {
        let built = strip_use(self.f, e);
        let parts = match self.op(built).clone() {
            Op::Construct(args) => args.iter().map(|a| self.keys[*a]).collect(),
            Op::Call(callee, args)
                if matches!(&callee, Callee::Path(p) if api::path_effect(p) == Some(Effect::VectorNew))
                    && args.len() >= 2 =>
            {
                args.iter().map(|a| self.keys[*a]).collect()
            }
            _ => {
                let width = self.f.values[e].ty.width;
                let k = self.keys[e];
                ["x", "y", "z", "w"]
                    .iter()
                    .take(if width >= 2 { width as usize } else { 0 })
                    .map(|axis| self.interner.key(KeyNode::Field(k, axis.to_string())))
                    .collect()
            }
        };
        Fact::Center {
            extent: self.keys[e],
            span: self.span(v),
            parts,
            // Only where the operand is spelled inside `E / 2` (not a WGSL
            // `let` shared with other uses).
            halved: (self.f.values[e].ty.is_float() && self.span(v).contains(self.span(e)))
                .then(|| self.span(e)),
        }
    }

    /// The parts of a vector are samples of one distribution: the vector
    /// is a sample of it, component by component.
    fn same_random(&self, parts: &[ValueId]) -> Option<Fact> {
        let first = self.facts[*parts.first()?].clone();
        let Fact::Random { .. } = first else {
            return None;
        };
        parts[1..]
            .iter()
            .all(|p| self.facts[*p] == first)
            .then_some(first)
    }

    /// `k` when `v` converts to float an unsigned integer of `k` bits
    /// (`f32(h)`, `f32(h >> 8u)`, `f32(h & 0xffffu)`, a vector of them):
    /// divided by `2^k`, a uniform sample in `[0, 1)` made of the bits.
    fn unit_bits(&self, v: ValueId) -> Option<u32> {
        match self.op(strip_use(self.f, v)) {
            Op::Cast(x) if self.f.values[v].ty.is_float() => self.int_bits(*x, 0),
            Op::Construct(parts) if parts.len() >= 2 => {
                let k = self.unit_bits(parts[0])?;
                parts[1..]
                    .iter()
                    .all(|p| self.unit_bits(*p) == Some(k))
                    .then_some(k)
            }
            _ => None,
        }
    }

    fn int_bits(&self, x: ValueId, depth: usize) -> Option<u32> {
        if depth > 4 || !self.f.values[x].ty.is_unsigned() {
            return None;
        }
        if matches!(self.facts[x], Fact::Index(_)) {
            return None;
        }
        match self.op(strip_use(self.f, x)) {
            Op::Binary(BinOp::Shr, a, c) => {
                let c = self.const_of(*c)?;
                let bits = self.int_bits(*a, depth + 1)?;
                (c >= 1.0 && c < bits as f64).then(|| bits - c as u32)
            }
            Op::Binary(BinOp::BitAnd, a, m) => {
                let m = self.const_of(*m)?;
                let k = (m + 1.0).log2();
                (k.fract() == 0.0 && (8.0..=32.0).contains(&k)).then(|| {
                    let k = k as u32;
                    self.int_bits(*a, depth + 1).map_or(k, |b| b.min(k))
                })
            }
            Op::Cast(_) => None,
            _ => Some(32),
        }
    }

    /// `wid.xy * 8u`: an invocation index times a whole tile size.
    fn tile_origin(&self, x: ValueId) -> Option<Index> {
        let Op::Binary(BinOp::Mul, p, q) = self.op(strip_use(self.f, x)) else {
            return None;
        };
        [(*p, *q), (*q, *p)]
            .into_iter()
            .find_map(|(i, k)| match &self.facts[i] {
                Fact::Index(index)
                    if is_invocation_index(index)
                        && self
                            .const_of(k)
                            .is_some_and(|c| c >= 1.0 && c.fract() == 0.0) =>
                {
                    Some(index.clone())
                }
                _ => None,
            })
    }

    /// `x0.max(0)..x1.min(w)` (the range `range`): the start clamped to at
    /// least 0, the end to at most `w`, a value that is no constant. An
    /// index over `w`; pixels when `w` is an image's or the clamped start
    /// a truncated float.
    fn clipped_bounds(&self, range: ValueId, start: ValueId, end: ValueId) -> Option<Fact> {
        let call = |v: ValueId, want: Effect| match self.op(strip_use(self.f, v)) {
            Op::Call(Callee::Method(m), args) if api::method_effect(m) == Some(want) => {
                match args.as_slice() {
                    [a, b] => Some((*a, *b)),
                    _ => None,
                }
            }
            _ => None,
        };
        let (lo, zero) = call(start, Effect::Max)?;
        let (_, extent) = call(end, Effect::Min)?;
        if self.const_of(zero) != Some(0.0) || self.const_of(extent).is_some() {
            return None;
        }
        let key = self.keys[extent];
        let proven = self.truncated_float(lo) || self.api_extents.contains(&key);
        let message = "`{name}` iterates over `{text}`, clipped to `0..` the extent";
        Some(self.span_index(range, Some(key), proven, message))
    }

    /// `x0 as i32`: a float truncated, the end of a continuous span that
    /// a loop rasterizes into pixels.
    fn truncated_float(&self, v: ValueId) -> bool {
        matches!(self.op(strip_use(self.f, v)), Op::Cast(y) if self.f.values[*y].ty.is_float())
    }

    /// The elements of the span loop `range`: an index from 0 over
    /// `extent` (`None`: the bound a dominating test gives it), pixels
    /// when `proven`.
    fn span_index(&self, range: ValueId, extent: Option<Key>, proven: bool, message: &str) -> Fact {
        Fact::Iterable {
            elem: Box::new(Fact::Index(Index {
                extent,
                offset: Offset::Exact(0.0),
                root: range,
                float: false,
                width: 1,
                pixel: if proven {
                    Pixelness::Proven
                } else {
                    Pixelness::Counter
                },
                evidence: vec![Evidence {
                    span: self.span(range),
                    message: message.to_string(),
                }],
            })),
            len: extent,
        }
    }

    /// The loop over the range `range` tests its variable against zero
    /// (`x < 0`, `x >= 0`, through conversions): the code clips it to the
    /// image from below.
    fn clipped_below(&self, range: ValueId) -> bool {
        let f = self.f;
        let strip = |mut x: ValueId| loop {
            match &f.values[x].op {
                Op::Use(y) | Op::Cast(y) => x = *y,
                _ => break x,
            }
        };
        let vars: Vec<ValueId> = (range..f.values.len())
            .filter(|&n| matches!(f.values[n].op, Op::Next(it) if strip_use(f, it) == range))
            .collect();
        if vars.is_empty() {
            return false;
        }
        f.values[range..].iter().any(|val| match &val.op {
            Op::Binary(op, l, r) if op.is_comparison() => {
                let (l, r) = (strip(*l), strip(*r));
                let zero = |x: ValueId| self.const_of(x) == Some(0.0);
                match op {
                    BinOp::Lt | BinOp::Ge => vars.contains(&l) && zero(r),
                    BinOp::Gt | BinOp::Le => vars.contains(&r) && zero(l),
                    _ => false,
                }
            }
            _ => false,
        })
    }

    /// The extent of index `i` (the value `v`) used in `block`: its own, or
    /// the bound a dominating branch tested it against.
    fn extent_of_index_at(&self, i: &Index, v: ValueId, block: BlockId) -> Option<Key> {
        if i.extent.is_some() {
            return i.extent;
        }
        // `(x + 1) / w` beside `x / w`, `x` tested against `w`: one grid.
        bound_in(&self.bounds, &self.idom, self.keys[v], block)
            .or_else(|| bound_in(&self.bounds, &self.idom, self.keys[i.root], block))
            .map(|b| b.bound)
    }

    fn phi(&mut self, v: ValueId, ins: &[(BlockId, ValueId)]) -> Fact {
        // `let mut x = 0; while … { …; x += 1 }`: a counter from 0 in steps of 1.
        if ins.len() == 2 {
            let (init, step) = (ins[0].1, ins[1].1);
            if let Op::Binary(BinOp::Add, p, one) = self.op(strip_use(self.f, step)) {
                let start = self.const_of(init);
                if strip_use(self.f, *p) == v
                    && self.const_of(*one) == Some(1.0)
                    && start.is_some_and(|s| s >= 0.0)
                {
                    return Fact::Index(Index {
                        extent: None,
                        offset: Offset::Exact(0.0),
                        root: v,
                        float: false,
                        width: 1,
                        pixel: Pixelness::Counter,
                        evidence: vec![Evidence {
                            span: self.span(step),
                            message: format!(
                                "`{}` counts up from {} here",
                                self.name(v),
                                start.unwrap_or(0.0)
                            ),
                        }],
                    });
                }
            }
        }
        let mut facts = ins
            .iter()
            .filter(|(_, x)| *x != v && *x < self.facts.len() && !self.undefined(*x));
        let Some((_, first)) = facts.next() else {
            return Fact::Unknown;
        };
        let f0 = self.facts[*first].clone();
        if facts.all(|(_, x)| *x < v && self.facts[*x] == f0) {
            f0
        } else {
            Fact::Unknown
        }
    }

    fn call(&mut self, v: ValueId, callee: &Callee, args: &[ValueId], ty: Ty) -> Fact {
        let effect = match callee {
            Callee::Method(m) => api::method_effect(m),
            Callee::Path(p) => api::path_effect(p),
            Callee::Local(f) => {
                return match self.summaries.get(*f).cloned().flatten() {
                    Some(Summary::Random { lo, hi }) => Fact::Random { lo, hi },
                    Some(Summary::Offset {
                        param,
                        offset,
                        float,
                    }) => match args.get(param).map(|a| self.facts[*a].clone()) {
                        Some(Fact::Index(i)) => match i.offset.combined(Offset::Exact(offset)) {
                            Some(o) => Fact::Index(Index {
                                offset: o,
                                float: i.float || float,
                                root: v,
                                ..i
                            }),
                            None => Fact::Unknown,
                        },
                        _ => Fact::Unknown,
                    },
                    None => Fact::Unknown,
                };
            }
            Callee::Dynamic => None,
        };
        let arg = |n: usize| args.get(n).copied();
        match effect {
            Some(Effect::Convert) => match arg(0) {
                Some(a) => self.converted(a, ty),
                None => Fact::Unknown,
            },
            Some(Effect::Unwrap) => match arg(0) {
                Some(a) => self.facts[a].clone(),
                None => Fact::Unknown,
            },
            Some(Effect::RandomUnit) => Fact::Random { lo: 0.0, hi: 1.0 },
            // A disk of a constant radius; any other has mean 0 too, which
            // the queries ask of the call itself.
            Some(Effect::RandomDisk) => match arg(0).and_then(|r| self.const_of(r)) {
                Some(r) if r > 0.0 => Fact::Random { lo: -r, hi: r },
                _ => Fact::Unknown,
            },
            Some(Effect::RandomRange) => {
                let range = if matches!(callee, Callee::Method(_)) {
                    arg(1)
                } else {
                    arg(0)
                };
                match range.map(|r| self.op(r).clone()) {
                    Some(Op::Range {
                        start: Some(s),
                        end: Some(e),
                        ..
                    }) => match (self.const_of(s), self.const_of(e)) {
                        (Some(lo), Some(hi)) => Fact::Random { lo, hi },
                        _ => Fact::Unknown,
                    },
                    _ => Fact::Unknown,
                }
            }
            Some(Effect::VectorNew) => {
                if let Some(r) = self.same_random(args) {
                    return r;
                }
                if (2..=4).contains(&args.len()) {
                    Fact::Tuple(args.iter().map(|a| self.facts[*a].clone()).collect())
                } else {
                    Fact::Unknown
                }
            }
            Some(Effect::Iter(kind)) => self.iterate(v, kind, args),
            _ => Fact::Unknown,
        }
    }

    fn iterate(&mut self, v: ValueId, kind: Iter, args: &[ValueId]) -> Fact {
        let Some(&recv) = args.first() else {
            return Fact::Unknown;
        };
        let recv_fact = self.facts[recv].clone();
        let (elem, len) = match &recv_fact {
            Fact::Iterable { elem, len } => ((**elem).clone(), *len),
            _ => (Fact::Unknown, None),
        };
        match kind {
            Iter::Same | Iter::Rev | Iter::StepBy => match recv_fact {
                Fact::Iterable { .. } => recv_fact,
                _ => Fact::Iterable {
                    elem: Box::new(Fact::Unknown),
                    len: None,
                },
            },
            Iter::Enumerate => {
                let pixel = if matches!(self.op(recv), Op::Call(Callee::Method(m), _) if m.starts_with("chunks") || m.starts_with("par_chunks") || m == "rows")
                    || len.is_some_and(|l| self.api_extents.contains(&l))
                {
                    Pixelness::Proven
                } else {
                    Pixelness::Counter
                };
                let index = Fact::Index(Index {
                    extent: len,
                    offset: Offset::Exact(0.0),
                    root: v,
                    float: false,
                    width: 1,
                    pixel,
                    evidence: vec![Evidence {
                        span: self.span(v),
                        message: "`{name}` counts the items of `{text}` here".to_string(),
                    }],
                });
                Fact::Iterable {
                    elem: Box::new(Fact::Tuple(vec![index, elem])),
                    len,
                }
            }
            Iter::EnumeratePixels => {
                let img = self.keys[recv];
                let made = match self.op(strip_use(self.f, recv)) {
                    Op::Call(Callee::Path(p), made)
                        if api::path_effect(p) == Some(Effect::NewImage) && made.len() == 2 =>
                    {
                        Some((self.keys[made[0]], self.keys[made[1]]))
                    }
                    _ => None,
                };
                let coord = |axis: &str, me: &mut Self| {
                    let k = match made {
                        Some((w, h)) => {
                            if axis == "width" {
                                w
                            } else {
                                h
                            }
                        }
                        None => me.interner.key(KeyNode::Method(img, axis.to_string())),
                    };
                    me.api_extents.insert(k);
                    Fact::Index(Index {
                        extent: Some(k),
                        offset: Offset::Exact(0.0),
                        root: v,
                        float: false,
                        width: 1,
                        pixel: Pixelness::Proven,
                        evidence: vec![Evidence {
                            span: me.span(v),
                            message: format!(
                                "the pixel {} coordinate from `{{text}}`",
                                if axis == "width" { "x" } else { "y" }
                            ),
                        }],
                    })
                };
                let x = coord("width", self);
                let y = coord("height", self);
                Fact::Iterable {
                    elem: Box::new(Fact::Tuple(vec![x, y, Fact::Unknown])),
                    len: None,
                }
            }
            Iter::Chunks => {
                let n = args.get(1).map(|a| self.keys[*a]);
                Fact::Iterable {
                    elem: Box::new(Fact::Iterable {
                        elem: Box::new(Fact::Unknown),
                        len: n,
                    }),
                    len: None,
                }
            }
            Iter::Visit => {
                let body = match args.get(1).map(|l| self.op(*l).clone()) {
                    Some(Op::Lambda(items)) => items.last().map(|b| self.facts[*b].clone()),
                    _ => None,
                };
                Fact::Iterable {
                    elem: Box::new(body.unwrap_or(Fact::Unknown)),
                    len,
                }
            }
        }
    }

    /// Every `value < bound` the branch ending block `b` establishes, in
    /// the successor where it holds (when `b` is its only predecessor).
    fn add_bounds(&mut self, b: BlockId) {
        let Terminator::Branch {
            cond,
            then,
            otherwise,
        } = self.f.blocks[b].terminator
        else {
            return;
        };
        for (target, holds) in [(then, true), (otherwise, false)] {
            if self.f.blocks[target].preds != [b] {
                continue;
            }
            let mut found = Vec::new();
            self.conditions(cond, holds, &mut found, 0);
            if !found.is_empty() {
                self.bounds.entry(target).or_default().extend(found);
            }
        }
    }

    fn conditions(&self, cond: ValueId, holds: bool, out: &mut Vec<Bound>, depth: usize) {
        if depth > 8 {
            return;
        }
        match self.op(cond) {
            Op::Unary(UnOp::Not, c) => self.conditions(*c, !holds, out, depth + 1),
            Op::Binary(BinOp::And, l, r) if holds => {
                self.conditions(*l, true, out, depth + 1);
                self.conditions(*r, true, out, depth + 1);
            }
            Op::Binary(BinOp::Or, l, r) if !holds => {
                self.conditions(*l, false, out, depth + 1);
                self.conditions(*r, false, out, depth + 1);
            }
            // `any(p >= dims)` is false: every component is below.
            Op::Call(Callee::Path(p), args)
                if args.len() == 1 && ((p == "any" && !holds) || (p == "all" && holds)) =>
            {
                self.conditions(args[0], holds, out, depth + 1);
            }
            // `(lo..hi).contains(&u)`: `u < hi`.
            Op::Call(Callee::Method(m), args) if m == "contains" && args.len() == 2 && holds => {
                if let Op::Range {
                    end: Some(end),
                    inclusive: false,
                    ..
                } = self.op(strip_use(self.f, args[0]))
                {
                    out.push(Bound {
                        value: self.keys[args[1]],
                        bound: self.keys[*end],
                        bound_value: *end,
                    });
                }
            }
            Op::Binary(op, l, r) if op.is_comparison() => {
                let op = if holds { *op } else { op.negated() };
                let (value, bound) = match op {
                    BinOp::Lt => (*l, *r),
                    BinOp::Gt => (*r, *l),
                    _ => return,
                };
                out.push(Bound {
                    value: self.keys[value],
                    bound: self.keys[bound],
                    bound_value: bound,
                });
            }
            _ => {}
        }
    }

    /// Keys of values a pixel read or write takes as coordinates. (A flat
    /// subscript `y * w + x` is no proof: tables are laid out that way too.)
    fn pixel_coordinates(&self) -> HashSet<Key> {
        let mut out = HashSet::default();
        for block in &self.f.blocks {
            for &v in &block.values {
                let Op::Call(callee, args) = self.op(v) else {
                    continue;
                };
                let effect = match callee {
                    Callee::Method(m) => api::method_effect(m),
                    Callee::Path(p) => api::path_effect(p),
                    _ => None,
                };
                if !matches!(effect, Some(Effect::Load | Effect::Store)) {
                    continue;
                }
                // `img.put_pixel(x, y, c)`: after the receiver; `textureLoad(t, p, 0)`.
                let coords = if matches!(callee, Callee::Method(_)) {
                    &args[1.min(args.len())..args.len().min(3)]
                } else {
                    &args[1.min(args.len())..args.len().min(2)]
                };
                for &c in coords {
                    out.insert(self.keys[c]);
                    let c = strip_use(self.f, c);
                    match self.op(c) {
                        Op::Construct(parts) => out.extend(parts.iter().map(|p| self.keys[*p])),
                        Op::Call(Callee::Path(p), parts)
                            if api::path_effect(p) == Some(Effect::VectorNew) =>
                        {
                            out.extend(parts.iter().map(|p| self.keys[*p]))
                        }
                        _ => {}
                    }
                }
            }
        }
        out
    }
}

/// The sample an unsigned integer of `bits` bits makes divided by
/// `2^bits`: in `[0, 1)`, except that above 24 bits the largest integers
/// round to `1.0` in `f32`.
fn unit_sample(bits: u32) -> Fact {
    Fact::Random {
        lo: 0.0,
        hi: if bits > 24 { 1.0 + f64::EPSILON } else { 1.0 },
    }
}

/// A sample in `[lo, hi)` times `c`.
fn scaled_random(lo: f64, hi: f64, c: f64) -> Fact {
    if c >= 0.0 {
        Fact::Random {
            lo: lo * c,
            hi: hi * c,
        }
    } else {
        Fact::Random {
            lo: hi * c,
            hi: lo * c,
        }
    }
}

/// An integer index of a shader invocation (no extent of its own yet).
fn is_invocation_index(i: &Index) -> bool {
    i.pixel == Pixelness::Proven && i.extent.is_none() && !i.float && i.offset == Offset::Exact(0.0)
}

/// The value a read of a local stands for.
/// `bbox.x()`, `bounds.min.x`, `rect.x0` where the box is what a library
/// method of [`api::is_float_bounds_method`] returned (through `?`,
/// `unwrap`, `ok_or`): the call that returned the box.
pub fn bounds_corner(f: &Function, v: ValueId) -> Option<ValueId> {
    let corner_of = |v: ValueId| match &f.values[strip_use(f, v)].op {
        Op::Call(Callee::Method(m), args) if args.len() == 1 && api::is_bounds_corner(m) => {
            Some(args[0])
        }
        Op::Field(base, c) if api::is_bounds_corner(c) => match &f.values[strip_use(f, *base)].op {
            Op::Field(inner, side) if matches!(side.as_str(), "min" | "max" | "origin") => {
                Some(*inner)
            }
            _ => Some(*base),
        },
        _ => None,
    };
    let mut b = corner_of(v)?;
    for _ in 0..8 {
        b = strip_use(f, b);
        match &f.values[b].op {
            Op::Opaque(parts) if parts.len() == 1 => b = parts[0],
            Op::Unary(UnOp::Ref | UnOp::Deref, x) => b = *x,
            Op::Call(Callee::Path(p), _) if api::is_float_bounds_path(p) => return Some(b),
            Op::Call(Callee::Method(m), args) if !args.is_empty() => {
                if f.library_box(b) {
                    return Some(b);
                }
                match m.as_str() {
                    "unwrap" | "expect" | "ok_or" | "ok_or_else" | "unwrap_or_default"
                    | "to_rect" | "to_non_zero_rect" => b = args[0],
                    _ => return None,
                }
            }
            _ => return None,
        }
    }
    None
}

pub fn strip_use(f: &Function, mut v: ValueId) -> ValueId {
    while let Op::Use(x) = f.values[v].op {
        v = x;
    }
    v
}

fn axis_method(field: &str) -> Option<&'static str> {
    match field {
        "0" | "x" => Some("width"),
        "1" | "y" => Some("height"),
        _ => None,
    }
}

fn is_swizzle(name: &str) -> bool {
    !name.is_empty() && name.len() <= 4 && name.chars().all(|c| matches!(c, 'x' | 'y' | 'z' | 'w'))
}

/// Immediate dominators (Cooper, Harvey and Kennedy, "A Simple, Fast
/// Dominance Algorithm"), over blocks in reverse post-order.
fn dominators(f: &Function, order: &[BlockId]) -> Vec<BlockId> {
    let n = f.blocks.len();
    let mut rpo_index = vec![usize::MAX; n];
    for (i, b) in order.iter().enumerate() {
        rpo_index[*b] = i;
    }
    const NONE: usize = usize::MAX;
    let mut idom = vec![NONE; n];
    if n == 0 {
        return idom;
    }
    idom[0] = 0;
    let mut changed = true;
    while changed {
        changed = false;
        for &b in order.iter().skip(1) {
            let mut new = NONE;
            for &p in &f.blocks[b].preds {
                if idom[p] == NONE {
                    continue;
                }
                new = if new == NONE {
                    p
                } else {
                    let (mut x, mut y) = (p, new);
                    while x != y {
                        while rpo_index[x] > rpo_index[y] {
                            x = idom[x];
                        }
                        while rpo_index[y] > rpo_index[x] {
                            y = idom[y];
                        }
                    }
                    x
                };
            }
            if new != NONE && idom[b] != new {
                idom[b] = new;
                changed = true;
            }
        }
    }
    for (b, d) in idom.iter_mut().enumerate() {
        if *d == NONE {
            *d = b;
        }
    }
    idom
}
