use crate::layout::{Layout, Run};
use crate::render::Renderer;

pub fn draw_selection<R: Renderer>(layout: &Layout, renderer: &mut R, width: f32) {
    for run in layout.runs() {
        let top = run.top;
        renderer.rectangle(
            0,
            top as i32, //~ truncating-coordinate-cast
            width as u32,
            run.height as u32,
            0x3366ff,
        );
    }
}

pub fn draw_cursor<R: Renderer>(layout: &Layout, renderer: &mut R, x: f32) {
    if let Some(run) = layout.runs().next() {
        renderer.rectangle(x as i32, run.top as i32, 1, run.height as u32, 0); //~ truncating-coordinate-cast
    }
}

pub fn draw_all<R: Renderer>(layout: &Layout, renderer: &mut R) {
    for run in layout.all() {
        renderer.rectangle(0, run.top as i32, 1, 1, 0); //~ truncating-coordinate-cast
    }
    for run in layout.visible() {
        renderer.rectangle(0, run.top as i32, 1, 1, 0); //~ truncating-coordinate-cast
    }
    if let Some(run) = layout.first() {
        renderer.rectangle(0, run.top as i32, 1, 1, 0); //~ truncating-coordinate-cast
    }
    let top = layout.all()[0].top;
    renderer.rectangle(0, top as i32, 1, 1, 0); //~ truncating-coordinate-cast
}

pub fn draw_at<R: Renderer>(renderer: &mut R, top: f32, scroll: f32) {
    let run = crate::layout::run_at(top, scroll);
    renderer.rectangle(0, run.top as i32, 1, 1, 0); //~ truncating-coordinate-cast
}

pub fn draw_through_getter<R: Renderer>(renderer: &mut R, run: &Run) {
    renderer.rectangle(0, run.top() as i32, 1, 1, 0); //~ truncating-coordinate-cast
}

pub fn draw_each<R: Renderer>(renderer: &mut R, layout: &Layout) {
    layout
        .all()
        .iter()
        .for_each(|run| renderer.rectangle(0, run.top as i32, 1, 1, 0)); //~ truncating-coordinate-cast
}

pub trait Draw {
    fn draw<R: Renderer>(&self, renderer: &mut R);
}

impl Draw for Layout {
    fn draw<R: Renderer>(&self, renderer: &mut R) {
        // `self` is a `Layout`: its `first` is the crate's.
        if let Some(run) = self.first() {
            renderer.rectangle(0, run.top as i32, 1, 1, 0); //~ truncating-coordinate-cast
        }
    }
}

pub fn draw_reversed<R: Renderer>(renderer: &mut R, layout: &Layout) {
    for run in layout.all().iter().rev().skip(1) {
        renderer.rectangle(0, run.top as i32, 1, 1, 0); //~ truncating-coordinate-cast
    }
}

pub fn draw_numbered<R: Renderer>(renderer: &mut R, layout: &Layout) {
    for (i, run) in layout.all().iter().enumerate() {
        renderer.rectangle(i as i32, run.top as i32, 1, 1, 0); //~ truncating-coordinate-cast
    }
}
