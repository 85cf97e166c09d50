// Look-alikes: helpers given a pixel position and the image's center that
// test at the pixel center, use the integer-center convention, lay the
// position out in world units, or get the center of other extents.
use glam::{vec2, Vec2};

pub struct Canvas {
    width: u32,
    height: u32,
    tile_width: u32,
    tile_height: u32,
}

fn point_in_ellipse(point: Vec2, center: Vec2, radii: Vec2) -> bool {
    let (nums, denoms) = (point - center, radii);
    let terms = (nums * nums) / (denoms * denoms);
    terms.x + terms.y < 1.0
}

fn world_offset(point: Vec2, center: Vec2) -> Vec2 {
    (point - center) / 50.0
}

impl Canvas {
    fn size_f32(&self) -> Vec2 {
        vec2(self.width as f32, self.height as f32)
    }

    fn tile_f32(&self) -> Vec2 {
        vec2(self.tile_width as f32, self.tile_height as f32)
    }

    pub fn centered(&self, radii: Vec2) -> Vec<bool> {
        let center = self.size_f32() * 0.5;
        let mut out = Vec::new();
        for y in 0..self.height {
            for x in 0..self.width {
                let p = vec2(x as f32 + 0.5, y as f32 + 0.5);
                out.push(point_in_ellipse(p, center, radii));
            }
        }
        out
    }

    pub fn integer_centers(&self, radii: Vec2) -> Vec<bool> {
        let center = (self.size_f32() - 1.0) * 0.5;
        let mut out = Vec::new();
        for y in 0..self.height {
            for x in 0..self.width {
                out.push(point_in_ellipse(vec2(x as f32, y as f32), center, radii));
            }
        }
        out
    }

    pub fn instances(&self) -> Vec<Vec2> {
        let center = self.size_f32() * 0.5;
        let mut out = Vec::new();
        for y in 0..self.height {
            for x in 0..self.width {
                out.push(world_offset(vec2(x as f32, y as f32), center));
            }
        }
        out
    }

    pub fn other_extents(&self, radii: Vec2) -> Vec<bool> {
        let center = self.tile_f32() * 0.5;
        let mut out = Vec::new();
        for y in 0..self.height {
            for x in 0..self.width {
                out.push(point_in_ellipse(vec2(x as f32, y as f32), center, radii));
            }
        }
        out
    }
}

// The half added after the difference: `p - c + 0.5` is `(p + 0.5) - c`.
fn inside_ellipse_centered(p: Vec2, c: Vec2, r: Vec2) -> bool {
    let d = (p - c + 0.5) / r;
    d.x * d.x + d.y * d.y < 1.0
}

pub fn ellipse_mask(img: &mut image::GrayImage, radii: Vec2) {
    let (w, h) = img.dimensions();
    let center = Vec2::new(w as f32, h as f32) / 2.0;
    for y in 0..h {
        for x in 0..w {
            let p = Vec2::new(x as f32, y as f32);
            let v = if inside_ellipse_centered(p, center, radii) { 255 } else { 0 };
            img.put_pixel(x, y, image::Luma([v]));
        }
    }
}
