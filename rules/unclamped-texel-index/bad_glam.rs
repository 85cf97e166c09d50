// halfpixel-test: unsafe-fixes
// glam texel lookups: a UV in [0, 1] scaled to the texture's size and
// converted with `as_uvec2()`, which is the size itself at uv == 1.0; and
// guards that test something else than the coordinate that is scaled.
use glam::{UVec2, Vec2};

pub struct Texture {
    pub size: UVec2,
    pub texels: Vec<[u8; 4]>,
}

impl Texture {
    pub fn texel(&self, uv: Vec2) -> [u8; 4] {
        let p = (uv * self.size.as_vec2()).as_uvec2(); //~ unclamped-texel-index
        self.texels[(p.y * self.size.x + p.x) as usize]
    }
}

pub fn lookup(data: &[f32], size: UVec2, uv: Vec2) -> f32 {
    let uv = uv.clamp(Vec2::ZERO, Vec2::ONE);
    let texel = (uv * size.as_vec2()).floor().as_uvec2(); //~ unclamped-texel-index
    data[(texel.y * size.x + texel.x) as usize]
}

pub fn tested_after(tex: &[u32], width: usize, u: f32) -> Option<u32> {
    let x = (u * width as f32) as usize; //~ unclamped-texel-index
    let texel = tex[x];
    // too late: the lookup above already read one past the end
    if u >= 1.0 {
        return None;
    }
    Some(texel)
}

pub fn tested_other(tex: &[u32], width: usize, u: f32, v: f32) -> Option<u32> {
    if v >= 1.0 {
        return None;
    }
    Some(tex[(u * width as f32) as usize]) //~ unclamped-texel-index
}

pub fn tested_shadowed(tex: &[u32], width: usize, u: f32) -> Option<u32> {
    if u >= 1.0 {
        return None;
    }
    let u = 1.0 - u;
    Some(tex[(u * width as f32) as usize]) //~ unclamped-texel-index
}

pub fn tested_in_branch(tex: &[u32], width: usize, u: f32, fallback: u32) -> u32 {
    let mut c = fallback;
    if u < 1.0 {
        c += 1;
    }
    c + tex[(u * width as f32) as usize] //~ unclamped-texel-index
}
