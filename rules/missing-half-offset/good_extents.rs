// Consts and fields that are not a pixel's extent, or are used with the half.
const STEPS: u32 = 16;

pub struct Camera {
    pub image_width: u32,
    pub image_height: u32,
}

pub fn render(cam: &Camera, img: &mut image::RgbImage) {
    for y in 0..cam.image_height {
        for x in 0..cam.image_width {
            let u = (x as f32 + 0.5) / cam.image_width as f32;
            let v = (y as f32 + 0.5) / cam.image_height as f32;
            img.put_pixel(x, y, image::Rgb([(u * 255.0) as u8, (v * 255.0) as u8, 0]));
        }
    }
}

pub fn ramp() -> Vec<f32> {
    // Steps of a ramp, not pixels.
    (0..STEPS).map(|s| s as f32 / STEPS as f32).collect()
}

pub fn sides(size: [u32; 2]) -> f32 {
    size[0] as f32 / size[1] as f32
}
