// Positions in an unbounded space rounded by `+ 0.5` then truncation:
// right above -0.5 only; below it rounds toward zero (-0.7 + 0.5 = -0.2,
// truncated to 0, not -1), so 0 takes all of (-1.5, 0.5), twice its share.
use glam::{IVec3, Vec3};

pub fn quantize(vertices: &[[f32; 3]], factor: f32) -> Vec<IVec3> {
    let mut out = Vec::new();
    for v in vertices {
        let position = Vec3::from_slice(v);
        let quantized = (position * factor + 0.5).as_ivec3(); //~ truncating-coordinate-cast
        out.push(quantized);
    }
    out
}

pub fn snap(world_x: f32, grid: f32) -> i32 {
    (world_x / grid + 0.5) as i32 //~ truncating-coordinate-cast
}
