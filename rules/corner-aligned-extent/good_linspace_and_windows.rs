// Linspace, window functions and colour ramps: `i / (n - 1)` where `n` is a
// count of samples, not a pixel extent, is exactly right.
use std::f32::consts::PI;

pub fn linspace(start: f32, end: f32, n: usize) -> Vec<f32> {
    (0..n)
        .map(|i| start + (end - start) * i as f32 / (n - 1) as f32)
        .collect()
}

pub fn hann_window(len: usize) -> Vec<f32> {
    (0..len)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f32 / (len - 1) as f32).cos())
        .collect()
}

pub fn gradient_stops(count: usize) -> Vec<f32> {
    let mut stops = Vec::with_capacity(count);
    for i in 0..count {
        stops.push(i as f32 / (count - 1) as f32);
    }
    stops
}

pub fn lut(size: usize) -> Vec<u8> {
    // A lookup table of `size` entries: `i` is an entry, not a pixel.
    (0..size)
        .map(|i| ((i as f32 / (size - 1) as f32).powf(2.2) * 255.0) as u8)
        .collect()
}

pub fn grid_lines(width: u32) -> Vec<f32> {
    // `0..=width` walks the width + 1 pixel edges: edges map to 0..1.
    (0..=width).map(|x| x as f32 / width as f32).collect()
}
