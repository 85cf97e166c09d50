// A rasterizer's span loop: the range runs between two projected
// endpoints, and the body clips the variable to the target (`x < 0 ||
// x >= width`). The loop variable is a pixel index over the width, so
// mapping it to NDC needs the pixel's centre.
pub struct Target {
    pub width: usize,
    pub height: usize,
}

pub fn depth_along(size: &Target, x0: f32, x1: f32, depth: &mut [f32]) {
    for x in x0 as i32..x1 as i32 {
        if x < 0 || x as usize >= size.width {
            continue;
        }
        let ndc = 2.0 * x as f32 / size.width as f32 - 1.0; //~ missing-half-offset
        depth[x as usize] = ndc;
    }
}

pub fn rows(size: &Target, y0: f32, y1: f32, out: &mut [f32]) {
    for y in y0 as i32..y1 as i32 {
        if y >= 0 && (y as usize) < size.height {
            out[y as usize] = y as f32 / size.height as f32; //~ missing-half-offset
        }
    }
}

// The span clipped in its bounds: `x0.max(0)..x1.min(width)`.
pub fn clamped_bounds(size: &Target, x0: f32, x1: f32, depth: &mut [f32]) {
    let w = size.width as i32;
    for x in (x0 as i32).max(0)..(x1 as i32).min(w) {
        depth[x as usize] = 2.0 * x as f32 / w as f32 - 1.0; //~ missing-half-offset
    }
}

// An inclusive span between two endpoints, clipped in the body.
pub fn inclusive(size: &Target, y0: f32, y1: f32, out: &mut [f32]) {
    for y in y0 as i32..=y1 as i32 {
        if y < 0 || y as usize >= size.height {
            continue;
        }
        out[y as usize] = y as f32 / size.height as f32; //~ missing-half-offset
    }
}
