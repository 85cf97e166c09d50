// halfpixel-test: unsafe-fixes
// The inverse of the corner-aligned mapping: a coordinate normalized to
// 0..1 scaled by `extent - 1` and turned into a texel of another image.
// The first and last texels get half the share of the others.

pub fn resize_nearest(src: &image::GrayImage, dst: &mut image::GrayImage) {
    let (sw, sh) = src.dimensions();
    let (dw, dh) = dst.dimensions();
    for y in 0..dh {
        for x in 0..dw {
            let u = (x as f32 + 0.5) / dw as f32;
            let v = (y as f32 + 0.5) / dh as f32;
            let sx = (u * (sw - 1) as f32).round() as u32; //~ corner-aligned-extent
            let sy = (v * (sh - 1) as f32) as u32; //~ corner-aligned-extent
            dst.put_pixel(x, y, *src.get_pixel(sx, sy));
        }
    }
}

