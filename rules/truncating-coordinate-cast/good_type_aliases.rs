// Aliases of primitive types that make no signed position.
type Px = u32;
type Real = f32;

pub struct Canvas {
    px: Vec<u32>,
}

impl Canvas {
    // Unsigned: nothing left of the canvas.
    pub fn fill(&mut self, x: Px, y: Px, w: Px, h: Px) {
        let _ = (x, y, w, h);
        self.px.clear();
    }
}

pub fn mark(c: &mut Canvas, cx: Real, r: Real) {
    // Saturates at zero by the unsigned type; no truncation toward zero of
    // a signed position.
    c.fill((cx - r) as Px, 0, 2, 2);
}

pub fn floored(c: &mut Canvas, cx: Real, r: Real) {
    c.fill((cx - r).floor().max(0.0) as Px, 0, 2, 2);
}
