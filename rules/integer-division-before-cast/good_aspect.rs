// Integer divisions of extents that are meant: tile counts, halves, and a
// quotient exact by construction.
const TILE: u32 = 16;

pub fn tiles(width: u32, height: u32) -> (f32, f32) {
    ((width / TILE) as f32, (height / TILE) as f32)
}

pub fn tiles_of(width: u32, tile_width: u32) -> f32 {
    (width / tile_width) as f32
}

pub fn double_wide(height: u32) -> f32 {
    let width = 2 * height;
    (width / height) as f32
}

pub fn center(img: &image::RgbImage) -> (f32, f32) {
    let (w, h) = img.dimensions();
    ((w / 2) as f32, (h / 2) as f32)
}

pub fn float_aspect(img: &image::RgbImage) -> f32 {
    let (w, h) = img.dimensions();
    w as f32 / h as f32
}
