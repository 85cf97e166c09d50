// Look-alikes: rounding continuous UI positions to pixel edges for crisp
// lines, rounding a position that is stored, not used as an index.
pub struct Rect {
    pub min: [f32; 2],
    pub max: [f32; 2],
}

pub fn round_rect_to_pixels(rect: &Rect, pixels_per_point: f32) -> Rect {
    let r = |v: f32| (v * pixels_per_point).round() / pixels_per_point;
    Rect {
        min: [r(rect.min[0]), r(rect.min[1])],
        max: [r(rect.max[0]), r(rect.max[1])],
    }
}

pub fn scissor(rect: &Rect, width: u32, height: u32) -> [u32; 4] {
    let x0 = rect.min[0].round().max(0.0) as u32;
    let y0 = rect.min[1].round().max(0.0) as u32;
    let x1 = (rect.max[0].round() as u32).min(width);
    let y1 = (rect.max[1].round() as u32).min(height);
    [x0, y0, x1 - x0, y1 - y0]
}

pub fn mouse_cell(cursor_x: f32, cell_size: f32) -> i32 {
    (cursor_x / cell_size).floor() as i32
}

pub fn frame_index(t: f32, frames: usize, fps: f32) -> usize {
    ((t * fps).round() as usize) % frames
}

pub fn dpi_width(width: u32, dpi_scale: f32) -> u32 {
    (width as f32 * dpi_scale).round() as u32
}

pub fn line_x(u: f32, width: f32) -> f32 {
    (u * width).round() + 0.5
}

// image's `interpolate_nearest`: coordinates in [0, w - 1] put pixel
// centers on integers, so rounding is that convention's nearest pixel.
pub fn interpolate_nearest(img: &image::GrayImage, x: f32, y: f32) -> Option<image::Luma<u8>> {
    let (w, h) = img.dimensions();
    if !(0.0..=((w - 1) as f32)).contains(&x) || !(0.0..=((h - 1) as f32)).contains(&y) {
        return None;
    }
    Some(*img.get_pixel(x.round() as u32, y.round() as u32))
}

// resvg-style displacement map: an integer index plus a displacement in
// pixels; both are in index units, so rounding picks the nearest pixel.
pub fn displace(src: &[u8], width: usize, x: usize, y: usize, dx: f32, dy: f32, scale: f32) -> u8 {
    let ox = (x as f32 + dx * scale).round() as usize;
    let oy = (y as f32 + dy * scale).round() as usize;
    src[oy.min(width - 1) * width + ox.min(width - 1)]
}

pub fn clip_rect(clip_x: f32, clip_y: f32, clip_w: f32, clip_h: f32) -> [i32; 4] {
    [
        clip_x.round() as i32,
        clip_y.round() as i32,
        (clip_x + clip_w).round() as i32,
        (clip_y + clip_h).round() as i32,
    ]
}

pub struct Terrain {
    pub size: usize,
    pub heights: Vec<f32>,
}

impl Terrain {
    /// Vertices sit at `0..=size` (`size + 1` a row): the nearest vertex is
    /// the rounded position.
    pub fn nearest_vertex(&self, u: f32, v: f32) -> f32 {
        let i = (u.clamp(0.0, 1.0) * self.size as f32).round() as usize;
        let j = (v.clamp(0.0, 1.0) * self.size as f32).round() as usize;
        self.heights[j * (self.size + 1) + i]
    }
}
