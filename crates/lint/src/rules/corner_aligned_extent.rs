use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Diagnostic, Level};

pub const RULE: Rule = Rule {
    id: "corner-aligned-extent",
    level: Level::Warning,
    fix: FixAvailability::Unsafe,
    docs: include_str!("../../../../rules/corner-aligned-extent/README.md"),
    check,
};

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    let findings = halfpixel_flow::query::corner_aligned_extent(ctx.flow, ctx.facts);
    super::flow::extend_uncovered(out, RULE.id, RULE.level, findings, ctx.source);
}
