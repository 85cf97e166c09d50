// Fragment shaders that add 0.5 to `@builtin(position)`, which WebGPU
// already puts at pixel centers.
struct Params {
    resolution: vec2<f32>,
    time: f32,
}

@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var src: texture_2d<f32>;
@group(0) @binding(2) var samp: sampler;

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) color: vec4<f32>,
}

@fragment
fn fs_param(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let uv = (position.xy + 0.5) / params.resolution; //~ double-half-offset
    return textureSample(src, samp, uv);
}

@fragment
fn fs_member(in: VertexOutput) -> @location(0) vec4<f32> {
    let p = in.clip_position.xy + 0.5; //~ double-half-offset
    let uv = p / params.resolution;
    return textureSample(src, samp, uv) * in.color;
}

@fragment
fn fs_splat(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let uv = (pos.xy + vec2<f32>(0.5)) / params.resolution; //~ double-half-offset
    let st = (pos.xy + vec2<f32>(0.5, 0.5)) / params.resolution; //~ double-half-offset
    return textureSample(src, samp, uv + st);
}

@fragment
fn fs_checker(@builtin(position) frag_coord: vec4<f32>) -> @location(0) vec4<f32> {
    let px = frag_coord.x + 0.5; //~ double-half-offset
    let py = 0.5 + frag_coord.y; //~ double-half-offset
    let c = (u32(px / 8.0) + u32(py / 8.0)) & 1u;
    return vec4<f32>(f32(c));
}

@fragment
fn fs_let(in: VertexOutput) -> @location(0) vec4<f32> {
    let frag = in.clip_position;
    let uv = (frag.xy + 0.5) / params.resolution; //~ double-half-offset
    return textureSample(src, samp, uv);
}

@fragment
fn aliased(@builtin(position) pos: vec4f) -> @location(0) vec4f {
    // `vec2f` is `vec2<f32>`.
    let uv = (pos.xy + vec2f(0.5)) / vec2f(textureDimensions(src)); //~ double-half-offset
    return textureSampleLevel(src, samp, uv, 0.0);
}
