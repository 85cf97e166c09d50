//! Building a [`Function`] in SSA form straight from structured syntax
//! (Braun et al., "Simple and Efficient Construction of Static Single
//! Assignment Form", CC 2013): a front end declares a [`Var`] per local,
//! [`Builder::def`]s it at every assignment and [`Builder::read`]s it at
//! every use; phis appear where control flow joins and are removed again
//! when trivial.

use crate::hash::HashMap;

use crate::ir::*;

/// A source-level local (a `let`, a parameter, a WGSL `var`), or one field
/// of a local aggregate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Var(pub usize);

pub struct Builder {
    f: Function,
    current: HashMap<(BlockId, Var), ValueId>,
    sealed: Vec<bool>,
    incomplete: HashMap<BlockId, Vec<(Var, ValueId)>>,
    var_types: Vec<(Ty, Option<String>)>,
    forward: Vec<Option<ValueId>>,
}

impl Builder {
    pub fn new(name: impl Into<String>, span: Span, stage: Option<Stage>) -> Self {
        let mut b = Builder {
            f: Function {
                name: name.into(),
                span,
                stage,
                params: Vec::new(),
                values: Vec::new(),
                blocks: Vec::new(),
                parent: None,
                method_targets: Vec::new(),
                permutations: Vec::new(),
                negative_elsewhere: Vec::new(),
                library_boxes: Vec::new(),
                declared_in: None,
            },
            current: HashMap::default(),
            sealed: Vec::new(),
            incomplete: HashMap::default(),
            var_types: Vec::new(),
            forward: Vec::new(),
        };
        let entry = b.new_block();
        b.seal(entry);
        b
    }

    pub fn function(&self) -> &Function {
        &self.f
    }

    /// The method call `call` calls the file's function `target`
    /// ([`Function::method_targets`]).
    pub fn resolve_method(&mut self, call: ValueId, target: FunctionId) {
        self.f.method_targets.push((call, target));
        self.f.method_targets.sort_unstable();
    }

    /// `v` reads a permutation table ([`Function::permutations`]).
    pub fn reads_permutation(&mut self, v: ValueId) {
        if let Err(i) = self.f.permutations.binary_search(&v) {
            self.f.permutations.insert(i, v);
        }
    }

    /// `v` calls a library's bounding-box method ([`Function::library_boxes`]).
    pub fn library_box(&mut self, v: ValueId) {
        if let Err(i) = self.f.library_boxes.binary_search(&v) {
            self.f.library_boxes.insert(i, v);
        }
    }

    /// The field read `v` can be negative by what another function of the
    /// crate writes to the field ([`Function::negative_elsewhere`]).
    pub fn negative_elsewhere(&mut self, v: ValueId, why: String) {
        if let Err(i) = self
            .f
            .negative_elsewhere
            .binary_search_by_key(&v, |(r, _)| *r)
        {
            self.f.negative_elsewhere.insert(i, (v, why));
        }
    }

    /// The function is a method of another file, declared at `at`
    /// ([`Function::declared_in`]).
    pub fn declared_in(&mut self, at: String) {
        self.f.declared_in = Some(at);
    }

    pub fn set_parent(&mut self, parent: FunctionId) {
        self.f.parent = Some(parent);
    }

    pub fn add_param(&mut self, param: Param) -> usize {
        self.f.params.push(param);
        self.f.params.len() - 1
    }

    pub fn new_var(&mut self, ty: Ty, name: Option<String>) -> Var {
        self.var_types.push((ty, name));
        Var(self.var_types.len() - 1)
    }

    pub fn var_ty(&self, v: Var) -> Ty {
        self.var_types[v.0].0
    }

    pub fn set_var_ty(&mut self, v: Var, ty: Ty) {
        self.var_types[v.0].0 = ty;
    }

    pub fn new_block(&mut self) -> BlockId {
        self.f.blocks.push(Block {
            values: Vec::new(),
            terminator: Terminator::Unreachable,
            preds: Vec::new(),
        });
        self.sealed.push(false);
        self.f.blocks.len() - 1
    }

    /// Appends a value to `block`.
    pub fn push(&mut self, block: BlockId, op: Op, ty: Ty, span: Span) -> ValueId {
        let id = self.f.values.len();
        self.f.values.push(Value {
            op,
            ty,
            span,
            block,
            name: None,
        });
        self.forward.push(None);
        self.f.blocks[block].values.push(id);
        id
    }

    pub fn value(&self, v: ValueId) -> &Value {
        &self.f.values[self.resolve(v)]
    }

    pub fn set_name(&mut self, v: ValueId, name: &str) {
        let v = self.resolve(v);
        if self.f.values[v].name.is_none() {
            self.f.values[v].name = Some(name.to_string());
        }
    }

    pub fn set_ty(&mut self, v: ValueId, ty: Ty) {
        let v = self.resolve(v);
        self.f.values[v].ty = ty;
    }

    /// Ends `block`; its successors learn their predecessor.
    pub fn terminate(&mut self, block: BlockId, t: Terminator) {
        if self.f.blocks[block].terminator != Terminator::Unreachable {
            return;
        }
        for s in t.successors() {
            self.f.blocks[s].preds.push(block);
        }
        self.f.blocks[block].terminator = t;
    }

    pub fn is_terminated(&self, block: BlockId) -> bool {
        self.f.blocks[block].terminator != Terminator::Unreachable
    }

    /// Every predecessor of `block` is known.
    pub fn seal(&mut self, block: BlockId) {
        if self.sealed[block] {
            return;
        }
        self.sealed[block] = true;
        for (var, phi) in self.incomplete.remove(&block).unwrap_or_default() {
            self.fill_phi(block, var, phi);
        }
    }

    pub fn def(&mut self, block: BlockId, var: Var, value: ValueId) {
        self.current.insert((block, var), value);
    }

    pub fn read(&mut self, block: BlockId, var: Var) -> ValueId {
        if let Some(v) = self.current.get(&(block, var)) {
            return self.resolve(*v);
        }
        let ty = self.var_types[var.0].0;
        let v = if !self.sealed[block] {
            let phi = self.push_phi(block, ty);
            self.incomplete.entry(block).or_default().push((var, phi));
            phi
        } else if self.f.blocks[block].preds.len() == 1 {
            let p = self.f.blocks[block].preds[0];
            self.read(p, var)
        } else if self.f.blocks[block].preds.is_empty() {
            self.push(block, Op::Undef, ty, Span::default())
        } else {
            let phi = self.push_phi(block, ty);
            self.def(block, var, phi);
            self.fill_phi(block, var, phi)
        };
        // The var's name, cloned only where the value has none yet.
        let r = self.resolve(v);
        if self.f.values[r].name.is_none() {
            self.f.values[r].name = self.var_types[var.0].1.clone();
        }
        self.def(block, var, v);
        v
    }

    fn push_phi(&mut self, block: BlockId, ty: Ty) -> ValueId {
        let id = self.f.values.len();
        self.f.values.push(Value {
            op: Op::Phi(Vec::new()),
            ty,
            span: Span::default(),
            block,
            name: None,
        });
        self.forward.push(None);
        self.f.blocks[block].values.insert(0, id);
        id
    }

    fn fill_phi(&mut self, block: BlockId, var: Var, phi: ValueId) -> ValueId {
        let preds = self.f.blocks[block].preds.clone();
        let mut ins = Vec::with_capacity(preds.len());
        for p in preds {
            let v = self.read(p, var);
            ins.push((p, v));
        }
        self.f.values[phi].op = Op::Phi(ins);
        self.try_remove_trivial(phi)
    }

    fn try_remove_trivial(&mut self, phi: ValueId) -> ValueId {
        let Op::Phi(ins) = &self.f.values[phi].op else {
            return phi;
        };
        let mut same = None;
        for (p, v) in ins {
            // A sealed block nothing jumps to (the code after a `return`)
            // contributes no value.
            if *p != Function::ENTRY && self.sealed[*p] && self.f.blocks[*p].preds.is_empty() {
                continue;
            }
            let v = self.resolve(*v);
            if Some(v) == same || v == phi {
                continue;
            }
            if same.is_some() {
                return phi;
            }
            same = Some(v);
        }
        let Some(same) = same else {
            return phi;
        };
        self.forward[phi] = Some(same);
        same
    }

    /// The value `v` stands for after trivial phis were removed.
    pub fn resolve(&self, mut v: ValueId) -> ValueId {
        while let Some(n) = self.forward[v] {
            v = n;
        }
        v
    }

    /// Seals what is left, removes trivial phis to a fixpoint and rewrites
    /// every operand to the value it stands for.
    pub fn finish(mut self) -> Function {
        for b in 0..self.f.blocks.len() {
            self.seal(b);
        }
        loop {
            let mut changed = false;
            for v in 0..self.f.values.len() {
                if self.forward[v].is_none()
                    && matches!(self.f.values[v].op, Op::Phi(_))
                    && self.try_remove_trivial(v) != v
                {
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
        let forward: Vec<ValueId> = (0..self.f.values.len()).map(|v| self.resolve(v)).collect();
        for value in &mut self.f.values {
            let r = |v: &mut ValueId| *v = forward[*v];
            match &mut value.op {
                Op::Phi(ins) => ins.iter_mut().for_each(|(_, v)| r(v)),
                Op::Unary(_, v) | Op::Cast(v) | Op::Field(v, _) | Op::Next(v) | Op::Use(v) => r(v),
                Op::Binary(_, a, b) | Op::Index(a, b) => {
                    r(a);
                    r(b)
                }
                Op::Construct(vs) | Op::Call(_, vs) | Op::Opaque(vs) | Op::Lambda(vs) => {
                    vs.iter_mut().for_each(r)
                }
                Op::Range { start, end, .. } => {
                    start.iter_mut().for_each(r);
                    end.iter_mut().for_each(r)
                }
                Op::Const(_) | Op::Param(_) | Op::Global(_) | Op::Undef | Op::LambdaParam(_) => {}
            }
        }
        for block in &mut self.f.blocks {
            block.values.retain(|v| forward[*v] == *v);
            match &mut block.terminator {
                Terminator::Branch { cond, .. } => *cond = forward[*cond],
                Terminator::Return(Some(v)) => *v = forward[*v],
                _ => {}
            }
        }
        // Names given to a removed phi belong to the value it stood for.
        for (v, &to) in forward.iter().enumerate() {
            if to != v {
                if let Some(n) = self.f.values[v].name.take() {
                    if self.f.values[to].name.is_none() {
                        self.f.values[to].name = Some(n);
                    }
                }
            }
        }
        self.f
    }
}
