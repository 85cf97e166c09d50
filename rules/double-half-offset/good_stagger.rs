// One half-pixel offset per value: staggers and blocks, not second offsets.

// A hex layout staggers odd rows by half a cell, on one branch only.
pub fn hex_centers(cols: u32, rows: u32) -> Vec<(f32, f32)> {
    let mut out = Vec::new();
    for row in 0..rows {
        for col in 0..cols {
            let mut cx = col as f32 + 0.5;
            if row % 2 == 1 {
                cx += 0.5;
            }
            let cy = row as f32 + 0.5;
            out.push((cx / cols as f32, cy / rows as f32));
        }
    }
    out
}

// A brick layout: the shifted and the unshifted center merge.
pub fn brick_centers(cols: u32, rows: u32) -> Vec<(f32, f32)> {
    let mut out = Vec::new();
    for row in 0..rows {
        for col in 0..cols {
            let c = col as f32 + 0.5;
            let cx = if row & 1 == 1 { c + 0.5 } else { c };
            out.push((cx / cols as f32, (row as f32 + 0.5) / rows as f32));
        }
    }
    out
}

// A 2x2 block's center from its first pixel's center: 2x + 1.
pub fn block_centers(width: u32) -> Vec<f32> {
    (0..width / 2)
        .map(|x| {
            let first = (x * 2) as f32 + 0.5;
            let mid = first + 0.5;
            mid / width as f32
        })
        .collect()
}
