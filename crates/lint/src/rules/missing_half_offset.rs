use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Diagnostic, Level};

pub const RULE: Rule = Rule {
    id: "missing-half-offset",
    level: Level::Warning,
    fix: FixAvailability::Sometimes,
    docs: include_str!("../../../../rules/missing-half-offset/README.md"),
    check,
};

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    let names = ctx.names;
    let configured = halfpixel_flow::names::Configured {
        extents: names.extents.clone(),
        pixel_indices: names.pixel_indices.clone(),
    };
    let findings = halfpixel_flow::query::missing_half_offset(ctx.flow, ctx.facts, &configured);
    super::flow::extend_uncovered(out, RULE.id, RULE.level, findings, ctx.source);
}
