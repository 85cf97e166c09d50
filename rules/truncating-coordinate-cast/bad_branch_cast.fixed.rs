// halfpixel-test: unsafe-fixes
// A branch's value cast as a whole: the finding and its fix cover the
// branch, not the text before it.
pub trait Renderer {
    fn rectangle(&mut self, x: i32, y: i32, w: u32, h: u32, color: u32);
}

pub fn underline<R: Renderer>(r: &mut R, top: f32, scroll: f32, shown: bool) {
    r.rectangle(0, (if shown { top - scroll } else { 0.0 }).floor() as i32, 1, 1, 0); //~ truncating-coordinate-cast
}

pub fn overline<R: Renderer>(r: &mut R, top: f32, scroll: f32, a: bool, b: bool) {
    r.rectangle(0, (if a { top - scroll } else if b { scroll - top } else { 0.0 }).floor() as i32, 1, 1, 0); //~ truncating-coordinate-cast
}

pub fn strike<R: Renderer>(r: &mut R, top: f32, scroll: f32, shown: bool) {
    let y = match shown {
        true => top - scroll,
        false => 0.0,
    };
    r.rectangle(0, y.floor() as i32, 1, 1, 0); //~ truncating-coordinate-cast
}
