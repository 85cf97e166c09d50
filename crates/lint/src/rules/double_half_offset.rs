use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Diagnostic, Level};

pub const RULE: Rule = Rule {
    id: "double-half-offset",
    level: Level::Warning,
    fix: FixAvailability::Safe,
    docs: include_str!("../../../../rules/double-half-offset/README.md"),
    check,
};

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    let findings = halfpixel_flow::query::double_half_offset(ctx.flow, ctx.facts);
    super::flow::extend_uncovered_in(out, RULE.id, RULE.level, findings, ctx.source, &|s| {
        ctx.language_at(s)
    });
}
