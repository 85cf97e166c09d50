// CPU renderers that take the pixel center twice.
use glam::Vec2;

pub struct Camera {
    pub pixel00_loc: [f64; 3],
}

pub fn uvs(width: u32, height: u32) -> Vec<(f32, f32)> {
    let mut out = Vec::new();
    for y in 0..height {
        for x in 0..width {
            let cx = x as f32 + 0.5;
            let cy = y as f32 + 0.5;
            let u = (cx + 0.5) / width as f32; //~ double-half-offset
            let v = (cy + 0.5) / height as f32; //~ double-half-offset
            out.push((u, v));
        }
    }
    out
}

pub fn ndc(px: u32, py: u32, size: Vec2) -> Vec2 {
    let center = Vec2::new(px as f32 + 0.5, py as f32 + 0.5);
    center / size * 2.0 - Vec2::ONE //~ double-half-offset
}

pub fn render(image_width: u32, image_height: u32, upper_left: f64, du: f64, dv: f64) -> Vec<f64> {
    // RTIOW v4's pixel00_loc already sits half a pixel in ...
    let pixel00_loc = upper_left + 0.5 * (du + dv);
    let mut centers = Vec::new();
    for j in 0..image_height {
        for i in 0..image_width {
            // ... and v3's `+ 0.5` in the loop adds another half.
            let pixel_center = pixel00_loc
                + ((i as f64) * du) //~ double-half-offset
                + (j as f64 * dv);
            centers.push(pixel_center);
        }
    }
    centers
}

pub fn shadowed(width: u32, height: u32) -> Vec<(f32, f32)> {
    let mut out = Vec::new();
    for y in 0..height {
        for x in 0..width {
            // `c - 0.5` is the column's left edge; the row's `c` gets a second half.
            let c = x as f32 + 0.5;
            let left = c - 0.5;
            let c = y as f32 + 0.5;
            out.push((left, (c + 0.5) / height as f32)); //~ double-half-offset
        }
    }
    out
}

fn center(i: u32) -> f32 {
    i as f32 + 0.5
}

pub fn helper_centers(width: u32) -> Vec<f32> {
    (0..width)
        .map(|x| center(x) / width as f32) //~ double-half-offset
        .collect()
}

fn to_uv(c: f32, width: u32) -> f32 {
    c / width as f32 //~ double-half-offset
}

pub fn caller_centers(width: u32) -> Vec<f32> {
    (0..width).map(|x| to_uv(x as f32 + 0.5, width)).collect()
}
