// Another crate's sink behind a lock or a cell: its guard calls the
// sink's `fill`, not the file's.
use std::cell::RefCell;
use std::sync::{Mutex, RwLock};

pub struct Layer {
    px: Vec<u32>,
}

impl Layer {
    pub fn fill(&mut self, x: i32, y: i32, w: u32, h: u32) {
        let _ = (x, y, w, h);
        self.px.clear();
    }
}

pub fn locked(s: &Mutex<ext::Sink>, peak: f32, floor_db: f32) {
    s.lock().unwrap().fill((peak - floor_db) as i32, 0, 0, 0);
}

pub fn written(s: &RwLock<ext::Sink>, peak: f32, floor_db: f32) {
    s.write().unwrap().fill((peak - floor_db) as i32, 0, 0, 0);
}

pub fn borrowed(s: &RefCell<ext::Sink>, peak: f32, floor_db: f32) {
    s.borrow_mut().fill((peak - floor_db) as i32, 0, 0, 0);
}
