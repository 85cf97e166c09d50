// Jitter from helpers whose bodies make the samples: the bits of a hash
// scaled into [0, 1), and a helper that moves them onto [-0.5, 0.5).
@group(0) @binding(0) var output: texture_storage_2d<rgba16float, write>;

fn mix_bits(v: u32) -> u32 {
    let state = v * 747796405u + 2891336453u;
    let word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

fn unit_sample(seed: ptr<function, u32>) -> f32 {
    *seed = mix_bits(*seed);
    return f32(*seed >> 8u) / 16777216.0;
}

fn film_offset(seed: ptr<function, u32>) -> vec2<f32> {
    return vec2<f32>(unit_sample(seed), unit_sample(seed)) - 0.5;
}

@compute @workgroup_size(8, 8)
fn trace(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    var seed = gid.x * 1973u + gid.y * 9277u;
    let uv = (vec2<f32>(gid.xy) + (film_offset(&seed) + 0.5)) / vec2<f32>(dims); //~ corner-centered-jitter
    let u = (f32(gid.x) + unit_sample(&seed)) / f32(dims.x); //~ corner-centered-jitter
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, u, 1.0));
}
