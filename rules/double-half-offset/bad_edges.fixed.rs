// A second center offset next to an interval's end: the clip is on the
// normalized value, not on the sum, so the sum is no edge.
pub fn clipped_uvs(width: u32) -> Vec<f32> {
    (0..width)
        .map(|x| {
            let cx = x as f32 + 0.5;
            ((cx + 0.5) / width as f32).min(1.0) //~ double-half-offset
        })
        .collect()
}

pub fn tested(width: u32, t: f32) -> Vec<bool> {
    (0..width)
        .map(|x| {
            let cx = x as f32 + 0.5;
            let u = (cx + 0.5) / width as f32; //~ double-half-offset
            u < t
        })
        .collect()
}
