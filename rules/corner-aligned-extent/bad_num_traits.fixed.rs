// halfpixel-test: unsafe-fixes
// Generic gradients converting with num-traits, and an extent minus one
// kept in a `let` named like the extent. A conversion the source does not
// spell (`NumCast::from(..).unwrap()`) or one inside the `let` gets no fix.
use num_traits::{NumCast, ToPrimitive};

pub fn vertical_gradient<R: NumCast + Copy + std::ops::Div<Output = R>>(height: u32, out: &mut Vec<R>) {
    for y in 0..height {
        let fy = <R as NumCast>::from(y).unwrap();
        let last = <R as NumCast>::from(height - 1).unwrap();
        out.push(fy / last); //~ corner-aligned-extent
    }
}

pub fn horizontal_ramp(width: usize, out: &mut Vec<f32>) {
    let width_m1 = (width - 1) as f32;
    for x in 0..width {
        out.push(x as f32 / width_m1); //~ corner-aligned-extent
    }
}

pub fn shade_rows(img: &image::GrayImage) -> Vec<f64> {
    let height = (img.height() - 1) as f64;
    (0..img.height())
        .map(|y| y.to_f64().unwrap() / height) //~ corner-aligned-extent
        .collect()
}

pub fn column_ramp(width: u32) -> Vec<f32> {
    let w = width - 1;
    (0..width).map(|x| (x as f32 + 0.5) / width as f32).collect() //~ corner-aligned-extent
}
