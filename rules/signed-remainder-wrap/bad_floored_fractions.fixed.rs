// A value split into `floor` and `fract`: the integer part floored into a
// signed integer (so the code expects the value below zero), the fraction
// Rust's `fract`, which truncates. On a monitor left of the primary one a
// touch at x = -1.5 lands on pixel -2 with fraction -0.5: -2.5.
pub struct Point {
    pub x: i32,
    pub y: i32,
}

pub fn touch_location(left: f64, top: f64, hx: f64, hy: f64, ratio: f64) -> (f64, f64) {
    let x = left + hx * ratio;
    let y = top + hy * ratio;
    let location = Point { x: x.floor() as i32, y: y.floor() as i32 };
    let x = location.x as f64 + x.rem_euclid(1.0); //~ signed-remainder-wrap
    let y = location.y as f64 + y.rem_euclid(1.0); //~ signed-remainder-wrap
    (x, y)
}

pub fn cell_and_offset(world: f32, cell: f32) -> (i32, f32) {
    let p = world / cell;
    (p.floor() as i32, p.rem_euclid(1.0)) //~ signed-remainder-wrap
}
