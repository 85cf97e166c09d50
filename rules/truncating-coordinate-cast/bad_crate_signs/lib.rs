// A crate of three files: the renderer's signature, the layout that
// scrolls runs above the top, and the editor that draws them.
mod editor;
mod layout;
mod render;
