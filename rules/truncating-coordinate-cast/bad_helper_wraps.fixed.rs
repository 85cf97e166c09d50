// A gradient's parameter `t` goes below zero before the first stop;
// `as i32` truncates it toward zero, and a helper of the file wraps the
// integer into a 256-entry table (`Repeat`): t = -0.001 reads entry 0
// where entry 255 belongs.
pub enum Spread {
    Pad,
    Repeat,
}

fn apply_spread(x: i32, spread: &Spread) -> i32 {
    match spread {
        Spread::Pad => x.clamp(0, 255),
        Spread::Repeat => x & 255,
    }
}

fn wrap_index(i: i32, n: i32) -> i32 {
    i.rem_euclid(n)
}

pub fn linear(lut: &[u32; 256], p: f32, start: f32, len: f32, spread: &Spread) -> u32 {
    let t = (p - start) / len;
    lut[apply_spread((t * 255.0).floor() as i32, spread) as usize] //~ truncating-coordinate-cast
}

pub fn tiled(cells: &[u8], world_x: f32, camera_x: f32, cell: f32, n: i32) -> u8 {
    let local = (world_x - camera_x) / cell;
    cells[wrap_index(local.floor() as i32, n) as usize] //~ truncating-coordinate-cast
}
