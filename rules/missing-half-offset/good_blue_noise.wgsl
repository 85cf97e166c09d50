// A masked blue-noise index with its half, and the same helper shape fed a
// sample counter (not a pixel) or loading the texel exactly.
struct Constants {
    sample_count: u32,
    noise_size_bits: vec2<u32>,
}

@group(0) @binding(0) var output: texture_storage_2d<rgba16float, write>;
@group(0) @binding(1) var linear_sampler: sampler;
@group(0) @binding(2) var<uniform> constants: Constants;
@group(0) @binding(3) var blue_noise: texture_2d<f32>;

fn noise_centered(pixel_coords: vec2<u32>) -> vec4<f32> {
    let noise_size = vec2<u32>(1u) << constants.noise_size_bits;
    let noise_coords = pixel_coords & (noise_size - vec2<u32>(1u));
    let uv = (vec2<f32>(noise_coords) + 0.5) / vec2<f32>(noise_size);
    return textureSampleLevel(blue_noise, linear_sampler, uv, 0.0);
}

fn noise_loaded(pixel_coords: vec2<u32>) -> vec4<f32> {
    let noise_size = vec2<u32>(1u) << constants.noise_size_bits;
    let noise_coords = pixel_coords & (noise_size - vec2<u32>(1u));
    return textureLoad(blue_noise, noise_coords, 0);
}

fn sequence_noise(sample: vec2<u32>) -> vec4<f32> {
    let noise_size = vec2<u32>(1u) << constants.noise_size_bits;
    let wrapped = sample & (noise_size - vec2<u32>(1u));
    let t = vec2<f32>(wrapped) / vec2<f32>(noise_size);
    return vec4<f32>(t, 0.0, 1.0);
}

@compute @workgroup_size(8, 8, 1)
fn prefilter(@builtin(global_invocation_id) global_id: vec3<u32>) {
    let size = textureDimensions(output);
    let coords = vec2<u32>(global_id.xy);
    if (any(coords >= size)) {
        return;
    }
    var sum = noise_centered(coords) + noise_loaded(coords);
    for (var i = 0u; i < constants.sample_count; i++) {
        sum += sequence_noise(vec2<u32>(i, i * 7u));
    }
    textureStore(output, coords, sum);
}
