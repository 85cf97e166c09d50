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

pub fn wu_line_unsigned(plot: &mut impl FnMut(i32, i32, f32), x0: u32, y0: u32, x1: u32, y1: u32) {
    // Between two unsigned rows the coordinate never goes below zero.
    let gradient = (y1 as f32 - y0 as f32) / (x1 as f32 - x0 as f32);
    let mut fy = y0 as f32;
    for x in x0..=x1 {
        plot(x as i32, fy as i32, 1.0 - fy.fract());
        fy += gradient;
    }
}

pub fn keyframe(now: f32, start: f32, fps: f32) -> (i32, f32) {
    // A time, not a coordinate.
    let t = (now - start) * fps;
    (t as i32, t.fract())
}

pub fn lut_tap(u: f32, n: i32) -> (i32, f32) {
    // `n - 1` is the last entry of a table, not a negative position.
    let px = u.clamp(0.0, 1.0) * (n - 1) as f32;
    (px as i32, px.fract())
}

pub fn squared(ax: f32, bx: f32) -> (i32, f32) {
    let dx = (ax - bx) * (ax - bx);
    (dx as i32, dx.fract())
}

pub fn guarded(pos_x: f32, origin_x: f32) -> Option<(i32, f32)> {
    let px = pos_x - origin_x;
    if px < 0.5 {
        return None;
    }
    Some((px as i32, px.fract()))
}
