// A count of the items of anything else is a counter, not a pixel: a
// table split into rows of `a` and normalized is no pixel mapping.
pub fn table(values: &[f32], a: usize, b: usize) -> Vec<(f32, f32)> {
    values
        .iter()
        .enumerate()
        .map(|(n, _)| ((n % a) as f32 / a as f32, (n / a) as f32 / b as f32))
        .collect()
}
