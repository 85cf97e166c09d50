// Look-alikes: texel indices clamped with `min`, `clamp`, a bounds check,
// a wrap, a checked accessor, a coordinate wrapped beforehand, or scaled by
// `w - 1`; and scaled values that are not indices.
use image::{Rgb, RgbImage};

pub fn sample_min(texels: &[u32], width: usize, height: usize, u: f32, v: f32) -> u32 {
    let x = ((u * width as f32) as usize).min(width - 1);
    let y = ((v * height as f32) as usize).min(height - 1);
    texels[y * width + x]
}

pub fn sample_clamp(img: &RgbImage, uv: [f32; 2]) -> Rgb<u8> {
    let x = ((uv[0] * img.width() as f32) as u32).clamp(0, img.width() - 1);
    let y = ((uv[1] * img.height() as f32) as u32).clamp(0, img.height() - 1);
    *img.get_pixel(x, y)
}

pub fn sample_guarded(data: &[u8], width: usize, height: usize, u: f64, v: f64) -> u8 {
    let mut i = (u * width as f64) as usize;
    let mut j = (v * height as f64) as usize;
    if i >= width {
        i = width - 1;
    }
    if j >= height {
        j = height - 1;
    }
    data[j * width + i]
}

pub fn sample_repeat(texels: &[u32], width: usize, u: f32) -> u32 {
    let u = u.fract();
    texels[(u * width as f32) as usize]
}

pub fn sample_wrap(texels: &[u32], width: usize, u: f32) -> u32 {
    texels[(u * width as f32) as usize % width]
}

pub fn sample_checked(texels: &[u32], width: usize, u: f32) -> Option<u32> {
    texels.get((u * width as f32) as usize).copied()
}

pub fn sample_corner(texels: &[u32], width: usize, u: f32) -> u32 {
    texels[(u * (width - 1) as f32) as usize]
}

pub fn scaled_size(width: u32, scale: f32) -> u32 {
    (scale * width as f32) as u32
}

pub fn sample_edge_guard(tex: &[u8], w: usize, u: f32) -> u8 {
    let x = (u * w as f32) as usize;
    if x < w {
        tex[x]
    } else {
        0
    }
}

pub fn progress_bar(progress: f32, bar_width: usize) -> String {
    let filled = (progress * bar_width as f32) as usize;
    "#".repeat(filled)
}

pub fn sample_shrunk(texels: &[u32], width: usize, u: f32) -> u32 {
    let u = u.clamp(0.0, 0.9999);
    texels[(u * width as f32) as usize]
}

pub struct Heightmap {
    pub size: usize,
    pub heights: Vec<f32>,
}

impl Heightmap {
    /// `size + 1` vertices a row: `i == size` is the last vertex.
    pub fn vertex_height(&self, u: f32, v: f32) -> f32 {
        let i = (u.clamp(0.0, 1.0) * self.size as f32) as usize;
        let j = (v.clamp(0.0, 1.0) * self.size as f32) as usize;
        self.heights[j * (self.size + 1) + i]
    }
}

pub fn guarded_lookup(tex: &[u32], width: usize, u: f32) -> Option<u32> {
    // `u < 1.0` here, so `u * width < width`.
    if !(0.0..1.0).contains(&u) {
        return None;
    }
    Some(tex[(u * width as f32) as usize])
}
