// A helper that samples, not gathers: the second half is a corner again.
@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var samp: sampler;
@group(0) @binding(2) var output: texture_storage_2d<rgba8unorm, write>;

fn sample_at(p: vec2<f32>) -> vec4<f32> {
    let dims = vec2<f32>(textureDimensions(src));
    return textureSampleLevel(src, samp, p / dims, 0.0);
}

fn gather_red(corner: vec2<f32>) -> vec4<f32> {
    let dims = vec2<f32>(textureDimensions(src));
    return textureGather(0, src, samp, corner / dims);
}

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let center = vec2<f32>(gid.xy) + 0.5;
    let s = sample_at(center + 0.5); //~ double-half-offset
    let quad = gather_red(center);
    textureStore(output, vec2<i32>(gid.xy), s + quad);
}
