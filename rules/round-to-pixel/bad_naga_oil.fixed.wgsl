// A Bevy full-screen pass in the naga_oil dialect that copies the texel
// under the fragment, read through the vertex output struct.
#define_import_path my_app::pixel_copy

#ifdef MULTISAMPLED
@group(0) @binding(0) var screen: texture_multisampled_2d<f32>;
#else
@group(0) @binding(0) var screen: texture_2d<f32>;
#endif

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@fragment
fn fragment(in: VertexOutput) -> @location(0) vec4<f32> {
    let texel = vec2<i32>(floor(in.clip_position.xy)); //~ round-to-pixel
    return textureLoad(screen, texel, 0);
}

@fragment
fn fragment_unsigned(@builtin(position) frag_coord: vec4<f32>) -> @location(0) vec4<f32> {
    return textureLoad(screen, vec2<u32>(floor(frag_coord.xy)), 0); //~ round-to-pixel
}
