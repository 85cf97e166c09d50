// Segment counts of meshes and layout columns are not pixel extents.
use std::f32::consts::TAU;

pub struct Cone {
    pub resolution: u32,
}

impl Cone {
    pub fn base(&self) -> Vec<[f32; 2]> {
        let step_theta = TAU / self.resolution as f32;
        let mut out = Vec::new();
        for i in 0..self.resolution {
            let theta = i as f32 * step_theta;
            out.push([theta.cos(), theta.sin()]);
        }
        for i in 1..self.resolution {
            let angle = (i as f32 / self.resolution as f32) * TAU;
            out.push([angle.cos(), angle.sin()]);
        }
        out
    }
}

const COLS: usize = 4;

pub fn hues(items: &[u8]) -> Vec<f32> {
    let mut out = Vec::new();
    for (col, _) in items.iter().enumerate() {
        out.push(col as f32 / COLS as f32 * 360.0);
    }
    out
}

pub fn lut(size: usize) -> Vec<f32> {
    (0..size).map(|i| (i as f32 / size as f32).powf(2.2)).collect()
}
