// A flat invocation index split into row and column: the integer division is the point.
struct Params { width: u32, height: u32 }
@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var<storage, read_write> data: array<f32>;
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let x = gid.x % params.width;
    let row = f32(gid.x / params.width);
    data[gid.x] = row + f32(x);
}
