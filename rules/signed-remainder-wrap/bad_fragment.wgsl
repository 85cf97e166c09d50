// A scrolling background: the uv goes negative as the offset grows.
struct Params {
    time: f32,
    speed: f32,
}

@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var tex: texture_2d<f32>;
@group(0) @binding(2) var samp: sampler;

struct VertexOutput {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@fragment
fn fs_scroll(in: VertexOutput) -> @location(0) vec4<f32> {
    let u = (in.uv.x - params.time * params.speed) % 1.0; //~ signed-remainder-wrap
    return textureSample(tex, samp, vec2<f32>(u, in.uv.y));
}
