// The crate's aliases of primitive types: `as Real` is `as f32`.
type Px = u32;
type Real = f32;

pub fn ramp(width: Px) -> Vec<Real> {
    let mut v = Vec::new();
    for x in 0..width {
        v.push(x as Real / width as Real); //~ missing-half-offset
    }
    v
}
