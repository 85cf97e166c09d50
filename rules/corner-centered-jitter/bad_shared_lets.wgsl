// Offsets in `let`s: read elsewhere too (no safe fix), or twice in one vector.
@group(0) @binding(0) var output: texture_storage_2d<rgba16float, write>;

fn pcg(v: u32) -> u32 {
    let state = v * 747796405u + 2891336453u;
    let word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

fn rand(state: ptr<function, u32>) -> f32 {
    *state = pcg(*state);
    return f32(*state) / 4294967296.0;
}

@compute @workgroup_size(8, 8)
fn tent(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    var seed = gid.x * 1973u + gid.y * 9277u;
    let jx = rand(&seed) - 0.5;
    let jy = rand(&seed) - 0.5;
    let uv = (vec2<f32>(gid.xy) + vec2<f32>(jx, jy)) / vec2<f32>(dims); //~ corner-centered-jitter
    // The same offsets weight the sample (a tent filter around the center).
    let weight = (1.0 - 2.0 * abs(jx)) * (1.0 - 2.0 * abs(jy));
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, weight, 1.0));
}

@compute @workgroup_size(8, 8)
fn diagonal(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    var seed = gid.x * 1973u + gid.y * 9277u;
    let r = rand(&seed) - 0.5;
    let uv = (vec2<f32>(gid.xy) + vec2<f32>(r, r)) / vec2<f32>(dims); //~ corner-centered-jitter
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}
