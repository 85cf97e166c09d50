// halfpixel-test: unsafe-fixes
// Extents the code proves from elsewhere: Bevy's view uniform keeps the
// viewport's size in `viewport.zw`; a storage image's size from `size[0]`.
struct View {
    viewport: vec4<f32>,
}

@group(0) @binding(0) var<uniform> view: View;
@group(0) @binding(1) var output: texture_storage_2d<rgba8unorm, write>;

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let uv = (vec2<f32>(gid.xy) + 0.5) / view.viewport.zw; //~ corner-aligned-extent
    let size = view.viewport.zw;
    let u = (f32(gid.x) + 0.5) / size.x; //~ corner-aligned-extent
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, u, 1.0));
}
