// A tile map whose `fill_tiles` takes a signed tile position beside an
// unsigned size, named `tx, ty` and `tw, th`: tiles left of the camera
// have negative positions, and truncation puts the tile at -0.5 on tile 0.
const TILE: f32 = 16.0;

pub trait Map {
    fn fill_tiles(&mut self, tx: i32, ty: i32, tw: u32, th: u32);
}

pub fn visible<M: Map>(m: &mut M, wx: f32, cam: f32) {
    m.fill_tiles(((wx - cam) / TILE) as i32, 0, 4, 4); //~ truncating-coordinate-cast
}
