// A blue-noise texel index wrapped with a power-of-two mask in a helper
// that gets the invocation id as a parameter, then sampled linearly; the
// helper is only compiled with a shader def, its caller in every
// configuration.
struct Constants {
    sample_count: u32,
    noise_size_bits: vec2<u32>,
}

@group(0) @binding(0) var output: texture_storage_2d<rgba16float, write>;
@group(0) @binding(1) var linear_sampler: sampler;
@group(0) @binding(2) var<uniform> constants: Constants;
@group(0) @binding(3) var blue_noise: texture_2d<f32>;

#ifdef HAS_BLUE_NOISE
fn sample_noise(pixel_coords: vec2<u32>) -> vec4<f32> {
    let noise_size = vec2<u32>(1u) << constants.noise_size_bits;
    let noise_size_mask = noise_size - vec2<u32>(1u);
    let noise_coords = pixel_coords & noise_size_mask;
    let uv = vec2<f32>(noise_coords) / vec2<f32>(noise_size); //~ missing-half-offset
    return textureSampleLevel(blue_noise, linear_sampler, uv, 0.0);
}
#else
fn sample_noise(pixel_coords: vec2<u32>) -> vec4<f32> {
    let h = (pixel_coords.x * 3966231743u) ^ (pixel_coords.y * 3928936651u);
    return vec4<f32>(f32(h & 0xffffu) / 65536.0);
}
#endif

@compute @workgroup_size(8, 8, 1)
fn prefilter(@builtin(global_invocation_id) global_id: vec3<u32>) {
    let size = textureDimensions(output);
    let coords = vec2<u32>(global_id.xy);
    if (any(coords >= size)) {
        return;
    }
    textureStore(output, coords, sample_noise(coords));
}
