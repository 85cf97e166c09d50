// halfpixel-test: unsafe-fixes
// A Bevy post-processing pass in the naga_oil dialect.
#define_import_path my_app::corner_aligned

#ifdef HDR
@group(0) @binding(0) var screen: texture_storage_2d<rgba16float, read_write>;
#else
@group(0) @binding(0) var screen: texture_storage_2d<rgba8unorm, read_write>;
#endif

@compute @workgroup_size(8, 8, 1)
fn vignette(@builtin(global_invocation_id) global_id: vec3<u32>) {
    let size = textureDimensions(screen);
    let uv = (vec2<f32>(global_id.xy) + 0.5) / vec2<f32>(size); //~ corner-aligned-extent
    let d = distance(uv, vec2<f32>(0.5));
    let c = textureLoad(screen, vec2<i32>(global_id.xy));
    textureStore(screen, vec2<i32>(global_id.xy), c * (1.0 - d));
}
