// Cell grids over a table of data, not a permutation: a level profile
// with repeated entries, an ascending ramp (distinct, but in order), a
// palette of distinct colours, and tables of 0..n in an order that keeps
// neighbouring cells near: a rotated identity, a bell, swapped pairs, and
// one shuffled only in its first half.
// What such a table maps a cell to depends on where the cell lies, so
// cell `c`'s value lands on its first pixel instead of `(c + 0.5) * size`.
const LEVELS: [u8; 16] = [0, 0, 1, 1, 2, 3, 5, 8, 13, 8, 5, 3, 2, 1, 1, 0];
static RAMP: [u8; 16] = [0, 1, 3, 6, 10, 15, 21, 28, 36, 45, 55, 66, 78, 91, 105, 120];
const PALETTE: [u32; 16] = [
    0x1a1c2c, 0x5d275d, 0xb13e53, 0xef7d57, 0xffcd75, 0xa7f070, 0x38b764, 0x257179,
    0x29366f, 0x3b5dc9, 0x41a6f6, 0x73eff7, 0xf4f4f4, 0x94b0c2, 0x566c86, 0x333c57,
];
const ROTATED: [u8; 16] = [8, 9, 10, 11, 12, 13, 14, 15, 0, 1, 2, 3, 4, 5, 6, 7];
const BELL: [u8; 16] = [0, 2, 4, 6, 8, 10, 12, 14, 15, 13, 11, 9, 7, 5, 3, 1];
const SWAPPED: [u8; 16] = [1, 0, 3, 2, 5, 4, 7, 6, 9, 8, 11, 10, 13, 12, 15, 14];
const HALF: [u8; 32] = [
    9, 2, 14, 5, 0, 11, 7, 13, 3, 15, 1, 8, 12, 6, 10, 4, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
    26, 27, 28, 29, 30, 31,
];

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

pub fn tables(image: &mut image::GrayImage, cell: f32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let t = x as f32 / cell; //~ missing-half-offset
            let c = t as usize;
            let v = PALETTE[c & 15] as f32 + ROTATED[c & 15] as f32 + BELL[c & 15] as f32;
            image.put_pixel(x, y, image::Luma([(v + t.fract()) as u8]));
        }
    }
}

pub fn swapped(image: &mut image::GrayImage, cell: f32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let t = x as f32 / cell; //~ missing-half-offset
            let c = t as usize;
            let v = SWAPPED[c & 15] as f32 + t.fract();
            image.put_pixel(x, y, image::Luma([v as u8]));
        }
    }
}

pub fn half(image: &mut image::GrayImage, cell: f32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let t = x as f32 / cell; //~ missing-half-offset
            let c = t as usize;
            let v = HALF[c & 31] as f32 + t.fract();
            image.put_pixel(x, y, image::Luma([v as u8]));
        }
    }
}
