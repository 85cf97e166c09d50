// Half a pixel from a center as the pixel's edge: a bound of a test, a
// clip or a clamp, in a compute and a fragment shader.
@group(0) @binding(0) var<storage, read_write> cover: array<f32>;
@group(0) @binding(1) var<uniform> edge: vec2<f32>;

@compute @workgroup_size(8, 8)
fn inside(@builtin(global_invocation_id) gid: vec3<u32>) {
    let c = vec2<f32>(gid.xy) + 0.5;
    if (all(edge < c + 0.5)) {
        cover[gid.x] = 1.0;
    }
}

@fragment
fn clipped(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    // The fragment's right edge, clipped by the shape's edge.
    let right = min(pos.x + 0.5, edge.x);
    let left = floor(pos.x);
    return vec4<f32>(max(right - left, 0.0));
}

@fragment
fn clamped(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let x = clamp(edge.x, floor(pos.x), pos.x + 0.5);
    return vec4<f32>(x - floor(pos.x));
}
