// A float jitter whose bits also reseed the hash: still a float offset.
@group(0) @binding(0) var output: texture_storage_2d<rgba16float, write>;

fn rand(state: ptr<function, u32>) -> f32 {
    let s = *state * 747796405u + 2891336453u;
    let word = ((s >> ((s >> 28u) + 4u)) ^ s) * 277803737u;
    *state = (word >> 22u) ^ word;
    return f32(*state) / 4294967296.0;
}

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    var seed = gid.x * 1973u + gid.y * 9277u;
    let j = rand(&seed) - 0.5; //~ corner-centered-jitter
    seed = seed ^ bitcast<u32>(j);
    let u = (f32(gid.x) + j) / f32(dims.x);
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(u, rand(&seed), 0.0, 1.0));
}
