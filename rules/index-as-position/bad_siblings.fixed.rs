// halfpixel-test: unsafe-fixes
// One pixel position, offset to the pixel center in one branch and used as
// the pixel's corner in another (a gradient, a transform).
use glam::{Mat2, Vec2};
use image::{Rgb, RgbImage};

pub enum Fill {
    Radial,
    Linear,
    Warped(Mat2),
}

pub fn fill(img: &mut RgbImage, fill: &Fill, origin: Vec2, dir: Vec2) {
    for (x, y, p) in img.enumerate_pixels_mut() {
        let pos = Vec2::new(x as f32, y as f32);
        let t = match fill {
            Fill::Radial => (pos + 0.5 - origin).length(),
            Fill::Linear => ((pos + 0.5) - origin).dot(dir), //~ index-as-position
            Fill::Warped(m) => (*m * (pos + 0.5)).x, //~ index-as-position
        };
        *p = Rgb([t.clamp(0.0, 255.0) as u8, 0, 0]);
    }
}

pub fn stripes(buf: &mut [f32], w: usize, h: usize, origin: Vec2, centers: bool) {
    for y in 0..h {
        for x in 0..w {
            let at = Vec2::new(x as f32, y as f32);
            buf[y * w + x] = if centers {
                (at + 0.5).distance(origin)
            } else {
                (at + 0.5).distance(origin) //~ index-as-position
            };
        }
    }
}
