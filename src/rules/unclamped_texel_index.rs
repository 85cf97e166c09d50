use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Diagnostic, Level};

pub const RULE: Rule = Rule {
    id: "unclamped-texel-index",
    level: Level::Warning,
    fix: FixAvailability::Unsafe,
    docs: include_str!("../../rules/unclamped-texel-index/README.md"),
    check,
};

fn check(_ctx: &Context, _out: &mut Vec<Diagnostic>) {}
