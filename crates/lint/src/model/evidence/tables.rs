//! Indexes of one function's structure, each built once on first use, so
//! that questions asked per candidate (which `let` holds this value, does
//! this subtree read that binding, what did an earlier walk find) cost a
//! lookup instead of a scan of the function. Without them a function of a
//! few thousand `let`s takes seconds.

use super::{BindingId, ExprId, ExprKind, Function, Origin};
use std::cell::{OnceCell, RefCell};
use std::collections::HashMap;

/// Where [`super::Analysis::unknown_term_at`] stands: `(expression, depth, via)`.
pub(super) type TermWalk = (ExprId, usize, Option<BindingId>);

#[derive(Default)]
pub(super) struct Tables {
    lets_by_init: OnceCell<HashMap<ExprId, Vec<BindingId>>>,
    tree: OnceCell<Option<Tree>>,
    /// Answers of [`super::Analysis::unknown_term_at`].
    pub(super) unknown_terms: RefCell<HashMap<TermWalk, Option<ExprId>>>,
    product_roots: OnceCell<Option<Vec<ExprId>>>,
}

impl Tables {
    /// The `let` bindings of each initializer, in declaration order.
    pub(super) fn lets_by_init(&self, f: &Function) -> &HashMap<ExprId, Vec<BindingId>> {
        self.lets_by_init.get_or_init(|| {
            let mut map: HashMap<ExprId, Vec<BindingId>> = HashMap::new();
            for (b, binding) in f.bindings.iter().enumerate() {
                if let Origin::Let { init: Some(init) } = binding.origin {
                    map.entry(init).or_default().push(b);
                }
            }
            map
        })
    }

    /// [`super::Analysis::product_root`] of every expression, computed from
    /// the top down (a parent comes after its children, so its root is
    /// known when a child asks; walking up from each factor of a long
    /// product instead is quadratic). `None` when some parent link points
    /// backwards.
    pub(super) fn product_roots(&self, a: &super::Analysis) -> Option<&[ExprId]> {
        self.product_roots
            .get_or_init(|| {
                let f = a.f;
                let n = f.exprs.len();
                if !f.ids().all(|id| f.parent(id).is_none_or(|p| p > id)) {
                    return None;
                }
                let mut root_of: Vec<ExprId> = (0..n).collect();
                for id in (0..n).rev() {
                    if let Some(p) = f.parent(id).filter(|&p| a.continues_product(p)) {
                        root_of[id] = root_of[p];
                    }
                }
                Some(root_of)
            })
            .as_deref()
    }

    /// The function's expressions as a forest, when every expression is
    /// the child of at most one other (the front ends build it so; `None`
    /// sends the questions back to walking the children).
    pub(super) fn tree(&self, f: &Function) -> Option<&Tree> {
        self.tree.get_or_init(|| Tree::new(f)).as_ref()
    }
}

/// Pre-order positions: the subtree of `e` is the positions
/// `pre[e] .. pre[e] + size[e]`.
pub(super) struct Tree {
    pre: Vec<u32>,
    size: Vec<u32>,
    /// The pre-order positions of the `Var` expressions reading each
    /// binding, ascending.
    reads: Vec<Vec<u32>>,
}

impl Tree {
    fn new(f: &Function) -> Option<Tree> {
        let n = f.exprs.len();
        let children: Vec<Vec<ExprId>> = f.ids().map(|id| f.children(id)).collect();
        let mut has_parent = vec![false; n];
        for (id, kids) in children.iter().enumerate() {
            for &c in kids {
                // Children come before their parent, once.
                if c >= id || std::mem::replace(&mut has_parent[c], true) {
                    return None;
                }
            }
        }
        let mut size = vec![1u32; n];
        for (id, kids) in children.iter().enumerate() {
            size[id] += kids.iter().map(|&c| size[c]).sum::<u32>();
        }
        let mut pre = vec![0u32; n];
        let mut next = 0u32;
        let mut stack = Vec::new();
        for root in (0..n).filter(|&id| !has_parent[id]) {
            stack.push(root);
            while let Some(e) = stack.pop() {
                pre[e] = next;
                next += 1;
                stack.extend(children[e].iter().rev());
            }
        }
        let mut reads = vec![Vec::new(); f.bindings.len()];
        for (id, e) in f.exprs.iter().enumerate() {
            if let ExprKind::Var(b) = e.kind {
                if let Some(r) = reads.get_mut(b) {
                    r.push(pre[id]);
                }
            }
        }
        for r in &mut reads {
            r.sort_unstable();
        }
        Some(Tree { pre, size, reads })
    }

    pub(super) fn range(&self, id: ExprId) -> std::ops::Range<u32> {
        self.pre[id]..self.pre[id] + self.size[id]
    }

    /// Does the subtree of `id` read `b`?
    pub(super) fn reads(&self, id: ExprId, b: BindingId) -> bool {
        let Some(reads) = self.reads.get(b) else {
            return false;
        };
        first_in(reads, self.range(id)).is_some()
    }
}

/// The first of the ascending `positions` inside `range`.
fn first_in(positions: &[u32], range: std::ops::Range<u32>) -> Option<u32> {
    let i = positions.partition_point(|&p| p < range.start);
    positions.get(i).copied().filter(|&p| p < range.end)
}

#[cfg(test)]
mod tests {
    use super::super::Analysis;
    use crate::source::{Language, SourceFile};

    /// Every Rust function of the corpus is a forest, and the indexes
    /// answer what walking it answers.
    #[test]
    fn the_indexes_agree_with_the_walks_on_the_corpus() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../rules");
        let mut functions = 0;
        let mut forests = 0;
        for entry in walkdir::WalkDir::new(root)
            .into_iter()
            .filter_map(Result::ok)
        {
            let path = entry.path();
            let Some(language) = Language::from_path(path) else {
                continue;
            };
            let text = std::fs::read_to_string(path).expect("a corpus file");
            let source = SourceFile::new(path, language, text);
            let model = crate::lower(&source, &crate::frontend::wgsl::ShaderLibrary::new()).model;
            for f in &model.functions {
                functions += 1;
                let a = Analysis::new(f, &source);
                for id in f.ids() {
                    assert_eq!(a.product_root(id), a.climb_product(id));
                }
                // WGSL functions share expressions (naga's arena is a
                // graph); they keep walking.
                let Some(tree) = a.tables.tree(f) else {
                    assert_eq!(f.language, Language::Wgsl, "{}: {}", path.display(), f.name);
                    continue;
                };
                forests += 1;
                for id in f.ids() {
                    for b in 0..f.bindings.len() {
                        let walked = a.reads_any(id, |v, _| v == b);
                        assert_eq!(tree.reads(id, b), walked, "{}: {}", path.display(), f.name);
                    }
                    let lets: Vec<_> = (0..f.bindings.len())
                        .filter(|&b| {
                            matches!(f.bindings[b].origin,
                                super::Origin::Let { init: Some(i) } if i == id)
                        })
                        .collect();
                    assert_eq!(a.lets_initialized_with(id), lets.as_slice());
                }
            }
        }
        assert!(
            functions > 100 && forests * 2 > functions,
            "{forests} forests of {functions} functions"
        );
    }
}
