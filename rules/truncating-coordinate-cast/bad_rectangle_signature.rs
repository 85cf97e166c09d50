// A painter trait whose `fill` takes a signed position beside an unsigned
// size: a rectangle may start left of or above the canvas, and the
// implementations clip it. A strike line placed a metric's offset above
// the baseline of a run on the first row starts above the canvas, where
// `as i32` moves -0.5 down onto row 0 instead of row -1. The same holds
// for a method of the file that takes its size first.
pub trait Painter {
    fn fill(&mut self, x: i32, y: i32, w: u32, h: u32, argb: u32);
}

pub struct Glyphs {
    pub baseline: f32,
    pub left: f32,
}

pub fn strike<P: Painter>(painter: &mut P, run: &Glyphs, offset: f32, em: f32, w: u32, argb: u32) {
    let top = run.baseline - offset * em;
    painter.fill(run.left.floor() as i32, top as i32, w, 1, argb); //~ truncating-coordinate-cast
}

pub struct Frame {
    pixels: Vec<u32>,
    stride: usize,
}

impl Frame {
    pub fn block(&mut self, w: u32, h: u32, x: i32, y: i32) {
        for row in y.max(0)..y + h as i32 {
            for col in x.max(0)..x + w as i32 {
                if let Some(p) = self.pixels.get_mut(row as usize * self.stride + col as usize) {
                    *p = 0;
                }
            }
        }
    }
}

pub fn drop_shadow(frame: &mut Frame, cx: f32, spread: f32, w: u32) {
    frame.block(w, w, (cx - spread) as i32, 0); //~ truncating-coordinate-cast
}

// A free function of the file with a rectangle's signature.
fn fill_rect(buf: &mut [u32], x: i32, y: i32, w: u32, h: u32) {
    let _ = (buf, x, y, w, h);
}

pub fn underline(buf: &mut [u32], baseline: f32, descent: f32, w: u32) {
    fill_rect(buf, 0, (baseline - descent) as i32, w, 1); //~ truncating-coordinate-cast
}
