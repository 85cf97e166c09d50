// halfpixel-test: unsafe-fixes
// Aspect ratios taken in integer arithmetic: 1 for a 1920 × 1080 image,
// 0 for a portrait one. The image's own dimensions make the fix safe;
// extents known only by their names get an unsafe one.

pub fn aspect(img: &image::RgbImage) -> f32 {
    let (w, h) = img.dimensions();
    (w / h) as f32 //~ integer-division-before-cast
}

pub fn aspect_of(img: &image::GrayImage) -> f64 {
    f64::from(img.width() / img.height()) //~ integer-division-before-cast
}

pub fn projection(width: u32, height: u32, fov: f32) -> [f32; 2] {
    let aspect = (width / height) as f32; //~ integer-division-before-cast
    [fov * aspect, fov]
}
