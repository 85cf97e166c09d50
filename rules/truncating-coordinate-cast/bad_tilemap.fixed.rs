// halfpixel-test: unsafe-fixes
// Tile maps, chunked worlds and mouse picking that truncate a signed
// position to a tile coordinate.
use bevy::prelude::*;
use glam::{IVec2, Vec2};

pub const TILE_SIZE: f32 = 16.0;
pub const CHUNK_SIZE: f32 = 32.0;

pub fn world_to_tile(world_x: f32, world_y: f32) -> (i32, i32) {
    let tx = (world_x / TILE_SIZE).floor() as i32; //~ truncating-coordinate-cast
    let ty = (world_y / TILE_SIZE).floor() as i32; //~ truncating-coordinate-cast
    (tx, ty)
}

pub fn tile_under_player(transform: &Transform) -> IVec2 {
    IVec2::new(
        (transform.translation.x / TILE_SIZE) as i32, //~ truncating-coordinate-cast
        (transform.translation.y / TILE_SIZE) as i32, //~ truncating-coordinate-cast
    )
}

pub fn chunk_of(pos: Vec2) -> IVec2 {
    (pos / CHUNK_SIZE).floor().as_ivec2() //~ truncating-coordinate-cast
}

pub struct Grid {
    pub origin: Vec2,
    pub cell_size: f32,
}

impl Grid {
    pub fn cell_at(&self, cursor_world: Vec2) -> (i32, i32) {
        let col = ((cursor_world.x - self.origin.x) / self.cell_size).floor() as i32; //~ truncating-coordinate-cast
        let row = ((cursor_world.y - self.origin.y) / self.cell_size).floor() as i32; //~ truncating-coordinate-cast
        (col, row)
    }
}

pub fn voxel_index(p: [f32; 3], voxel_size: f32) -> [isize; 3] {
    let inv = 1.0 / voxel_size;
    let world_pos = p;
    [
        (world_pos[0] * inv).floor() as isize, //~ truncating-coordinate-cast
        (world_pos[1] * inv).floor() as isize, //~ truncating-coordinate-cast
        (world_pos[2] * inv).floor() as isize, //~ truncating-coordinate-cast
    ]
}

pub fn block_at(player_pos: Vec2, block_size: f32) -> IVec2 {
    let bx = player_pos.x / block_size;
    let by = player_pos.y / block_size;
    IVec2::new(bx.floor() as i32, by.floor() as i32) //~ truncating-coordinate-cast
}

pub fn chunk_column(world_x: f32) -> i32 {
    // `trunc()` spelled out truncates just the same.
    (world_x / CHUNK_SIZE).floor() as i32 //~ truncating-coordinate-cast
}

pub fn chunk_row(world_y: f32) -> i32 {
    f32::floor(world_y / CHUNK_SIZE) as i32 //~ truncating-coordinate-cast
}
