// Cell grids whose cell index is wrapped, shifted or stepped with a
// wrapping add before it subscripts: still a grid of the image's cells
// (a tiling lookup), not a hash. Cell `c`'s center lands on its first
// pixel instead of `(c + 0.5) * size`.
pub fn tiled_profile(image: &image::GrayImage, cell: f32, bins: &[f32], out: &mut Vec<f32>) {
    let mask = bins.len() - 1;
    for (x, _y, p) in image.enumerate_pixels() {
        let t = x as f32 / cell; //~ missing-half-offset
        let c = t as usize;
        let w = t.fract();
        let a = bins[c & mask];
        let b = bins[c.wrapping_add(1) & mask];
        out.push(p[0] as f32 * (a * (1.0 - w) + b * w));
    }
}

pub fn paired_profile(image: &image::GrayImage, cell: f32, bins: &[f32], out: &mut Vec<f32>) {
    for (x, _y, p) in image.enumerate_pixels() {
        let t = x as f32 / cell; //~ missing-half-offset
        let c = t as usize;
        let w = t - t.floor();
        let a = bins[(c >> 1) << 1];
        let b = bins[((c + 1) >> 1) << 1];
        out.push(p[0] as f32 * (a * (1.0 - w) + b * w));
    }
}
