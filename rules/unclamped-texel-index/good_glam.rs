// Look-alikes: glam lookups clamped to the last texel or wrapped, and
// scalar lookups behind a test that keeps the coordinate below 1.0.
use glam::{UVec2, Vec2};

pub fn clamped(data: &[f32], size: UVec2, uv: Vec2) -> f32 {
    let texel = (uv * size.as_vec2()).as_uvec2().min(size - 1);
    data[(texel.y * size.x + texel.x) as usize]
}

pub fn wrapped(data: &[f32], size: UVec2, uv: Vec2) -> f32 {
    let texel = (uv.fract() * size.as_vec2()).as_uvec2();
    data[(texel.y * size.x + texel.x) as usize]
}

pub fn early_return(tex: &[u32], width: usize, u: f32) -> Option<u32> {
    if u >= 1.0 {
        return None;
    }
    Some(tex[(u * width as f32) as usize])
}

pub fn inside_test(tex: &[u32], width: usize, u: f32) -> u32 {
    if u < 1.0 {
        tex[(u * width as f32) as usize]
    } else {
        tex[width - 1]
    }
}

pub fn clamped_scalar(tex: &[u32], width: usize, u: f32) -> u32 {
    tex[((u * width as f32) as usize).clamp(0, width - 1)]
}

pub fn index_tested(tex: &[u32], width: usize, u: f32) -> u32 {
    let x = (u * width as f32) as usize;
    if x < width {
        tex[x]
    } else {
        0
    }
}
