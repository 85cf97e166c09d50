// Look-alikes: centered indices, integer-center conventions, continuous
// positions, vertex grids, jitter, integer arithmetic and other extents.
use glam::Vec2;
use image::{GrayImage, Luma, RgbImage, Rgb};
use rand::Rng;

pub fn centered_fade(img: &mut RgbImage) {
    let (w, h) = img.dimensions();
    let center = Vec2::new(w as f32 / 2.0, h as f32 / 2.0);
    for (x, y, p) in img.enumerate_pixels_mut() {
        let d = Vec2::new(x as f32 + 0.5, y as f32 + 0.5).distance(center);
        *p = Rgb([d as u8, 0, 0]);
    }
}

pub fn integer_centers(img: &mut GrayImage) {
    let (w, h) = img.dimensions();
    let cx = (w - 1) as f32 / 2.0;
    let cy = (h - 1) as f32 / 2.0;
    for (x, y, p) in img.enumerate_pixels_mut() {
        let d = ((x as f32 - cx).powi(2) + (y as f32 - cy).powi(2)).sqrt();
        *p = Luma([d as u8]);
    }
}

pub fn cursor_offset(cursor: Vec2, w: u32) -> f32 {
    cursor.x - w as f32 / 2.0
}

pub fn vertex_grid(w: u32) -> Vec<f32> {
    let mut out = Vec::new();
    for x in 0..=w {
        out.push(x as f32 - w as f32 / 2.0);
    }
    out
}

pub fn jittered(img: &mut GrayImage, rng: &mut impl Rng) {
    let w = img.width();
    for (x, _y, p) in img.enumerate_pixels_mut() {
        let dx = x as f32 + rng.gen::<f32>() - w as f32 / 2.0;
        *p = Luma([dx.abs() as u8]);
    }
}

pub fn integer_math(img: &mut GrayImage) {
    let w = img.width();
    for (x, _y, p) in img.enumerate_pixels_mut() {
        let dx = x as i32 - (w / 2) as i32;
        *p = Luma([dx.unsigned_abs() as u8]);
    }
}

pub fn tile_center(img: &mut GrayImage, tile: u32) {
    for (x, _y, p) in img.enumerate_pixels_mut() {
        let dx = (x % tile) as f32 - tile as f32 / 3.0;
        *p = Luma([dx.abs() as u8]);
    }
}

pub fn normalized(img: &mut GrayImage) {
    let w = img.width();
    for (x, _y, p) in img.enumerate_pixels_mut() {
        let u = (x as f32 + 0.5 - w as f32 / 2.0) / w as f32;
        *p = Luma([(u * 255.0) as u8]);
    }
}

pub fn centered_after_difference(img: &mut GrayImage) {
    let (w, h) = img.dimensions();
    let cx = w as f32 / 2.0;
    for y in 0..h {
        for x in 0..w {
            // `x - cx + 0.5` is `(x + 0.5) - cx`: the pixel center.
            let dx = x as f32 - cx + 0.5;
            img.put_pixel(x, y, Luma([dx.abs() as u8]));
        }
    }
}
