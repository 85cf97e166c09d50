use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Diagnostic, Level};

pub const RULE: Rule = Rule {
    id: "truncating-coordinate-cast",
    level: Level::Warning,
    fix: FixAvailability::Safe,
    docs: include_str!("../../rules/truncating-coordinate-cast/README.md"),
    check,
};

fn check(_ctx: &Context, _out: &mut Vec<Diagnostic>) {}
