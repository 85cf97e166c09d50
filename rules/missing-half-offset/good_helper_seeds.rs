// Look-alikes: a pixel index over the image's width handed to a helper
// without its extent. The helper divides it by something only its name
// calls an extent (a stripe's width, a brush's height); inline, the same
// division is silent, since the index is known to run over another extent.
use image::{GrayImage, Luma};

fn stripe(x: u32, line_width: f32) -> u8 {
    let phase = (x as f32 / line_width).fract();
    (phase * 255.0) as u8
}

fn brush_row(y: u32, brush_height: u32) -> f32 {
    y as f32 / brush_height as f32
}

pub fn stripes(image: &mut GrayImage, line_width: f32, brush_height: u32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let v = stripe(x, line_width) as f32 * brush_row(y, brush_height);
            image.put_pixel(x, y, Luma([v as u8]));
        }
    }
}

pub fn stripes_inline(image: &mut GrayImage, line_width: f32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let phase = (x as f32 / line_width).fract();
            image.put_pixel(x, y, Luma([(phase * 255.0) as u8]));
        }
    }
}
