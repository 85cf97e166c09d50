// A pinhole camera that shoots one ray per pixel.
use glam::Vec3;

pub struct Camera {
    pub width: u32,
    pub height: u32,
    pub aspect: f32,
}

impl Camera {
    pub fn render(&self, trace: impl Fn(Vec3) -> [f32; 3]) -> Vec<[f32; 3]> {
        let mut out = Vec::new();
        for y in 0..self.height {
            for x in 0..self.width {
                let ndc_x = 2.0 * ((x as f32 + 0.5) / self.width as f32) - 1.0; //~ missing-half-offset
                let ndc_y = 1.0 - 2.0 * ((y as f32 + 0.5) / self.height as f32); //~ missing-half-offset
                out.push(trace(Vec3::new(ndc_x * self.aspect, ndc_y, -1.0)));
            }
        }
        out
    }
}

pub fn ndc_of(x: u32, y: u32, width: u32, height: u32) -> (f32, f32) {
    let nx = x as f32 / width as f32 * 2.0 - 1.0; //~ missing-half-offset
    let ny = 2.0 * y as f32 / height as f32 - 1.0; //~ missing-half-offset
    (nx, ny)
}
