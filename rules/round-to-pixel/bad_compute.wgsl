// Texel indices from continuous pixel coordinates, rounded instead of
// floored: a point-sampled UV, a nearest-neighbour resize by a scale, and
// `+ 0.5` before the conversion (the same round in disguise). The resizes
// map the invocation id without its half offset: flooring, or dropping the
// `+ 0.5`, would leave them half a pixel off, so they get no fix.
@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var dst: texture_storage_2d<rgba8unorm, write>;

struct Params {
    scale: f32,
    inv_scale: f32,
}

@group(0) @binding(2) var<uniform> params: Params;

@fragment
fn fs_point(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let dims = textureDimensions(src);
    let texel = vec2<i32>(round(uv * vec2<f32>(dims))); //~ round-to-pixel
    return textureLoad(src, texel, 0);
}

@fragment
fn fs_point_half(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let dims = vec2<f32>(textureDimensions(src));
    let texel = vec2<i32>(floor(uv * dims + 0.5)); //~ round-to-pixel
    return textureLoad(src, texel, 0);
}

@compute @workgroup_size(8, 8)
fn cs_nearest(@builtin(global_invocation_id) gid: vec3<u32>) {
    let x = i32(round(f32(gid.x) * params.scale)); //~ round-to-pixel
    let y = i32(round(f32(gid.y) * params.scale)); //~ round-to-pixel
    textureStore(dst, vec2<i32>(gid.xy), textureLoad(src, vec2<i32>(x, y), 0));
}

@compute @workgroup_size(8, 8)
fn cs_nearest_half(@builtin(global_invocation_id) gid: vec3<u32>) {
    let x = u32(f32(gid.x) * params.inv_scale + 0.5); //~ round-to-pixel
    textureStore(dst, gid.xy, textureLoad(src, vec2<u32>(x, gid.y), 0));
}
