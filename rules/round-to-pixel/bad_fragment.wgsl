// A full-screen pass that reads the texel under the fragment
// (webgpu-samples issue 130: `round(position.xy)` gave 2-pixel bands).
@group(0) @binding(0) var src: texture_2d<f32>;

struct VsOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@fragment
fn fs_copy(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let texel = vec2<i32>(round(position.xy)); //~ round-to-pixel
    return textureLoad(src, texel, 0);
}

@fragment
fn fs_member(in: VsOut) -> @location(0) vec4<f32> {
    return textureLoad(src, vec2<i32>(round(in.position.xy)), 0); //~ round-to-pixel
}
