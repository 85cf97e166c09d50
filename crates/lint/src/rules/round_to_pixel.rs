use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Diagnostic, Level};

pub const RULE: Rule = Rule {
    id: "round-to-pixel",
    level: Level::Warning,
    fix: FixAvailability::Safe,
    docs: include_str!("../../../../rules/round-to-pixel/README.md"),
    check,
};

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    let findings = halfpixel_flow::query::round_to_pixel(ctx.flow, ctx.facts);
    let language_at = |s| ctx.language_at(s);
    super::flow::extend_uncovered_in(out, RULE.id, RULE.level, findings, ctx.source, &language_at);
}
