// Wraps of coordinates whose sign comes from elsewhere: a dot product, a
// camera-relative position, a scrolled offset. `%` and Rust's `fract()`
// keep the sign, so left of the origin the wrapped index is negative.
use glam::{Vec2, Vec3};

pub fn stripe_texel(p: Vec2, dir: Vec2, texture: &[u8], tex_w: usize) -> u8 {
    let t = (p.dot(dir) * 8.0).floor() as i32;
    let u = t.rem_euclid(tex_w as i32); //~ signed-remainder-wrap
    texture[u as usize]
}

pub fn ground_texel(world: Vec3, camera: Vec3, img: &image::GrayImage) -> u8 {
    // Truncated, then wrapped: both keep the sign.
    let rel = world - camera;
    let tx = ((rel.x * 4.0).floor() as i32).rem_euclid(img.width() as i32); //~ signed-remainder-wrap truncating-coordinate-cast
    let ty = ((rel.z * 4.0).floor() as i32).rem_euclid(img.height() as i32); //~ signed-remainder-wrap truncating-coordinate-cast
    img.get_pixel(tx as u32, ty as u32).0[0]
}

pub fn wrapped_u(world_x: f32, origin_x: f32, texture: &[u8], width: usize) -> u8 {
    // Rust's `fract` is `x - x.trunc()`: -0.25 stays -0.25.
    let u = (world_x - origin_x).rem_euclid(1.0); //~ signed-remainder-wrap
    texture[(u * width as f32) as usize]
}

pub fn scroll_texel(texture: &[u8], width: usize, x: usize, speed: f32, t: f32) -> u8 {
    let mut offset = x as f32;
    offset -= speed * t;
    let u = (offset / width as f32).rem_euclid(1.0); //~ signed-remainder-wrap
    texture[(u * width as f32) as usize]
}

pub fn neighbour(grid: &[u8], cols: usize, x: usize, dx: i32) -> u8 {
    for k in -1..=1 {
        let nx = (x as i32 + dx.signum() * k).rem_euclid(cols as i32); //~ signed-remainder-wrap
        if grid[nx as usize] != 0 {
            return grid[nx as usize];
        }
    }
    0
}
