// Procedural images and a ray tracer's camera loop, with the quotient taken
// in integer arithmetic before the conversion.
use image::{ImageBuffer, Rgb, RgbImage};

pub fn gradient(width: u32, height: u32) -> RgbImage {
    let mut img: RgbImage = ImageBuffer::new(width, height);
    for y in 0..height {
        for x in 0..width {
            let r = (x as f32 + 0.5) / width as f32; //~ integer-division-before-cast
            let g = (y as f32 + 0.5) / height as f32; //~ integer-division-before-cast
            img.put_pixel(x, y, Rgb([(r * 255.0) as u8, (g * 255.0) as u8, 64]));
        }
    }
    img
}

pub fn render(image_width: u32, image_height: u32) -> Vec<[f64; 3]> {
    let mut out = Vec::with_capacity((image_width * image_height) as usize);
    for j in (0..image_height).rev() {
        for i in 0..image_width {
            let u = f64::from(i) / f64::from(image_width - 1); //~ integer-division-before-cast
            let v = j as f64 / (image_height - 1) as f64; //~ integer-division-before-cast
            out.push([u, v, 0.25]);
        }
    }
    out
}

pub fn ndc_rays(w: usize, h: usize) -> Vec<(f32, f32)> {
    let mut rays = Vec::new();
    for py in 0..h {
        for px in 0..w {
            let ndc_x = (px as f32 + 0.5) / w as f32 * 2.0 - 1.0; //~ integer-division-before-cast
            let ndc_y = 1.0 - 2.0 * (py as f32 + 0.5) / h as f32; //~ integer-division-before-cast
            rays.push((ndc_x, ndc_y));
        }
    }
    rays
}
