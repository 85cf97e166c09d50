// A dereferenced pixel index: the fix keeps the `*` (`*xr` read as `xr`
// would not compile: `f32: From<&u16>` does not exist).
pub fn shade(width: u16, img: &mut Vec<f32>) {
    for x in 0..width {
        let xr = &x;
        img.push((f32::from(*xr) + 0.5) / f32::from(width)); //~ integer-division-before-cast
    }
}

pub fn rows(width: u16, height: u16, out: &mut Vec<f32>) {
    for y in 0..height {
        let yr = &y;
        out.push((f32::from(*yr) + 0.5) / f32::from(height)); //~ integer-division-before-cast
        let _ = width;
    }
}
