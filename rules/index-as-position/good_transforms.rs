// Look-alikes: rotations and masks that keep one convention throughout
// (integer centers with the center at (E - 1) / 2, or i + 0.5 with E / 2),
// vertex grids, glyph quads and plots over sample counts.
use glam::{vec2, Mat2, UVec2, Vec2};
use image::{GrayImage, ImageBuffer, Luma};

pub fn rotate_nearest(src: &GrayImage, angle: f32) -> GrayImage {
    let (w, h) = src.dimensions();
    let (cx, cy) = ((w - 1) as f32 / 2.0, (h - 1) as f32 / 2.0);
    let (s, c) = angle.sin_cos();
    let mut out = GrayImage::new(w, h);
    for (x, y, p) in out.enumerate_pixels_mut() {
        let dx = x as f32 - cx;
        let dy = y as f32 - cy;
        let sx = (dx * c + dy * s + cx).round();
        let sy = (-dx * s + dy * c + cy).round();
        if sx >= 0.0 && sy >= 0.0 && sx < w as f32 && sy < h as f32 {
            *p = *src.get_pixel(sx as u32, sy as u32);
        }
    }
    out
}

pub fn rotate_edges(src: &GrayImage, angle: f32) -> GrayImage {
    let (w, h) = src.dimensions();
    let center = vec2(w as f32, h as f32) * 0.5;
    let rot = Mat2::from_angle(angle);
    ImageBuffer::from_fn(w, h, |x, y| {
        let q = rot * (vec2(x as f32 + 0.5, y as f32 + 0.5) - center) + center;
        let sx = (q.x.floor().max(0.0) as u32).min(w - 1);
        let sy = (q.y.floor().max(0.0) as u32).min(h - 1);
        *src.get_pixel(sx, sy)
    })
}

pub fn ellipse_mask(size: UVec2, rx: f32, ry: f32) -> GrayImage {
    let c = (size.as_vec2() - 1.0) * 0.5;
    ImageBuffer::from_fn(size.x, size.y, |x, y| {
        let e = ((x as f32 - c.x) / rx).powi(2) + ((y as f32 - c.y) / ry).powi(2);
        Luma([if e <= 1.0 { 255 } else { 0 }])
    })
}

pub fn vertex_grid(cols: u32, rows: u32, size: Vec2) -> Vec<Vec2> {
    let mut out = Vec::new();
    for j in 0..=rows {
        for i in 0..=cols {
            out.push(Vec2::new(i as f32, j as f32) - vec2(cols as f32, rows as f32) / 2.0);
        }
    }
    out.iter().map(|p| *p * size).collect()
}

pub fn glyph_quad(col: u32, row: u32, cell: Vec2, atlas: Vec2) -> [Vec2; 2] {
    let min = Vec2::new(col as f32, row as f32) * cell - atlas / 2.0;
    [min, min + cell]
}

pub fn plot(samples: usize, f: impl Fn(f32) -> f32) -> Vec<[f32; 2]> {
    let mut points = Vec::with_capacity(samples);
    for i in 0..samples {
        let t = i as f32 - samples as f32 / 2.0;
        points.push([t, f(t)]);
    }
    points
}

pub fn normalized_falloff(img: &mut GrayImage) {
    let (w, h) = img.dimensions();
    let half = vec2(w as f32, h as f32) / 2.0;
    for (x, y, p) in img.enumerate_pixels_mut() {
        let r = ((vec2(x as f32 + 0.5, y as f32 + 0.5) - half) / half).length();
        *p = Luma([(r.min(1.0) * 255.0) as u8]);
    }
}
