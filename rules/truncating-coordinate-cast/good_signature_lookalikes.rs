// Signatures shaped like a rectangle's (a signed pair beside an unsigned
// pair) that are not drawing positions: an audio mix, a slider's range, a
// scroll delta; and a std method of the same name as the file's painter.
pub struct Mixer {
    out: Vec<i32>,
}

impl Mixer {
    pub fn push(&mut self, left: i32, right: i32, rate: u32, channels: u32) {
        let _ = (rate, channels);
        self.out.push(left);
        self.out.push(right);
    }
}

pub fn mid_side(m: &mut Mixer, mid: f32, side: f32) {
    m.push((mid + side) as i32, (mid - side) as i32, 48_000, 2);
}

pub struct Slider {
    lo: i32,
    hi: i32,
}

impl Slider {
    pub fn set_range(&mut self, min: i32, max: i32, step: u32, ticks: u32) {
        let _ = (step, ticks);
        self.lo = min;
        self.hi = max;
    }
}

pub fn from_db(s: &mut Slider, gain: f32, span: f32) {
    s.set_range((gain - span) as i32, (gain + span) as i32, 1, 10);
}

pub struct View {
    pub top: i32,
    pub left: i32,
}

impl View {
    pub fn scroll_by(&mut self, dx: i32, dy: i32, w: u32, h: u32) {
        self.left = (self.left + dx).clamp(0, w as i32);
        self.top = (self.top + dy).clamp(0, h as i32);
    }
}

pub fn on_wheel(view: &mut View, prev_y: f32, y: f32, w: u32, h: u32) {
    let delta = y - prev_y;
    view.scroll_by(0, delta as i32, w, h);
}

pub struct Canvas {
    px: Vec<u32>,
}

impl Canvas {
    pub fn fill(&mut self, x: i32, y: i32, w: u32, h: u32) {
        let _ = (x, y, w, h);
        self.px.clear();
    }
}

pub fn reset(hi: f32, lo: f32) -> Vec<i32> {
    let mut row: Vec<i32> = vec![0; 16];
    row.fill((lo - hi) as i32);
    row
}
