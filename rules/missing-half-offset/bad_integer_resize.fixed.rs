// halfpixel-test: unsafe-fixes
// Integer nearest-neighbour resampling without the center, in each integer
// type.
pub fn resize_u64(src: &[u8], src_w: u64, dst: &mut [u8], dst_w: u64) {
    for dst_x in 0..dst_w {
        let src_x = dst_x * src_w / dst_w; //~ missing-half-offset
        dst[dst_x as usize] = src[src_x as usize];
    }
}

pub fn resize_usize(src: &[u8], src_w: usize, dst: &mut [u8], dst_w: usize) {
    for x in 0..dst_w {
        dst[x] = src[x * src_w / dst_w]; //~ missing-half-offset
    }
}
