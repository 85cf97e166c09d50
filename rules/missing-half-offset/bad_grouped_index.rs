// Pixel indices normalized without the half, written in parentheses of
// their own, `(x as f32) / width as f32`: the fix adds the half inside
// them, `(x as f32 + 0.5)`, not in a second pair.
pub fn uvs(width: u32, out: &mut Vec<f32>) {
    for x in 0..width {
        out.push((x as f32) / width as f32); //~ missing-half-offset
        out.push(2.0 * ((x as f32) / (width as f32)) - 1.0); //~ missing-half-offset
    }
}
