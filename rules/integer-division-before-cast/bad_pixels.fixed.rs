// Per-pixel shading through image's enumerate_pixels, closures over ranges,
// integer pixel parameters and glam vectors.
use glam::{UVec2, Vec2};
use image::{Rgba, RgbaImage};

pub fn vignette(img: &mut RgbaImage) {
    let (w, h) = img.dimensions();
    for (x, y, pixel) in img.enumerate_pixels_mut() {
        let fx = (x as f32 + 0.5) / w as f32 - 0.5; //~ integer-division-before-cast
        let fy = (y as f32 + 0.5) / h as f32 - 0.5; //~ integer-division-before-cast
        let d = (fx * fx + fy * fy).sqrt();
        *pixel = Rgba([(255.0 * (1.0 - d)) as u8, 0, 0, 255]);
    }
}

pub fn row_of_us(width: u32) -> Vec<f32> {
    (0..width).map(|x| (x as f32 + 0.5) / width as f32).collect() //~ integer-division-before-cast
}

pub fn shade(x: u32, y: u32, width: u32, height: u32) -> [f32; 2] {
    let col = x;
    let s = (col / width) as f32; //~ integer-division-before-cast
    [s, (y / height) as f32] //~ integer-division-before-cast
}

pub fn uv_of(pixel: UVec2, size: UVec2) -> Vec2 {
    (pixel / size).as_vec2() //~ integer-division-before-cast
}
