// One half-pixel offset, in the places it belongs.
#![no_std]
use spirv_std::glam::{UVec3, Vec2, Vec4};
use spirv_std::spirv;

#[spirv(fragment)]
pub fn plain_fs(#[spirv(frag_coord)] frag_coord: Vec4, output: &mut Vec4) {
    // Already centered: used as is.
    let uv = frag_coord.xy() / Vec2::new(800.0, 600.0);
    // Back to the integer pixel coordinate.
    let texel = frag_coord.xy() - 0.5;
    let cell = frag_coord.xy().floor();
    // Depth is not a pixel coordinate.
    let depth = frag_coord.z + 0.5;
    *output = Vec4::new(uv.x, texel.y + cell.x, depth, 1.0);
}

#[spirv(compute(threads(8, 8)))]
pub fn blit_cs(#[spirv(global_invocation_id)] gid: UVec3, #[spirv(push_constant)] size: &Vec2) {
    // An invocation id is an integer index: the one offset is right.
    let uv = (gid.truncate().as_vec2() + 0.5) / *size;
    let _ = uv;
}

pub fn uvs(width: u32, height: u32) -> Vec<(f32, f32)> {
    let mut out = Vec::new();
    for y in 0..height {
        for x in 0..width {
            let u = (x as f32 + 0.5) / width as f32;
            let v = (y as f32 + 0.5) / height as f32;
            out.push((u, v));
        }
    }
    out
}

pub fn coverage(width: u32, edge: f32) -> Vec<f32> {
    // The two edges of a pixel around its center.
    (0..width)
        .map(|x| {
            let c = x as f32 + 0.5;
            let left = c - 0.5;
            let right = c + 0.5;
            (right.min(edge) - left.min(edge)).max(0.0)
        })
        .collect()
}

pub fn jittered(width: u32, jitter: f32) -> Vec<f32> {
    (0..width)
        .map(|x| {
            let c = x as f32 + 0.5;
            (c + 0.5 * jitter) / width as f32
        })
        .collect()
}

pub fn rtiow_v4(image_width: u32, upper_left: f64, du: f64, dv: f64) -> Vec<f64> {
    let pixel00_loc = upper_left + 0.5 * (du + dv);
    (0..image_width)
        .map(|i| pixel00_loc + (i as f64 * du))
        .collect()
}

pub fn rtiow_v3(image_width: u32, lower_left: f64, horizontal: f64) -> Vec<f64> {
    (0..image_width)
        .map(|i| lower_left + (i as f64 + 0.5) / image_width as f64 * horizontal)
        .collect()
}

pub fn snapped(rect_x: f32) -> f32 {
    // A rectangle edge moved onto a pixel center for crisp 1px lines.
    rect_x.floor() + 0.5
}

pub fn shadowed_edges(width: u32, height: u32) -> Vec<f32> {
    let mut out = Vec::new();
    for y in 0..height {
        for x in 0..width {
            // The row's `c` has both its edges: the twin is on this `c`.
            let c = x as f32 + 0.5;
            let c = c + y as f32 * width as f32;
            let top = c - 0.5;
            let bottom = c + 0.5;
            out.push(bottom - top);
        }
    }
    out
}

fn edge(i: u32) -> f32 {
    i as f32
}

pub fn helper_edges(width: u32) -> Vec<f32> {
    (0..width).map(|x| (edge(x) + 0.5) / width as f32).collect()
}

fn to_uv_edge(c: f32, width: u32) -> f32 {
    (c + 0.5) / width as f32
}

pub fn caller_edges(width: u32) -> Vec<f32> {
    (0..width).map(|x| to_uv_edge(x as f32, width)).collect()
}
