// Another crate's types behind a glob import, an enum's variants glob-
// imported beside it, and an alias with a lifetime: they call their own
// `fill`, not the file's `Layer::fill(x, y, w, h)`.
use ext::*;

pub enum Dir {
    Left,
    Right,
}
use Dir::*;

pub type Surface<'a> = skia::Canvas<'a>;

pub struct Layer {
    px: Vec<u32>,
}

impl Layer {
    pub fn fill(&mut self, x: i32, y: i32, w: u32, h: u32) {
        let _ = (x.max(0), y.max(0), w, h);
        self.px.clear();
    }
}

pub fn meter(s: &mut Sink, t: &mut Surface<'_>, d: Dir, peak: f32, floor_db: f32) {
    let off = match d {
        Left => -1.0,
        Right => 1.0,
    };
    s.fill((peak - floor_db + off) as i32, 0, 4, 4);
    t.fill((peak - floor_db + off) as i32, 0, 4, 4);
}
