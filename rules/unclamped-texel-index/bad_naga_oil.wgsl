// halfpixel-test: unsafe-fixes
// A Bevy picking pass in the naga_oil dialect: the texel under a cursor
// given in normalized coordinates, which are 1.0 at the right edge.
#define_import_path my_app::picking

struct Picker {
    cursor_uv: vec2<f32>,
    padding: vec2<f32>,
}

@group(0) @binding(0) var<uniform> picker: Picker;
#ifdef MULTISAMPLED
@group(0) @binding(1) var ids: texture_multisampled_2d<u32>;
#else
@group(0) @binding(1) var ids: texture_2d<u32>;
#endif
@group(0) @binding(2) var<storage, read_write> picked: array<u32>;

@compute @workgroup_size(1)
fn pick() {
    let dims = textureDimensions(ids);
    let x = u32(picker.cursor_uv.x * f32(dims.x)); //~ unclamped-texel-index
    let y = u32(picker.cursor_uv.y * f32(dims.y)); //~ unclamped-texel-index
    picked[0] = textureLoad(ids, vec2<u32>(x, y), 0).r;
}
