// A jitter helper, and a mirrored offset: `0.5 - rand()` is as zero-mean
// as `rand() - 0.5`.
use rand::Rng;

fn jitter(rng: &mut impl Rng) -> f32 {
    rng.gen::<f32>() - 0.5
}

pub fn render(img: &mut image::RgbImage, rng: &mut impl Rng) {
    let (w, h) = img.dimensions();
    for y in 0..h {
        for x in 0..w {
            let u = (x as f32 + jitter(rng)) / w as f32; //~ corner-centered-jitter
            let v = (y as f32 + (0.5 - rng.gen::<f32>())) / h as f32; //~ corner-centered-jitter
            img.put_pixel(x, y, shade(u, v));
        }
    }
}

pub fn render_pairs(img: &mut image::RgbImage, rng: &mut impl Rng) {
    let (w, h) = img.dimensions();
    for y in 0..h {
        for x in 0..w {
            // A tuple of two samples is two samples, read field by field.
            let (jx, jy) = (rng.gen::<f32>() - 0.5, rng.gen::<f32>() - 0.5); //~ corner-centered-jitter
            let u = (x as f32 + jx) / w as f32;
            let v = (y as f32 + jy) / h as f32;
            img.put_pixel(x, y, shade(u, v));
        }
    }
}
