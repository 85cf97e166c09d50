use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Diagnostic, Level};

pub const RULE: Rule = Rule {
    id: "unclamped-texel-index",
    level: Level::Warning,
    fix: FixAvailability::Unsafe,
    docs: include_str!("../../../../rules/unclamped-texel-index/README.md"),
    check,
};

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    let findings = halfpixel_flow::query::unclamped_texel_index(ctx.flow, ctx.facts);
    let language_at = |s| ctx.language_at(s);
    super::flow::extend_uncovered_in(out, RULE.id, RULE.level, findings, ctx.source, &language_at);
}
