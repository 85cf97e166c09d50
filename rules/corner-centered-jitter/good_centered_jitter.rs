// Jitter that is already centered on the pixel, or is not a pixel sample.
use rand::Rng;

struct Camera {
    pixel00_loc: Vec3,
    pixel_delta_u: Vec3,
    pixel_delta_v: Vec3,
}

impl Camera {
    // RTIOW v4: the offset is relative to `pixel00_loc`, which already
    // carries the half pixel.
    fn get_ray(&self, i: usize, j: usize) -> Ray {
        let offset = Vec3::new(random_double() - 0.5, random_double() - 0.5, 0.0);
        let pixel_sample = self.pixel00_loc
            + ((i as f64 + offset.x()) * self.pixel_delta_u)
            + ((j as f64 + offset.y()) * self.pixel_delta_v);
        Ray::new(self.center, pixel_sample - self.center)
    }
}

fn correct_jitter(width: u32, height: u32, rng: &mut impl Rng) {
    for y in 0..height {
        for x in 0..width {
            // `rand()` in [0, 1): mean 0.5, the pixel center.
            let u = (x as f32 + rng.gen::<f32>()) / width as f32;
            // centered, then jittered around the center
            let v = (y as f32 + 0.5 + rng.gen_range(-0.5..0.5)) / height as f32;
            shade(u, v);
        }
    }
}

fn tent_filter(x: u32, width: u32) -> f32 {
    // A tent filter: two samples, a different filter shape; not this rule.
    (x as f32 + 0.5 + (rand() - rand())) / width as f32
}

fn jittered_vertex(pos: Vec2, scale: f32) -> Vec2 {
    // A continuous position, not a pixel index.
    pos + Vec2::new(fastrand::f32() - 0.5, fastrand::f32() - 0.5) * scale
}

fn dither(value: f32) -> u8 {
    // Dithering a colour value before quantization.
    ((value * 255.0) + (fastrand::f32() - 0.5)).clamp(0.0, 255.0) as u8
}

fn blue_noise_offset(x: u32, width: u32, offset: f32) -> f32 {
    // An unknown term after normalization may carry the half.
    (x as f32 + rand() - 0.5) / width as f32 + offset
}

fn particle_spawn(i: usize, count: usize) -> f32 {
    // `count` particles, not pixels.
    (i as f32 + rand() - 0.5) / count as f32
}

fn stratified(i: u32, n: u32, rng: &mut impl rand::Rng) -> f32 {
    // A stratum of `n`, not a pixel: no name or code says otherwise.
    (i as f32 + rng.gen::<f32>() - 0.5) / n as f32
}
