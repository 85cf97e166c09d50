// The file's PERM is a permutation, but this function reads its own local
// `const PERM` (a data ramp with the same name) that shadows it.
static PERM: [u8; 16] = [7, 3, 12, 0, 9, 14, 1, 5, 11, 2, 15, 8, 4, 13, 6, 10];

pub fn noise(image: &mut image::GrayImage, cell: f32) -> u8 {
    PERM[(cell as usize) & 15]
}

pub fn ramp(image: &mut image::GrayImage, cell: f32) {
    const PERM: [u8; 16] = [0, 1, 3, 6, 10, 15, 21, 28, 36, 45, 55, 66, 78, 91, 105, 120];
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let t = x as f32 / cell; //~ missing-half-offset
            let c = t as usize;
            let w = t.fract();
            let a = PERM[c & 15] as f32;
            let b = PERM[(c + 1) & 15] as f32;
            image.put_pixel(x, y, image::Luma([(a + (b - a) * w) as u8]));
        }
    }
}
