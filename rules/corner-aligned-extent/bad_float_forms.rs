// halfpixel-test: unsafe-fixes
// Software rasteriser and procedural images: corner-aligned UVs in several spellings.
use glam::{UVec2, Vec2};

pub fn shade(width: u32, height: u32, pixels: &mut [u32]) {
    for y in 0..height {
        for x in 0..width {
            let u = x as f32 / (width as f32 - 1.0); //~ corner-aligned-extent
            let v = y as f32 * (1.0 / (height - 1) as f32); //~ corner-aligned-extent
            pixels[(y * width + x) as usize] = pack(u, v);
        }
    }
}

pub fn ndc(w: usize, h: usize) -> Vec<(f32, f32)> {
    let wm1 = w - 1;
    let hm1 = h - 1;
    let mut out = Vec::new();
    for py in 0..h {
        for px in 0..w {
            let nx = 2.0 * px as f32 / wm1 as f32 - 1.0; //~ corner-aligned-extent
            let ny = 1.0 - 2.0 * (py as f32 / hm1 as f32); //~ corner-aligned-extent
            out.push((nx, ny));
        }
    }
    out
}

pub fn uv_grid(size: UVec2) -> Vec<Vec2> {
    let mut uvs = Vec::new();
    for y in 0..size.y {
        for x in 0..size.x {
            let p = Vec2::new(x as f32, y as f32);
            let uv = p / Vec2::new((size.x - 1) as f32, (size.y - 1) as f32); //~ corner-aligned-extent
            uvs.push(uv);
        }
    }
    uvs
}

pub fn plasma(img: &mut image::RgbImage) {
    let (w, h) = img.dimensions();
    let inv_w = 1.0 / (w - 1) as f32;
    for (x, y, px) in img.enumerate_pixels_mut() {
        let fx = x as f32 * inv_w; //~ corner-aligned-extent
        let t = (fx * 6.28).sin() * 0.5 + 0.5;
        *px = image::Rgb([(t * 255.0) as u8, 0, y as u8]);
    }
}
