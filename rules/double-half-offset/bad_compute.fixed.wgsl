// A compute shader whose index got its center offset twice.
@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = vec2<f32>(textureDimensions(output));
    let center = vec2<f32>(gid.xy) + 0.5;
    let uv = (center + 0.5) / dims; //~ double-half-offset
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}
