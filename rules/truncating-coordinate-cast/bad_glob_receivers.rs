// The file's own types beside a glob import (`use bevy::prelude::*` is in
// most Bevy files) and behind the pointers std is imported for: `c: &mut
// Canvas`, `Arc::new(Layer::new())` and `&Arc<Layer>` call the file's methods, which
// take a signed position beside an unsigned size.
use bevy::prelude::*;
use std::sync::Arc;

pub struct Canvas {
    px: Vec<u32>,
}

impl Canvas {
    pub fn fill(&mut self, x: i32, y: i32, w: u32, h: u32) {
        let _ = (x.max(0), y.max(0), w, h);
        self.px.clear();
    }
}

pub struct Layer {
    px: std::sync::Mutex<Vec<u32>>,
}

impl Layer {
    pub fn new() -> Self {
        Layer { px: Default::default() }
    }
    pub fn blit(&self, x: i32, y: i32, w: u32, h: u32) {
        let _ = (x.max(0), y.max(0), w, h);
        self.px.lock().unwrap().clear();
    }
}

pub fn glow(c: &mut Canvas, cx: f32, spread: f32) {
    c.fill((cx - spread) as i32, 0, 4, 4); //~ truncating-coordinate-cast
    let layer = Arc::new(Layer::new());
    layer.blit((cx - spread) as i32, 0, 4, 4); //~ truncating-coordinate-cast
}

pub fn shared(layer: &Arc<Layer>, cx: f32, spread: f32) {
    layer.blit((cx - spread) as i32, 0, 4, 4); //~ truncating-coordinate-cast
}
