// The half added to a copy of the difference that is not what gets
// measured: `label` is `dx + 0.5`, but the disc tests `dx` itself.
use image::{GrayImage, Luma};

pub fn disc(img: &mut GrayImage, radius: f32, labels: &mut Vec<f32>) {
    let (w, h) = img.dimensions();
    let (cx, cy) = (w as f32 / 2.0, h as f32 / 2.0);
    for y in 0..h {
        for x in 0..w {
            let dx = x as f32 - cx; //~ index-as-position
            let dy = y as f32 - cy; //~ index-as-position
            let label = dx + 0.5;
            labels.push(label);
            labels.push(dy + 0.5);
            if dx * dx + dy * dy < radius * radius {
                img.put_pixel(x, y, Luma([255]));
            }
        }
    }
}
