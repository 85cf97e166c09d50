// Drawing positions that are whole, clamped, non-negative by construction,
// or only a margin: truncation and floor agree, or nothing says negative.
use tiny_skia::{Pixmap, PixmapPaint, Transform};

fn draw(canvas: &mut Pixmap, img: &Pixmap, x: i32, y: i32) {
    canvas.draw_pixmap(x, y, img.as_ref(), &PixmapPaint::default(), Transform::identity(), None);
}

pub fn rounded(canvas: &mut Pixmap, img: &Pixmap, dx: f32, dy: f32) {
    canvas.draw_pixmap(
        dx.round() as i32,
        dy.floor() as i32,
        img.as_ref(),
        &PixmapPaint::default(),
        Transform::identity(),
        None,
    );
}

pub fn clamped(canvas: &mut Pixmap, img: &Pixmap, dx: f32, dy: f32) {
    canvas.draw_pixmap(
        dx.max(0.0) as i32,
        dy.clamp(0.0, 100.0) as i32,
        img.as_ref(),
        &PixmapPaint::default(),
        Transform::identity(),
        None,
    );
}

pub fn margins(canvas: &mut Pixmap, img: &Pixmap, margin: f32, scale: f32) {
    canvas.draw_pixmap(
        (margin * scale) as i32,
        margin as i32,
        img.as_ref(),
        &PixmapPaint::default(),
        Transform::identity(),
        None,
    );
}

pub fn quarter(canvas: &mut Pixmap, img: &Pixmap) {
    let x = canvas.width() as f32 * 0.25;
    canvas.draw_pixmap(x as i32, 0, img.as_ref(), &PixmapPaint::default(), Transform::identity(), None);
}

pub fn integer_offset(canvas: &mut Pixmap, img: &Pixmap, dx: i32, dy: i32) {
    draw(canvas, img, dx, dy);
    canvas.draw_pixmap(dx - 1, dy, img.as_ref(), &PixmapPaint::default(), Transform::identity(), None);
}

// A count of tiles to skip: `as i32` of a quotient, not drawn.
pub fn skipped_tiles(scroll: f32, tile: f32) -> i32 {
    (scroll / tile) as i32
}
