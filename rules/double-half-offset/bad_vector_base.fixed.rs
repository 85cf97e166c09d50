// A vector of converted pixel indices, centered twice.
use glam::Vec2;

pub fn centers(width: u32, height: u32) -> Vec<Vec2> {
    let mut out = Vec::new();
    for y in 0..height {
        for x in 0..width {
            let c = Vec2::new(x as f32, y as f32) + 0.5;
            out.push((c + 0.5) / Vec2::new(width as f32, height as f32)); //~ double-half-offset
        }
    }
    out
}
