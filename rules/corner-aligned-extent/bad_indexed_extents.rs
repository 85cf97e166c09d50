// halfpixel-test: unsafe-fixes
// Extents read as `size[0]` and `size[1]`: the same extents the loops run
// over, whatever they are called.

pub fn ramp(size: [usize; 2], out: &mut Vec<[f32; 2]>) {
    for y in 0..size[1] {
        for x in 0..size[0] {
            let u = x as f32 / (size[0] - 1) as f32; //~ corner-aligned-extent
            let v = y as f32 / (size[1] - 1) as f32; //~ corner-aligned-extent
            out.push([u, v]);
        }
    }
}
