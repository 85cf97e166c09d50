//! Evidence helpers shared by rules.
