// A crate of three files: the renderer's signature, the layout that
// scrolls runs above the top, and the editor that draws them.
mod editor;
mod layout;
mod render;

use layout::Run;
use render::Renderer;

// Paths through the crate root's own modules (`mod layout;`).
pub fn draw_root<R: Renderer>(renderer: &mut R, run: &Run) {
    renderer.rectangle(0, run.top as i32, 1, 1, 0); //~ truncating-coordinate-cast
}
