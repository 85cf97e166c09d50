use crate::layout::Run;

// Test code builds runs above the top on purpose.
#[allow(dead_code)]
fn above(top: f32, scroll: f32) -> Run {
    Run {
        top: top - scroll,
        height: 20.0,
    }
}
