//! WGSL front end (naga).

mod lower;

use super::Lowered;
use crate::model::Model;
use crate::source::SourceFile;
use crate::Problem;

pub fn lower(source: &SourceFile) -> Lowered {
    let text = &source.text;
    match naga::front::wgsl::parse_str(text) {
        Ok(module) => {
            let mut validator = naga::valid::Validator::new(
                naga::valid::ValidationFlags::all(),
                naga::valid::Capabilities::all(),
            );
            let info = validator.validate(&module).ok();
            Lowered {
                model: Model {
                    functions: lower::lower_module(&module, info.as_ref(), text, text.len()),
                },
                problems: Vec::new(),
                analysed: true,
            }
        }
        Err(e) => Lowered {
            model: Model::default(),
            problems: vec![Problem {
                message: e.message().to_string(),
                span: None,
            }],
            analysed: false,
        },
    }
}
