// A blit whose rectangle follows a signed layer: `layer, x` is a signed
// pair too, but no size follows it; `x, y` is the position before the
// size `w, h`. A sprite placed half its width left of a point near the
// left edge starts left of the canvas, where `as i32` moves -0.5 onto
// column 0 instead of column -1.
pub struct Layers {
    pixels: Vec<u32>,
    stride: usize,
}

impl Layers {
    pub fn blit(&mut self, layer: i32, x: i32, y: i32, w: u32, h: u32) {
        let base = layer.max(0) as usize * self.stride * self.stride;
        for row in y.max(0)..y + h as i32 {
            for col in x.max(0)..x + w as i32 {
                if let Some(p) = self.pixels.get_mut(base + row as usize * self.stride + col as usize) {
                    *p = 0;
                }
            }
        }
    }
}

pub fn place(l: &mut Layers, cx: f32, cy: f32, half: f32) {
    l.blit(0, (cx - half) as i32, cy.floor() as i32, 4, 4); //~ truncating-coordinate-cast
    l.blit(1, cx.floor() as i32, (cy - half) as i32, 4, 4); //~ truncating-coordinate-cast
}
