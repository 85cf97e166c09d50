// Texture lookups and resizers that round a continuous pixel coordinate.
use image::{GrayImage, Rgb, RgbImage};

pub struct Texture {
    pub width: usize,
    pub height: usize,
    pub texels: Vec<[f32; 3]>,
}

impl Texture {
    pub fn sample_nearest(&self, u: f32, v: f32) -> [f32; 3] {
        let x = ((u * self.width as f32).round() as usize).min(self.width - 1); //~ round-to-pixel
        let y = ((v * self.height as f32).round() as usize).min(self.height - 1); //~ round-to-pixel
        self.texels[y * self.width + x]
    }

    pub fn sample_uv(&self, uv: [f32; 2]) -> [f32; 3] {
        let fx = uv[0] * self.width as f32;
        let tx = (fx + 0.5) as usize; //~ round-to-pixel
        let ty = (uv[1] * self.height as f32).floor() as usize;
        self.texels[ty.min(self.height - 1) * self.width + tx.min(self.width - 1)]
    }
}

pub fn lookup(img: &RgbImage, tex_coord: (f32, f32)) -> Rgb<u8> {
    let px = (tex_coord.0 * img.width() as f32 + 0.5).floor() as u32; //~ round-to-pixel
    let py = (tex_coord.1 * img.height() as f32).floor() as u32;
    *img.get_pixel(px.min(img.width() - 1), py.min(img.height() - 1))
}

pub fn resize_nearest(src: &GrayImage, dst_w: u32, dst_h: u32) -> GrayImage {
    let (src_w, src_h) = src.dimensions();
    let scale_x = src_w as f32 / dst_w as f32;
    let scale_y = src_h as f32 / dst_h as f32;
    let mut dst = GrayImage::new(dst_w, dst_h);
    for y in 0..dst_h {
        for x in 0..dst_w {
            let sx = ((x as f32 + 0.5) * scale_x).round() as u32; //~ round-to-pixel
            let sy = ((y as f32 + 0.5) * scale_y).floor() as u32;
            dst.put_pixel(x, y, *src.get_pixel(sx.min(src_w - 1), sy.min(src_h - 1)));
        }
    }
    dst
}

pub fn nearest_vec(img: &GrayImage, uv: glam::Vec2, size: glam::UVec2) -> u8 {
    let p = (uv * size.as_vec2()).round().as_uvec2().min(size - 1); //~ round-to-pixel
    img.get_pixel(p.x, p.y).0[0]
}
