// Pixel indices mapped into a coarser grid of cells and split into a cell
// and a weight (HOG's bilinear cell voting): cell `c`'s center lands on its
// first pixel instead of `(c + 0.5) * size`. No fix: `(x + 0.5) / size -
// 0.5` is negative for the first half cell, which truncation does not floor.
struct Interpolation {
    indices: [usize; 2],
    weights: [f32; 2],
}

impl Interpolation {
    fn new(indices: [usize; 2], weights: [f32; 2]) -> Interpolation {
        Interpolation { indices, weights }
    }

    fn from_position(pos: f32) -> Interpolation {
        let fraction = pos - pos.floor();
        Self::new([pos as usize, pos as usize + 1], [1f32 - fraction, fraction])
    }
}

pub fn cell_histograms(image: &image::GrayImage, cell_side: usize, grid: &mut [f32], cells: usize) {
    let (width, height) = image.dimensions();
    let cell_side = cell_side as f32;
    for y in 0..height {
        let y_inter = Interpolation::from_position(y as f32 / cell_side); //~ missing-half-offset
        for x in 0..width {
            let x_inter = Interpolation::from_position(x as f32 / cell_side); //~ missing-half-offset
            let m = image.get_pixel(x, y)[0] as f32;
            for iy in 0..2 {
                for ix in 0..2 {
                    let (cx, cy) = (x_inter.indices[ix], y_inter.indices[iy]);
                    if cx < cells && cy < cells {
                        grid[cy * cells + cx] += m * x_inter.weights[ix] * y_inter.weights[iy];
                    }
                }
            }
        }
    }
}

pub fn row_profile(image: &image::GrayImage, cell: f32, bins: &mut [f32]) {
    for (x, _y, p) in image.enumerate_pixels() {
        let t = x as f32 / cell; //~ missing-half-offset
        let c = t as usize;
        let w = t.fract();
        if c + 1 < bins.len() {
            bins[c] += p[0] as f32 * (1.0 - w);
            bins[c + 1] += p[0] as f32 * w;
        }
    }
}
