// Library bounding boxes whose corners are floored, rounded to whole
// pixels first, clamped, or not drawn at all; and extents of a box, which
// are never negative.
use tiny_skia::{Pixmap, PixmapPaint, Transform};

pub fn floored(node: &usvg::Node, page: &mut Pixmap, layer: &Pixmap) -> Option<()> {
    let bbox = node.abs_layer_bounding_box()?;
    page.draw_pixmap(
        bbox.x().floor() as i32,
        bbox.y().floor() as i32,
        layer.as_ref(),
        &PixmapPaint::default(),
        Transform::default(),
        None,
    );
    Some(())
}

pub fn clamped(outline: &ab_glyph::OutlinedGlyph, canvas: &mut Pixmap, coverage: &Pixmap) {
    let bounds = outline.px_bounds();
    canvas.draw_pixmap(
        bounds.min.x.max(0.0) as i32,
        bounds.min.y.round() as i32,
        coverage.as_ref(),
        &PixmapPaint::default(),
        Transform::identity(),
        None,
    );
}

// A size is no position: `width()` of a box is never negative.
pub fn sized(node: &usvg::Node) -> Option<Pixmap> {
    let bbox = node.abs_layer_bounding_box()?;
    Pixmap::new(bbox.width() as u32, bbox.height() as u32)
}

// The corner printed, not drawn.
pub fn printed(node: &usvg::Node) -> Option<String> {
    let bbox = node.abs_bounding_box()?;
    Some(format!("{},{}", bbox.x() as i32, bbox.y() as i32))
}

// The corner of some other box, which no table describes.
pub fn other(rect: &Rect, page: &mut Pixmap, layer: &Pixmap) {
    page.draw_pixmap(
        rect.x() as i32,
        rect.y() as i32,
        layer.as_ref(),
        &PixmapPaint::default(),
        Transform::default(),
        None,
    );
}

pub struct Rect {
    x: f32,
    y: f32,
}

impl Rect {
    pub fn x(&self) -> f32 {
        self.x.max(0.0)
    }
    pub fn y(&self) -> f32 {
        self.y.max(0.0)
    }
}

// A sign test of the corner itself.
pub fn tested(node: &usvg::Node, page: &mut Pixmap, layer: &Pixmap) -> Option<()> {
    let b = node.abs_bounding_box()?;
    if b.x() < 0.0 || b.y() < 0.0 {
        return None;
    }
    page.draw_pixmap(
        b.x() as i32,
        b.y() as i32,
        layer.as_ref(),
        &PixmapPaint::default(),
        Transform::default(),
        None,
    );
    Some(())
}

// The file's own `bounding_box`, which clamps: not the library's.
pub struct Sprite {
    left: f32,
}

pub struct Bounds {
    pub min: Corner,
}

pub struct Corner {
    pub x: f32,
}

impl Sprite {
    pub fn bounding_box(&self) -> Bounds {
        Bounds {
            min: Corner {
                x: self.left.max(0.0),
            },
        }
    }
}

pub fn own(s: &Sprite, page: &mut Pixmap, layer: &Pixmap) {
    let b = s.bounding_box();
    page.draw_pixmap(
        b.min.x as i32,
        0,
        layer.as_ref(),
        &PixmapPaint::default(),
        Transform::default(),
        None,
    );
}
