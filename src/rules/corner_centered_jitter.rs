use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Diagnostic, Level};

pub const RULE: Rule = Rule {
    id: "corner-centered-jitter",
    level: Level::Warning,
    fix: FixAvailability::Safe,
    docs: include_str!("../../rules/corner-centered-jitter/README.md"),
    check,
};

fn check(_ctx: &Context, _out: &mut Vec<Diagnostic>) {}
