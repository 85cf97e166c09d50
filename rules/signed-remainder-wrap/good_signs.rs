// Look-alikes: wraps of values the code proves non-negative, WGSL-style
// `fract_gl`, `rem_euclid`, and fractions that are weights, not
// coordinates.
use glam::{Vec2, Vec3};

pub fn unsigned_texel(x: u32, texture: &[u8]) -> u8 {
    texture[(x as i32 % texture.len() as i32) as usize]
}

pub fn in_front(world: Vec3, camera: Vec3, img: &image::GrayImage) -> u8 {
    let rel = world - camera;
    if rel.x < 0.0 {
        return 0;
    }
    let tx = (rel.x * 4.0).floor() as i32 % img.width() as i32;
    img.get_pixel(tx as u32, 0).0[0]
}

pub fn symmetric(world_x: f32, origin_x: f32, texture: &[u8], width: usize) -> u8 {
    let u = (world_x - origin_x).abs().fract();
    texture[(u * width as f32) as usize]
}

pub fn euclid(world_x: f32, origin_x: f32, texture: &[u8], width: usize) -> u8 {
    let u = (world_x - origin_x).rem_euclid(1.0);
    texture[(u * width as f32) as usize]
}

pub fn distance_ring(p: Vec2, c: Vec2, rings: &[u8]) -> u8 {
    let r = (p.distance(c) * 4.0) as i32 % rings.len() as i32;
    rings[r as usize]
}

pub fn pixel_phase(img: &image::GrayImage, scale: f32) -> Vec<u8> {
    let mut out = Vec::new();
    for x in 0..img.width() {
        let u = ((x as f32 + 0.5) * scale).fract();
        out.push(img.get_pixel((u * img.width() as f32) as u32, 0).0[0]);
    }
    out
}

pub fn bilinear_weight(world_x: f32, origin_x: f32) -> f32 {
    // A weight, not a coordinate: nothing is indexed with it.
    let t = (world_x - origin_x).fract();
    1.0 - t
}

pub fn colour(world_x: f32, origin_x: f32) -> u8 {
    ((world_x - origin_x).fract().abs() * 255.0) as u8
}

pub fn after_sign_test(x: i32, dx: i32, cols: i32, grid: &[u8]) -> u8 {
    let nx = x + dx;
    if nx < 0 {
        return 0;
    }
    grid[(nx % cols) as usize]
}

pub struct Ligatures {
    pub match_length: usize,
    pub positions: [u32; 64],
}

impl Ligatures {
    pub fn last(&self) -> u32 {
        // `match_length` is unsigned: `- 1` cannot make the remainder negative.
        self.positions[(self.match_length - 1) % 64]
    }
}
