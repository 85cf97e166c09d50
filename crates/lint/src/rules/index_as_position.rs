use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Diagnostic, Level};

pub const RULE: Rule = Rule {
    id: "index-as-position",
    level: Level::Warning,
    fix: FixAvailability::Sometimes,
    docs: include_str!("../../../../rules/index-as-position/README.md"),
    check,
};

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    let findings = halfpixel_flow::query::index_as_position(ctx.flow, ctx.facts);
    super::flow::extend_uncovered(out, RULE.id, RULE.level, findings, ctx.source);
}
