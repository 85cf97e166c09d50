// Compute shaders in Shadertoy's centered convention, helpers that get the
// invocation id as a parameter, and indices wrapped with a mask.
@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(1) var noise: texture_2d<f32>;
@group(0) @binding(2) var samp: sampler;

@compute @workgroup_size(8, 8)
fn shadertoy(@builtin(global_invocation_id) gid: vec3<u32>) {
    let res = vec2<f32>(textureDimensions(output));
    let p = (vec2<f32>(gid.xy) + 0.5);
    let uv = (2.0 * p - res) / res.y; //~ missing-half-offset
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}

@compute @workgroup_size(8, 8)
fn centered(@builtin(global_invocation_id) gid: vec3<u32>) {
    let res = vec2<f32>(textureDimensions(output));
    let uv = ((vec2<f32>(gid.xy) + 0.5) - res / 2.0) / res.y; //~ missing-half-offset
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}

fn shade(p: vec2<u32>, size: vec2<u32>) -> vec4<f32> {
    let uv = (vec2<f32>(p) + 0.5) / vec2<f32>(size); //~ missing-half-offset
    return vec4<f32>(uv, 0.0, 1.0);
}

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let size = textureDimensions(output);
    if (gid.x >= size.x || gid.y >= size.y) {
        return;
    }
    textureStore(output, vec2<i32>(gid.xy), shade(gid.xy, size));
}

@compute @workgroup_size(8, 8)
fn blue_noise(@builtin(global_invocation_id) gid: vec3<u32>) {
    let size = textureDimensions(noise);
    let t = gid.xy & (size - 1u);
    let uv = (vec2<f32>(t) + 0.5) / vec2<f32>(size); //~ missing-half-offset
    let n = textureSampleLevel(noise, samp, uv, 0.0);
    textureStore(output, vec2<i32>(gid.xy), n);
}

@compute @workgroup_size(8, 8)
fn tile_mask(@builtin(global_invocation_id) gid: vec3<u32>) {
    let t = gid.xy & vec2<u32>(63u);
    let uv = (vec2<f32>(t) + 0.5) / 64.0; //~ missing-half-offset
    let n = textureSampleLevel(noise, samp, uv, 0.0);
    textureStore(output, vec2<i32>(gid.xy), n);
}
