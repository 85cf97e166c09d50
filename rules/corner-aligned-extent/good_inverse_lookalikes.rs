// Scaled by `n - 1` where `n - 1` intervals are meant: a palette's
// stops, a series resampled with both ends kept, a plot's rows.

pub fn gradient_fill(img: &mut image::RgbImage, palette: &[image::Rgb<u8>]) {
    let (w, h) = img.dimensions();
    for y in 0..h {
        for x in 0..w {
            let t = (x as f32 + 0.5) / w as f32;
            let i = (t * (palette.len() - 1) as f32).round() as usize;
            img.put_pixel(x, y, palette[i]);
        }
    }
}

pub fn sample_positions(n: usize) -> Vec<f32> {
    // A linspace: the positions of `n` samples, both ends included.
    (0..n).map(|i| i as f32 / (n - 1) as f32).collect()
}

pub fn resample_series(series: &[f32], out: &mut [f32]) {
    let n = series.len();
    let m = out.len();
    for k in 0..m {
        let t = k as f32 / (m - 1) as f32;
        out[k] = series[(t * (n - 1) as f32).round() as usize];
    }
}

pub fn plot(values: &[f32], img: &mut image::GrayImage) {
    let (w, h) = img.dimensions();
    for x in 0..w {
        let s = values[x as usize];
        let y = ((1.0 - s) * (h - 1) as f32).round() as u32;
        img.put_pixel(x, y.min(h - 1), image::Luma([255]));
    }
}
