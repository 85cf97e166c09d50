// Look-alikes: floored tile coordinates, non-negative positions, sizes and
// counts, unsigned results, and integer arithmetic.
use glam::{IVec2, Vec2};

pub const TILE_SIZE: f32 = 16.0;

pub fn world_to_tile(world_x: f32, world_y: f32) -> (i32, i32) {
    ((world_x / TILE_SIZE).floor() as i32, (world_y / TILE_SIZE).floor() as i32)
}

pub fn chunk_of(pos: Vec2, chunk_size: f32) -> IVec2 {
    (pos / chunk_size).floor().as_ivec2()
}

pub fn tiles_across(screen_width: f32) -> i32 {
    (screen_width / TILE_SIZE).ceil() as i32
}

pub fn visible_tiles(view_width: f32, tile_size: f32) -> i32 {
    (view_width / tile_size) as i32 + 2
}

pub fn cursor_cell(cursor_x: f32, cell_size: f32) -> i32 {
    (cursor_x / cell_size) as i32
}

pub fn distance_in_tiles(a: Vec2, b: Vec2) -> i32 {
    ((a - b).length() / TILE_SIZE) as i32
}

pub fn abs_tile(world_x: f32) -> i32 {
    (world_x.abs() / TILE_SIZE) as i32
}

pub fn clamped_tile(world_x: f32, map_tiles: i32) -> i32 {
    ((world_x / TILE_SIZE) as i32).clamp(0, map_tiles - 1)
}

pub fn unsigned_tile(world_x: f32) -> usize {
    (world_x / TILE_SIZE) as usize
}

pub fn int_tile(world_x: i32, tile: i32) -> i32 {
    world_x.div_euclid(tile)
}

pub fn pixel_tile(px: u32, tile_size: u32) -> i32 {
    (px as f32 / tile_size as f32) as i32
}

pub fn positive_tile(pos_x: f32, tile_size: f32) -> i32 {
    (pos_x.max(0.0) / tile_size) as i32
}

pub fn scaled(pos_x: f32, zoom: f32) -> i32 {
    (pos_x / zoom) as i32
}

pub fn cell_at(world_x: f32, origin_x: f32, cell_size: f32) -> Option<i32> {
    // Negative positions return early: truncation equals floor after it.
    let rel = world_x - origin_x;
    if rel < 0.0 {
        return None;
    }
    Some((rel / cell_size) as i32)
}

pub fn tiles_spanned(bounds: &Aabb, tile_size: f32) -> (i32, i32) {
    // A box's size in tiles, not a position.
    let cols = ((bounds.max.x - bounds.min.x) / tile_size) as i32;
    let rows = ((bounds.max.y - bounds.min.y) / tile_size) as i32;
    (cols, rows)
}

pub fn tile_in_bounds(world_x: f32, min_x: f32, max_x: f32, tile_size: f32) -> i32 {
    // Clamped to `min_x` first: the difference is never negative.
    let world_x = world_x.clamp(min_x, max_x);
    ((world_x - min_x) / tile_size) as i32
}
