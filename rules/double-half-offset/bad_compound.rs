// A center offset twice through a compound assignment: the finding has
// no fix, since dropping the term would leave `c;`.
pub fn compound(width: u32) -> Vec<f32> {
    let mut out = Vec::new();
    for x in 0..width {
        let mut c = x as f32 + 0.5;
        c += 0.5; //~ double-half-offset
        out.push(c / width as f32);
    }
    out
}
