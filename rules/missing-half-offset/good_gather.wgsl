// A corner UV on purpose: textureGather at a pixel's top-left corner returns
// the 2×2 block around it, so the half offset would pick the wrong block.
@group(0) @binding(0) var depth: texture_2d<f32>;
@group(0) @binding(1) var point_clamp: sampler;
@group(0) @binding(2) var out_tex: texture_storage_2d<r32float, write>;

@compute @workgroup_size(8, 8, 1)
fn depth_differences(@builtin(global_invocation_id) gid: vec3<u32>) {
    let size = vec2<f32>(textureDimensions(depth));
    let uv = vec2<f32>(gid.xy) / size;
    let upper_left = textureGather(0, depth, point_clamp, uv);
    let bottom_right = textureGather(0, depth, point_clamp, uv, vec2<i32>(1i, 1i));
    textureStore(out_tex, vec2<i32>(gid.xy), vec4<f32>(upper_left.y - bottom_right.x));
}
