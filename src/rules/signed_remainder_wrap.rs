use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Diagnostic, Level};

pub const RULE: Rule = Rule {
    id: "signed-remainder-wrap",
    level: Level::Warning,
    fix: FixAvailability::Safe,
    docs: include_str!("../../rules/signed-remainder-wrap/README.md"),
    check,
};

fn check(_ctx: &Context, _out: &mut Vec<Diagnostic>) {}
