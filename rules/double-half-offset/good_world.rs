// A base that holds half of some other delta is no pixel center: only
// half of the very step that scales the index, added the same way, is.
pub const TILE: f32 = 16.0;

// A map centred on `origin`: its corner is half the map's size away.
pub fn tiles(origin: f32, cols: u32, size: f32) -> Vec<f32> {
    let start = origin - 0.5 * size;
    (0..cols).map(|i| start + (i as f32 + 0.5) * TILE).collect()
}

// A margin of half a border, then tile centers in world units.
pub fn tiles_with_margin(origin: f32, cols: u32, border: f32) -> Vec<f32> {
    let start = origin + 0.5 * border;
    (0..cols).map(|i| start + (i as f32 + 0.5) * TILE).collect()
}

// A camera: the viewport's corner is half the viewport from its center.
pub fn camera(image_width: u32, center: f64, viewport_u: f64) -> Vec<f64> {
    let du = viewport_u / image_width as f64;
    let upper_left = center - viewport_u / 2.0;
    (0..image_width)
        .map(|i| upper_left + (i as f64 + 0.5) * du)
        .collect()
}

// A grid laid out from its center, cells of another size.
pub fn grid(cols: u32, rows: u32, origin: (f32, f32), cell: f32, w: f32, h: f32) -> Vec<(f32, f32)> {
    let x0 = origin.0 - w * 0.5;
    let y0 = origin.1 - h / 2.0;
    let mut out = Vec::new();
    for r in 0..rows {
        for c in 0..cols {
            out.push((x0 + (c as f32 + 0.5) * cell, y0 + (r as f32 + 0.5) * cell));
        }
    }
    out
}

// Half a pixel step *back*: `(i + 0.5) * du` brings it to pixel i's
// corner, and dropping the loop's half would move it further away.
pub fn half_back(image_width: u32, center: f64, du: f64) -> Vec<f64> {
    let start = center - 0.5 * du;
    (0..image_width)
        .map(|i| start + (i as f64 + 0.5) * du)
        .collect()
}
