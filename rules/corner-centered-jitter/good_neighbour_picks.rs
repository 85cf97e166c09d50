// Random neighbours picked around the pixel center, by rounding, by whole
// pixels, or with an offset in [0, 1) that truncation keeps on the pixel.
use image::RgbImage;
use rand::Rng;

pub fn scatter(src: &RgbImage, out: &mut RgbImage, rng: &mut impl Rng) {
    let (w, h) = src.dimensions();
    for y in 0..h {
        for x in 0..w {
            let cx = (x as f32 + 0.5 + rng.gen_range(-2.0..2.0)).clamp(0.0, (w - 1) as f32) as u32;
            let rx = (x as f32 + rng.gen_range(-2.0..2.0)).round().max(0.0) as u32;
            let wx = (x as i32 + rng.gen_range(-2..=2)).max(0) as u32;
            let ux = (x as f32 + rng.gen::<f32>()) as u32;
            let sy = y.min(h - 1);
            let p = *src.get_pixel(cx.min(w - 1), sy);
            let q = *src.get_pixel(rx.min(w - 1), sy);
            let r = *src.get_pixel(wx.min(w - 1), sy);
            let s = *src.get_pixel(ux.min(w - 1), sy);
            out.put_pixel(x, y, if p == q { r } else { s });
        }
    }
}
