// The same iterators with the half, or counting what is not a pixel.
use indicatif::ProgressIterator;
use rayon::prelude::*;

pub fn flat(img: &mut image::GrayImage) {
    let (w, h) = img.dimensions();
    for (i, p) in img.pixels_mut().enumerate() {
        let x = i as u32 % w;
        let y = i as u32 / w;
        let u = (x as f32 + 0.5) / w as f32;
        let v = (y as f32 + 0.5) / h as f32;
        p.0[0] = (u * v * 255.0) as u8;
    }
}

pub fn rows(img: &mut image::GrayImage) {
    let w = img.width() as usize;
    let h = img.height();
    for (y, row) in img.chunks_exact_mut(w).enumerate() {
        let v = (y as f32 + 0.5) / h as f32;
        for (x, p) in row.iter_mut().enumerate() {
            // Every other row, by its number.
            *p = if y % 2 == 0 { (v * 255.0) as u8 } else { x as u8 };
        }
    }
}

pub fn parallel_pixels(out: &mut [f32], width: usize) {
    out.par_iter_mut().enumerate().for_each(|(x, p)| {
        *p = (x as f32 + 0.5) / width as f32;
    });
}

pub fn progress(samples: &mut Vec<f32>, count: u32) {
    // A sample counter over a count of samples.
    for i in (0..count).progress() {
        samples.push(i as f32 / count as f32);
    }
}
