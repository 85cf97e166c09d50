// A scalar offset merged from branches: the finding goes on its read, with
// no fix (the half would go into each branch); other fixes still apply.
use rand::Rng;

fn shade(u: f32, v: f32) -> image::Rgb<u8> {
    image::Rgb([(u * 255.0) as u8, (v * 255.0) as u8, 0])
}

pub fn let_if(img: &mut image::RgbImage, rng: &mut impl Rng, wide: bool) {
    let (w, h) = img.dimensions();
    for y in 0..h {
        for x in 0..w {
            let jx = if wide {
                rng.gen::<f32>() - 0.5
            } else {
                0.5 - rng.gen::<f32>()
            };
            let u = (x as f32 + jx) / w as f32; //~ corner-centered-jitter
            let v = (y as f32 + 0.5) / h as f32;
            img.put_pixel(x, y, shade(u, v));
        }
    }
}

pub fn reassigned(img: &mut image::RgbImage, rng: &mut impl Rng, soft: bool) {
    let (w, h) = img.dimensions();
    for y in 0..h {
        for x in 0..w {
            let mut jx = rng.gen::<f32>() - 0.5;
            if soft {
                jx = rng.gen::<f32>() - 0.5;
            }
            let u = (x as f32 + jx) / w as f32; //~ corner-centered-jitter
            img.put_pixel(x, y, shade(u, 0.0));
        }
    }
}

pub fn plain(img: &mut image::RgbImage, rng: &mut impl Rng) {
    let (w, h) = img.dimensions();
    for y in 0..h {
        for x in 0..w {
            let u = (x as f32 + rng.gen::<f32>()) / w as f32; //~ corner-centered-jitter
            img.put_pixel(x, y, shade(u, 0.0));
        }
    }
}
