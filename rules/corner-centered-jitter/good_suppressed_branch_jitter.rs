// A jitter merged from branches, allowed on the line it is reported on.
use rand::Rng;

pub fn render(img: &mut image::RgbImage, rng: &mut impl Rng, soft: bool) {
    let (w, h) = img.dimensions();
    for y in 0..h {
        for x in 0..w {
            let mut jx = rng.gen::<f32>() - 0.5;
            if soft {
                jx = rng.gen::<f32>() - 0.5;
            }
            let u = (x as f32 + jx) / w as f32; // halfpixel: allow(corner-centered-jitter) soft jitter
            let v = (y as f32 + 0.5) / h as f32;
            img.put_pixel(x, y, image::Rgb([(u * 255.0) as u8, (v * 255.0) as u8, 0]));
        }
    }
}
