pub trait Renderer {
    fn rectangle(&mut self, x: i32, y: i32, w: u32, h: u32, color: u32);
}
