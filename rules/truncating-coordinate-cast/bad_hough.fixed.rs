// A Hough transform's accumulator: r = x cos + y sin is negative for many
// angles; the code shifts it by rmax and tests the sum against zero, but
// the cast truncated first, so r in (-1, 1) all votes in bin rmax.
use image::{GrayImage, ImageBuffer, Luma};

pub fn vote(image: &GrayImage, lut: &[(f32, f32)], rmax: i32) -> ImageBuffer<Luma<u32>, Vec<u32>> {
    let mut acc = ImageBuffer::new(2 * rmax as u32 + 1, lut.len() as u32);
    for (x, y, p) in image.enumerate_pixels() {
        if p[0] == 0 {
            continue;
        }
        for (m, (s, c)) in lut.iter().enumerate() {
            let r = (x as f32) * c + (y as f32) * s;
            let d = r.floor() as i32 + rmax; //~ truncating-coordinate-cast
            if d <= 2 * rmax && d >= 0 {
                let votes = acc.get_pixel(d as u32, m as u32)[0] + 1;
                acc.put_pixel(d as u32, m as u32, Luma([votes]));
            }
        }
    }
    acc
}
