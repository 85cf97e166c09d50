//! An image resizer and a texture sampler.

pub fn resize_nearest(src: &[u8], src_w: usize, src_h: usize, dst_w: usize, dst_h: usize) -> Vec<u8> {
    let mut dst = vec![0; dst_w * dst_h];
    for dy in 0..dst_h {
        for dx in 0..dst_w {
            let sx = (dx as f32 * src_w as f32 / dst_w as f32).round() as usize;
            let sy = (dy as f32 * src_h as f32 / dst_h as f32).round() as usize;
            dst[dy * dst_w + dx] = src[sy.min(src_h - 1) * src_w + sx.min(src_w - 1)];
        }
    }
    dst
}

pub fn gradient(width: u32, height: u32) -> Vec<f32> {
    let mut out = Vec::new();
    for y in 0..height {
        for x in 0..width {
            let t = (x / width) as f32;
            out.push(t * (y as f32 + 0.5) / height as f32);
        }
    }
    out
}

pub struct Texture {
    pub width: usize,
    pub height: usize,
    pub texels: Vec<[u8; 4]>,
}

impl Texture {
    pub fn sample_nearest(&self, u: f32, v: f32) -> [u8; 4] {
        let tx = (u * self.width as f32) as usize;
        let ty = (v * self.height as f32) as usize;
        self.texels[ty * self.width + tx]
    }
}
