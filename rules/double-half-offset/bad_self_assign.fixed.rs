// A second half assigned back to the center: dropping it would leave
// `c = c;` (or `let c = c;`), which clippy denies, so there is no fix.
pub fn reassigned(width: u32) -> Vec<f32> {
    let mut out = Vec::new();
    for x in 0..width {
        let mut c = x as f32 + 0.5;
        c = c + 0.5; //~ double-half-offset
        out.push(c / width as f32);
    }
    out
}

pub fn shadowed(width: u32) -> Vec<f32> {
    let mut out = Vec::new();
    for x in 0..width {
        let c = x as f32 + 0.5;
        let c: f32 = 0.5 + c; //~ double-half-offset
        out.push(c / width as f32);
    }
    out
}
