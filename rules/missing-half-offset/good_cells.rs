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

// Value noise: the pixel position scaled into a lattice whose cells are
// hashed, not a grid of the image's cells. Where the lattice lies, no
// pixel sees.
fn lattice_hash(ix: i32, iy: i32) -> f32 {
    let mut h = (ix as u32).wrapping_mul(374761393) ^ (iy as u32).wrapping_mul(668265263);
    h = (h ^ (h >> 13)).wrapping_mul(1274126177);
    (h & 0xffff) as f32 / 65535.0
}

fn value_noise(x: f32, y: f32) -> f32 {
    let (ix, iy) = (x.floor() as i32, y.floor() as i32);
    let (fx, fy) = (x - x.floor(), y - y.floor());
    let sx = fx * fx * (3.0 - 2.0 * fx);
    let sy = fy * fy * (3.0 - 2.0 * fy);
    let top = lattice_hash(ix, iy) * (1.0 - sx) + lattice_hash(ix + 1, iy) * sx;
    let bottom = lattice_hash(ix, iy + 1) * (1.0 - sx) + lattice_hash(ix + 1, iy + 1) * sx;
    top * (1.0 - sy) + bottom * sy
}

pub fn clouds(image: &mut image::GrayImage, scale: f32) {
    for (x, y, p) in image.enumerate_pixels_mut() {
        let n = value_noise(x as f32 / scale, y as f32 / scale);
        *p = image::Luma([(n * 255.0) as u8]);
    }
}

pub fn noise_rows(image: &mut image::GrayImage, scale: f32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let t = x as f32 / scale;
            let cell = t as i32;
            let weight = t.fract();
            let a = lattice_hash(cell, y as i32);
            let b = lattice_hash(cell + 1, y as i32);
            image.put_pixel(x, y, image::Luma([((a + (b - a) * weight) * 255.0) as u8]));
        }
    }
}
