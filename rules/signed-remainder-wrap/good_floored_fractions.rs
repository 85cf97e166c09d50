// Values split into `floor` and `fract` where both agree: the integer part
// is unsigned (the value is never negative), the value is tested against
// zero, the fraction is `rem_euclid`, or the floored value is another one.
pub fn bilinear(row: &[f32], x: f32) -> f32 {
    let x0 = x.floor() as usize;
    let t = x.fract();
    row[x0] * (1.0 - t) + row[x0 + 1] * t
}

pub fn tested(world: f32) -> (i32, f32) {
    if world < 0.0 {
        return (0, 0.0);
    }
    (world.floor() as i32, world.fract())
}

pub fn euclid(world: f32) -> (i32, f32) {
    (world.floor() as i32, world.rem_euclid(1.0))
}

pub fn other_value(a: f32, b: f32) -> (i32, f32) {
    (a.floor() as i32, b.fract())
}

pub fn squared(t: f32) -> (i32, f32) {
    let s = t * t;
    (s.floor() as i32, s.fract())
}

pub fn floored_float(x: f32) -> (f32, f32) {
    (x.floor(), x.fract())
}

// The fraction's size, its sign handled by the caller: a shear whose
// weights swap when the shear is negative.
pub fn shear_row(shear: f32, y: u32) -> (i32, f32) {
    let skew = shear * (y as f32 + 0.5);
    (skew.floor() as i32, skew.fract().abs())
}
