// Integer offsets, kernel taps and tile corners: no pixel's sub-pixel jitter.
use rand::Rng;

pub fn neighbour_uv(img: &image::RgbImage, rng: &mut impl Rng) -> Vec<f32> {
    let (w, h) = img.dimensions();
    let mut out = Vec::new();
    for y in 0..h {
        for x in 0..w {
            // A random neighbour column: an integer offset, not a sub-pixel jitter.
            let u = (x as i32 + rng.gen_range(-1..=1)) as f32 / w as f32;
            let v = (y as i32 + rng.gen_range(-2..2)) as f32 / h as f32;
            out.push(u * v);
        }
    }
    out
}

/// A box-filtered tap of a kernel: tap `dx` covers `[dx - 0.5, dx + 0.5)`.
pub fn kernel_tap(dx: i32, kernel_size: u32, rng: &mut impl Rng) -> f32 {
    let t = (dx as f32 + rng.gen::<f32>() - 0.5) / kernel_size as f32;
    (-t * t).exp()
}

/// Trees on the lattice of tile corners, jittered around each corner.
pub fn tree_uv(tile_x: i32, map_size: u32, rng: &mut impl Rng) -> f32 {
    (tile_x as f32 + rng.gen_range(-0.5..0.5)) / map_size as f32
}

/// Props scattered around world grid points.
pub fn prop_u(world_x: i32, width: u32, rng: &mut impl Rng) -> f32 {
    (world_x as f32 + rng.gen::<f32>() - 0.5) / width as f32
}
