// Centered, texel deltas, full-screen triangles and integer loads stay silent.
@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(1) var input: texture_2d<f32>;
@group(0) @binding(2) var samp: sampler;

@compute @workgroup_size(8, 8)
fn centered(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    let uv = (vec2<f32>(gid.xy) + 0.5) / vec2<f32>(dims);
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}

@compute @workgroup_size(8, 8)
fn blur(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = vec2<f32>(textureDimensions(input));
    let uv = (vec2<f32>(gid.xy) + vec2<f32>(0.5)) / dims;
    var sum = vec4<f32>(0.0);
    for (var i = 0; i < 5; i++) {
        let offset = vec2<f32>(f32(i) - 2.0, 0.0) / dims;
        sum += textureSampleLevel(input, samp, uv + offset, 0.0);
    }
    textureStore(output, vec2<i32>(gid.xy), sum / 5.0);
}

@compute @workgroup_size(8, 8)
fn copy(@builtin(global_invocation_id) gid: vec3<u32>) {
    let c = textureLoad(input, vec2<i32>(gid.xy), 0);
    textureStore(output, vec2<i32>(gid.xy), c);
}

struct VertexOutput {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@vertex
fn fullscreen(@builtin(vertex_index) vertex_index: u32) -> VertexOutput {
    let uv = vec2<f32>(f32((vertex_index << 1u) & 2u), f32(vertex_index & 2u));
    var out: VertexOutput;
    out.position = vec4<f32>(uv * 2.0 - 1.0, 0.0, 1.0);
    out.uv = uv;
    return out;
}

@fragment
fn fragment(in: VertexOutput) -> @location(0) vec4<f32> {
    let dims = vec2<f32>(textureDimensions(input));
    let uv = in.position.xy / dims;
    return textureSample(input, samp, uv);
}

@compute @workgroup_size(64)
fn linspace(@builtin(global_invocation_id) gid: vec3<u32>) {
    let n = 64u;
    let t = f32(gid.x) / f32(n - 1u);
    textureStore(output, vec2<i32>(i32(gid.x), 0), vec4<f32>(t));
}

@group(0) @binding(5) var<storage, read_write> lattice: array<vec2<f32>>;

@compute @workgroup_size(8, 8)
fn corner_lattice(@builtin(global_invocation_id) gid: vec3<u32>) {
    // (w + 1) x (h + 1) points on the pixel corners: a row stride of `dims.x + 1u`.
    let dims = textureDimensions(input);
    if (gid.x > dims.x || gid.y > dims.y) {
        return;
    }
    let uv = vec2<f32>(gid.xy) / vec2<f32>(dims);
    lattice[gid.y * (dims.x + 1u) + gid.x] = uv;
}
