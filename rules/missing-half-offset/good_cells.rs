// Cell grids that are right, or not an interpolation of pixel positions.
fn split(pos: f32) -> (usize, f32) {
    (pos as usize, pos - pos.floor())
}

pub fn centered_cells(image: &image::GrayImage, cell: f32, bins: &mut [f32]) {
    for (x, _y, p) in image.enumerate_pixels() {
        // Pixel centers to cell centers.
        let t = ((x as f32 + 0.5) / cell - 0.5).max(0.0);
        let (c, w) = split(t);
        if c + 1 < bins.len() {
            bins[c] += p[0] as f32 * (1.0 - w);
            bins[c + 1] += p[0] as f32 * w;
        }
    }
}

pub fn tile_of_each_pixel(image: &image::GrayImage, tile: f32, counts: &mut [u32]) {
    for (x, _y, _p) in image.enumerate_pixels() {
        // A whole tile, no weight: which tile the pixel is in.
        let c = (x as f32 / tile) as usize;
        counts[c] += 1;
    }
}

pub fn stripes(image: &mut image::GrayImage, period: f32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            // A periodic pattern: only the fraction.
            let phase = (x as f32 / period).fract();
            image.put_pixel(x, y, image::Luma([(phase * 255.0) as u8]));
        }
    }
}

pub fn histogram_bins(values: &[f32], bin_width: f32, hist: &mut [f32]) {
    for i in 0..values.len() {
        // Not a pixel: an element index of a list of values.
        let t = i as f32 / bin_width;
        let (c, w) = split(t);
        if c + 1 < hist.len() {
            hist[c] += values[i] * (1.0 - w);
            hist[c + 1] += values[i] * w;
        }
    }
}
