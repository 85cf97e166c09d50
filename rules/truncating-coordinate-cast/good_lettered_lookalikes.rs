// One-letter names beside a size that are no position: a velocity
// `vx, vy`, a scale `sx, sy`, radii `rx, ry` after the size, cell counts
// `nx, ny`. Only a rectangle lettered the same on all four (`tx, ty, tw,
// th`) is a position and size.
pub trait World {
    fn spawn(&mut self, vx: i32, vy: i32, w: u32, h: u32);
    fn stretch(&mut self, sx: i32, sy: i32, w: u32, h: u32);
    fn rounded(&mut self, w: u32, h: u32, rx: i32, ry: i32);
    fn grid(&mut self, nx: i32, ny: i32, cw: u32, ch: u32);
}

pub fn shoot<W: World>(world: &mut W, target_x: f32, gun_x: f32, speed: f32) {
    let d = (target_x - gun_x) * speed;
    world.spawn(d as i32, 0, 4, 4);
    world.stretch(d as i32, 1, 4, 4);
    world.rounded(4, 4, d as i32, 2);
    world.grid(d as i32, 3, 4, 4);
}
