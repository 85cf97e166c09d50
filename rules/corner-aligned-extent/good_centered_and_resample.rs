// Centered mappings, align-corners resampling and integer arithmetic.

pub fn uv(width: u32, height: u32) -> Vec<(f32, f32)> {
    let mut out = Vec::new();
    for y in 0..height {
        for x in 0..width {
            let u = (x as f32 + 0.5) / width as f32;
            let v = (y as f32 + 0.5) / height as f32;
            out.push((u, v));
        }
    }
    out
}

/// Bilinear resize in PyTorch's `align_corners=True` mode, chosen on purpose.
pub fn resize_align_corners(src: &[f32], src_w: usize, dst_w: usize) -> Vec<f32> {
    let mut dst = vec![0.0; dst_w];
    for x in 0..dst_w {
        let sx = x as f32 * (src_w - 1) as f32 / (dst_w - 1) as f32;
        let i = sx.floor() as usize;
        let t = sx - i as f32;
        dst[x] = src[i] * (1.0 - t) + src[(i + 1).min(src_w - 1)] * t;
    }
    dst
}

pub fn gray_ramp(width: u32, height: u32) -> Vec<u8> {
    // Integer arithmetic: the last column is exactly 255 by design.
    let mut out = Vec::new();
    for _y in 0..height {
        for x in 0..width {
            out.push((x * 255 / (width - 1)) as u8);
        }
    }
    out
}

pub fn clamp_to_last(px: f32, width: u32) -> u32 {
    // `width - 1` as the last valid index, not as a divisor.
    (px.floor() as u32).min(width - 1)
}

pub fn tile_uv(tile_x: u32, tile_size: u32) -> f32 {
    // A tile's own size, not the image's.
    tile_x as f32 / (tile_size - 1) as f32
}

pub fn cursor_to_ndc(cursor_x: f32, window_width: f32) -> f32 {
    2.0 * cursor_x / (window_width - 1.0) - 1.0
}
