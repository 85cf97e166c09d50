// Perlin-style value noise: the permutation table is read twice,
// `perm[perm[xi] + yi]`, a hash of the lattice cell. Where the lattice
// lies no pixel sees, so the cell grid needs no half-pixel offset.
pub fn render(perm: &[usize; 512], image: &mut image::GrayImage, scale: f32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let tx = x as f32 / scale;
            let ty = y as f32 / scale;
            let (xi, yi) = ((tx as usize) & 255, (ty as usize) & 255);
            let (fx, fy) = (tx.fract(), ty.fract());
            let aa = perm[perm[xi] + yi] as f32 / 255.0;
            let ba = perm[perm[xi + 1] + yi] as f32 / 255.0;
            let ab = perm[perm[xi] + yi + 1] as f32 / 255.0;
            let bb = perm[perm[xi + 1] + yi + 1] as f32 / 255.0;
            let top = aa + (ba - aa) * fx;
            let bot = ab + (bb - ab) * fx;
            image.put_pixel(x, y, image::Luma([((top + (bot - top) * fy) * 255.0) as u8]));
        }
    }
}
