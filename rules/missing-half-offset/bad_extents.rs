// Extents as consts, struct fields and array elements.
const W: u32 = 640;
const H: u32 = 480;

pub struct Camera {
    pub image_width: u32,
    pub image_height: u32,
}

pub fn consts(img: &mut image::GrayImage) {
    for y in 0..H {
        for x in 0..W {
            let u = x as f32 / W as f32; //~ missing-half-offset
            let v = y as f32 / H as f32; //~ missing-half-offset
            img.put_pixel(x, y, image::Luma([(u * v * 255.0) as u8]));
        }
    }
}

pub fn render(cam: &Camera, img: &mut image::RgbImage) {
    for y in 0..cam.image_height {
        for x in 0..cam.image_width {
            let u = x as f32 / cam.image_width as f32; //~ missing-half-offset
            let v = y as f32 / cam.image_height as f32; //~ missing-half-offset
            img.put_pixel(x, y, image::Rgb([(u * 255.0) as u8, (v * 255.0) as u8, 0]));
        }
    }
}

pub fn first_side(size: [u32; 2], img: &mut image::GrayImage) {
    for x in 0..size[0] {
        let u = x as f32 / size[0] as f32; //~ missing-half-offset
        img.put_pixel(x, 0, image::Luma([(u * 255.0) as u8]));
    }
}
