// Look-alikes: projected coordinates floored, projected positions rounded
// but kept as positions (a polyline, a snapped vertex), and sizes and
// counts rounded.
use glam::{IVec2, UVec2, Vec2};

pub fn splat_floor(buf: &mut [u32], width: usize, ndc_x: f32, color: u32) {
    let x = ((ndc_x + 1.0) * 0.5 * width as f32).floor() as usize;
    buf[x.min(width - 1)] = color;
}

pub fn to_screen(points: &[Vec2], size: UVec2) -> Vec<IVec2> {
    points
        .iter()
        .map(|p| ((*p * 0.5 + 0.5) * size.as_vec2()).round().as_ivec2())
        .collect()
}

pub fn snapped_vertex(ndc_x: f32, width: u32) -> f32 {
    ((ndc_x + 1.0) * 0.5 * width as f32).round()
}

pub fn half_count(items: usize) -> usize {
    (items as f32 * 0.5).round() as usize
}

pub fn columns_for(width: u32, column_width: f32) -> usize {
    (width as f32 / column_width).round() as usize
}

pub fn quantize(pixels: &mut [u8], colors: &[f32]) {
    for (p, c) in pixels.iter_mut().zip(colors) {
        *p = (c.clamp(0.0, 1.0) * 255.0).round() as u8;
    }
}
