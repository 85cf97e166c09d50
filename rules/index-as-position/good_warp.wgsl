// Look-alikes: warps that keep one convention throughout (integer centers
// about (E - 1) / 2, or i + 0.5 about E / 2), and integer vertex corners.
@group(0) @binding(0) var out_tex: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(1) var src_tex: texture_2d<f32>;
@group(0) @binding(2) var src_sampler: sampler;

struct Warp { rot: mat2x2<f32> }
@group(0) @binding(3) var<uniform> warp: Warp;

@compute @workgroup_size(8, 8)
fn rotate_integer_centers(@builtin(global_invocation_id) gid: vec3<u32>) {
    let c = (vec2<f32>(textureDimensions(src_tex)) - 1.0) * 0.5;
    let r = warp.rot * (vec2<f32>(gid.xy) - c) + c;
    let texel = textureLoad(src_tex, vec2<i32>(round(r)), 0);
    textureStore(out_tex, vec2<i32>(gid.xy), texel);
}

@compute @workgroup_size(8, 8)
fn rotate_edges(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = vec2<f32>(textureDimensions(src_tex));
    let c = dims / 2.0;
    let r = warp.rot * (vec2<f32>(gid.xy) + 0.5 - c) + c;
    let texel = textureSampleLevel(src_tex, src_sampler, r / dims, 0.0);
    textureStore(out_tex, vec2<i32>(gid.xy), texel);
}

struct VsOut { @builtin(position) pos: vec4<f32> }

@vertex
fn quad(@location(0) corner: vec2<i32>, @location(1) size: vec2<f32>) -> VsOut {
    var o: VsOut;
    o.pos = vec4<f32>(vec2<f32>(corner) - size / 2.0, 0.0, 1.0);
    return o;
}
