// Value noise whose lattice cells are hashed by an xor-shift, a large odd
// multiplier or std's `Hash`: where the lattice lies, no pixel sees.
use std::hash::{Hash, Hasher};

fn xorshift(mut h: u32) -> u32 {
    h ^= h << 13;
    h ^= h >> 17;
    h ^ (h << 5)
}

pub fn xorshift_noise(image: &mut image::GrayImage, scale: f32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let t = x as f32 / scale;
            let cell = t as u32;
            let weight = t.fract();
            let a = xorshift(cell ^ (y << 16)) as f32 / u32::MAX as f32;
            let b = xorshift((cell + 1) ^ (y << 16)) as f32 / u32::MAX as f32;
            image.put_pixel(x, y, image::Luma([((a + (b - a) * weight) * 255.0) as u8]));
        }
    }
}

pub fn multiplied_noise(image: &mut image::GrayImage, scale: f32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let t = x as f32 / scale;
            let cell = t as u32;
            let weight = t - t.floor();
            let a = (cell.wrapping_mul(2654435761) >> 24) as f32 / 255.0;
            let b = ((cell + 1).wrapping_mul(2654435761) >> 24) as f32 / 255.0;
            image.put_pixel(x, y, image::Luma([((a + (b - a) * weight) * 255.0) as u8]));
        }
    }
}

pub fn hashed_noise(image: &mut image::GrayImage, scale: f32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let t = x as f32 / scale;
            let cell = t as u32;
            let weight = t.fract();
            let mut h = std::collections::hash_map::DefaultHasher::new();
            cell.hash(&mut h);
            let a = (h.finish() & 0xff) as f32 / 255.0;
            image.put_pixel(x, y, image::Luma([(a * weight * 255.0) as u8]));
        }
    }
}
