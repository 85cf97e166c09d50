// Texture and cell coordinates whose sign comes from elsewhere: a dot
// product, a camera-relative position, an explicit truncating call. `as`
// and `trunc` round toward zero, so every cell left of or behind the
// origin is off by one, and cell 0 is twice as wide.
use glam::{IVec2, Vec2, Vec3};

pub fn stripe(p: Vec3, axis: Vec3, stripes: &[[u8; 3]]) -> [u8; 3] {
    // How far along `axis` the point lies: negative behind the origin.
    let t = (p.dot(axis) * 8.0).floor() as i32; //~ truncating-coordinate-cast
    stripes[t.rem_euclid(stripes.len() as i32) as usize]
}

pub fn ground_texel(world: Vec3, camera: Vec3, img: &image::GrayImage) -> u8 {
    let rel = world - camera;
    let tx = ((rel.x * 4.0).floor() as i32).rem_euclid(img.width() as i32); //~ truncating-coordinate-cast
    let ty = ((rel.z * 4.0).floor() as i32).rem_euclid(img.height() as i32); //~ truncating-coordinate-cast
    img.get_pixel(tx as u32, ty as u32).0[0]
}

pub fn cell_under(cursor: Vec2, start: Vec2, cell_size: f32, cells: &[u8], cols: i32) -> u8 {
    let mut p = cursor;
    p -= start;
    let c: IVec2 = (p / cell_size).floor().as_ivec2(); //~ truncating-coordinate-cast
    cells[(c.y.rem_euclid(cols) * cols + c.x.rem_euclid(cols)) as usize]
}

pub fn chunk_column(world_x: f32, origin_x: f32, map: &[u8], chunks: usize) -> u8 {
    let c = libm::floorf((world_x - origin_x) / 32.0) as i32; //~ truncating-coordinate-cast
    map[c.rem_euclid(chunks as i32) as usize]
}

pub fn row_of(py: f32, oy: f32, rows: &[u8]) -> u8 {
    let r = f32::floor(py - oy) as i64; //~ truncating-coordinate-cast
    rows[r.rem_euclid(rows.len() as i64) as usize]
}

pub fn dither(px: f32, pattern: &[u8; 16]) -> u8 {
    // Pixel centers sit at `.5`: the first one is at -0.5 after the shift.
    let k = (px - 0.5).floor() as i32; //~ truncating-coordinate-cast
    pattern[(k & 15) as usize]
}
