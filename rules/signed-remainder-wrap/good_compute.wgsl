// Unsigned wraps, the hand-written Euclidean remainder, an extent added
// first, parity tests and guarded negatives stay silent.
struct Params {
    size: vec2<i32>,
    frame: u32,
}

@group(0) @binding(0) var input: texture_2d<f32>;
@group(0) @binding(1) var output: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(2) var<uniform> params: Params;

@compute @workgroup_size(8, 8)
fn unsigned_wrap(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(input);
    let right = (gid.x + 1u) % dims.x;
    let c = textureLoad(input, vec2<u32>(right, gid.y), 0);
    textureStore(output, vec2<i32>(gid.xy), c);
}

@compute @workgroup_size(8, 8)
fn euclid(@builtin(global_invocation_id) gid: vec3<u32>) {
    let w = i32(textureDimensions(input).x);
    let left = ((i32(gid.x) - 1) % w + w) % w;
    textureStore(output, vec2<i32>(gid.xy), textureLoad(input, vec2<i32>(left, 0), 0));
}

@compute @workgroup_size(8, 8)
fn extent_first(@builtin(global_invocation_id) gid: vec3<u32>) {
    let width = i32(textureDimensions(input).x);
    let left = (i32(gid.x) + width - 1) % width;
    textureStore(output, vec2<i32>(gid.xy), textureLoad(input, vec2<i32>(left, 0), 0));
}

@compute @workgroup_size(8, 8)
fn parity(@builtin(global_invocation_id) gid: vec3<u32>) {
    let p = vec2<i32>(gid.xy);
    let odd = (p.x + p.y) % 2;
    let stripe = (p.x - p.y) % 8 == 0;
    textureStore(output, p, vec4<f32>(f32(odd), f32(stripe), 0.0, 1.0));
}

@compute @workgroup_size(8, 8)
fn guarded(@builtin(global_invocation_id) gid: vec3<u32>) {
    let width = params.size.x;
    var tx = i32(gid.x) - 1;
    if (tx < 0) {
        tx += width;
    }
    let x = tx % width;
    textureStore(output, vec2<i32>(x, 0), vec4<f32>(1.0));
}

@compute @workgroup_size(64)
fn frame_cycle(@builtin(global_invocation_id) gid: vec3<u32>) {
    let phase = (params.frame + gid.x) % 60u;
    let t = f32(phase) / 60.0;
    textureStore(output, vec2<i32>(i32(gid.x), 0), vec4<f32>(t));
}

struct VertexOutput {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@fragment
fn fs_fract(in: VertexOutput) -> @location(0) vec4<f32> {
    let u = fract(in.uv.x * 4.0);
    let band = (in.uv.y * 10.0) % 2.0;
    return vec4<f32>(u, band, 0.0, 1.0);
}
