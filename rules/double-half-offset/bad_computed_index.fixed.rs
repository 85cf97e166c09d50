// Pixel indices computed from an index or a parameter are still pixel
// indices: whole pixels away (a tile's origin, a mirror) or a field of a
// pixel parameter. Centering them twice is a second offset.
use glam::UVec2;

pub fn tile_uvs(x0: u32, tile_w: u32, width: u32) -> Vec<f32> {
    let mut out = Vec::new();
    for x in 0..tile_w {
        let gx = x0 + x;
        let c = gx as f32 + 0.5;
        out.push((c + 0.5) / width as f32); //~ double-half-offset
    }
    out
}

pub fn mirrored(width: u32) -> Vec<f32> {
    let mut out = Vec::new();
    for x in 0..width {
        let mx = width - 1 - x;
        let c = mx as f32 + 0.5;
        out.push((c + 0.5) / width as f32); //~ double-half-offset
    }
    out
}

pub fn uv_of(pixel: UVec2, size: UVec2) -> f32 {
    let c = pixel.x as f32 + 0.5;
    (c + 0.5) / size.x as f32 //~ double-half-offset
}

pub struct Px {
    pub x: u32,
}

pub fn u_of(p: &Px, width: u32) -> f32 {
    let c = p.x as f32 + 0.5;
    (c + 0.5) / width as f32 //~ double-half-offset
}

pub fn v_of(p: (u32, u32), height: u32) -> f32 {
    let c = p.1 as f32 + 0.5;
    (c + 0.5) / height as f32 //~ double-half-offset
}
