// A wrapping tile map and a scrolling background: coordinates go negative
// when the camera moves left or up.
pub const CHUNK_SIZE: i32 = 32;

pub struct TileMap {
    pub width: i32,
    pub height: i32,
    pub tiles: Vec<u8>,
}

impl TileMap {
    pub fn neighbour(&self, x: i32, y: i32, dx: i32, dy: i32) -> u8 {
        let nx = (x + dx).rem_euclid(self.width); //~ signed-remainder-wrap
        let ny = (y + dy).rem_euclid(self.height); //~ signed-remainder-wrap
        self.tiles[(ny * self.width + nx) as usize]
    }

    pub fn left_of(&self, x: i32, y: i32) -> u8 {
        let lx = (x - 1).rem_euclid(self.width); //~ signed-remainder-wrap
        self.tiles[(y * self.width + lx) as usize]
    }

    pub fn above(&self, x: i32, y: i32) -> u8 {
        let uy = (y + -1).rem_euclid(self.height); //~ signed-remainder-wrap
        self.tiles[(uy * self.width + x) as usize]
    }
}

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

pub fn sample_wrapped(src: &[u32], width: usize, x: i64, offset_x: i64) -> u32 {
    let sx = (x + offset_x).rem_euclid(width as i64); //~ signed-remainder-wrap
    src[sx as usize]
}

pub fn wrap_left(x: i32, width: i32) -> i32 {
    let nx = x - 1;
    nx.rem_euclid(width) //~ signed-remainder-wrap
}
