// A Bevy-style accumulation pass in the naga_oil dialect.
#define_import_path my_app::accumulate

#ifdef TEMPORAL_JITTER
const SAMPLES: u32 = 4u;
#else
const SAMPLES: u32 = 1u;
#endif

@group(0) @binding(0) var accum: texture_storage_2d<rgba16float, read_write>;

fn random_float(state: ptr<function, u32>) -> f32 {
    *state = *state * 747796405u + 2891336453u;
    return f32((*state >> 8u) & 0xffffffu) / 16777216.0;
}

@compute @workgroup_size(8, 8, 1)
fn accumulate(@builtin(global_invocation_id) global_id: vec3<u32>) {
    let size = textureDimensions(accum);
    var state = global_id.x * 7919u + global_id.y;
    var sum = vec4<f32>(0.0);
    for (var s = 0u; s < SAMPLES; s++) {
        let x = (f32(global_id.x) + random_float(&state)) / f32(size.x); //~ corner-centered-jitter
        sum += vec4<f32>(x);
    }
    textureStore(accum, vec2<i32>(global_id.xy), sum / f32(SAMPLES));
}
