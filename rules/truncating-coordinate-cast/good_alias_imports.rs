// An alias of an imported name is that import: `Target` is another
// crate's `skia::Surface`, whatever `fill` this file declares.
use skia::Surface as Sk;
type Target = Sk;

pub struct Layer {
    px: Vec<u32>,
}

impl Layer {
    pub fn fill(&mut self, x: i32, y: i32, w: u32, h: u32) {
        let _ = (x, y, w, h);
        self.px.clear();
    }
}

pub fn draw(s: &mut Target, cx: f32, r: f32) {
    s.fill((cx - r) as i32, 0, 2, 2);
}
