// A software rasteriser and a heightmap that round coordinates to pixels.
pub struct Heightmap {
    pub size: usize,
    pub data: Vec<f32>,
}

impl Heightmap {
    pub fn height_at(&self, s: f32, t: f32) -> f32 {
        let i = (s * self.size as f32).round() as usize; //~ round-to-pixel
        let j = (t * self.size as f32).round() as usize; //~ round-to-pixel
        self.data[j.min(self.size - 1) * self.size + i.min(self.size - 1)]
    }
}

pub fn upscale(src: &[u32], src_w: usize, src_h: usize, dst_w: usize, dst_h: usize) -> Vec<u32> {
    let mut out = vec![0; dst_w * dst_h];
    for dy in 0..dst_h {
        for dx in 0..dst_w {
            let sx = f32::round((dx as f32 + 0.5) * src_w as f32 / dst_w as f32) as usize; //~ round-to-pixel
            let sy = ((dy as f32 + 0.5) * src_h as f32 / dst_h as f32) as usize;
            out[dy * dst_w + dx] = src[sy.min(src_h - 1) * src_w + sx.min(src_w - 1)];
        }
    }
    out
}

pub fn splat(buf: &mut [u32], width: usize, height: usize, uv: glam::Vec2, color: u32) {
    let x = (0.5 + uv.x * width as f32) as i32; //~ round-to-pixel
    let y = (uv.y * height as f32) as i32;
    if x >= 0 && y >= 0 && (x as usize) < width && (y as usize) < height {
        buf[y as usize * width + x as usize] = color;
    }
}
