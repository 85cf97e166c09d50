// Graph plots: the column index `x` is the abscissa of a function whose value
// picks the row to mark in the same grid. A graph's samples include both
// ends, so `x / (W - 1)` there is a linspace, not a pixel mapping.

pub fn plot_easing(easing: impl Fn(f32) -> f32) -> Vec<Vec<char>> {
    const WIDTH: usize = 80;
    const HEIGHT: usize = 40;
    let mut plot = vec![vec![' '; WIDTH]; HEIGHT];
    for x in 0..WIDTH {
        let t = x as f32 / (WIDTH - 1) as f32;
        let y = easing(t);
        let row = ((1.0 - y) * (HEIGHT - 1) as f32).round() as usize;
        let row = row.min(HEIGHT - 1);
        plot[row][x] = '*';
    }
    plot
}

pub fn sine_wave(buf: &mut [u8], width: usize, height: usize) {
    for x in 0..width {
        let phase = x as f32 / (width - 1) as f32 * std::f32::consts::TAU;
        let y = ((phase.sin() * 0.5 + 0.5) * (height - 1) as f32) as usize;
        buf[y * width + x] = 255;
    }
}

pub fn waveform(img: &mut image::GrayImage, samples: &[f32]) {
    let (w, h) = img.dimensions();
    for x in 0..w {
        let t = x as f32 / (w - 1) as f32;
        let s = sample_at(samples, t);
        let y = ((1.0 - s) * 0.5 * (h - 1) as f32) as u32;
        img.put_pixel(x, y, image::Luma([255]));
    }
}

pub fn waveform_polyline(samples: &[f32], width: usize, mid: f32, amp: f32) -> Vec<[f32; 2]> {
    // A graph drawn as a polyline: each point is `[x, f(t)]`.
    let n = samples.len();
    let mut pts = Vec::with_capacity(width);
    for x in 0..width {
        let t = x as f32 / (width - 1) as f32;
        let s = samples[(t * (n - 1) as f32).round() as usize];
        pts.push([x as f32, mid - s * amp]);
    }
    pts
}
