// A scatter filter that copies each pixel from a random neighbour in a
// window around it. The offsets have mean 0, but around the pixel's
// corner, so truncating the sum picks the pixels up and left of it more
// often than those down and right.
use image::RgbImage;
use rand::Rng;

pub fn scatter(src: &RgbImage, out: &mut RgbImage, rng: &mut impl Rng) {
    let (w, h) = src.dimensions();
    for y in 0..h {
        for x in 0..w {
            let sx = (x as f32 + rng.gen_range(-2.0..2.0)).clamp(0.0, (w - 1) as f32) as u32; //~ corner-centered-jitter
            let sy = (y as f32 + rng.gen::<f32>() - 0.5).floor().max(0.0) as u32; //~ corner-centered-jitter
            out.put_pixel(x, y, *src.get_pixel(sx, sy.min(h - 1)));
        }
    }
}
