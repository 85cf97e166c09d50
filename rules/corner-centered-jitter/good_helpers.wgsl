// Samples from the same helpers, centered on the pixel or not a pixel
// mapping at all.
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
    // Around the pixel center: mean 0.5.
    let uv = (vec2<f32>(gid.xy) + 0.5 + film_offset(&seed)) / vec2<f32>(dims);
    // In [0, 1): already centered.
    let st = (vec2<f32>(gid.xy) + vec2<f32>(unit_sample(&seed), unit_sample(&seed))) / vec2<f32>(dims);
    // A disk of radius 0.5 around the center.
    let disk = 2.0 * vec2<f32>(unit_sample(&seed), unit_sample(&seed)) - 1.0;
    let blur = (vec2<f32>(gid.xy) + 0.5 + disk * 0.5) / vec2<f32>(dims);
    // Not divided by an extent: a position in pixels, not a mapping.
    let p = vec2<f32>(gid.xy) + film_offset(&seed);
    // The index's own bits are no sample.
    let h = f32(gid.x) / 4294967296.0;
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv + st, blur + p * h));
}
