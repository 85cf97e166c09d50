// Staggers in other spellings: the half is added on some paths only and
// the others read the unshifted center, so no value gets it twice.
use glam::Vec2;

// A component shifted on one branch (glam).
pub fn hex_components(cols: u32, rows: u32) -> Vec<Vec2> {
    let mut out = Vec::new();
    for row in 0..rows {
        for col in 0..cols {
            let mut c = Vec2::new(col as f32 + 0.5, row as f32 + 0.5);
            if row % 2 == 1 {
                c.x += 0.5;
            }
            out.push(c / Vec2::new(cols as f32, rows as f32));
        }
    }
    out
}

// Odd rows return early with the stagger.
pub fn hex_center_x(col: u32, row: u32, cols: u32) -> f32 {
    let c = col as f32 + 0.5;
    if row % 2 == 1 {
        return (c + 0.5) / cols as f32;
    }
    c / cols as f32
}

// The branches normalize: the merge is of `(c + 0.5) / w` and `c / w`.
pub fn hex_inline(cols: u32, rows: u32) -> Vec<f32> {
    let mut out = Vec::new();
    for row in 0..rows {
        for col in 0..cols {
            let c = col as f32 + 0.5;
            let u = if row % 2 == 1 { (c + 0.5) / cols as f32 } else { c / cols as f32 };
            out.push(u);
        }
    }
    out
}

// A closure arm merged with the unshifted center.
pub fn hex_then(cols: u32, rows: u32) -> Vec<f32> {
    let mut out = Vec::new();
    for row in 0..rows {
        for col in 0..cols {
            let c = col as f32 + 0.5;
            let e = (row % 2 == 1).then(|| c + 0.5).unwrap_or(c);
            out.push(e / cols as f32);
        }
    }
    out
}
