use crate::layout::Layout;
use crate::render::{Meter, Renderer};

pub fn draw_selection<R: Renderer>(layout: &Layout, renderer: &mut R, width: f32) {
    // Runs are never above the top: truncation and flooring agree.
    for run in layout.runs() {
        renderer.rectangle(0, run.top as i32, width as u32, run.height as u32, 0);
    }
}

pub fn draw_meter(meter: &mut Meter, x: f32, y: f32) {
    // Another file's method, but of unsigned positions.
    meter.bar(x as u32, y as u32, 4, 4);
}

pub fn draw_other<R: Renderer>(renderer: &mut R, item: &Item) {
    // `top` of a value of unknown type: `Run` and `Glyph` both have one.
    renderer.rectangle(0, item.top as i32, 1, 1, 0);
}

pub struct Item {
    pub top: f32,
}

pub fn draw_foreign(canvas: &mut skia::Canvas, layout: &Layout) {
    // Another crate's `rectangle`, whatever this crate declares.
    let shifted = layout.shifted(3.0);
    canvas.rectangle(shifted.left as i32, 0, 1, 1, 0);
}

pub fn draw_generic<C: skia::Draw>(canvas: &mut C, a: f32, b: f32) {
    // Another crate's trait: its `rectangle`, not the crate's.
    canvas.rectangle(0, (a - b) as i32, 1, 1, 0);
}

pub fn draw_dyn(canvas: &mut dyn skia::Draw, a: f32, b: f32) {
    canvas.rectangle(0, (a - b) as i32, 1, 1, 0);
}

pub fn draw_rects(rects: &mut Vec<skia::Rect>, a: f32, b: f32) {
    rects[0].rectangle(0, (a - b) as i32, 1, 1, 0);
    for r in rects.iter_mut() {
        r.rectangle(0, (a - b) as i32, 1, 1, 0);
    }
}

pub fn draw_window(w: &mut crate::layout::Window, a: f32, b: f32) {
    // A field of another crate's type.
    w.canvas.rectangle(0, (a - b) as i32, 1, 1, 0);
}

pub fn draw_foreign_runs<R: Renderer>(renderer: &mut R, runs: &[textlib::Run]) {
    // Another crate's runs: their `top` is not the crate's `Run::top`.
    for run in runs {
        renderer.rectangle(0, run.top as i32, 1, 1, 0);
    }
}

pub fn draw_marks<R: Renderer>(renderer: &mut R, marks: &[crate::layout::Mark]) {
    // `Mark::top` is written negative only by a test.
    for m in marks {
        renderer.rectangle(0, m.top as i32, 1, 1, 0);
    }
}

pub fn draw_through_getter<R: Renderer>(renderer: &mut R, run: &crate::layout::Run) {
    // `Run::top` is never written negative: its getter neither.
    renderer.rectangle(0, run.top() as i32, 1, 1, 0);
}

pub fn draw_firsts<R: Renderer>(renderer: &mut R, marks: Vec<crate::layout::Mark>) {
    // `first` of a Vec, not the crate's `Layout::first`, whatever its name.
    let all: Vec<_> = marks.into_iter().collect();
    if let Some(m) = all.first() {
        renderer.rectangle(0, m.top as i32, 1, 1, 0);
    }
}

pub fn draw_each(canvases: &mut Vec<skia::Canvas>, a: f32, b: f32) {
    // The closure takes another crate's canvases.
    canvases
        .iter_mut()
        .for_each(|c| c.rectangle(0, (a - b) as i32, 1, 1, 0));
    canvases.first_mut().unwrap().rectangle(0, (a - b) as i32, 1, 1, 0);
}

pub fn draw_shifted<R: Renderer>(renderer: &mut R, s: &crate::layout::Shifted) {
    // `Shifted::left` is written negative only in test code.
    renderer.rectangle(s.left as i32, 0, 1, 1, 0);
}

pub fn draw_folded<R: Renderer>(renderer: &mut R, glyphs: Vec<crate::layout::Glyph>) {
    // `fold`'s first parameter is its accumulator, a `Mark`, not a `Glyph`.
    let _ = glyphs.into_iter().fold(crate::layout::mark(0), |acc, _glyph| {
        renderer.rectangle(0, acc.top as i32, 1, 1, 0);
        acc
    });
}

pub fn draw_numbered<R: Renderer>(renderer: &mut R, rects: &[skia::Rect]) {
    // Another crate's rectangles, enumerated.
    for (i, r) in rects.iter().enumerate() {
        renderer.rectangle(i as i32, r.top as i32, 1, 1, 0);
    }
}
