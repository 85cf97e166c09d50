// A count of an image's pixels is a flat pixel index whatever it is
// called: split into a column and a row by the image's own width, each
// normalized without the half.
pub fn shade(target: &mut image::GrayImage) {
    let (a, b) = target.dimensions();
    for (n, p) in target.pixels_mut().enumerate() {
        let i = n as u32 % a;
        let j = n as u32 / a;
        let s = (i as f32 + 0.5) / a as f32; //~ missing-half-offset
        let t = (j as f32 + 0.5) / b as f32; //~ missing-half-offset
        p.0[0] = (s * t * 255.0) as u8;
    }
}

pub fn tint(frame: &tiny_skia::Pixmap) -> Vec<f32> {
    let a = frame.width();
    frame
        .pixels()
        .iter()
        .enumerate()
        .map(|(n, _)| ((n as u32 % a) as f32 + 0.5) / a as f32) //~ missing-half-offset
        .collect()
}
