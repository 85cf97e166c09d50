// Cell grids over a table of data, not a permutation: a level profile
// with repeated entries and an ascending ramp (distinct, but in order).
// What such a table maps a cell to depends on where the cell lies, so
// cell `c`'s value lands on its first pixel instead of `(c + 0.5) * size`.
const LEVELS: [u8; 16] = [0, 0, 1, 1, 2, 3, 5, 8, 13, 8, 5, 3, 2, 1, 1, 0];
static RAMP: [u8; 16] = [0, 1, 3, 6, 10, 15, 21, 28, 36, 45, 55, 66, 78, 91, 105, 120];

pub fn levels(image: &mut image::GrayImage, cell: f32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let t = x as f32 / cell; //~ missing-half-offset
            let c = t as usize;
            let w = t.fract();
            let a = LEVELS[c & 15] as f32;
            let b = LEVELS[(c + 1) & 15] as f32;
            image.put_pixel(x, y, image::Luma([(a + (b - a) * w) as u8]));
        }
    }
}

pub fn ramp(image: &mut image::GrayImage, cell: f32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let t = x as f32 / cell; //~ missing-half-offset
            let c = t as usize;
            let w = t.fract();
            let a = RAMP[c & 15] as f32;
            let b = RAMP[(c + 1) & 15] as f32;
            image.put_pixel(x, y, image::Luma([(a + (b - a) * w) as u8]));
        }
    }
}
