// The file's own layer behind a lock or a cell: the guard calls the
// file's `fill`, which draws at signed positions.
use std::cell::RefCell;
use std::sync::Mutex;

pub struct Layer {
    px: Vec<u32>,
}

impl Layer {
    pub fn fill(&mut self, x: i32, y: i32, w: u32, h: u32) {
        let _ = (x, y, w, h);
        self.px.clear();
    }
}

pub fn locked(s: &Mutex<Layer>, cx: f32, r: f32) {
    s.lock().unwrap().fill((cx - r) as i32, 0, 2, 2); //~ truncating-coordinate-cast
}

pub fn borrowed(s: &RefCell<Layer>, cx: f32, r: f32) {
    s.borrow_mut().fill((cx - r) as i32, 0, 2, 2); //~ truncating-coordinate-cast
}
