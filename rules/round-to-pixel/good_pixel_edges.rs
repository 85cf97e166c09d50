// Look-alikes: rounding continuous UI positions to pixel edges for crisp
// lines, rounding a position that is stored, not used as an index.
pub struct Rect {
    pub min: [f32; 2],
    pub max: [f32; 2],
}

pub fn round_rect_to_pixels(rect: &Rect, pixels_per_point: f32) -> Rect {
    let r = |v: f32| (v * pixels_per_point).round() / pixels_per_point;
    Rect {
        min: [r(rect.min[0]), r(rect.min[1])],
        max: [r(rect.max[0]), r(rect.max[1])],
    }
}

pub fn scissor(rect: &Rect, width: u32, height: u32) -> [u32; 4] {
    let x0 = rect.min[0].round().max(0.0) as u32;
    let y0 = rect.min[1].round().max(0.0) as u32;
    let x1 = (rect.max[0].round() as u32).min(width);
    let y1 = (rect.max[1].round() as u32).min(height);
    [x0, y0, x1 - x0, y1 - y0]
}

pub fn mouse_cell(cursor_x: f32, cell_size: f32) -> i32 {
    (cursor_x / cell_size).floor() as i32
}

pub fn frame_index(t: f32, frames: usize, fps: f32) -> usize {
    ((t * fps).round() as usize) % frames
}

pub fn dpi_width(width: u32, dpi_scale: f32) -> u32 {
    (width as f32 * dpi_scale).round() as u32
}

pub fn line_x(u: f32, width: f32) -> f32 {
    (u * width).round() + 0.5
}
