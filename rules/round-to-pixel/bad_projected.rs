// Projected coordinates rounded to pixels: a point in normalized device
// coordinates mapped to the viewport `[0, w]` lies in pixel `floor(p)`.
use glam::{IVec2, UVec2, Vec2};

pub fn splat_point(buf: &mut [u32], width: usize, height: usize, ndc: [f32; 2], color: u32) {
    let x = ((ndc[0] + 1.0) * 0.5 * width as f32).round() as usize; //~ round-to-pixel
    let y = ((1.0 - ndc[1]) * 0.5 * height as f32).round() as usize; //~ round-to-pixel
    if x < width && y < height {
        buf[y * width + x] = color;
    }
}

pub fn plot(buf: &mut [u8], width: usize, height: usize, ndc_x: f32, ndc_y: f32) {
    let px = (ndc_x * 0.5 + 0.5) * width as f32;
    let py = (ndc_y * 0.5 + 0.5) * height as f32;
    let ix = (px + 0.5) as usize; //~ round-to-pixel
    let iy = (py + 0.5) as usize; //~ round-to-pixel
    buf[iy.min(height - 1) * width + ix.min(width - 1)] = 255;
}

pub fn mark(img: &mut image::GrayImage, size: UVec2, clip: Vec2) {
    let screen = (clip * 0.5 + 0.5) * size.as_vec2();
    let p: IVec2 = screen.round().as_ivec2(); //~ round-to-pixel
    if p.x >= 0 && p.y >= 0 && p.x < size.x as i32 && p.y < size.y as i32 {
        img.put_pixel(p.x as u32, p.y as u32, image::Luma([255]));
    }
}
