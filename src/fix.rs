//! Applying fixes: sorted, non-overlapping edits, repeated to a fixpoint.
