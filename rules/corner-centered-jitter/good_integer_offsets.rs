// Integer neighbour offsets converted to float before the add: a random
// neighbour, not a sub-pixel jitter.
use rand::Rng;

pub fn neighbour_uv(img: &image::RgbImage, rng: &mut impl Rng) -> Vec<f32> {
    let (w, h) = img.dimensions();
    let mut out = Vec::new();
    for y in 0..h {
        for x in 0..w {
            let u = (x as f32 + rng.gen_range(-1..=1) as f32) / w as f32;
            let dy: i32 = rng.gen_range(-1..=1);
            let v = (y as f32 + dy as f32) / h as f32;
            out.push(u * v);
        }
    }
    out
}
