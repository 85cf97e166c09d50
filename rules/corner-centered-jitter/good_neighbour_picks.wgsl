// Neighbour picks around the pixel center, rounded, by whole-pixel
// offsets, with an offset in [0, 1) (already centered), or around a value
// nothing proves is a pixel.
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

fn square_offset(state: ptr<function, u32>) -> vec2<f32> {
    return vec2(next_unit(state), next_unit(state)) * 2.0 - 1.0;
}

fn centered(pixel: vec2<u32>, state: ptr<function, u32>) -> vec2<u32> {
    var p = vec2<f32>(pixel) + 0.5 + square_offset(state) * 4.0;
    p = clamp(p, vec2(0.0), frame.size - 1.0);
    return vec2<u32>(p);
}

fn rounded(pixel: vec2<u32>, state: ptr<function, u32>) -> vec2<u32> {
    let p = round(vec2<f32>(pixel) + square_offset(state) * 4.0);
    return vec2<u32>(clamp(p, vec2(0.0), frame.size - 1.0));
}

fn whole(pixel: vec2<u32>, state: ptr<function, u32>) -> vec2<u32> {
    let step = vec2<i32>(square_offset(state) * 2.0);
    return vec2<u32>(max(vec2<i32>(pixel) + step, vec2(0)));
}

fn unit(pixel: vec2<u32>, state: ptr<function, u32>) -> vec2<u32> {
    let p = vec2<f32>(pixel) + vec2(next_unit(state), next_unit(state));
    return vec2<u32>(p);
}

fn gather(pixel: vec2<u32>, state: ptr<function, u32>) -> vec4<f32> {
    var sum = textureLoad(history, centered(pixel, state), 0);
    sum += textureLoad(history, rounded(pixel, state), 0);
    sum += textureLoad(history, whole(pixel, state), 0);
    sum += textureLoad(history, unit(pixel, state), 0);
    return sum;
}

// A probe's position in world units, not a pixel.
fn probe_cell(probe: vec2<f32>, state: ptr<function, u32>) -> vec2<i32> {
    return vec2<i32>(probe + square_offset(state));
}

@compute @workgroup_size(8, 8)
fn reuse(@builtin(global_invocation_id) gid: vec3<u32>) {
    var state = gid.x * 9781u + gid.y * 6271u + frame.seed;
    let cell = probe_cell(vec2<f32>(frame.size * 0.5), &state);
    textureStore(output, gid.xy, gather(gid.xy, &state) + vec4<f32>(vec2<f32>(cell), 0.0, 0.0));
}
