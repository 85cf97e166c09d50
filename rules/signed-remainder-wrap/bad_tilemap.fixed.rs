// A wrapping tile map and a scrolling background: coordinates go negative
// when the camera moves left or up.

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

pub fn sample_wrapped(src: &[u32], width: usize, x: i64, offset_x: i64) -> u32 {
    let sx = (x + offset_x).rem_euclid(width as i64); //~ signed-remainder-wrap
    src[sx as usize]
}
