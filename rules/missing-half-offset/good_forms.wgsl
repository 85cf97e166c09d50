// The same extents with the half, and texel steps that are deltas.
struct View {
    viewport: vec4<f32>,
}

@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(1) var input: texture_2d<f32>;
@group(0) @binding(2) var samp: sampler;
@group(0) @binding(3) var<uniform> view: View;

@compute @workgroup_size(8, 8)
fn texel_size(@builtin(global_invocation_id) gid: vec3<u32>) {
    let size = textureDimensions(output);
    let texel = 1.0 / vec2<f32>(size);
    let uv = (vec2<f32>(gid.xy) + 0.5) * texel;
    let right = textureSampleLevel(input, samp, uv + vec2<f32>(texel.x, 0.0), 0.0);
    textureStore(output, vec2<i32>(gid.xy), right);
}

@compute @workgroup_size(8, 8)
fn dispatch(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let size = groups.xy * 8u;
    let uv = (vec2<f32>(gid.xy) + 0.5) / vec2<f32>(size);
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}

@compute @workgroup_size(8, 8)
fn viewport(@builtin(global_invocation_id) gid: vec3<u32>) {
    let uv = (vec2<f32>(gid.xy) + 0.5) / view.viewport.zw;
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}
