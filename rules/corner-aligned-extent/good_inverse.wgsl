// Scaled by a count minus one: a colour ramp's stops, read at a value
// that is no texture coordinate.
struct Params {
    stops: u32,
}

@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var samp: sampler;
@group(0) @binding(2) var<uniform> params: Params;
@group(0) @binding(3) var<storage, read> ramp: array<vec4<f32>>;

struct VsOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    let lum = textureSample(src, samp, in.uv).r;
    let stop = u32(round(lum * f32(params.stops - 1u)));
    let last = arrayLength(&ramp) - 1u;
    let entry = u32(lum * f32(last));
    return ramp[stop] + ramp[entry];
}
