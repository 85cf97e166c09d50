// A Bevy-style tile map shader in the naga_oil dialect.
#define_import_path my_app::tilemap

#ifdef LARGE_MAP
const MAP_WIDTH: i32 = 256;
#else
const MAP_WIDTH: i32 = 64;
#endif

@group(0) @binding(0) var tiles: texture_2d<u32>;
@group(0) @binding(1) var output: texture_storage_2d<rgba8unorm, write>;

@compute @workgroup_size(8, 8, 1)
fn neighbours(@builtin(global_invocation_id) global_id: vec3<u32>) {
    let tile_x = i32(global_id.x);
    let map_width = MAP_WIDTH;
    let west = (((tile_x - 1) % map_width) + map_width) % map_width; //~ signed-remainder-wrap
    let t = textureLoad(tiles, vec2<i32>(west, i32(global_id.y)), 0).r;
    textureStore(output, vec2<i32>(global_id.xy), vec4<f32>(f32(t) / 255.0));
}
