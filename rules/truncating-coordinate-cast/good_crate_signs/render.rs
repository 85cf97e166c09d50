pub trait Renderer {
    fn rectangle(&mut self, x: i32, y: i32, w: u32, h: u32, color: u32);
}

pub struct Meter;

impl Meter {
    // Unsigned: no position left of the canvas.
    pub fn bar(&mut self, x: u32, y: u32, w: u32, h: u32) {
        let _ = (x, y, w, h);
    }
}
