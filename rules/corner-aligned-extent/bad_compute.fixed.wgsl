// halfpixel-test: unsafe-fixes
// Compute shaders that map the first and last pixel centers onto the
// edges: the image is stretched by `w / (w - 1)`.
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
    let u = (f32(gid.x) + 0.5) / f32(dims.x); //~ corner-aligned-extent
    let v = (f32(gid.y) + 0.5) / f32(dims.y); //~ corner-aligned-extent
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(u, v, 0.0, 1.0));
}

@compute @workgroup_size(8, 8)
fn uv_vector(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    let uv = (vec2<f32>(gid.xy) + 0.5) / vec2<f32>(dims); //~ corner-aligned-extent
    let st = (vec2<f32>(gid.xy) + 0.5) / vec2<f32>(dims); //~ corner-aligned-extent
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, st));
}

@compute @workgroup_size(16, 16)
fn rays(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = params.resolution;
    let ndc_x = 2.0 * (f32(id.x) + 0.5) / f32(size.x) - 1.0; //~ corner-aligned-extent
    let ndc_y = 1.0 - 2.0 * (f32(id.y) + 0.5) / f32(params.resolution.y); //~ corner-aligned-extent
    textureStore(output, vec2<i32>(id.xy), vec4<f32>(ndc_x, ndc_y, 0.0, 1.0));
}

@compute @workgroup_size(8, 8)
fn tiles(@builtin(workgroup_id) wid: vec3<u32>, @builtin(local_invocation_id) lid: vec3<u32>) {
    let dims = vec2<f32>(textureDimensions(output));
    let p = wid.xy * 8u + lid.xy;
    let uv = (vec2<f32>(p) + 0.5) / dims; //~ corner-aligned-extent
    textureStore(output, vec2<i32>(p), vec4<f32>(uv, 0.0, 1.0));
}
