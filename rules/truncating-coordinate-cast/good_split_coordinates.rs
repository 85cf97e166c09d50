// Coordinates split into a pixel and a weight that are correct: floored,
// never negative, or handled by an explicit negative branch.

pub fn wu_line_floor(plot: &mut impl FnMut(i32, i32, f32), start: (i32, i32), end: (i32, i32)) {
    let gradient = (end.1 - start.1) as f32 / (end.0 - start.0) as f32;
    let mut fy = start.1 as f32;
    for x in start.0..=end.0 {
        let y = fy.floor();
        plot(x, y as i32, 1.0 - (fy - y));
        plot(x, y as i32 + 1, fy - y);
        fy += gradient;
    }
}

pub fn bilinear_in_image(img: &[f32], width: u32, px: u32, frac_step: f32) -> f32 {
    // Starts at an unsigned pixel and only moves right: never negative.
    let mut x = px as f32;
    x += frac_step.abs();
    let i = x as i32;
    let t = x.fract();
    img[i as usize] * (1.0 - t) + img[(i + 1).min(width as i32 - 1) as usize] * t
}

pub fn subpixel_bin(pos: f32) -> (i32, f32) {
    // Negative positions take their own branch.
    let trunc = pos as i32;
    let fract = pos.fract();
    if pos.is_sign_negative() {
        (trunc - 1, fract + 1.0)
    } else {
        (trunc, fract)
    }
}

pub fn clamped_split(p: f32, n: i32) -> (i32, f32) {
    let q = p.max(0.0);
    ((q as i32).min(n - 1), q.fract())
}

pub fn truncated_size(extent: f32) -> (i32, f32) {
    // A length, not a coordinate.
    let len = extent.abs();
    (len as i32, len.fract())
}

pub fn offsets(dx: f32) -> i32 {
    // A cast without a weight: not a split.
    let shift = dx * 2.0;
    shift as i32
}
