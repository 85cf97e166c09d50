// Shifted coordinates that truncation does not move.
use image::{GrayImage, ImageBuffer, Luma};

pub fn vote_floored(image: &GrayImage, lut: &[(f32, f32)], rmax: i32) -> ImageBuffer<Luma<u32>, Vec<u32>> {
    let mut acc = ImageBuffer::new(2 * rmax as u32 + 1, lut.len() as u32);
    for (x, y, _) in image.enumerate_pixels() {
        for (m, (s, c)) in lut.iter().enumerate() {
            let r = (x as f32) * c + (y as f32) * s;
            let d = r.floor() as i32 + rmax;
            if d >= 0 && d <= 2 * rmax {
                acc.put_pixel(d as u32, m as u32, Luma([1]));
            }
        }
    }
    acc
}

pub fn vote_unsigned(image: &GrayImage, rmax: i32) -> ImageBuffer<Luma<u32>, Vec<u32>> {
    // A distance is never negative: the test only bounds the top.
    let mut acc = ImageBuffer::new(2 * rmax as u32 + 1, 1);
    for (x, y, _) in image.enumerate_pixels() {
        let r = ((x * x + y * y) as f32).sqrt();
        let d = r as i32 + rmax;
        if d >= 0 && d <= 2 * rmax {
            acc.put_pixel(d as u32, 0, Luma([1]));
        }
    }
    acc
}

pub fn untested(lut: &[(f32, f32)], rmax: i32) -> Vec<i32> {
    // Shifted but never tested nor used as a coordinate.
    lut.iter().map(|(s, c)| (s + c) as i32 + rmax).collect()
}
