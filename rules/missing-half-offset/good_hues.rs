// A hue is periodic: half a pixel of hue changes nothing a user can see.
use egui::ecolor::Hsva;

pub struct ColorImage {
    pub size: [usize; 2],
    pub pixels: Vec<egui::Color32>,
}

impl ColorImage {
    // epaint's example image: the hue goes round once across the columns.
    pub fn example() -> Vec<egui::Color32> {
        let width = 128;
        let height = 64;
        let mut pixels = Vec::new();
        for _y in 0..height {
            for x in 0..width {
                let h = x as f32 / width as f32;
                pixels.push(Hsva { h, s: 1.0, v: 1.0, a: 1.0 }.into());
            }
        }
        pixels
    }
}

pub fn wheel(img: &mut image::RgbImage) {
    let w = img.width();
    for (x, _y, pixel) in img.enumerate_pixels_mut() {
        let hue = x as f32 / w as f32;
        let c = palette::Hsv::new(hue * 360.0, 1.0, 1.0);
        *pixel = to_rgb(Hsva::new(x as f32 / w as f32, 1.0, 1.0, 1.0), c);
    }
}

fn to_rgb(_a: Hsva, _b: palette::Hsv) -> image::Rgb<u8> {
    image::Rgb([0, 0, 0])
}
