// Value noise through a permutation table: `PERM` is a `static` whose
// literal is the 256 integers 0..=255 shuffled, so what it maps a cell to
// is a hash of the cell. Where the lattice lies no pixel sees, so the cell
// grid needs no half-pixel offset: read through a helper (`PERM[i & 255]`)
// or directly.
static PERM: [u8; 256] = [
    238, 162, 134, 78, 222, 66, 227, 236, 6, 13, 185, 21, 112, 246, 111, 186,
    15, 93, 123, 83, 202, 242, 124, 91, 39, 95, 182, 14, 170, 75, 243, 29,
    233, 117, 43, 195, 212, 127, 77, 50, 203, 156, 149, 151, 4, 235, 37, 49,
    160, 176, 84, 192, 67, 92, 148, 137, 62, 204, 53, 61, 136, 80, 223, 189,
    194, 103, 82, 181, 135, 32, 207, 71, 106, 89, 217, 74, 180, 73, 163, 27,
    64, 231, 225, 146, 102, 57, 69, 166, 19, 72, 175, 94, 226, 250, 244, 116,
    90, 245, 147, 206, 237, 45, 158, 171, 218, 104, 56, 54, 201, 184, 88, 33,
    79, 65, 140, 113, 105, 125, 31, 183, 188, 110, 239, 254, 60, 251, 114, 247,
    86, 63, 241, 85, 100, 138, 232, 34, 46, 129, 143, 70, 35, 211, 200, 52,
    154, 172, 150, 219, 177, 253, 230, 99, 159, 152, 96, 16, 36, 101, 118, 115,
    0, 126, 5, 174, 10, 22, 208, 119, 153, 229, 214, 248, 47, 76, 199, 131,
    12, 3, 240, 8, 17, 228, 141, 197, 107, 173, 51, 97, 224, 179, 108, 120,
    130, 142, 20, 220, 221, 145, 28, 128, 2, 9, 1, 196, 144, 7, 161, 18,
    26, 190, 68, 81, 191, 213, 121, 165, 193, 167, 40, 209, 187, 30, 44, 157,
    58, 25, 205, 109, 11, 215, 255, 178, 59, 249, 168, 41, 198, 155, 210, 87,
    42, 169, 216, 24, 98, 164, 38, 139, 133, 122, 55, 132, 23, 48, 234, 252,
];

fn hash(i: usize) -> f32 {
    PERM[i & 255] as f32 / 255.0
}

pub fn helper_noise(image: &mut image::GrayImage, scale: f32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let t = x as f32 / scale;
            let c = t as usize;
            let w = t.fract();
            let v = hash(c) + (hash(c + 1) - hash(c)) * w;
            image.put_pixel(x, y, image::Luma([(v * 255.0) as u8]));
        }
    }
}

pub fn direct_noise(image: &mut image::GrayImage, scale: f32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let t = x as f32 / scale;
            let xi = t as usize;
            let f = t.fract();
            let a = PERM[(xi & 255) + y as usize % 256] as f32 / 255.0;
            let b = PERM[((xi + 1) & 255) + y as usize % 256] as f32 / 255.0;
            let s = f * f * (3.0 - 2.0 * f);
            image.put_pixel(x, y, image::Luma([((a + (b - a) * s) * 255.0) as u8]));
        }
    }
}
