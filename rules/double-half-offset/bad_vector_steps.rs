// A pixel center moved by whole pixels written as a vector constant
// (`Vec2::splat(1.0)`, `vec2(1.0, 1.0)`) is still a center: adding
// `Vec2::splat(0.5)` to it takes the half a second time.
use glam::{vec2, Vec2};

pub fn diagonal_centers(img: &image::GrayImage, out: &mut Vec<Vec2>) {
    let (w, h) = img.dimensions();
    for y in 0..h - 1 {
        for x in 0..w - 1 {
            let center = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            let below_right = center + Vec2::splat(1.0);
            out.push(below_right + Vec2::splat(0.5)); //~ double-half-offset
            let above_left = center - vec2(1.0, 1.0);
            out.push(above_left + vec2(0.5, 0.5)); //~ double-half-offset
        }
    }
}
