// Centered forms with the half, fragment positions (already centered),
// continuous positions, and a row's top edge.
#![no_std]
use spirv_std::glam::{UVec3, Vec2, Vec4};
use spirv_std::spirv;

pub struct Consts {
    pub resolution: Vec2,
    pub width: u32,
}

#[spirv(fragment)]
pub fn main_fs(#[spirv(frag_coord)] frag_coord: Vec4, #[spirv(push_constant)] c: &Consts, output: &mut Vec4) {
    let res = c.resolution;
    let uv = (2.0 * frag_coord.xy() - res) / res.y;
    *output = uv.extend(0.0).extend(1.0);
}

#[spirv(compute(threads(8, 8)))]
pub fn main_cs(
    #[spirv(global_invocation_id)] gid: UVec3,
    #[spirv(push_constant)] c: &Consts,
    #[spirv(storage_buffer, descriptor_set = 0, binding = 0)] out: &mut [Vec4],
) {
    let res = c.resolution;
    let p = gid.xy().as_vec2() + 0.5;
    let uv = (2.0 * p - res) / res.y;
    out[(gid.y * c.width + gid.x) as usize] = uv.extend(0.0).extend(1.0);
}

pub fn cursor(mouse: Vec2, res: Vec2) -> Vec2 {
    (2.0 * mouse - res) / res.y
}

pub fn centered(img: &mut image::RgbImage) {
    let (w, h) = img.dimensions();
    let res = Vec2::new(w as f32, h as f32);
    for (x, y, px) in img.enumerate_pixels_mut() {
        let p = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
        let uv = (p - res / 2.0) / res.y;
        *px = image::Rgb([(uv.x * 255.0) as u8, (uv.y * 255.0) as u8, 0]);
    }
}

pub fn row_tops(height: u32, total: f32) -> Vec<f32> {
    // The top edge of each row: an edge, no half.
    let mut tops = Vec::new();
    for y in 0..height {
        let top = y as f32 * total / height as f32;
        tops.push(top);
    }
    tops
}

pub fn row_top(y: u32, total: f32, height: u32) -> f32 {
    y as f32 * total / height as f32
}
