// halfpixel-test: unsafe-fixes
// Scale factors apart from the index, extents from the number of
// workgroups or a viewport, and an index wrapped inline.
struct View {
    viewport: vec4<f32>,
}

@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(1) var<uniform> view: View;

@compute @workgroup_size(8, 8)
fn texel_size(@builtin(global_invocation_id) gid: vec3<u32>) {
    let size = textureDimensions(output);
    let texel = 1.0 / vec2<f32>(size);
    let uv = (vec2<f32>(gid.xy) + 0.5) * texel; //~ missing-half-offset
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}

@compute @workgroup_size(8, 8)
fn dispatch(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let size = groups.xy * 8u;
    let uv = (vec2<f32>(gid.xy) + 0.5) / vec2<f32>(size); //~ missing-half-offset
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}

@compute @workgroup_size(8, 8)
fn viewport(@builtin(global_invocation_id) gid: vec3<u32>) {
    let uv = (vec2<f32>(gid.xy) + 0.5) / view.viewport.zw; //~ missing-half-offset
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}

@compute @workgroup_size(64)
fn rows(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(output);
    let u = (f32(id.x % size.x) + 0.5) / f32(size.x); //~ missing-half-offset
    textureStore(output, vec2<u32>(id.x % size.x, id.x / size.x), vec4<f32>(u));
}
