// The same helper, used around the pixel center or not on a pixel.
use rand::Rng;

fn jitter(rng: &mut impl Rng) -> f32 {
    rng.gen::<f32>() - 0.5
}

pub fn render(img: &mut image::RgbImage, rng: &mut impl Rng) {
    let (w, h) = img.dimensions();
    for y in 0..h {
        for x in 0..w {
            let u = (x as f32 + 0.5 + jitter(rng)) / w as f32;
            let v = (y as f32 + rng.gen::<f32>()) / h as f32;
            img.put_pixel(x, y, shade(u, v));
        }
    }
}

pub fn scatter(points: &mut Vec<f32>, n: usize, rng: &mut impl Rng) {
    // `n` particles, not pixels.
    for i in 0..n {
        points.push((i as f32 + jitter(rng)) / n as f32);
    }
}

pub fn render_pairs(img: &mut image::RgbImage, rng: &mut impl Rng) {
    let (w, h) = img.dimensions();
    for y in 0..h {
        for x in 0..w {
            // The pair's second sample is centered, its first is no offset of `x`.
            let (angle, jy) = (rng.gen::<f32>() - 0.5, rng.gen::<f32>());
            let v = (y as f32 + jy) / h as f32;
            img.put_pixel(x, y, shade(angle, v));
        }
    }
}
