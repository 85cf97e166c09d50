// halfpixel-test: unsafe-fixes
// Nearest-neighbour and bilinear resizers in the "asymmetric" convention.
pub fn resize_nearest(src: &[u8], src_w: usize, src_h: usize, dst_w: usize, dst_h: usize) -> Vec<u8> {
    let mut dst = vec![0; dst_w * dst_h];
    for dy in 0..dst_h {
        let sy = (dy as f32 * src_h as f32 / dst_h as f32) as usize; //~ missing-half-offset
        for dx in 0..dst_w {
            let scale = src_w as f32 / dst_w as f32;
            let sx = (dx as f32 * scale) as usize; //~ missing-half-offset
            dst[dy * dst_w + dx] = src[sy.min(src_h - 1) * src_w + sx.min(src_w - 1)];
        }
    }
    dst
}

pub fn sample_positions(width: u32) -> Vec<f64> {
    (0..width).map(|i| f64::from(i) / f64::from(width)).collect() //~ missing-half-offset
}

pub fn resize_bilinear(src: &[f32], src_w: usize, dst_w: usize) -> Vec<f32> {
    let mut out = vec![0.0; dst_w];
    for x in 0..dst_w {
        let sx = x as f32 * (src_w as f32 / dst_w as f32); //~ missing-half-offset
        let x0 = sx.floor() as usize;
        let x1 = (x0 + 1).min(src_w - 1);
        let t = sx - sx.floor();
        out[x] = src[x0] * (1.0 - t) + src[x1] * t;
    }
    out
}

pub fn resize_nearest(img: &image::RgbImage, nwidth: u32, nheight: u32) -> image::RgbImage {
    // image's own parameter names for the target size.
    let (width, height) = img.dimensions();
    let ratio_x = width as f32 / nwidth as f32;
    let ratio_y = height as f32 / nheight as f32;
    image::RgbImage::from_fn(nwidth, nheight, |outx, outy| {
        let sx = (outx as f32 * ratio_x) as u32; //~ missing-half-offset
        let sy = (outy as f32 * ratio_y) as u32; //~ missing-half-offset
        *img.get_pixel(sx.min(width - 1), sy.min(height - 1))
    })
}
