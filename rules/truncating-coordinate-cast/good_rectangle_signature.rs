// Callers of rectangle-shaped painters that floor, clamp or pass values
// nothing says are negative; a painter whose `u32` after the position is a
// colour, not a size; and a method name two traits declare, so the call
// could be either.
pub trait Painter {
    fn fill(&mut self, x: i32, y: i32, w: u32, h: u32, argb: u32);
    fn dot(&mut self, x: i32, y: i32, argb: u32);
}

pub trait Outline {
    fn frame(&mut self, x: i32, y: i32, w: u32, h: u32);
}

pub trait Border {
    fn frame(&mut self, x: i32, y: i32, w: u32, h: u32);
}

pub struct Glyphs {
    pub baseline: f32,
    pub left: f32,
}

pub fn floored<P: Painter>(painter: &mut P, run: &Glyphs, offset: f32, em: f32, w: u32) {
    let top = run.baseline - offset * em;
    painter.fill(run.left as i32, top.floor() as i32, w, 1, 0);
    painter.fill(0, top.round() as i32, w, 1, 0);
}

pub fn clamped<P: Painter>(painter: &mut P, run: &Glyphs, offset: f32, em: f32, w: u32) {
    let top = (run.baseline - offset * em).max(0.0);
    painter.fill(0, top as i32, w, 1, 0);
}

pub fn scaled<P: Painter>(painter: &mut P, col: u32, em: f32, w: u32) {
    painter.fill((col as f32 * em) as i32, (em * 0.5) as i32, w, 1, 0);
}

pub fn coloured<P: Painter>(painter: &mut P, run: &Glyphs, offset: f32, em: f32) {
    let top = run.baseline - offset * em;
    painter.dot(0, top as i32, 0xff00_0000);
}

pub fn either<O: Outline>(outline: &mut O, run: &Glyphs, offset: f32, em: f32) {
    let top = run.baseline - offset * em;
    outline.frame(0, top as i32, 4, 4);
}
