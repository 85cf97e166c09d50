// RTIOW v4's `pixel00_loc` spelled other ways, with v3's `+ 0.5` in the
// loop: half the pixel step, then half of it again.
pub fn halved(image_width: u32, upper_left: f64, du: f64, dv: f64) -> Vec<f64> {
    let pixel00_loc = upper_left + (du + dv) / 2.0;
    (0..image_width)
        .map(|i| pixel00_loc + (i as f64 + 0.5) * du) //~ double-half-offset
        .collect()
}

pub fn terms(image_height: u32, upper_left: f64, du: f64, dv: f64) -> Vec<f64> {
    let pixel00_loc = upper_left + du * 0.5 + 0.5 * dv;
    (0..image_height)
        .map(|j| pixel00_loc + (j as f64 + 0.5) * dv) //~ double-half-offset
        .collect()
}

// Rows counted upwards: both halves go down.
pub fn upwards(image_height: u32, top: f64, dv: f64) -> Vec<f64> {
    let row0 = top - 0.5 * dv;
    (0..image_height)
        .map(|j| row0 - (j as f64 + 0.5) * dv) //~ double-half-offset
        .collect()
}
