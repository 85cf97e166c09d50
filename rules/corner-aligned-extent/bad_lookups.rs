// halfpixel-test: unsafe-fixes
// Corner-aligned coordinates that go on through a function to a lookup table
// or a texture: the table is not the grid `x` walks, so this is no graph plot.

pub fn tone_map(dst: &mut [u32], w: usize, h: usize, palette: &[u32; 256]) {
    for y in 0..h {
        for x in 0..w {
            let t = x as f32 / (w - 1) as f32; //~ corner-aligned-extent
            dst[y * w + x] = palette[(t.powf(2.2) * 255.0) as usize];
        }
    }
}

pub fn shade(img: &mut image::RgbImage, noise: &Noise) {
    let (width, height) = img.dimensions();
    for (x, y, px) in img.enumerate_pixels_mut() {
        let u = x as f32 / (width - 1) as f32; //~ corner-aligned-extent
        let v = y as f32 / (height - 1) as f32; //~ corner-aligned-extent
        let n = noise.get(u * 8.0, v * 8.0);
        *px = image::Rgb([(n * 255.0) as u8; 3]);
    }
}

pub fn colormap_fill(img: &mut image::RgbImage, colormap: impl Fn(f32) -> image::Rgb<u8>) {
    let (w, h) = img.dimensions();
    for y in 0..h {
        for x in 0..w {
            let t = x as f32 / (w - 1) as f32; //~ corner-aligned-extent
            let c = colormap(t);
            img.put_pixel(x, y, c);
        }
    }
}

pub fn ripple(dst: &mut [u8], src: &[u8], w: usize, h: usize) {
    for y in 0..h {
        for x in 0..w {
            let u = x as f32 / (w - 1) as f32; //~ corner-aligned-extent
            let dy = ((u * 6.28).sin() * 4.0) as usize;
            dst[y * w + x] = src[(y + dy).min(h - 1) * w + x];
        }
    }
}
