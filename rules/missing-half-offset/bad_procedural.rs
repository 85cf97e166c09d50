// halfpixel-test: unsafe-fixes
// Procedural images: UVs of every pixel.
use image::{Rgb, RgbImage};

pub fn gradient(img: &mut RgbImage) {
    for (x, y, pixel) in img.enumerate_pixels_mut() {
        let u = x as f32 / img.width() as f32; //~ missing-half-offset
        let v = y as f32 * (1.0 / img.height() as f32); //~ missing-half-offset
        *pixel = Rgb([(u * 255.0) as u8, (v * 255.0) as u8, 0]);
    }
}

pub fn uv_rows(width: usize, height: usize) -> Vec<f32> {
    let inv_w = 1.0 / width as f32;
    (0..height)
        .flat_map(|_| (0..width).map(move |x| x as f32 * inv_w)) //~ missing-half-offset
        .collect()
}

pub fn uv_grid(size: glam::UVec2) -> Vec<glam::Vec2> {
    let mut uvs = Vec::new();
    for y in 0..size.y {
        for x in 0..size.x {
            let pixel = glam::UVec2::new(x, y);
            uvs.push(glam::Vec2::new(x as f32, y as f32) / size.as_vec2()); //~ missing-half-offset
            let _ = pixel;
        }
    }
    uvs
}

pub fn vignette(img: &RgbImage, width: u32, height: u32) -> Vec<f32> {
    let mut out = Vec::new();
    for (y, row) in img.rows().enumerate() {
        for (x, _pixel) in row.enumerate() {
            let u = x as f32 / width as f32; //~ missing-half-offset
            let v = y as f32 / height as f32; //~ missing-half-offset
            out.push((u - 0.5).hypot(v - 0.5));
        }
    }
    out
}

pub fn ramp_with_float_width(width: u32, out: &mut Vec<f32>) {
    let fw = width as f32;
    for x in 0..width {
        out.push(x as f32 / fw); //~ missing-half-offset
    }
}

pub fn shade_row(width: u32, aa: bool, jitter: f32) -> Vec<f32> {
    // `x + jitter` is a sample, not a far corner: `x / width` is no edge.
    let mut out = Vec::new();
    for x in 0..width {
        let u = if aa {
            (x as f32 + jitter) / width as f32
        } else {
            x as f32 / width as f32 //~ missing-half-offset
        };
        out.push(u);
    }
    out
}

// The hue is periodic; the alpha ramp across rows is not.
pub fn example(width: usize, height: usize) -> Vec<egui::ecolor::Hsva> {
    let mut out = Vec::new();
    for y in 0..height {
        for x in 0..width {
            let h = x as f32 / width as f32;
            let a = y as f32 / height as f32; //~ missing-half-offset
            out.push(egui::ecolor::Hsva { h, s: 1.0, v: 1.0, a });
        }
    }
    out
}
