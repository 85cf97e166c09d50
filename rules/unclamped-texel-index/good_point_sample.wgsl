// Look-alikes: texel indices clamped with `min` or `clamp`.
@group(0) @binding(0) var src: texture_2d<f32>;

@fragment
fn fs_min(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let dims = textureDimensions(src);
    let x = min(u32(uv.x * f32(dims.x)), dims.x - 1u);
    let y = min(u32(uv.y * f32(dims.y)), dims.y - 1u);
    return textureLoad(src, vec2<u32>(x, y), 0);
}

@fragment
fn fs_clamp(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let dims = vec2<i32>(textureDimensions(src));
    let x = clamp(i32(uv.x * f32(dims.x)), 0, dims.x - 1);
    let y = clamp(i32(uv.y * f32(dims.y)), 0, dims.y - 1);
    return textureLoad(src, vec2<i32>(x, y), 0);
}

@fragment
fn fs_varying(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    // an interpolated varying is read at pixel centers: it never reaches 1.0
    let dims = textureDimensions(src);
    let x = u32(uv.x * f32(dims.x));
    let y = u32(uv.y * f32(dims.y));
    return textureLoad(src, vec2<u32>(x, y), 0);
}
