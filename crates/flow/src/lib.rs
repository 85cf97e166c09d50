//! halfpixel's analysis core: a language-neutral IR with control flow
//! ([`ir`]), built in SSA form by the front ends through [`ssa::Builder`];
//! what library functions do in pixel terms ([`api`], one table); one
//! forward abstract interpretation that gives every value a pixel fact
//! ([`facts`], [`analysis`]); and the rules as queries over those facts
//! ([`query`]), each returning a typed fix plan that the caller spells in
//! the file's language.
//!
//! This crate depends on no parser: the front ends (syn, naga) live in the
//! `halfpixel` crate and only ever hand it [`ir::Function`]s.

pub mod analysis;
pub mod api;
pub mod dump;
pub mod facts;
pub mod hash;
pub mod interval;
pub mod ir;
pub mod names;
pub mod query;
pub mod ssa;
