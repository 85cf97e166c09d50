use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Diagnostic, Level};

pub const RULE: Rule = Rule {
    id: "corner-aligned-extent",
    level: Level::Warning,
    fix: FixAvailability::Unsafe,
    docs: include_str!("../../rules/corner-aligned-extent/README.md"),
    check,
};

fn check(_ctx: &Context, _out: &mut Vec<Diagnostic>) {}
