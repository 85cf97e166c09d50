// Jitter in `[-1.5, 1.5)` around a pixel index already written in
// parentheses, `(x as f32)`: the samples are centred on the pixel's
// corner. The fix adds the half inside the parentheses that are there,
// `(x as f32 + 0.5)`, not in a second pair.
use rand::Rng;

pub fn scatter(src: &image::GrayImage, out: &mut image::GrayImage, rng: &mut impl Rng) {
    for (x, y, p) in out.enumerate_pixels_mut() {
        let sx = ((x as f32 + 0.5) + rng.gen_range(-1.5f32..1.5)).max(0.0) as u32; //~ corner-centered-jitter
        *p = *src.get_pixel(sx.min(src.width() - 1), y);
    }
}
