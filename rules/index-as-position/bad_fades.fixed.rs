// Radial fades measured from `E / 2` at the pixel corner, then normalized
// by a radius or an extent: a distance stays a position whatever it is
// divided by. The first is bevy's `cpu_draw` example (consts as extents,
// bevy `Image::pixel_bytes_mut` as the pixel write).
use bevy::image::Image;
use bevy::math::{UVec3, Vec2};
use image::{GrayImage, Luma};

const IMAGE_WIDTH: u32 = 256;
const IMAGE_HEIGHT: u32 = 256;

pub fn fade_alpha(image: &mut Image) {
    for y in 0..IMAGE_HEIGHT {
        for x in 0..IMAGE_WIDTH {
            let center = Vec2::new(IMAGE_WIDTH as f32 / 2.0, IMAGE_HEIGHT as f32 / 2.0);
            let max_radius = IMAGE_HEIGHT.min(IMAGE_WIDTH) as f32 / 2.0;
            let r = (Vec2::new(x as f32, y as f32) + 0.5).distance(center); //~ index-as-position
            let a = 1.0 - (r / max_radius).clamp(0.0, 1.0);
            let pixel_bytes = image.pixel_bytes_mut(UVec3::new(x, y, 0)).unwrap();
            pixel_bytes[3] = (a * u8::MAX as f32) as u8;
        }
    }
}

pub fn vignette(img: &mut GrayImage) {
    let (w, h) = img.dimensions();
    let center = Vec2::new(w as f32, h as f32) / 2.0;
    for (x, y, p) in img.enumerate_pixels_mut() {
        let t = (Vec2::new(x as f32, y as f32) + 0.5).distance(center) / w as f32; //~ index-as-position
        *p = Luma([(255.0 * (1.0 - t)) as u8]);
    }
}
