// Casts and signatures spelled with the crate's aliases of primitive
// types: `as Px` is `as i32`.
type Px = i32;
type Size = u32;
type Real = f32;

pub struct Canvas {
    px: Vec<u32>,
}

impl Canvas {
    pub fn fill(&mut self, x: Px, y: Px, w: Size, h: Size) {
        let _ = (x, y, w, h);
        self.px.clear();
    }
}

pub fn mark(c: &mut Canvas, cx: Real, r: Real) {
    c.fill((cx - r) as Px, 0, 2, 2); //~ truncating-coordinate-cast
}
