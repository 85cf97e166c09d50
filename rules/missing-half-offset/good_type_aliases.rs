// The same aliases, with the half-pixel offset.
type Px = u32;
type Real = f32;

pub fn ramp(width: Px) -> Vec<Real> {
    let mut v = Vec::new();
    for x in 0..width {
        v.push((x as Real + 0.5) / width as Real);
    }
    v
}
