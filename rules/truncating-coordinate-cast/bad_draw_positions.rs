// Images drawn at positions that can be negative: a shadow offset, a label
// centered in a box shorter than it. tiny-skia's `draw_pixmap` takes any
// signed position and clips; `as i32` truncates toward zero, so -0.6 and
// +0.6 both draw at 0.
use tiny_skia::{Pixmap, PixmapPaint, Transform};

pub fn offset(canvas: &mut Pixmap, input: &Pixmap, fe_dx: f32, fe_dy: f32, scale: (f32, f32)) {
    let (dx, dy) = (fe_dx * scale.0, fe_dy * scale.1);
    canvas.draw_pixmap(
        dx as i32, //~ truncating-coordinate-cast
        dy as i32, //~ truncating-coordinate-cast
        input.as_ref(),
        &PixmapPaint::default(),
        Transform::identity(),
        None,
    );
}

pub fn centered_label(canvas: &mut Pixmap, label: &Pixmap, left: i32) {
    let header_h = canvas.height() as f32;
    let y = header_h / 2.0 - label.height() as f32 / 2.0;
    canvas.draw_pixmap(
        left,
        y as i32, //~ truncating-coordinate-cast
        label.as_ref(),
        &PixmapPaint::default(),
        Transform::identity(),
        None,
    );
}
