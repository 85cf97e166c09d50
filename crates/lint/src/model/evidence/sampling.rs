//! Fragment positions.

use super::*;

impl<'a> Analysis<'a> {
    /// Does the value come from a fragment `@builtin(position)` (through
    /// fields, swizzles and lets)? Returns the binding.
    pub fn frag_position(&self, id: ExprId) -> Option<BindingId> {
        let mut id = self.strip(id);
        for _ in 0..MAX_DEPTH {
            match self.kind(id) {
                ExprKind::Field(base, _) => id = self.strip(*base),
                ExprKind::Var(b) => {
                    if self.binding(*b).origin == Origin::Builtin(Builtin::FragPosition) {
                        return Some(*b);
                    }
                    id = self.strip(self.let_init(*b)?);
                }
                _ => return None,
            }
        }
        None
    }
}
