// rust-gpu fragment shaders: `frag_coord` is already at pixel centers.
#![no_std]
use spirv_std::glam::{vec2, Vec2, Vec4};
use spirv_std::spirv;

pub struct Constants {
    pub width: f32,
    pub height: f32,
}

#[spirv(fragment)]
pub fn main_fs(
    #[spirv(frag_coord)] frag_coord: Vec4,
    #[spirv(push_constant)] constants: &Constants,
    output: &mut Vec4,
) {
    let resolution = vec2(constants.width, constants.height);
    let uv = frag_coord.xy() / resolution; //~ double-half-offset
    *output = uv.extend(0.0).extend(1.0);
}

#[spirv(fragment)]
pub fn checker_fs(#[spirv(frag_coord)] in_frag_coord: Vec4, output: &mut Vec4) {
    let px = in_frag_coord.x; //~ double-half-offset
    let py = in_frag_coord.y; //~ double-half-offset
    let c = ((px / 8.0) as u32 + (py / 8.0) as u32) & 1;
    *output = Vec4::splat(c as f32);
}

#[spirv(fragment)]
pub fn texel_fs(
    #[spirv(frag_coord)] frag_coord: Vec4,
    #[spirv(push_constant)] constants: &Constants,
    output: &mut Vec4,
) {
    let p = frag_coord.xy();
    let size = vec2(constants.width, constants.height);
    let st = p / size; //~ double-half-offset
    let st2 = p / size; //~ double-half-offset
    *output = st.extend(st2.x).extend(1.0);
}
