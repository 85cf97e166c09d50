// halfpixel-test: unsafe-fixes
// A second half on some paths only, with no unshifted read beside it: still
// a second offset, but its fix is unsafe (the code may mean the paths to
// differ).
pub fn masked(width: u32, mask: &[bool]) -> Vec<f32> {
    let mut out = Vec::new();
    for x in 0..width {
        let c = x as f32 + 0.5;
        if mask[x as usize] {
            out.push((c + 0.5) / width as f32); //~ double-half-offset
        }
    }
    out
}
