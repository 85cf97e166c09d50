// Integer divisions that are meant, and float divisions that look similar.
const TILE_SIZE: u32 = 16;

pub fn rows_from_linear(width: u32, height: u32) -> Vec<(f32, f32)> {
    let mut out = Vec::new();
    // A linear index divided by the width is its row: deliberate.
    for i in 0..width * height {
        let row = (i / width) as f32;
        let col = (i % width) as f32;
        out.push((col, row));
    }
    out
}

pub fn rows_from_buffer(buf: &[u8], width: usize) -> Vec<f32> {
    let mut ys = Vec::new();
    for (i, _px) in buf.chunks(4).enumerate() {
        ys.push((i / width) as f32);
    }
    ys
}

pub fn tile_of(x: u32, y: u32) -> (f32, f32) {
    // Which tile a pixel falls in: integer division by a tile size.
    ((x / TILE_SIZE) as f32, (y / TILE_SIZE) as f32)
}

pub fn centered_uv(width: u32, height: u32) -> Vec<[f32; 2]> {
    let mut uvs = Vec::new();
    for y in 0..height {
        for x in 0..width {
            let u = (x as f32 + 0.5) / width as f32;
            let v = (y as f32 + 0.5) / height as f32;
            uvs.push([u, v]);
        }
    }
    uvs
}

pub fn gradient_bytes(width: u32) -> Vec<u8> {
    // Integer gradient to a byte: an integer result is what is wanted.
    (0..width).map(|x| (x * 255 / width) as u8).collect()
}

pub fn center(width: u32, height: u32) -> (f32, f32) {
    ((width / 2) as f32, (height / 2) as f32)
}

pub fn halves(width: u32) -> Vec<f32> {
    (0..width).map(|x| (x / 2) as f32).collect()
}

pub fn nearest_resize(src_w: u32, dst_w: u32) -> Vec<f32> {
    // Nearest-neighbour source column in integer arithmetic.
    (0..dst_w).map(|x| (x * src_w / dst_w) as f32).collect()
}

pub fn float_quotient(xs: &[f64], width: f64) -> Vec<f32> {
    xs.iter().map(|&x| (x / width) as f32).collect()
}
