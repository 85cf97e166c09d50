// An inclusive range reaches its end: the interval shown is closed.
use rand::Rng;

pub fn render(img: &mut image::RgbImage, rng: &mut impl Rng) {
    let (w, h) = img.dimensions();
    for y in 0..h {
        for x in 0..w {
            let u = (x as f32 + rng.gen_range(0.0..=1.0)) / w as f32; //~ corner-centered-jitter
            img.put_pixel(x, y, image::Rgb([(u * 255.0) as u8, 0, 0]));
        }
    }
}
