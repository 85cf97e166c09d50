//! WGSL front end (naga). Not yet written.

use super::Lowered;
use crate::model::Model;
use crate::source::SourceFile;

pub fn lower(_source: &SourceFile) -> Lowered {
    Lowered {
        model: Model::default(),
        problems: Vec::new(),
        analysed: true,
    }
}
