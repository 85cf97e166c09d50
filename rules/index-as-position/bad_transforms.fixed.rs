// Centers spelled as half a vector or times 0.5, measured against pixel
// indices; and rotations read back with integer pixel centers (`round`,
// bilinear weights), where the center belongs at (E - 1) / 2.
use glam::{vec2, Mat2, UVec2, Vec2};
use image::{GrayImage, ImageBuffer, Luma};

pub fn ellipse_mask(size: UVec2, rx: f32, ry: f32) -> GrayImage {
    let cx = size.x as f32 * 0.5;
    let cy = size.y as f32 * 0.5;
    ImageBuffer::from_fn(size.x, size.y, |x, y| {
        let ex = (((x as f32 + 0.5) - cx) / rx).powi(2); //~ index-as-position
        let ey = (((y as f32 + 0.5) - cy) / ry).powi(2); //~ index-as-position
        Luma([if ex + ey <= 1.0 { 255 } else { 0 }])
    })
}

pub fn halo(img: &mut GrayImage) {
    let (w, h) = img.dimensions();
    let center = vec2(w as f32, h as f32) / 2.0;
    for (x, y, p) in img.enumerate_pixels_mut() {
        let d = (vec2(x as f32, y as f32) + 0.5).distance(center); //~ index-as-position
        *p = Luma([d.min(255.0) as u8]);
    }
}

pub fn falloff(size: UVec2) -> Vec<f32> {
    let mid = size.as_vec2() / 2.0;
    let mut out = vec![0.0; (size.x * size.y) as usize];
    for y in 0..size.y {
        for x in 0..size.x {
            let r = (Vec2::new(x as f32, y as f32) - mid).length(); //~ index-as-position
            out[(y * size.x + x) as usize] = 1.0 / (1.0 + r);
        }
    }
    out
}

pub fn rotate_nearest(src: &GrayImage, angle: f32) -> GrayImage {
    let (w, h) = src.dimensions();
    let (cx, cy) = ((w as f32 - 1.0) / 2.0, (h as f32 - 1.0) / 2.0);
    let (s, c) = angle.sin_cos();
    let mut out = GrayImage::new(w, h);
    for (x, y, p) in out.enumerate_pixels_mut() {
        let dx = x as f32 - cx; //~ index-as-position
        let dy = y as f32 - cy; //~ index-as-position
        let sx = (dx * c + dy * s + cx).round();
        let sy = (-dx * s + dy * c + cy).round();
        if sx >= 0.0 && sy >= 0.0 && sx < w as f32 && sy < h as f32 {
            *p = *src.get_pixel(sx as u32, sy as u32);
        }
    }
    out
}

pub fn rotate_bilinear(src: &GrayImage, angle: f32) -> GrayImage {
    let (w, h) = src.dimensions();
    let center = Vec2::new((w as f32 - 1.0) / 2.0, (h as f32 - 1.0) / 2.0);
    let rot = Mat2::from_angle(angle);
    ImageBuffer::from_fn(w, h, |x, y| {
        let q = rot * (Vec2::new(x as f32, y as f32) - center) + center; //~ index-as-position
        let base = q.floor();
        let t = q - base;
        let x0 = (base.x.max(0.0) as u32).min(w - 1);
        let y0 = (base.y.max(0.0) as u32).min(h - 1);
        let x1 = (x0 + 1).min(w - 1);
        let y1 = (y0 + 1).min(h - 1);
        let at = |x: u32, y: u32| src.get_pixel(x, y)[0] as f32;
        let top = at(x0, y0) * (1.0 - t.x) + at(x1, y0) * t.x;
        let bottom = at(x0, y1) * (1.0 - t.x) + at(x1, y1) * t.x;
        Luma([(top * (1.0 - t.y) + bottom * t.y) as u8])
    })
}
