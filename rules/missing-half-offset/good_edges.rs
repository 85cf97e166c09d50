// Look-alikes that map pixel edges, continuous positions or texel deltas.
pub struct Rect {
    pub x: f32,
    pub y: f32,
    pub w: f32,
    pub h: f32,
}

pub fn rect_to_uv(rect: &Rect, atlas_width: f32, atlas_height: f32) -> [f32; 4] {
    [
        rect.x / atlas_width,
        rect.y / atlas_height,
        (rect.x + rect.w) / atlas_width,
        (rect.y + rect.h) / atlas_height,
    ]
}

pub fn grid_lines(width: f32, cols: u32) -> Vec<f32> {
    (0..=cols).map(|i| i as f32 / cols as f32 * width).collect()
}

pub fn cell_edges(width: u32) -> Vec<(f32, f32)> {
    let mut out = Vec::new();
    for i in 0..width {
        let x0 = i as f32 / width as f32;
        let x1 = (i + 1) as f32 / width as f32;
        out.push((x0, x1));
    }
    out
}

pub fn cursor_to_ndc(cursor_x: f32, width: f32) -> f32 {
    cursor_x / width * 2.0 - 1.0
}

pub fn blur_taps(uv: [f32; 2], width: u32) -> Vec<[f32; 2]> {
    let mut taps = Vec::new();
    for i in 0..5u32 {
        taps.push([uv[0] + i as f32 / width as f32, uv[1]]);
    }
    taps
}

pub fn viewport(ndc_x: f32, vp_x: f32, vp_w: f32) -> f32 {
    (ndc_x + 1.0) * 0.5 * vp_w + vp_x
}

pub fn region_uv(x: u32, y: u32, w: u32, h: u32, tex_width: u32, tex_height: u32) -> [f32; 4] {
    // A sub-image's corners: `x` beside its far corner `x + w` is an edge.
    [
        x as f32 / tex_width as f32,
        y as f32 / tex_height as f32,
        (x + w) as f32 / tex_width as f32,
        (y + h) as f32 / tex_height as f32,
    ]
}

pub struct SpriteBatch {
    pub width: i32,
    pub height: i32,
}

pub struct Sprite {
    pub w: i32,
    pub h: i32,
}

impl SpriteBatch {
    pub fn quad(&self, x: i32, y: i32, sprite: &Sprite) -> [f32; 4] {
        let left = x as f32 / self.width as f32 * 2.0 - 1.0;
        let right = (x + sprite.w) as f32 / self.width as f32 * 2.0 - 1.0;
        let top = 1.0 - y as f32 / self.height as f32 * 2.0;
        let bottom = 1.0 - (y + sprite.h) as f32 / self.height as f32 * 2.0;
        [left, right, top, bottom]
    }
}
