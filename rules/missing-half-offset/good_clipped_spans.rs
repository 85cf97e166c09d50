// Span loops whose variable is centred first, not clipped below, divided
// by something that bounds nothing, or offsets around a centre.
pub struct Target {
    pub width: usize,
}

pub fn centred(size: &Target, x0: f32, x1: f32, depth: &mut [f32]) {
    for x in x0 as i32..x1 as i32 {
        if x < 0 || x as usize >= size.width {
            continue;
        }
        depth[x as usize] = 2.0 * (x as f32 + 0.5) / size.width as f32 - 1.0;
    }
}

// Nothing tests `i` against 0: a count between two marks.
pub fn unclipped(a: i32, b: i32, n: i32, out: &mut Vec<f32>) {
    for i in a..b {
        if i >= n {
            break;
        }
        out.push(i as f32 / n as f32);
    }
}

// Offsets around a centre: `-r..r`.
pub fn kernel(r: i32, out: &mut Vec<f32>) {
    for d in -r..r {
        if d < 0 || d >= r {
            continue;
        }
        out.push(d as f32 / r as f32);
    }
}

// Clipped, but divided by a length the test does not bound it by.
pub fn other_divisor(size: &Target, x0: f32, x1: f32, span: f32, out: &mut Vec<f32>) {
    for x in x0 as i32..x1 as i32 {
        if x < 0 || x as usize >= size.width {
            continue;
        }
        out.push(x as f32 / span);
    }
}

// Clipped by `w`, divided by `h`: the test says it runs over `w`.
pub fn bounded_by_another(w: i32, h: i32, x0: f32, x1: f32, out: &mut Vec<f32>) {
    for x in x0 as i32..x1 as i32 {
        if x < 0 || x >= w {
            continue;
        }
        out.push(x as f32 / h as f32);
    }
}

// The two edges of each column.
pub fn edges(w: i32, x0: f32, x1: f32, out: &mut Vec<(f32, f32)>) {
    for x in x0 as i32..x1 as i32 {
        if x < 0 || x >= w {
            continue;
        }
        out.push((x as f32 / w as f32, (x + 1) as f32 / w as f32));
    }
}

// Clipped in its bounds: edges, another divisor, an already centred index.
pub fn clamped_bounds(w: i32, h: i32, x0: f32, x1: f32, out: &mut Vec<(f32, f32)>) {
    for x in (x0 as i32).max(0)..(x1 as i32).min(w) {
        out.push((x as f32 / w as f32, (x + 1) as f32 / w as f32));
        out.push((x as f32 / h as f32, (x as f32 + 0.5) / w as f32));
    }
}
