// Differences a branch does not bound below by zero: the test `a > b`
// says nothing of `b - a` (negative there) nor of `a - c`, and after
// `a > b` has been left behind (`a <= b` here) `a - b` can be negative.
// A bar placed at such a value above the canvas starts on row 0 instead
// of row -1.
pub trait Painter {
    fn fill(&mut self, x: i32, y: i32, w: u32, h: u32);
}

pub fn gaps<P: Painter>(p: &mut P, a: f32, b: f32, c: f32) {
    if a > b {
        p.fill(0, (b - a) as i32, 4, 4); //~ truncating-coordinate-cast
        p.fill(0, (a - c) as i32, 4, 4); //~ truncating-coordinate-cast
    }
    if a > b {
        return;
    }
    p.fill(0, (a - b) as i32, 4, 4); //~ truncating-coordinate-cast
}
