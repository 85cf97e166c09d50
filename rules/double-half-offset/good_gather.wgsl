// A corner handed to a gather through helpers: the 2x2 footprint is
// chosen around a corner, as when the gather is written in place.
@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var samp: sampler;
@group(0) @binding(2) var output: texture_storage_2d<rgba8unorm, write>;

fn gather_red(corner: vec2<f32>) -> vec4<f32> {
    let dims = vec2<f32>(textureDimensions(src));
    return textureGather(0, src, samp, corner / dims);
}

fn gather_via(p: vec2<f32>) -> vec4<f32> {
    return gather_red(p);
}

fn gather_uv(uv: vec2<f32>) -> vec4<f32> {
    return textureGather(1, src, samp, uv);
}

@compute @workgroup_size(8, 8)
fn helpers(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = vec2<f32>(textureDimensions(src));
    let center = vec2<f32>(gid.xy) + 0.5;
    let a = gather_red(center + 0.5);
    let b = gather_via(center + vec2<f32>(0.5));
    let c = gather_uv((center + 0.5) / dims);
    textureStore(output, vec2<i32>(gid.xy), a + b + c);
}

@fragment
fn fragment_quad(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    return gather_red(pos.xy + 0.5);
}
