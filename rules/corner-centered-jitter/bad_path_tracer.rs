// Path tracers and samplers that jitter around the pixel corner.
use glam::{UVec2, Vec2};
use rand::Rng;

fn render(width: u32, height: u32, spp: u32, rng: &mut impl Rng) -> Vec<f32> {
    let mut out = Vec::new();
    for y in 0..height {
        for x in 0..width {
            let mut acc = 0.0;
            for _ in 0..spp {
                let u = (x as f32 + rng.gen::<f32>() - 0.5) / width as f32; //~ corner-centered-jitter
                let v = (y as f32 + rng.gen_range(-0.5..0.5)) / height as f32; //~ corner-centered-jitter
                acc += trace(u, v);
            }
            out.push(acc / spp as f32);
        }
    }
    out
}

// RTIOW's sampler: a uniform draw in `[0, 1)`.
fn random_double() -> f64 {
    rand::random::<f64>()
}

fn render_rtiow(img: &mut image::Rgb32FImage, image_width: u32, image_height: u32, samples: usize) {
    for j in 0..image_height {
        for i in 0..image_width {
            for _ in 0..samples {
                let u = (i as f64 + random_double() - 0.5) / image_width as f64; //~ corner-centered-jitter
                let v = (j as f64 - 0.5 + random_double()) / image_height as f64; //~ corner-centered-jitter
                img.put_pixel(i, j, shade(u, v));
            }
        }
    }
}

fn film_sample(px: u32, py: u32, res: UVec2) -> Vec2 {
    let jx = fastrand::f32() - 0.5; //~ corner-centered-jitter
    let jy = (fastrand::f32() - 0.5); //~ corner-centered-jitter
    let sx = px as f32 + jx;
    let sy = py as f32 + jy;
    Vec2::new(sx / res.x as f32, sy / res.y as f32)
}

fn ndc_sample(x: u32, y: u32, w: u32, h: u32) -> (f32, f32) {
    let sx = 2.0 * (x as f32 + (rand::random::<f32>() - 0.5)) / w as f32 - 1.0; //~ corner-centered-jitter
    let sy = 1.0 - 2.0 * (y as f32 + (-0.5 + rand::random::<f32>())) / h as f32; //~ corner-centered-jitter
    (sx, sy)
}

fn uv_vector(pixel: UVec2, size: UVec2, rng: &mut impl Rng) -> Vec2 {
    let jitter = Vec2::new(rng.gen::<f32>() - 0.5, rng.gen::<f32>() - 0.5); //~ corner-centered-jitter
    (pixel.as_vec2() + jitter) / size.as_vec2()
}

fn pixel_ray(x: u32, y: u32, width: u32, height: u32, rng: &mut impl Rng) -> (f32, f32) {
    // Only the names say `x` and `width` are a pixel and its extent: unsafe fix.
    let u = (x as f32 + rng.gen::<f32>() - 0.5) / width as f32; //~ corner-centered-jitter
    let v = (y as f32 - 0.5 + rng.gen::<f32>()) / height as f32; //~ corner-centered-jitter
    (u, v)
}
