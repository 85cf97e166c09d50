// Already centered, jittered, or not a pixel mapping at all.
pub fn centered(width: u32, height: u32) -> Vec<(f32, f32)> {
    let mut out = Vec::new();
    for y in 0..height {
        for x in 0..width {
            let u = (x as f32 + 0.5) / width as f32;
            let v = (y as f32 + 0.5) / height as f32;
            out.push((u, v));
        }
    }
    out
}

pub fn jittered(width: u32, rand: impl Fn() -> f32) -> Vec<f32> {
    (0..width).map(|x| (x as f32 + rand()) / width as f32).collect()
}

pub fn linspace(n: usize) -> Vec<f32> {
    (0..n).map(|i| i as f32 / n as f32).collect()
}

pub fn hann(n: usize) -> Vec<f32> {
    (0..n)
        .map(|i| 0.5 - 0.5 * (2.0 * std::f32::consts::PI * i as f32 / (n - 1) as f32).cos())
        .collect()
}

pub fn progress(done: u32, total: u32) -> f32 {
    done as f32 / total as f32
}

pub fn tile_of(x: u32, tile_width: u32) -> f32 {
    (x as f32 / tile_width as f32).floor()
}

pub fn pixel00(viewport_u: f32, width: u32, corner: f32) -> Vec<f32> {
    let delta_u = viewport_u / width as f32;
    let pixel00_loc = corner + 0.5 * delta_u;
    (0..width).map(|i| pixel00_loc + i as f32 * delta_u).collect()
}

pub fn rows_of_flat_buffer(pixels: &[u8], width: usize) -> Vec<f32> {
    let mut out = Vec::new();
    for (i, _p) in pixels.iter().enumerate() {
        out.push(i as f32 / width as f32);
    }
    out
}
