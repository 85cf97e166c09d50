// Centered normalized-device coordinates from integer pixels, in
// Shadertoy's convention: `(2p - res) / res.y` and `(p - res / 2) / res.y`.
#![no_std]
use spirv_std::glam::{UVec3, Vec2, Vec4};
use spirv_std::spirv;

pub struct Consts {
    pub resolution: Vec2,
    pub width: u32,
}

pub fn shadertoy(img: &mut image::RgbImage) {
    let (w, h) = img.dimensions();
    let res = Vec2::new(w as f32, h as f32);
    for (x, y, px) in img.enumerate_pixels_mut() {
        let p = Vec2::new(x as f32, y as f32);
        let uv = (2.0 * p - res) / res.y; //~ missing-half-offset
        *px = image::Rgb([(uv.x * 255.0) as u8, (uv.y * 255.0) as u8, 0]);
    }
}

pub fn centered(img: &mut image::RgbImage) {
    let (w, h) = img.dimensions();
    let res = Vec2::new(w as f32, h as f32);
    for (x, y, px) in img.enumerate_pixels_mut() {
        let uv = (Vec2::new(x as f32, y as f32) - res / 2.0) / res.y; //~ missing-half-offset
        *px = image::Rgb([(uv.x * 255.0) as u8, (uv.y * 255.0) as u8, 0]);
    }
}

#[spirv(compute(threads(8, 8)))]
pub fn main_cs(
    #[spirv(global_invocation_id)] gid: UVec3,
    #[spirv(push_constant)] c: &Consts,
    #[spirv(storage_buffer, descriptor_set = 0, binding = 0)] out: &mut [Vec4],
) {
    let res = c.resolution;
    let p = gid.xy().as_vec2();
    let uv = (2.0 * p - res) / res.y; //~ missing-half-offset
    out[(gid.y * c.width + gid.x) as usize] = uv.extend(0.0).extend(1.0);
}
