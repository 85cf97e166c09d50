// A type of the file's own named `Image`, beside bevy's prelude: its
// `get_color_at(i, ..)` reads a palette entry, not a texel, and the method
// the file defines wins over bevy's of the same name.
use bevy::prelude::*;

pub struct Image {
    palette: Vec<Color>,
}

impl Image {
    pub fn get_color_at(&self, i: u32, _layer: u32) -> Color {
        self.palette[i as usize]
    }
}

pub fn swatches(image: &Image, n: u32, out: &mut Vec<(f32, Color)>) {
    for i in 0..n {
        let c = image.get_color_at(i, 0);
        let t = i as f32 / n as f32;
        out.push((t, c));
    }
}
