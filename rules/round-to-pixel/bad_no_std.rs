// A `no_std` crate: `f32::floor` is std's, so the fix that floors is not
// safe to apply here (it may not build without `libm`).
#![no_std]

pub struct Heightmap<'a> {
    pub size: usize,
    pub data: &'a [f32],
}

impl Heightmap<'_> {
    pub fn height_at(&self, s: f32) -> f32 {
        let i = (s * self.size as f32).round() as usize; //~ round-to-pixel
        self.data[i.min(self.size - 1)]
    }
}
