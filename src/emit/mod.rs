//! Emitters: the only code that knows output formats.
