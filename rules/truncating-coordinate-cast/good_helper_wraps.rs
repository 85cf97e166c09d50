// Helpers that clamp rather than wrap, take an unsigned integer, or get a
// value that is never negative or already floored.
fn pad(x: i32) -> i32 {
    x.clamp(0, 255)
}

fn wrap_unsigned(x: u32) -> u32 {
    x & 255
}

fn repeat(x: i32) -> i32 {
    x & 255
}

pub fn clamped(lut: &[u32; 256], p: f32, start: f32, len: f32) -> u32 {
    let t = (p - start) / len;
    lut[pad((t * 255.0) as i32) as usize]
}

pub fn unsigned(lut: &[u32; 256], t: f32) -> u32 {
    lut[wrap_unsigned((t * 255.0) as u32) as usize]
}

pub fn floored(lut: &[u32; 256], p: f32, start: f32, len: f32) -> u32 {
    let t = (p - start) / len;
    lut[repeat((t * 255.0).floor() as i32) as usize]
}

pub fn positive(lut: &[u32; 256], p: f32, len: f32) -> u32 {
    let t = p.abs() / len.abs();
    lut[repeat((t * 255.0) as i32) as usize]
}
