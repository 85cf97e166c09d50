// halfpixel-test: unsafe-fixes
// World positions that can be negative, divided by a tile or cell size and
// truncated toward zero: tile 0 covers two tiles' worth of space.
const TILE_SIZE: f32 = 16.0;

struct Camera {
    position: vec2<f32>,
    tile_size: f32,
}

struct Grid {
    origin: vec2<f32>,
    cell_size: f32,
}

@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> grid: Grid;
@group(0) @binding(2) var tiles: texture_2d<u32>;

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) world_position: vec3<f32>,
}

@fragment
fn fs_tile(in: VertexOutput) -> @location(0) vec4<f32> {
    let tile = vec2<i32>(in.world_position.xy / TILE_SIZE); //~ truncating-coordinate-cast
    let id = textureLoad(tiles, tile, 0).r;
    return vec4<f32>(f32(id) / 255.0);
}

@fragment
fn fs_checker(@location(0) pos: vec2<f32>) -> @location(0) vec4<f32> {
    let cx = i32((pos.x - grid.origin.x) / grid.cell_size); //~ truncating-coordinate-cast
    let cy = i32((pos.y - grid.origin.y) / grid.cell_size); //~ truncating-coordinate-cast
    return vec4<f32>(vec3<f32>(f32((cx + cy) & 1)), 1.0);
}

@fragment
fn fs_relative(@location(0) world_pos: vec2<f32>) -> @location(0) vec4<f32> {
    let tile = vec2<i32>((world_pos - camera.position) / camera.tile_size); //~ truncating-coordinate-cast
    return vec4<f32>(textureLoad(tiles, tile & vec2<i32>(63), 0)) / 255.0;
}
