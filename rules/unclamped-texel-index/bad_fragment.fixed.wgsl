// halfpixel-test: unsafe-fixes
// A varying is interpolated at pixel centers and never reaches 1.0, but
// a UV moved by an offset does: a parallax offset on a struct input, and a
// distortion offset read from another texture.
@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var distortion: texture_2d<f32>;
@group(0) @binding(2) var distortion_sampler: sampler;

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) parallax: vec2<f32>,
}

@fragment
fn fs_parallax(in: VertexOutput) -> @location(0) vec4<f32> {
    let dims = textureDimensions(src);
    let uv = in.uv + in.parallax * 0.05;
    let texel = min(vec2<i32>(uv * vec2<f32>(dims)), vec2<i32>(dims) - 1); //~ unclamped-texel-index
    return textureLoad(src, texel, 0);
}

@fragment
fn fs_distort(@location(0) tex_coords: vec2<f32>) -> @location(0) vec4<f32> {
    let dims = textureDimensions(src);
    let offset = textureSample(distortion, distortion_sampler, tex_coords).xy * 0.02;
    let uv = tex_coords + offset;
    let x = min(u32(uv.x * f32(dims.x)), u32(dims.x) - 1); //~ unclamped-texel-index
    let y = min(u32(uv.y * f32(dims.y)), u32(dims.y) - 1); //~ unclamped-texel-index
    return textureLoad(src, vec2<u32>(x, y), 0);
}
