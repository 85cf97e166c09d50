// Look-alikes: a pixel position offset to the center in one branch and, in
// the other, used for integer addressing, as a difference of two pixel
// indices, a neighbour offset, in the same straight line, or a different
// value built from the same index.
use glam::Vec2;
use image::{GrayImage, Luma};

pub fn addressing(img: &mut GrayImage, src: &GrayImage, origin: Vec2, smooth: bool) {
    for (x, y, p) in img.enumerate_pixels_mut() {
        let pos = Vec2::new(x as f32, y as f32);
        let v = if smooth {
            (pos + 0.5).distance(origin)
        } else {
            src.get_pixel(pos.x as u32, pos.y as u32)[0] as f32
        };
        *p = Luma([v as u8]);
    }
}

pub fn differences(img: &mut GrayImage, seed: (u32, u32), origin: Vec2, fine: bool) {
    let anchor = Vec2::new(seed.0 as f32, seed.1 as f32);
    for (x, y, p) in img.enumerate_pixels_mut() {
        let pos = Vec2::new(x as f32, y as f32);
        let d = if fine {
            (pos + 0.5).distance(origin)
        } else {
            let step = pos - anchor;
            (pos - Vec2::ONE).length() + step.length()
        };
        *p = Luma([d as u8]);
    }
}

pub fn straight_line(img: &mut GrayImage, origin: Vec2) {
    for (x, y, p) in img.enumerate_pixels_mut() {
        let pos = Vec2::new(x as f32, y as f32);
        let sample = (pos + 0.5).distance(origin);
        let edge = (pos - origin).length();
        *p = Luma([(sample - edge).abs() as u8]);
    }
}

pub fn separate_values(img: &mut GrayImage, origin: Vec2, centers: bool) {
    for (x, y, p) in img.enumerate_pixels_mut() {
        let t = if centers {
            (Vec2::new(x as f32, y as f32) + 0.5).distance(origin)
        } else {
            (Vec2::new(x as f32 * 8.0, y as f32) - origin).length()
        };
        *p = Luma([t as u8]);
    }
}

pub fn grid_lines(w: u32, origin: Vec2, labels: bool) -> Vec<f32> {
    let mut out = Vec::new();
    for x in 0..=w {
        let gx = Vec2::new(x as f32, 0.0);
        out.push(if labels {
            (gx + 0.5).x
        } else {
            (gx - origin).x
        });
    }
    out
}
