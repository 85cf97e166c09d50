// A block's first pixel is no pixel index of the image being normalized:
// its center plus half a pixel is the block's center.
pub fn downsample_inline(dst_w: u32, src_w: u32) -> Vec<f32> {
    let mut out = Vec::new();
    for x in 0..dst_w {
        let sx = x * 2;
        let first = sx as f32 + 0.5;
        out.push((first + 0.5) / src_w as f32);
    }
    out
}

pub fn downsample_shift(dst_w: u32, src_w: u32) -> Vec<f32> {
    (0..dst_w)
        .map(|x| {
            let first = (x << 1) as f32 + 0.5;
            (first + 0.5) / src_w as f32
        })
        .collect()
}

pub fn downsample_tile(x0: u32, dst_w: u32, src_w: u32) -> Vec<f32> {
    let mut out = Vec::new();
    for x in 0..dst_w {
        let first = (x0 + x * 2) as f32 + 0.5;
        out.push((first + 0.5) / src_w as f32);
    }
    out
}
