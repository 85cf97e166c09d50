// Callers of a clipping `pixel` that floor, round, pass integers or values
// the code proves non-negative, or add a brush offset that goes negative
// itself; and a `pixel` that does not clip.
pub struct Canvas {
    data: Vec<u32>,
    width: i32,
    height: i32,
}

impl Canvas {
    fn pixel(&mut self, x: i32, y: i32, color: u32) {
        if x >= 0 && y >= 0 && x < self.width && y < self.height {
            self.data[(y * self.width + x) as usize] = color;
        }
    }

    fn unclipped(&mut self, x: i32, y: i32, color: u32) {
        self.data[(y * self.width + x) as usize] = color;
    }

    pub fn floored(&mut self, cx: f32, cy: f32, color: u32) {
        self.pixel(cx.floor() as i32, cy.round() as i32, color);
    }

    pub fn unsigned(&mut self, col: u32, row: u32, scale: f32, color: u32) {
        self.pixel((col as f32 * scale) as i32, (row as f32 * 0.5) as i32, color);
    }

    pub fn clamped(&mut self, cx: f32, cy: f32, color: u32) {
        self.pixel(cx.max(0.0) as i32, cy.abs() as i32, color);
    }

    pub fn brush(&mut self, cx: f32, cy: f32, r: i32, color: u32) {
        for dy in -r..=r {
            for dx in -r..=r {
                self.pixel(cx as i32 + dx, cy as i32 + dy, color);
            }
        }
    }

    pub fn integers(&mut self, x: i32, y: i32, color: u32) {
        self.pixel(x - 1, y, color);
    }

    pub fn no_clip(&mut self, cx: f32, cy: f32, color: u32) {
        self.unclipped(cx as i32, cy as i32, color);
    }
}
