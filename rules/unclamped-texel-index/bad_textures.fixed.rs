// halfpixel-test: unsafe-fixes
// Image textures in ray tracers and software renderers: point sampling
// that reads one past the last texel at u == 1.0.
use image::{Rgb, RgbImage};

pub struct ImageTexture {
    pub width: usize,
    pub height: usize,
    pub data: Vec<u8>,
}

impl ImageTexture {
    pub fn value(&self, u: f64, v: f64) -> [f64; 3] {
        let u = u.clamp(0.0, 1.0);
        let v = 1.0 - v.clamp(0.0, 1.0);
        let i = ((u * self.width as f64) as usize).min(self.width as usize - 1); //~ unclamped-texel-index
        let j = ((v * self.height as f64) as usize).min(self.height as usize - 1); //~ unclamped-texel-index
        let k = 3 * (j * self.width + i);
        let scale = 1.0 / 255.0;
        [
            self.data[k] as f64 * scale,
            self.data[k + 1] as f64 * scale,
            self.data[k + 2] as f64 * scale,
        ]
    }
}

pub struct Texture {
    pub w: u32,
    pub h: u32,
    pub texels: Vec<u32>,
}

impl Texture {
    pub fn sample(&self, uv: glam::Vec2) -> u32 {
        let x = ((uv.x * self.w as f32) as u32).min(self.w as u32 - 1); //~ unclamped-texel-index
        let y = ((uv.y * self.h as f32).floor() as u32).min(self.h as u32 - 1); //~ unclamped-texel-index
        self.texels[(y * self.w + x) as usize]
    }
}

pub fn sample_image(img: &RgbImage, tex_coords: [f32; 2]) -> Rgb<u8> {
    let width = img.width();
    let height = img.height();
    *img.get_pixel(
        ((tex_coords[0] * width as f32) as u32).min(width as u32 - 1), //~ unclamped-texel-index
        ((tex_coords[1] * height as f32) as u32).min(height as u32 - 1), //~ unclamped-texel-index
    )
}

pub fn checker_lookup(pixels: &[f32], width: usize, s: f32) -> f32 {
    pixels[((s * width as f32) as usize).min(width - 1)] //~ unclamped-texel-index
}

pub struct Hit {
    pub u: f32,
    pub v: f32,
}

pub fn shade(hit: &Hit, tex: &[[u8; 4]], tex_width: usize, tex_height: usize) -> [u8; 4] {
    let tx = ((hit.u * tex_width as f32) as usize).min(tex_width - 1); //~ unclamped-texel-index
    let ty = (((1.0 - hit.v) * tex_height as f32) as usize).min(tex_height - 1); //~ unclamped-texel-index
    tex[ty * tex_width + tx]
}

pub fn sample_vec(img: &image::GrayImage, uv: glam::Vec2, size: glam::UVec2) -> u8 {
    let p = (uv * size.as_vec2()).as_uvec2().min(size - 1); //~ unclamped-texel-index
    img.get_pixel(p.x, p.y).0[0]
}

pub fn scanline_texture(dst: &mut [u32], width: usize, tex: &[u32], tex_w: usize, u0: f32, du: f32) {
    for x in 0..width {
        let u = u0 + du * x as f32;
        let tx = (u * tex_w as f32) as usize;
        dst[x] = tex[tx.min(tex_w - 1)];
    }
}

pub fn guarded_badly(tex: &[u32], width: usize, u: f32) -> Option<u32> {
    // `u > 1.0` lets 1.0 through to the lookup.
    if u < 0.0 || u > 1.0 {
        return None;
    }
    Some(tex[((u * width as f32) as usize).min(width - 1)]) //~ unclamped-texel-index
}
