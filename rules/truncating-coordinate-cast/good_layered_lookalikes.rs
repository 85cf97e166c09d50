// Three signed parameters before an unsigned pair whose names are no
// position and size: a gain before a stereo pair and its rate, a layer
// before a range. The pair search tries `gain, left` and `left, right`;
// neither is a point beside a size.
pub struct Mixer {
    out: Vec<i32>,
}

impl Mixer {
    pub fn push(&mut self, gain: i32, left: i32, right: i32, rate: u32, channels: u32) {
        let _ = (rate, channels);
        self.out.push(gain * left);
        self.out.push(gain * right);
    }
}

pub fn mid_side(m: &mut Mixer, mid: f32, side: f32) {
    m.push(1, (mid - side) as i32, (mid - side) as i32, 48_000, 2);
}

pub struct Stack {
    ranges: Vec<(i32, i32, i32)>,
}

impl Stack {
    pub fn set_range(&mut self, layer: i32, min: i32, max: i32, step: u32, ticks: u32) {
        let _ = (step, ticks);
        self.ranges.push((layer, min, max));
    }
}

pub fn from_db(s: &mut Stack, gain: f32, span: f32) {
    s.set_range(0, (gain - span) as i32, (gain - span) as i32, 1, 10);
}
