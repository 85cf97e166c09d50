// A denoiser that reuses the samples of random neighbours: a disk of
// offsets around the pixel index, truncated back to a pixel. The offsets
// have mean 0 but the index is the pixel's corner, so the neighbours picked
// lean half a pixel up and left. The pixel reaches the helpers as a
// parameter from the invocation id two calls up.
struct Frame {
    size: vec2<f32>,
    seed: u32,
}

@group(0) @binding(0) var history: texture_2d<f32>;
@group(0) @binding(1) var output: texture_storage_2d<rgba16float, write>;
@group(0) @binding(2) var<uniform> frame: Frame;

fn next_unit(state: ptr<function, u32>) -> f32 {
    *state = *state * 1664525u + 1013904223u;
    return f32(*state >> 8u) / 16777216.0;
}

// In [-1, 1) on each axis, mean 0.
fn square_offset(state: ptr<function, u32>) -> vec2<f32> {
    return vec2(next_unit(state), next_unit(state)) * 2.0 - 1.0;
}

fn pick_neighbour(pixel: vec2<u32>, state: ptr<function, u32>) -> vec2<u32> {
    var p = (vec2<f32>(pixel) + 0.5) + square_offset(state) * 4.0; //~ corner-centered-jitter
    p = clamp(p, vec2(0.0), frame.size - 1.0);
    return vec2<u32>(p);
}

fn pick_floored(pixel: vec2<u32>, state: ptr<function, u32>) -> vec2<i32> {
    let q = floor((vec2<f32>(pixel) + 0.5) + (vec2(next_unit(state), next_unit(state)) - 0.5) * 6.0); //~ corner-centered-jitter
    return vec2<i32>(q);
}

fn gather(pixel: vec2<u32>, state: ptr<function, u32>) -> vec4<f32> {
    var sum = vec4<f32>(0.0);
    for (var i = 0u; i < 4u; i++) {
        sum += textureLoad(history, pick_neighbour(pixel, state), 0);
        sum += textureLoad(history, pick_floored(pixel, state), 0);
    }
    return sum / 8.0;
}

@compute @workgroup_size(8, 8)
fn reuse(@builtin(global_invocation_id) gid: vec3<u32>) {
    var state = gid.x * 9781u + gid.y * 6271u + frame.seed;
    textureStore(output, gid.xy, gather(gid.xy, &state));
}
