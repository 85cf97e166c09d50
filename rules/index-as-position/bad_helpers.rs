// halfpixel-test: unsafe-fixes
// A mip chain's source image: concentric ellipses about the image's center
// `size * 0.5`, tested by a helper at each pixel's corner.
use glam::{vec2, Vec2};

#[derive(Clone, Copy)]
pub enum ImageSize {
    Size480 = 480,
    Size640 = 640,
}

pub struct AppStatus {
    image_width: ImageSize,
    image_height: ImageSize,
}

fn point_in_ellipse(point: Vec2, center: Vec2, radii: Vec2) -> bool {
    let (nums, denoms) = (point - center, radii);
    let terms = (nums * nums) / (denoms * denoms);
    terms.x + terms.y < 1.0
}

impl AppStatus {
    fn image_size_f32(&self) -> Vec2 {
        vec2(
            self.image_width as u32 as f32,
            self.image_height as u32 as f32,
        )
    }

    fn outer_ellipse_radii(&self) -> Vec2 {
        self.image_size_f32() * 0.5
    }

    fn inner_ellipse_radii(&self) -> Vec2 {
        self.image_size_f32() * 0.25
    }

    pub fn generate_image_data(&self, inner_color: [u8; 3], outer_color: [u8; 3]) -> Vec<u8> {
        let mut image_data =
            vec![0u8; 4 * self.image_width as usize * self.image_height as usize];
        let center = self.image_size_f32() * 0.5;
        let inner_ellipse_radii = self.inner_ellipse_radii();
        let outer_ellipse_radii = self.outer_ellipse_radii();
        for y in 0..(self.image_height as u32) {
            for x in 0..(self.image_width as u32) {
                let p = vec2(x as f32, y as f32); //~ index-as-position
                let (color, alpha) = if point_in_ellipse(p, center, inner_ellipse_radii) {
                    (inner_color, 255)
                } else if point_in_ellipse(p, center, outer_ellipse_radii) {
                    (outer_color, 255)
                } else {
                    ([0; 3], 0)
                };
                let start = (4 * (x + y * (self.image_width as u32))) as usize;
                image_data[start..(start + 3)].copy_from_slice(&color);
                image_data[start + 3] = alpha;
            }
        }
        image_data
    }
}
