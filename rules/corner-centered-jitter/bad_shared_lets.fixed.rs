// Offsets read elsewhere too, or made by a branch: no safe fix, or none.
use glam::{UVec2, Vec2};
use rand::Rng;

pub fn uv(pixel: UVec2, size: UVec2, rng: &mut impl Rng) -> (Vec2, f32) {
    let jx = rng.gen::<f32>() - 0.5;
    let jy = rng.gen::<f32>() - 0.5;
    let uv = (pixel.as_vec2() + Vec2::new(jx, jy)) / size.as_vec2(); //~ corner-centered-jitter
    (uv, jx * jy)
}

fn shade(u: f32, v: f32) -> image::Rgb<u8> {
    image::Rgb([(u * 255.0) as u8, (v * 255.0) as u8, 0])
}

pub fn render(img: &mut image::RgbImage, rng: &mut impl Rng, wide: bool) {
    let (w, h) = img.dimensions();
    for y in 0..h {
        for x in 0..w {
            let (jx, jy) = if wide { //~ corner-centered-jitter
                (rng.gen::<f32>() - 0.5, rng.gen::<f32>() - 0.5)
            } else {
                (0.5 - rng.gen::<f32>(), 0.5 - rng.gen::<f32>())
            };
            let u = (x as f32 + jx) / w as f32;
            let v = (y as f32 + jy) / h as f32;
            img.put_pixel(x, y, shade(u, v));
        }
    }
}
