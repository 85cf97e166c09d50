// Method calls whose receiver has a known type other than the one whose
// method of the same name the file declares: another crate's sink (a
// parameter, a typed `let`, a constructor's value) and a `Vec`'s
// `slice::fill`. They call that type's `fill`, not `Canvas::fill(x, y,
// w, h)`, so nothing says the value is a drawing position.
pub struct Canvas {
    px: Vec<u32>,
}

impl Canvas {
    pub fn fill(&mut self, x: i32, y: i32, w: u32, h: u32) {
        let _ = (x, y, w, h);
        self.px.clear();
    }
}

pub fn level(sink: &mut ext::Sink, peak: f32, floor_db: f32) {
    sink.fill((peak - floor_db) as i32, 0, 0, 0);
}

pub fn meter(peak: f32, floor_db: f32) {
    let mut m: ext::Meter = ext::Meter::open();
    m.fill((peak - floor_db) as i32, 0, 0, 0);
    let mut s = ext::Sink::new();
    s.fill((peak - floor_db) as i32, 0, 0, 0);
}

pub fn reset(hi: f32, lo: f32) -> Vec<i32> {
    let mut row: Vec<i32> = vec![0; 16];
    row.fill((lo - hi) as i32);
    row
}

pub fn tone(c: &mut skia::Canvas, peak: f32, floor_db: f32) {
    c.fill((peak - floor_db) as i32, 0, 0, 0);
}

pub fn boxed(peak: f32, floor_db: f32) {
    let mut s = Box::new(ext::Sink::new());
    s.fill((peak - floor_db) as i32, 0, 0, 0);
}

pub type Surface = skia::Canvas;

pub fn aliased(s: &mut Surface, peak: f32, floor_db: f32) {
    s.fill((peak - floor_db) as i32, 0, 0, 0);
}
