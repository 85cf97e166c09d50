// Differences a branch proves non-negative where they are converted: the
// test `a > b` (or `b < a`, `x >= origin`, the `else` of `a <= b`) bounds
// `a - b` below by zero in the blocks it guards, as `if d >= 0.0` bounds
// `d`. Truncating a non-negative value is flooring it.
pub trait Painter {
    fn fill(&mut self, x: i32, y: i32, w: u32, h: u32);
}

pub fn gaps<P: Painter>(p: &mut P, a: f32, b: f32, x: f32, origin: f32) {
    if a > b {
        p.fill(0, (a - b) as i32, 4, 4);
    }
    if b < a {
        p.fill((a - b) as i32, 0, 4, 4);
    }
    if x >= origin {
        let left = x - origin;
        p.fill(left as i32, 0, 4, 4);
    }
    if a <= b {
        p.fill(0, 0, 4, 4);
    } else {
        p.fill(0, (a - b) as i32, 4, 4);
    }
}
