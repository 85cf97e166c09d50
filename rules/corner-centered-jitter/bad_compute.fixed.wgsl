// Compute path tracers that jitter each sample around the pixel corner.
struct Camera {
    resolution: vec2<u32>,
    frame: u32,
}

@group(0) @binding(0) var output: texture_storage_2d<rgba16float, write>;
@group(0) @binding(1) var<uniform> camera: Camera;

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
fn trace(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    var seed = gid.x * 1973u + gid.y * 9277u + camera.frame * 26699u;
    let uv = (vec2<f32>(gid.xy) + hash2(gid.xy)) / vec2<f32>(dims); //~ corner-centered-jitter
    let u = (f32(gid.x) + rand(&seed)) / f32(dims.x); //~ corner-centered-jitter
    let v = (f32(gid.y) + rand(&seed)) / f32(dims.y); //~ corner-centered-jitter
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, u, v));
}

@compute @workgroup_size(8, 8)
fn primary_rays(@builtin(global_invocation_id) id: vec3<u32>) {
    var rng = id.x + id.y * camera.resolution.x + camera.frame;
    let jitter = vec2<f32>(rand(&rng), rand(&rng)) - 0.5; //~ corner-centered-jitter
    let uv = (vec2<f32>(id.xy) + jitter) / vec2<f32>(camera.resolution);
    let offset = vec2<f32>(rand(&rng) - 0.5, rand(&rng) - 0.5); //~ corner-centered-jitter
    let st = (vec2<f32>(id.xy) + offset) / vec2<f32>(camera.resolution);
    textureStore(output, vec2<i32>(id.xy), vec4<f32>(uv, st));
}

@compute @workgroup_size(16, 16)
fn ndc(@builtin(global_invocation_id) id: vec3<u32>) {
    let p = 2.0 * (vec2<f32>(id.xy) + (hash2(id.xy ^ vec2<u32>(camera.frame)) - 0.5)) / vec2<f32>(camera.resolution) - 1.0; //~ corner-centered-jitter
    textureStore(output, vec2<i32>(id.xy), vec4<f32>(p, 0.0, 1.0));
}

fn pcg_f32(state: ptr<function, u32>) -> f32 {
    *state = pcg(*state);
    return f32(*state >> 8u) / 16777216.0;
}

@compute @workgroup_size(8, 8)
fn trace_pcg(@builtin(global_invocation_id) gid: vec3<u32>) {
    // A generator named after its algorithm, not `rand`.
    let dims = textureDimensions(output);
    var seed = gid.x * 1973u + gid.y * 9277u;
    let u = (f32(gid.x) + pcg_f32(&seed)) / f32(dims.x); //~ corner-centered-jitter
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(u, 0.0, 0.0, 1.0));
}
