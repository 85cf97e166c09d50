// Look-alikes: rounding colours, sizes and counts, floor conversions,
// rounding of an already-integer index, and edge positions.
pub fn to_u8(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0).round() as u8
}

pub fn write_rgb(out: &mut Vec<u8>, color: [f32; 3]) {
    for c in color {
        out.push((c * 255.0 + 0.5) as u8);
    }
}

pub fn thumbnail_size(width: u32, height: u32, max_side: u32) -> (u32, u32) {
    let scale = max_side as f32 / width.max(height) as f32;
    let w = (width as f32 * scale).round() as u32;
    let h = (height as f32 * scale).round() as u32;
    (w.max(1), h.max(1))
}

pub fn physical_size(logical_width: f32, scale_factor: f32) -> u32 {
    (logical_width * scale_factor).round() as u32
}

pub fn texel_floor(texels: &[u8], width: usize, u: f32, v: f32, height: usize) -> u8 {
    let x = ((u * width as f32).floor() as usize).min(width - 1);
    let y = ((v * height as f32).floor() as usize).min(height - 1);
    texels[y * width + x]
}

pub fn snap_to_grid(pos: f32, grid: f32) -> f32 {
    (pos / grid).round() * grid
}

pub fn histogram_bin(value: f32, bins: usize) -> usize {
    ((value * (bins - 1) as f32).round() as usize).min(bins - 1)
}

pub fn centered_index(x: u32, scale: f32) -> u32 {
    ((x as f32 + 0.5) * scale) as u32
}

pub fn label_width(text_width: f32, padding: f32) -> u32 {
    (text_width + 2.0 * padding).round() as u32
}

pub fn corner_aligned(data: &[f32], width: usize, u: f32) -> f32 {
    data[(u * (width - 1) as f32).round() as usize]
}
