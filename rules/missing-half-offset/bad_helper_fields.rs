// A pixel index handed to a helper with its image's extent inside a struct
// or tuple argument: the helper divides by that field, the extent the
// index runs over, without the half.
use image::{GrayImage, Luma};

pub struct Size {
    pub width: u32,
    pub height: u32,
}

fn uv(x: u32, y: u32, size: Size) -> (f32, f32) {
    (
        x as f32 / size.width as f32,  //~ missing-half-offset
        y as f32 / size.height as f32, //~ missing-half-offset
    )
}

fn column(x: u32, dims: (u32, u32)) -> f32 {
    x as f32 / dims.0 as f32 //~ missing-half-offset
}

pub fn gradient(image: &mut GrayImage) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let (u, v) = uv(x, y, Size { width, height });
            let c = column(x, (width, height));
            image.put_pixel(x, y, Luma([((u * v + c) * 85.0) as u8]));
        }
    }
}
