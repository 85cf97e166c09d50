// Method calls on receivers whose type is the one that declares the
// method: a parameter and a constructor's value of the file's `Canvas`,
// and a receiver of an `impl`'s type parameter bounded by the file's
// trait. Each is a rectangle's position that can lie left of the canvas,
// where `as i32` moves -0.5 onto column 0 instead of column -1.
#[derive(Default)]
pub struct Canvas {
    px: Vec<u32>,
    stride: usize,
}

impl Canvas {
    pub fn blit(&mut self, x: i32, y: i32, w: u32, h: u32) {
        for row in y.max(0)..y + h as i32 {
            for col in x.max(0)..x + w as i32 {
                if let Some(p) = self.px.get_mut(row as usize * self.stride + col as usize) {
                    *p = 0;
                }
            }
        }
    }
}

pub fn sprite(canvas: &mut Canvas, cx: f32, half: f32) {
    canvas.blit((cx - half) as i32, 0, 8, 8); //~ truncating-coordinate-cast
    let mut scratch = Canvas::default();
    scratch.blit((cx - half) as i32, 0, 8, 8); //~ truncating-coordinate-cast
}

pub trait Surface {
    fn fill_rect(&mut self, x: i32, y: i32, w: u32, h: u32);
}

pub struct Scene<S> {
    pub surface: S,
}

impl<S: Surface> Scene<S> {
    pub fn shadow(&mut self, target: &mut S, cx: f32, spread: f32) {
        target.fill_rect((cx - spread) as i32, 0, 4, 4); //~ truncating-coordinate-cast
    }
}

pub trait Painter {
    fn paint(&mut self, x: i32, y: i32, w: u32, h: u32);
}

pub struct Layer {
    px: Vec<u32>,
    stride: usize,
}

impl Painter for Layer {
    fn paint(&mut self, x: i32, y: i32, w: u32, h: u32) {
        for row in y.max(0)..y + h as i32 {
            for col in x.max(0)..x + w as i32 {
                if let Some(p) = self.px.get_mut(row as usize * self.stride + col as usize) {
                    *p = 0;
                }
            }
        }
    }
}

pub type Screen = Layer;

pub fn glow(layer: &mut Layer, screen: &mut Screen, cx: f32, spread: f32) {
    layer.paint((cx - spread) as i32, 0, 4, 4); //~ truncating-coordinate-cast
    screen.paint((cx - spread) as i32, 0, 4, 4); //~ truncating-coordinate-cast
}

pub mod gfx {
    pub struct Board {
        pub px: Vec<u32>,
        pub stride: usize,
    }

    impl Board {
        pub fn stamp(&mut self, x: i32, y: i32, w: u32, h: u32) {
            for row in y.max(0)..y + h as i32 {
                for col in x.max(0)..x + w as i32 {
                    let i = row as usize * self.stride + col as usize;
                    if let Some(p) = self.px.get_mut(i) {
                        *p = 0;
                    }
                }
            }
        }
    }
}

use gfx::Board;

pub fn mark(board: &mut Board, other: &mut gfx::Board, cx: f32, spread: f32) {
    board.stamp((cx - spread) as i32, 0, 4, 4); //~ truncating-coordinate-cast
    other.stamp((cx - spread) as i32, 0, 4, 4); //~ truncating-coordinate-cast
}
