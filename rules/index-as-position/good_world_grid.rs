// A grid of cells in world units, measured from the grid's center: the
// loop runs over grid constants, no image extent, and nothing reads,
// writes or samples a pixel. Only the names `x`, `y` say pixel.
use glam::Vec2;

const GRID_W: u32 = 64;
const GRID_H: u32 = 64;
const CELL_SIZE: f32 = 16.0;

pub fn crater(heights: &mut Vec<(Vec2, f32)>, radius: f32) {
    let center = Vec2::new(GRID_W as f32 / 2.0, GRID_H as f32 / 2.0);
    for y in 0..GRID_H {
        for x in 0..GRID_W {
            let d = Vec2::new(x as f32, y as f32).distance(center);
            if d < radius {
                heights.push((Vec2::new(x as f32, y as f32) * CELL_SIZE, radius - d));
            }
        }
    }
}

pub fn ridge(marks: &mut Vec<f32>) {
    let cx = GRID_W as f32 * 0.5;
    for x in 0..GRID_W {
        let dx = x as f32 - cx;
        if dx.abs() < 4.0 {
            marks.push(dx * CELL_SIZE);
        }
    }
}
