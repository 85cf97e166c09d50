// Wraps that are already right, and remainders that are not wraps.
pub struct Ring {
    pub width: i32,
    pub height: i32,
}

impl Ring {
    pub fn left(&self, x: i32) -> i32 {
        // The extent is added first, so the sum stays non-negative.
        (x + self.width - 1) % self.width
    }

    pub fn wrap(&self, x: i32) -> i32 {
        ((x % self.width) + self.width) % self.width
    }

    pub fn wrap_euclid(&self, x: i32, dx: i32) -> i32 {
        (x + dx).rem_euclid(self.width)
    }
}

pub fn unsigned_column(i: usize, width: usize) -> usize {
    i % width
}

pub fn unsigned_next(x: u32, width: u32) -> u32 {
    (x + 1) % width
}

pub fn checker(x: i32, y: i32) -> bool {
    // Parity: `== 0` works for negative sums too.
    (x + y) % 2 == 0
}

pub fn pattern(x: i32, y: i32) -> i32 {
    (x * 3 + y * 5) % 7
}

pub fn grid_line(x: i32, origin_x: i32, spacing_width: i32) -> bool {
    (x - origin_x) % spacing_width == 0
}

pub fn hash(x: i32, y: i32, table_size: i32) -> i32 {
    (x.wrapping_mul(73856093) ^ y.wrapping_mul(19349663)) % table_size
}

pub fn phase(t: f32, period: f32) -> f32 {
    (t * 0.5) % period
}

pub fn fract_uv(u: f32) -> f32 {
    (u * 4.0) % 1.0
}

pub fn wrap_after_guard(mut tx: i32, src_width: u32) -> i32 {
    // resvg's convolve matrix: negatives are lifted before the `%`.
    while tx < 0 {
        tx += src_width as i32;
    }
    tx %= src_width as i32;
    tx
}

pub fn wrap_by_hand(x: i32, dx: i32, width: i32) -> i32 {
    // The negative remainder is corrected on the next line.
    let mut nx = (x + dx) % width;
    if nx < 0 {
        nx += width;
    }
    nx
}

pub fn wrap_expression(x: i32, w: i32) -> i32 {
    let r = x % w;
    if r < 0 {
        r + w
    } else {
        r
    }
}

pub fn phase_of(step: i32, period: i32) -> i32 {
    // A parameter wrapped around something no code or name calls an
    // extent, and not used as a coordinate: a phase, not a wrap.
    step % period
}

pub fn scaled_repeat(texels: &[u32], width: usize, x: usize, scale: f32) -> u32 {
    // A parameter as a factor is a scale: callers pass non-negative ones.
    let u = (x as f32 * scale).fract();
    texels[(u * width as f32) as usize]
}
