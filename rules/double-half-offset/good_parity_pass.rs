// A hex grid drawn in two passes over the rows of each parity: the odd
// rows' loop, `(1..rows).step_by(2)`, shifts each cell center by half a
// cell, as `if row % 2 == 1 { c + 0.5 }` does. No value gets the offset
// twice; the odd rows get it once.
pub fn hex_centers(cols: u32, rows: u32) -> Vec<(f32, f32)> {
    let mut out = Vec::new();
    for row in (0..rows).step_by(2) {
        for col in 0..cols {
            let c = col as f32 + 0.5;
            out.push((c / cols as f32, (row as f32 + 0.5) / rows as f32));
        }
    }
    for row in (1..rows).step_by(2) {
        for col in 0..cols {
            let c = col as f32 + 0.5;
            let shifted = c + 0.5;
            out.push((shifted / cols as f32, (row as f32 + 0.5) / rows as f32));
        }
    }
    out
}
