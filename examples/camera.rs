//! A small ray tracer's camera, written the way many tutorials write it.
//! `cargo run --release -- check examples` reports the pixel-math bugs.

pub struct Camera {
    pub width: u32,
    pub height: u32,
    pub aspect: f32,
}

impl Camera {
    /// Primary ray directions in view space, one per pixel.
    pub fn primary_rays(&self) -> Vec<[f32; 3]> {
        let (width, height) = (self.width, self.height);
        let mut rays = Vec::with_capacity((width * height) as usize);
        for y in 0..height {
            for x in 0..width {
                let ndc_x = 2.0 * (x as f32 / width as f32) - 1.0;
                let ndc_y = 1.0 - 2.0 * (y as f32 / height as f32);
                rays.push([ndc_x * self.aspect, ndc_y, -1.0]);
            }
        }
        rays
    }
}

/// "Ray Tracing in One Weekend" v3: corner-aligned UVs with jitter.
pub fn render(image_width: u32, image_height: u32, random_double: impl Fn() -> f64) -> Vec<(f64, f64)> {
    let mut samples = Vec::new();
    for j in (0..image_height).rev() {
        for i in 0..image_width {
            let u = (i as f64 + random_double()) / (image_width - 1) as f64;
            let v = (j as f64 + random_double()) / (image_height - 1) as f64;
            samples.push((u, v));
        }
    }
    samples
}

/// Antialiasing that centers the samples on the pixel corner.
pub fn jittered_uv(x: u32, y: u32, width: u32, height: u32, rng: &mut impl rand::Rng) -> (f32, f32) {
    let u = (x as f32 + rng.gen::<f32>() - 0.5) / width as f32;
    let v = (y as f32 + rng.gen::<f32>() - 0.5) / height as f32;
    (u, v)
}
