// A Bevy-style fullscreen pass in the naga_oil dialect.
#define_import_path my_app::fullscreen_blit

struct FullscreenVertexOutput {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@group(0) @binding(0) var screen_texture: texture_2d<f32>;
@group(0) @binding(1) var texture_sampler: sampler;

@fragment
fn fragment(in: FullscreenVertexOutput) -> @location(0) vec4<f32> {
    let size = vec2<f32>(textureDimensions(screen_texture));
#ifdef USE_VERTEX_UV
    let uv = in.uv;
#else
    let uv = in.position.xy / size; //~ double-half-offset
#endif
    return textureSample(screen_texture, texture_sampler, uv);
}
