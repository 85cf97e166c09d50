// A tile-map shader that finds the tile under a world position.
struct Map {
    origin: vec2<f32>,
    tile_size: f32,
}

@group(0) @binding(0) var<uniform> map: Map;
@group(0) @binding(1) var tiles: texture_2d<u32>;

@fragment
fn fs_main(@location(0) world_pos: vec2<f32>) -> @location(0) vec4<f32> {
    let tile = vec2<i32>((world_pos - map.origin) / map.tile_size); //~ truncating-coordinate-cast
    let id = textureLoad(tiles, tile, 0).r;
    return vec4<f32>(f32(id) / 255.0, 0.0, 0.0, 1.0);
}
