// A gradient widget's own colour ramp, sampled at n stops: `t = i / n` is a
// stop position, not a pixel; `get_color_at` is the ramp's, not bevy's Image.
pub struct Ramp {
    stops: Vec<[f32; 4]>,
}

impl Ramp {
    pub fn get_color_at(&self, i: u32, _layer: u32) -> [f32; 4] {
        self.stops[i as usize]
    }
}

pub fn legend(ramp: &Ramp, n: u32, out: &mut Vec<(f32, [f32; 4])>) {
    for i in 0..n {
        let c = ramp.get_color_at(i, 0);
        let t = i as f32 / n as f32;
        out.push((t, c));
    }
}

pub fn legend_plain(ramp: &Ramp, n: u32, out: &mut Vec<(f32, [f32; 4])>) {
    for i in 0..n {
        let c = ramp.stops[i as usize];
        let t = i as f32 / n as f32;
        out.push((t, c));
    }
}
