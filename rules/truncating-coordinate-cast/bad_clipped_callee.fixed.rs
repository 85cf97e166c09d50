// A canvas whose `pixel` clips coordinates below zero and past its extent:
// the code expects negative coordinates there. Callers that truncate a
// float toward zero draw -0.5 on pixel 0 instead of clipping it, and a Wu
// line's helper `ipart` puts the coverage of every negative row one row
// off.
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

    pub fn dot(&mut self, cx: f32, cy: f32, color: u32) {
        self.pixel(cx.floor() as i32, cy.floor() as i32, color); //~ truncating-coordinate-cast truncating-coordinate-cast
    }

    pub fn wu_rows(&mut self, x0: i32, x1: i32, y0: f64, gradient: f64, color: u32) {
        fn ipart(x: f64) -> i32 {
            x.trunc() as i32
        }
        let mut intery = y0 + gradient;
        for x in x0..x1 {
            self.pixel(x, ipart(intery), color); //~ truncating-coordinate-cast
            self.pixel(x, ipart(intery) + 1, color);
            intery += gradient;
        }
    }
}
