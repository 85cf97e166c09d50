// Integer resampling through the centers, and integer ramps that are not
// resampling.
pub fn resize_centered(src: &[u8], src_w: usize, dst: &mut [u8], dst_w: usize) {
    for dst_x in 0..dst_w {
        let src_x = (2 * dst_x + 1) * src_w / (2 * dst_w);
        dst[dst_x] = src[src_x];
    }
}

pub fn gradient(width: u32) -> Vec<u8> {
    (0..width).map(|x| (x * 255 / width) as u8).collect()
}
