// bevy's `Image`, reached through `ResMut<Assets<Image>>` and
// `images.get_mut(..)`, written with `set_color_at(x, y, ..)` and read with
// `get_color_at(x, y)`: the radial fades are centred half a pixel up-left.
use bevy::prelude::*;

const IMAGE_WIDTH: u32 = 64;
const IMAGE_HEIGHT: u32 = 64;

#[derive(Resource)]
struct Canvas(Handle<Image>);

fn fade(canvas: Res<Canvas>, mut images: ResMut<Assets<Image>>) {
    let Some(image) = images.get_mut(&canvas.0) else {
        return;
    };
    let center = Vec2::new(IMAGE_WIDTH as f32 / 2.0, IMAGE_HEIGHT as f32 / 2.0);
    for y in 0..IMAGE_HEIGHT {
        for x in 0..IMAGE_WIDTH {
            let r = Vec2::new(x as f32, y as f32).distance(center); //~ index-as-position
            let a = 1.0 - (r / 32.0).clamp(0.0, 1.0);
            image.set_color_at(x, y, Color::srgba(1.0, 1.0, 1.0, a)).unwrap();
        }
    }
}

fn darken(image: &mut Image) {
    let center = Vec2::new(IMAGE_WIDTH as f32 / 2.0, IMAGE_HEIGHT as f32 / 2.0);
    for y in 0..IMAGE_HEIGHT {
        for x in 0..IMAGE_WIDTH {
            let r = Vec2::new(x as f32, y as f32).distance(center); //~ index-as-position
            let c = image.get_color_at(x, y).unwrap();
            image.set_color_at(x, y, c.darker(r / 64.0)).unwrap();
        }
    }
}
