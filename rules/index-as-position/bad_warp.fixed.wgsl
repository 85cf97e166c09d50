// Rotations about the texture's center `E / 2` of invocation ids that the
// shader reads back with integer pixel centers: the center belongs at
// (E - 1) / 2.
@group(0) @binding(0) var out_tex: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(1) var src_tex: texture_2d<f32>;
@group(0) @binding(2) var src_sampler: sampler;

struct Warp { rot: mat2x2<f32> }
@group(0) @binding(3) var<uniform> warp: Warp;

@compute @workgroup_size(8, 8)
fn rotate_nearest(@builtin(global_invocation_id) gid: vec3<u32>) {
    let c = (vec2<f32>(textureDimensions(src_tex)) - 1.0) * 0.5;
    let p = vec2<f32>(gid.xy) - c; //~ index-as-position
    let r = warp.rot * p + c;
    let texel = textureLoad(src_tex, vec2<i32>(round(r)), 0);
    textureStore(out_tex, vec2<i32>(gid.xy), texel);
}

@compute @workgroup_size(8, 8)
fn rotate_sampled(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = vec2<f32>(textureDimensions(src_tex));
    let c = (vec2<f32>(textureDimensions(src_tex)) - 1.0) / 2.0;
    let r = warp.rot * (vec2<f32>(gid.xy) - c) + c; //~ index-as-position
    let texel = textureSampleLevel(src_tex, src_sampler, (r + 0.5) / dims, 0.0);
    textureStore(out_tex, vec2<i32>(gid.xy), texel);
}

@compute @workgroup_size(8, 8)
fn offset_y(@builtin(global_invocation_id) gid: vec3<u32>) {
    let size = vec2<f32>(textureDimensions(out_tex));
    let dy = (f32(gid.y) + 0.5) - size.y * 0.5; //~ index-as-position
    textureStore(out_tex, vec2<i32>(gid.xy), vec4<f32>(abs(dy) / size.y, 0.0, 0.0, 1.0));
}
