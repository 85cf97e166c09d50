//! Front ends: source text → [`Model`]. A front end never fails: what it
//! cannot read becomes a [`Problem`], and the rest is still lowered.

pub mod rust;
pub mod wgsl;

use crate::model::Model;
use crate::Problem;

pub struct Lowered {
    pub model: Model,
    pub problems: Vec<Problem>,
    /// False when nothing of the file could be read.
    pub analysed: bool,
    /// Shader modules that parsed but that naga's validator rejects (the
    /// file is still analysed, with types from naga's typifier). A fix must
    /// not add to them.
    pub invalid_shaders: usize,
}
