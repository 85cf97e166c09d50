// Jitter in [0, 1), centers added elsewhere, fragment positions (already
// centered), colour dither and texel-delta jitter stay silent.
struct Camera {
    resolution: vec2<u32>,
    frame: u32,
    jitter: vec2<f32>,
}

@group(0) @binding(0) var output: texture_storage_2d<rgba16float, write>;
@group(0) @binding(1) var<uniform> camera: Camera;
@group(0) @binding(2) var src: texture_2d<f32>;
@group(0) @binding(3) var samp: sampler;

fn pcg(v: u32) -> u32 {
    let state = v * 747796405u + 2891336453u;
    let word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

fn rand(state: ptr<function, u32>) -> f32 {
    *state = pcg(*state);
    return f32(*state) / 4294967296.0;
}

fn hash2(p: vec2<u32>) -> vec2<f32> {
    let a = pcg(p.x ^ pcg(p.y));
    let b = pcg(a);
    return vec2<f32>(f32(a), f32(b)) / 4294967296.0;
}

@compute @workgroup_size(8, 8)
fn unit_jitter(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    var seed = gid.x * 1973u + gid.y * 9277u;
    let uv = (vec2<f32>(gid.xy) + hash2(gid.xy)) / vec2<f32>(dims);
    let u = (f32(gid.x) + rand(&seed)) / f32(dims.x);
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, u, 1.0));
}

@compute @workgroup_size(8, 8)
fn center_then_jitter(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = vec2<f32>(textureDimensions(output));
    let uv = (vec2<f32>(gid.xy) + 0.5 + hash2(gid.xy) - 0.5) / dims;
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}

@compute @workgroup_size(8, 8)
fn pixel00_delta(@builtin(global_invocation_id) gid: vec3<u32>) {
    var seed = gid.x + gid.y * 4099u;
    let delta = vec2<f32>(1.0) / vec2<f32>(camera.resolution);
    let pixel00 = 0.5 * delta;
    let center = pixel00 + vec2<f32>(gid.xy) * delta;
    let sample = center + (vec2<f32>(rand(&seed), rand(&seed)) - 0.5) * delta;
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(sample, 0.0, 1.0));
}

@compute @workgroup_size(8, 8)
fn taa_offset(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = vec2<f32>(textureDimensions(output));
    let uv = (vec2<f32>(gid.xy) + 0.5 + camera.jitter) / dims;
    let blur = (vec2<f32>(gid.xy) + 0.5) / dims + (hash2(gid.xy) - 0.5) / dims;
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, blur));
}

@compute @workgroup_size(8, 8)
fn dither(@builtin(global_invocation_id) gid: vec3<u32>) {
    let c = textureLoad(src, vec2<i32>(gid.xy), 0);
    let noise = (hash2(gid.xy).x - 0.5) / 255.0;
    textureStore(output, vec2<i32>(gid.xy), c + vec4<f32>(noise));
}

struct VsOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@fragment
fn fs_jitter(in: VsOut) -> @location(0) vec4<f32> {
    let p = vec2<u32>(in.position.xy);
    let uv = (in.position.xy + hash2(p) - 0.5) / vec2<f32>(camera.resolution);
    return textureSample(src, samp, uv);
}
