// halfpixel-test: unsafe-fixes
// Bounding boxes that libraries return in a space whose content can lie
// left of or above the origin: a usvg node that overhangs the page, a
// glyph whose left bearing is negative. Their corners truncated with
// `as i32` and drawn: -0.6 and +0.6 both land on 0.
use tiny_skia::{Pixmap, PixmapPaint, Transform};

pub fn export_area_page(node: &usvg::Node, page: &mut Pixmap, layer: &Pixmap) -> Option<()> {
    let bbox = node.abs_layer_bounding_box()?;
    page.draw_pixmap(
        bbox.x().floor() as i32, //~ truncating-coordinate-cast
        bbox.y().floor() as i32, //~ truncating-coordinate-cast
        layer.as_ref(),
        &PixmapPaint::default(),
        Transform::default(),
        None,
    );
    Some(())
}

pub fn glyph(outline: &ab_glyph::OutlinedGlyph, canvas: &mut Pixmap, coverage: &Pixmap) {
    let bounds = outline.px_bounds();
    canvas.draw_pixmap(
        bounds.min.x.floor() as i32, //~ truncating-coordinate-cast
        bounds.min.y.floor() as i32, //~ truncating-coordinate-cast
        coverage.as_ref(),
        &PixmapPaint::default(),
        Transform::identity(),
        None,
    );
}

pub fn unwrapped(node: &usvg::Node, page: &mut Pixmap, layer: &Pixmap) {
    let bbox = node.abs_bounding_box().unwrap();
    page.draw_pixmap(
        bbox.left().floor() as i32, //~ truncating-coordinate-cast
        0,
        layer.as_ref(),
        &PixmapPaint::default(),
        Transform::default(),
        None,
    );
}

// The receiver's type names the library; no `use` item does.
pub fn typed_only(node: &usvg::Group, page: &mut tiny_skia::Pixmap, layer: &tiny_skia::Pixmap) {
    if let Some(b) = node.abs_bounding_box() {
        page.draw_pixmap(
            (-b.x()).floor() as i32, //~ truncating-coordinate-cast
            0,
            layer.as_ref(),
            &PixmapPaint::default(),
            Transform::default(),
            None,
        );
    }
}

pub fn path_box(path: &lyon::path::Path, canvas: &mut Pixmap, layer: &Pixmap) {
    let b = lyon::algorithms::aabb::bounding_box(path.iter());
    canvas.draw_pixmap(
        b.min.x.floor() as i32, //~ truncating-coordinate-cast
        0,
        layer.as_ref(),
        &PixmapPaint::default(),
        Transform::identity(),
        None,
    );
}

// The file has a `bounding_box` of its own, but this receiver is usvg's.
pub struct Badge;

impl Badge {
    pub fn bounding_box(&self) -> (i32, i32) {
        (0, 0)
    }
}

pub fn typed_receiver(node: &usvg::Node, page: &mut Pixmap, layer: &Pixmap) -> Option<()> {
    let b = node.bounding_box()?;
    page.draw_pixmap(
        b.x().floor() as i32, //~ truncating-coordinate-cast
        0,
        layer.as_ref(),
        &PixmapPaint::default(),
        Transform::default(),
        None,
    );
    Some(())
}
