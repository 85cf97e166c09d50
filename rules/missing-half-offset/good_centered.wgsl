// Centered forms that already carry the half, fragment positions (already
// at pixel centers), integer vertex attributes, helpers called with
// something other than an invocation id, and periodic quantities.
struct Params {
    size: vec2<u32>,
    mouse: vec2<f32>,
}

@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(1) var noise: texture_2d<f32>;
@group(0) @binding(2) var samp: sampler;
@group(0) @binding(3) var<uniform> params: Params;

@compute @workgroup_size(8, 8)
fn shadertoy(@builtin(global_invocation_id) gid: vec3<u32>) {
    let res = vec2<f32>(textureDimensions(output));
    let p = vec2<f32>(gid.xy) + 0.5;
    let uv = (2.0 * p - res) / res.y;
    let m = (2.0 * params.mouse - res) / res.y;
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, m));
}

struct VsOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@fragment
fn fs_centered(in: VsOut) -> @location(0) vec4<f32> {
    let res = vec2<f32>(textureDimensions(noise));
    let uv = (2.0 * in.position.xy - res) / res.y;
    let st = (in.position.xy - res / 2.0) / res.y;
    return vec4<f32>(uv, st);
}

@vertex
fn vs_grid(@location(0) pos: vec2<i32>, @location(1) corner: vec2<u32>) -> VsOut {
    // Integer vertex attributes: grid corners, not pixel indices.
    var out: VsOut;
    let p = vec2<f32>(pos) / vec2<f32>(params.size);
    out.position = vec4<f32>(p * 2.0 - 1.0, 0.0, 1.0);
    out.uv = corner_uv(corner, params.size);
    return out;
}

fn corner_uv(c: vec2<u32>, size: vec2<u32>) -> vec2<f32> {
    return vec2<f32>(c) / vec2<f32>(size);
}

@compute @workgroup_size(8, 8)
fn blue_noise(@builtin(global_invocation_id) gid: vec3<u32>) {
    let size = textureDimensions(noise);
    let t = gid.xy & (size - 1u);
    let uv = (vec2<f32>(t) + 0.5) / vec2<f32>(size);
    let n = textureSampleLevel(noise, samp, uv, 0.0);
    textureStore(output, vec2<i32>(gid.xy), n);
}

@compute @workgroup_size(64)
fn ring(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    let angle = f32(gid.x) / f32(dims.x) * 6.2831853;
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(cos(angle), sin(angle), 0.0, 1.0));
}
