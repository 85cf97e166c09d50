// Look-alikes: the same conversions of values the code proves
// non-negative (unsigned, `max(0.0)`, returned early when negative, `abs`,
// a length, a pixel index), floored first, clamped after, or colours.
use glam::{Vec2, Vec3};

pub fn unsigned_stripe(x: u32, stripes: &[u8]) -> u8 {
    let t = (x as f32 * 0.5) as i32;
    stripes[t.rem_euclid(stripes.len() as i32) as usize]
}

pub fn clamped_stripe(p: Vec3, axis: Vec3, stripes: &[u8]) -> u8 {
    let t = (p.dot(axis).max(0.0) * 8.0) as i32;
    stripes[t.rem_euclid(stripes.len() as i32) as usize]
}

pub fn in_front_only(world: Vec3, camera: Vec3, img: &image::GrayImage) -> u8 {
    let rel = world - camera;
    if rel.x < 0.0 || rel.z < 0.0 {
        return 0;
    }
    let tx = ((rel.x * 4.0) as i32).rem_euclid(img.width() as i32);
    let ty = ((rel.z * 4.0) as i32).rem_euclid(img.height() as i32);
    img.get_pixel(tx as u32, ty as u32).0[0]
}

pub fn symmetric(world_x: f32, origin_x: f32, map: &[u8]) -> u8 {
    let c = libm::truncf((world_x - origin_x).abs() / 32.0) as i32;
    map[c.rem_euclid(map.len() as i32) as usize]
}

pub fn ring(p: Vec2, center: Vec2, rings: &[u8]) -> u8 {
    let r = ((p - center).length() * 4.0) as i32;
    rings[(r % rings.len() as i32) as usize]
}

pub fn squared(p: Vec2, table: &[u8]) -> u8 {
    let k = (p.dot(p) * 0.25) as i32;
    table[(k & 255) as usize]
}

pub fn resample(src: &[u8], src_w: usize, dst_w: usize) -> Vec<u8> {
    let scale = src_w as f32 / dst_w as f32;
    (0..dst_w)
        .map(|x| {
            let sx = ((x as f32 + 0.5) * scale) as i32;
            src[sx.rem_euclid(src_w as i32) as usize]
        })
        .collect()
}

pub fn floored(p: Vec3, axis: Vec3, stripes: &[u8]) -> u8 {
    let t = (p.dot(axis) * 8.0).floor() as i32;
    stripes[t.rem_euclid(stripes.len() as i32) as usize]
}

pub fn clamped_after(p: Vec3, axis: Vec3, ramp: &[u8]) -> u8 {
    let t = (p.dot(axis) * 8.0) as i32;
    ramp[t.clamp(0, ramp.len() as i32 - 1) as usize]
}

pub fn toon_band(normal: Vec3, light: Vec3) -> i32 {
    // A shading band, not a coordinate: nothing is indexed with it.
    (normal.dot(light) * 4.0) as i32 % 4
}

pub fn shade(normal: Vec3, light: Vec3) -> u8 {
    let s = (normal.dot(light) * 255.0) as i32;
    s.max(0) as u8
}

pub fn span_in_cells(min: Vec2, max: Vec2, cell: f32) -> i32 {
    ((max.x - min.x) / cell) as i32
}
