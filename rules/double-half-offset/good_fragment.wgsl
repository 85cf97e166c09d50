// The fragment position used as is, half offsets on compute indices and on
// vertex positions, and whole-pixel neighbours stay silent.
struct Params {
    resolution: vec2<f32>,
    time: f32,
}

@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var src: texture_2d<f32>;
@group(0) @binding(2) var samp: sampler;
@group(0) @binding(3) var output: texture_storage_2d<rgba8unorm, write>;

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) local: vec2<f32>,
}

@fragment
fn fs_uv(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let uv = position.xy / params.resolution;
    return textureSample(src, samp, uv);
}

@fragment
fn fs_neighbour(in: VertexOutput) -> @location(0) vec4<f32> {
    let right = (in.clip_position.xy + vec2<f32>(1.0, 0.0)) / params.resolution;
    let left = (in.clip_position.xy - vec2<f32>(1.0, 0.0)) / params.resolution;
    return textureSample(src, samp, right) + textureSample(src, samp, left);
}

@fragment
fn fs_local(in: VertexOutput) -> @location(0) vec4<f32> {
    let d = length(in.local - 0.5) + 0.5;
    let fade = clamp(in.clip_position.z + 0.5, 0.0, 1.0);
    return vec4<f32>(d * fade);
}

@compute @workgroup_size(8, 8)
fn cs_center(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = vec2<f32>(textureDimensions(output));
    let uv = (vec2<f32>(gid.xy) + 0.5) / dims;
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}

@vertex
fn vs_quad(@builtin(vertex_index) vi: u32) -> VertexOutput {
    let corner = vec2<f32>(f32(vi & 1u), f32(vi >> 1u));
    var out: VertexOutput;
    out.local = corner;
    out.clip_position = vec4<f32>((corner + 0.5) * 0.5, 0.0, 1.0);
    return out;
}

@fragment
fn fs_floor_center(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let texel = floor(position.xy) + 0.5;
    return textureSample(src, samp, texel / params.resolution);
}

@compute @workgroup_size(8, 8)
fn gather_quad(@builtin(global_invocation_id) gid: vec3<u32>) {
    // A gather reads the 2x2 texels around a corner: the corner is the point.
    let dims = vec2<f32>(textureDimensions(src));
    let center = vec2<f32>(gid.xy) + 0.5;
    let quad = textureGather(0, src, samp, (center + 0.5) / dims);
    textureStore(output, vec2<i32>(gid.xy), quad);
}
