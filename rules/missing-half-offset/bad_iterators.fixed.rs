// halfpixel-test: unsafe-fixes
// Pixel indices from iterators and their adapters, normalized without the
// half: flat pixel buffers, rows of chunks, rayon, reversed and strided
// loops, a progress bar.
use indicatif::ProgressIterator;
use rayon::prelude::*;

pub fn flat(img: &mut image::GrayImage) {
    let (w, h) = img.dimensions();
    for (i, p) in img.pixels_mut().enumerate() {
        let x = i as u32 % w;
        let y = i as u32 / w;
        let u = (x as f32 + 0.5) / w as f32; //~ missing-half-offset
        let v = (y as f32 + 0.5) / h as f32; //~ missing-half-offset
        p.0[0] = (u * v * 255.0) as u8;
    }
}

pub fn rows(img: &mut image::GrayImage) {
    let w = img.width() as usize;
    let h = img.height();
    for (y, row) in img.chunks_exact_mut(w).enumerate() {
        let v = (y as f32 + 0.5) / h as f32; //~ missing-half-offset
        for (x, p) in row.iter_mut().enumerate() {
            let u = (x as f32 + 0.5) / w as f32; //~ missing-half-offset
            *p = (u * v * 255.0) as u8;
        }
    }
}

pub fn parallel_rows(buf: &mut [f32], width: usize) {
    buf.par_chunks_mut(width).for_each(|row| {
        for (x, p) in row.iter_mut().enumerate() {
            *p = (x as f32 + 0.5) / width as f32; //~ missing-half-offset
        }
    });
}

pub fn parallel_pixels(out: &mut [f32], width: usize) {
    out.par_iter_mut().enumerate().for_each(|(x, p)| {
        *p = (x as f32 + 0.5) / width as f32; //~ missing-half-offset
    });
}

pub fn adapters(out: &mut Vec<f32>, width: u32) {
    for x in (0..width).rev() {
        out.push((x as f32 + 0.5) / width as f32); //~ missing-half-offset
    }
    for x in (0..width).step_by(2) {
        out.push((x as f32 + 0.5) / width as f32); //~ missing-half-offset
    }
    for x in (0..width).progress() {
        out.push((x as f32 + 0.5) / width as f32); //~ missing-half-offset
    }
}
