// halfpixel-test: unsafe-fixes
// Wu's antialiased lines and bilinear taps that split a coordinate into a
// pixel and a coverage weight with `as i32` and `fract()`.

pub fn wu_line(plot: &mut impl FnMut(i32, i32, f32), start: (i32, i32), end: (i32, i32)) {
    let dx = end.0 - start.0;
    let dy = end.1 - start.1;
    let gradient = dy as f32 / dx as f32;
    let mut fy = start.1 as f32;
    for x in start.0..=end.0 {
        plot(x, fy as i32, 1.0 - fy.fract()); //~ truncating-coordinate-cast
        plot(x, fy as i32 + 1, fy.fract());
        fy += gradient;
    }
}

pub fn sample_row(row: &[f32], world_x: f32, origin_x: f32) -> f32 {
    let sx = world_x - origin_x;
    let i = sx as i32; //~ truncating-coordinate-cast
    let t = sx.fract();
    let at = |k: i32| row[k.clamp(0, row.len() as i32 - 1) as usize];
    at(i) * (1.0 - t) + at(i + 1) * t
}

pub fn scroll_tap(offset_x: f32, speed: f32, steps: usize, out: &mut Vec<(i64, f32)>) {
    let mut x = offset_x;
    for _ in 0..steps {
        out.push((x as i64, x.fract())); //~ truncating-coordinate-cast
        x -= speed;
    }
}

pub fn bilinear_tap(x: usize, scale: f32) -> (i32, f32) {
    // The usual `- 0.5` before a bilinear tap makes the first pixel negative.
    let sx = (x as f32 + 0.5) * scale - 0.5;
    let t = &sx.fract();
    (sx as i32, *t) //~ truncating-coordinate-cast
}

pub fn scroll_from_zero(step: f32, out: &mut Vec<(i32, f32)>) {
    // No fix: `0.0` leaves the float type to inference, where `floor` fails.
    let mut x = 0.0;
    for _ in 0..4 {
        let i = x as i32; //~ truncating-coordinate-cast
        out.push((i, x.fract()));
        x -= step;
    }
}

pub fn wu_ipart(plot: &mut impl FnMut(i32, i32, f32), x0: i32, y0: f32, gradient: f32, n: i32) {
    let mut intery = y0 - 0.5;
    for x in x0..x0 + n {
        plot(x, intery.trunc() as i32, 1.0 - intery.fract()); //~ truncating-coordinate-cast
        intery += gradient;
    }
}
