use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Diagnostic, Level};

pub const RULE: Rule = Rule {
    id: "truncating-coordinate-cast",
    level: Level::Warning,
    fix: FixAvailability::Safe,
    docs: include_str!("../../../../rules/truncating-coordinate-cast/README.md"),
    check,
};

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    let findings = halfpixel_flow::query::truncating_coordinate_cast(ctx.flow, ctx.facts);
    let language_at = |s| ctx.language_at(s);
    super::flow::extend_uncovered_in(out, RULE.id, RULE.level, findings, ctx.source, &language_at);
}
