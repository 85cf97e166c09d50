use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Diagnostic, Level};

pub const RULE: Rule = Rule {
    id: "double-half-offset",
    level: Level::Warning,
    fix: FixAvailability::Safe,
    docs: include_str!("../../rules/double-half-offset/README.md"),
    check,
};

fn check(_ctx: &Context, _out: &mut Vec<Diagnostic>) {}
