// halfpixel-test: unsafe-fixes
// Point sampling with textureLoad from a UV in [0, 1].
@group(0) @binding(0) var src: texture_2d<f32>;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let dims = textureDimensions(src);
    let x = min(u32(uv.x * f32(dims.x)), u32(dims.x) - 1); //~ unclamped-texel-index
    let y = min(u32(uv.y * f32(dims.y)), u32(dims.y) - 1); //~ unclamped-texel-index
    return textureLoad(src, vec2<u32>(x, y), 0);
}
