// `+ 0.5` then truncation of values that are not positions in an unbounded
// space, or cannot go below zero: colours, sizes, counts, screen positions
// left to round-to-pixel.
use glam::Vec3;

pub fn to_byte(c: f32) -> i32 {
    (c * 255.0 + 0.5) as i32
}

pub fn scaled_len(len: f32, scale: f32) -> i32 {
    (len * scale + 0.5) as i32
}

pub fn scaled_size(size: f32, scale: f32) -> i32 {
    (size * scale + 0.5) as i32
}

pub fn width_of(left: f32, right: f32) -> i32 {
    ((right - left) + 0.5) as i32
}

pub fn distance_bin(position: Vec3, bin: f32) -> i32 {
    (position.length() / bin + 0.5) as i32
}

pub fn clamped(position: f32) -> i32 {
    (position.max(0.0) + 0.5) as i32
}

pub fn floored(world_x: f32) -> i32 {
    (world_x + 0.5).floor() as i32
}

pub fn unsigned(world_x: f32) -> u32 {
    (world_x + 0.5) as u32
}
