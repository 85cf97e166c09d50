// A Bevy-style compute pass in the naga_oil dialect.
#define_import_path my_app::ramp

#ifdef VERTICAL
const AXIS: u32 = 1u;
#else
const AXIS: u32 = 0u;
#endif

@group(0) @binding(0) var target_texture: texture_storage_2d<rgba8unorm, write>;

@compute @workgroup_size(8, 8, 1)
fn ramp(@builtin(global_invocation_id) global_id: vec3<u32>) {
    let size = textureDimensions(target_texture);
    let t = (vec2<f32>(global_id.xy) + 0.5) / vec2<f32>(size); //~ integer-division-before-cast
    textureStore(target_texture, vec2<i32>(global_id.xy), vec4<f32>(t[AXIS]));
}
