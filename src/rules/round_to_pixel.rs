use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Diagnostic, Level};

pub const RULE: Rule = Rule {
    id: "round-to-pixel",
    level: Level::Warning,
    fix: FixAvailability::Sometimes,
    docs: include_str!("../../rules/round-to-pixel/README.md"),
    check,
};

fn check(_ctx: &Context, _out: &mut Vec<Diagnostic>) {}
