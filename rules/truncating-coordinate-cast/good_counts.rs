// Casts that are not cell coordinates, or whose zero test is about another term.
use image::{GrayImage, Luma};

pub struct Brush {
    pub x: f32,
    pub y: f32,
    pub radius: i32,
}

// A splat around a point: the `px >= 0` test is there because `dx` is
// negative, not because the brush position is.
pub fn splat(img: &mut GrayImage, brush: &Brush) {
    let (w, h) = (img.width() as i32, img.height() as i32);
    for dy in -brush.radius..=brush.radius {
        for dx in -brush.radius..=brush.radius {
            let px = brush.x as i32 + dx;
            let py = brush.y as i32 + dy;
            if px >= 0 && px < w && py >= 0 && py < h {
                img.put_pixel(px as u32, py as u32, Luma([255]));
            }
        }
    }
}

// Counts of steps, not cells: a difference divided by a step.
pub fn steps(start: f32, end: f32, step: f32) -> i32 {
    ((end - start) / step) as i32
}

pub fn frames_behind(now: f64, last: f64, frame_dt: f64) -> i64 {
    ((now - last) / frame_dt) as i64
}

pub fn samples(t0: f32, t1: f32, dt: f32) -> Vec<f32> {
    let n = ((t1 - t0) / dt) as i32;
    (0..n).map(|i| t0 + i as f32 * dt).collect()
}
