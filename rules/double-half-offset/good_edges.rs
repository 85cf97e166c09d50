// Half a pixel from a center is the pixel's edge when the sum is used as
// an interval's end: compared, a range's end, clipped or a clamp's bound.

// A hit test against each pixel's right edge.
pub fn hit(width: u32, p: f32) -> Option<u32> {
    for x in 0..width {
        let cx = x as f32 + 0.5;
        if p < cx + 0.5 {
            return Some(x);
        }
    }
    None
}

// The span a pixel covers, from its left edge to its right edge.
pub fn spans(width: u32) -> Vec<std::ops::Range<f32>> {
    (0..width)
        .map(|x| {
            let cx = x as f32 + 0.5;
            x as f32..cx + 0.5
        })
        .collect()
}

// Coverage of a clip edge: the pixel's box, its right side clipped.
pub fn coverage(width: u32, clip: f32) -> Vec<f32> {
    (0..width)
        .map(|x| {
            let cx = x as f32 + 0.5;
            let hi = (cx + 0.5).min(clip);
            let lo = (x as f32).max(0.0);
            (hi - lo).max(0.0)
        })
        .collect()
}

// A point clamped into the pixel's rows: the bottom edge is a bound.
pub fn clamp_rows(height: u32, p: f32) -> Vec<f32> {
    (0..height)
        .map(|y| {
            let cy = y as f32 + 0.5;
            p.clamp(y as f32, cy + 0.5)
        })
        .collect()
}
