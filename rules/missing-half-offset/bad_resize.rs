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
