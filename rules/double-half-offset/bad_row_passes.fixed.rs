// Loops over rows that are no pass of one parity: a loop over every third
// row, and a second half added after the odd rows' loop has ended. The
// cell center `col + 0.5` gets another half: `col + 1.0` is the corner it
// shares with the next cell.
pub fn every_third(cols: u32, rows: u32) -> Vec<(f32, f32)> {
    let mut out = Vec::new();
    for row in (0..rows).step_by(3) {
        for col in 0..cols {
            let c = col as f32 + 0.5;
            let s = c + 0.5; //~ double-half-offset
            out.push((s / cols as f32, (row as f32 + 0.5) / rows as f32));
        }
    }
    out
}

pub fn after_the_pass(cols: u32, rows: u32) -> Vec<f32> {
    let mut out = Vec::new();
    for row in (1..rows).step_by(2) {
        out.push((row as f32 + 0.5) / rows as f32);
    }
    for col in 0..cols {
        let c = col as f32 + 0.5;
        let s = c + 0.5; //~ double-half-offset
        out.push(s / cols as f32);
    }
    out
}
