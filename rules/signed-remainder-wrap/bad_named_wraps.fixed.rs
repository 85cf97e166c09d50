// halfpixel-test: unsafe-fixes
// Wraps that only names say are wraps (a tile map's chunk size, a map's
// width, a texture coordinate): the fixes are not safe.
pub const CHUNK_SIZE: i32 = 32;

pub fn local_in_chunk(tile_x: i32, tile_y: i32) -> (i32, i32) {
    (tile_x.rem_euclid(CHUNK_SIZE), tile_y.rem_euclid(CHUNK_SIZE)) //~ signed-remainder-wrap
}

pub fn scroll(mut cam_x: i32, speed: i32, map_width: i32) -> i32 {
    cam_x -= speed;
    cam_x = cam_x.rem_euclid(map_width); //~ signed-remainder-wrap
    cam_x
}

pub fn repeat_u(u: f32, scroll_t: f32) -> f32 {
    (u - scroll_t).rem_euclid(1.0) //~ signed-remainder-wrap
}

pub fn wrap_left(x: i32, width: i32) -> i32 {
    let nx = x - 1;
    nx.rem_euclid(width) //~ signed-remainder-wrap
}
