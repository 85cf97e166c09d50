// Centered mappings, linspaces, window functions, align-corners resampling
// and clamps to the last pixel stay silent.
struct Params {
    resolution: vec2<u32>,
    taps: u32,
    bins: u32,
}

@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(1) var<uniform> params: Params;
@group(0) @binding(2) var input: texture_2d<f32>;
@group(0) @binding(3) var samp: sampler;

@compute @workgroup_size(8, 8)
fn centered(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    let u = (f32(gid.x) + 0.5) / f32(dims.x);
    let uv = (vec2<f32>(gid.xy) + 0.5) / vec2<f32>(dims);
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, u, 1.0));
}

@compute @workgroup_size(64)
fn linspace(@builtin(global_invocation_id) gid: vec3<u32>) {
    let n = 16u;
    var acc = 0.0;
    for (var i = 0u; i < n; i++) {
        let t = f32(i) / f32(n - 1u);
        acc += t * t;
    }
    textureStore(output, vec2<i32>(i32(gid.x), 0), vec4<f32>(acc));
}

@compute @workgroup_size(64)
fn window(@builtin(global_invocation_id) gid: vec3<u32>) {
    var sum = 0.0;
    for (var k = 0u; k < params.taps; k++) {
        let w = 0.5 - 0.5 * cos(6.2831853 * f32(k) / f32(params.taps - 1u));
        sum += w;
    }
    textureStore(output, vec2<i32>(i32(gid.x), 0), vec4<f32>(sum));
}

@compute @workgroup_size(8, 8)
fn resize_align_corners(@builtin(global_invocation_id) gid: vec3<u32>) {
    let src_dims = textureDimensions(input);
    let dst_dims = textureDimensions(output);
    let src = vec2<f32>(gid.xy) * vec2<f32>(src_dims - 1u) / vec2<f32>(dst_dims - 1u);
    let c = textureLoad(input, vec2<i32>(src), 0);
    textureStore(output, vec2<i32>(gid.xy), c);
}

@compute @workgroup_size(8, 8)
fn clamp_to_last(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(input);
    let p = (vec2<f32>(gid.xy) + 0.5) * 2.0;
    let q = clamp(p, vec2<f32>(0.0), vec2<f32>(dims - 1u));
    let last = min(gid.xy, dims - 1u);
    let c = textureLoad(input, vec2<i32>(q), 0) + textureLoad(input, vec2<i32>(last), 0);
    textureStore(output, vec2<i32>(gid.xy), c);
}

@compute @workgroup_size(64)
fn histogram_bins(@builtin(global_invocation_id) gid: vec3<u32>) {
    let bin = gid.x % params.bins;
    let level = f32(bin) / f32(params.bins - 1u);
    textureStore(output, vec2<i32>(i32(gid.x), 0), vec4<f32>(level));
}

struct VsOut {
    @builtin(position) position: vec4<f32>,
    @location(0) t: f32,
}

@vertex
fn line_strip(@builtin(vertex_index) vertex_index: u32) -> VsOut {
    let segments = 32u;
    let t = f32(vertex_index) / f32(segments - 1u);
    var out: VsOut;
    out.position = vec4<f32>(t * 2.0 - 1.0, sin(t * 6.2831853), 0.0, 1.0);
    out.t = t;
    return out;
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    let uv = in.position.xy / vec2<f32>(params.resolution);
    return textureSample(input, samp, uv) * in.t;
}
