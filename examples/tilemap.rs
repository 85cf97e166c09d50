//! A tile map in world coordinates that can be negative.

pub const TILE_SIZE: f32 = 16.0;
pub const CHUNK: i32 = 32;

pub fn tile_at(world_x: f32, world_y: f32) -> (i32, i32) {
    let tx = (world_x / TILE_SIZE) as i32;
    let ty = (world_y / TILE_SIZE) as i32;
    (tx, ty)
}

pub fn local_in_chunk(tile_x: i32, tile_y: i32) -> (i32, i32) {
    (tile_x % CHUNK, tile_y % CHUNK)
}

pub fn neighbour(x: i32, dx: i32, width: i32) -> i32 {
    (x + dx) % width
}
