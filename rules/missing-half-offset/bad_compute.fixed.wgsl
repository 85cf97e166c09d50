// halfpixel-test: unsafe-fixes
// Compute shaders that turn an invocation id into UV or NDC.
struct Params {
    resolution: vec2<u32>,
    time: f32,
}

@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(1) var<uniform> params: Params;

@compute @workgroup_size(8, 8)
fn gradient(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    if (gid.x >= dims.x || gid.y >= dims.y) {
        return;
    }
    let uv = (vec2<f32>(gid.xy) + 0.5) / vec2<f32>(dims); //~ missing-half-offset
    let ndc_x = 2.0 * (f32(gid.x) + 0.5) / f32(dims.x) - 1.0; //~ missing-half-offset
    let ndc_y = 1.0 - 2.0 * ((f32(gid.y) + 0.5) / f32(dims.y)); //~ missing-half-offset
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, ndc_x, ndc_y));
}

@compute @workgroup_size(16, 16)
fn rays(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = params.resolution;
    let p = (vec2<f32>(id.xy) + 0.5) / vec2<f32>(size); //~ missing-half-offset
    let inv_w = 1.0 / f32(size.x);
    let u = (f32(id.x) + 0.5) * inv_w; //~ missing-half-offset
    textureStore(output, vec2<i32>(id.xy), vec4<f32>(p, u, 1.0));
}

@compute @workgroup_size(8, 8)
fn tiles(@builtin(workgroup_id) wid: vec3<u32>, @builtin(local_invocation_id) lid: vec3<u32>) {
    let dims = textureDimensions(output);
    let p = wid.xy * 8u + lid.xy;
    let uv = (vec2<f32>(p) + 0.5) / vec2<f32>(dims); //~ missing-half-offset
    textureStore(output, vec2<i32>(p), vec4<f32>(uv, 0.0, 1.0));
}

@group(0) @binding(2) var noise: texture_2d<f32>;
@group(0) @binding(3) var noise_sampler: sampler;

@compute @workgroup_size(8, 8)
fn dither(@builtin(global_invocation_id) gid: vec3<u32>) {
    let noise_size = textureDimensions(noise);
    let tile = gid.xy % noise_size;
    let noise_uv = (vec2<f32>(tile) + 0.5) / vec2<f32>(noise_size); //~ missing-half-offset
    let n = textureSampleLevel(noise, noise_sampler, noise_uv, 0.0);
    textureStore(output, vec2<i32>(gid.xy), n);
}
