// Look-alikes: floored tile coordinates, and unsigned conversions.
struct Map {
    origin: vec2<f32>,
    tile_size: f32,
}

@group(0) @binding(0) var<uniform> map: Map;
@group(0) @binding(1) var tiles: texture_2d<u32>;

@fragment
fn fs_floor(@location(0) world_pos: vec2<f32>) -> @location(0) vec4<f32> {
    let tile = vec2<i32>(floor((world_pos - map.origin) / map.tile_size));
    let id = textureLoad(tiles, tile, 0).r;
    return vec4<f32>(f32(id) / 255.0, 0.0, 0.0, 1.0);
}

@fragment
fn fs_unsigned(@location(0) world_pos: vec2<f32>) -> @location(0) vec4<f32> {
    let tile = vec2<u32>((world_pos - map.origin) / map.tile_size);
    let id = textureLoad(tiles, tile, 0).r;
    return vec4<f32>(f32(id) / 255.0, 0.0, 0.0, 1.0);
}

struct ViewRect { viewport: vec4<f32> }
@group(0) @binding(3) var<uniform> view_rect: ViewRect;

@fragment
fn viewport_tile(@builtin(position) frag_coord: vec4<f32>) -> @location(0) vec4<f32> {
    // A fragment lies inside its viewport: the difference is never negative.
    let tile = vec2<i32>((frag_coord.xy - view_rect.viewport.xy) / 16.0);
    return vec4<f32>(vec2<f32>(tile), 0.0, 1.0);
}
