// Nearest-neighbour resizes whose mapping lacks the half offset, then
// rounded: `floor()` alone, or dropping the `+ 0.5`, would leave the
// result half a pixel off, so these get no fix (the mapping needs
// `(x + 0.5) * scale`).
use image::GrayImage;

pub fn resize_rounded(src: &GrayImage, dst_w: u32, dst_h: u32) -> GrayImage {
    let (src_w, src_h) = src.dimensions();
    let scale_x = src_w as f32 / dst_w as f32;
    let scale_y = src_h as f32 / dst_h as f32;
    let mut dst = GrayImage::new(dst_w, dst_h);
    for y in 0..dst_h {
        for x in 0..dst_w {
            let sx = (x as f32 * scale_x + 0.5) as u32; //~ round-to-pixel missing-half-offset
            let sy = (y as f32 * scale_y).round() as u32; //~ round-to-pixel
            dst.put_pixel(x, y, *src.get_pixel(sx.min(src_w - 1), sy.min(src_h - 1)));
        }
    }
    dst
}
