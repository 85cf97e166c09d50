// Look-alikes: a grid of instances, one per pixel of an image, laid out
// about the image's center in world space: the position is scaled to
// world units and handed to a transform, never read back as a pixel.
use bevy::prelude::*;

pub fn setup(mut commands: Commands, mesh: Handle<Mesh>) {
    let image_dims = UVec2::new(256, 256);
    let total_pixels = image_dims.x * image_dims.y;
    for index in 0..total_pixels {
        let x = index % image_dims.x;
        let y = index / image_dims.x;
        let world_x = (x as f32 - image_dims.x as f32 / 2.0) / 50.0;
        let world_y = -((y as f32 - image_dims.y as f32 / 2.0) / 50.0);
        commands.spawn((
            Mesh3d(mesh.clone()),
            MeshTag(index),
            Transform::from_xyz(world_x, world_y, 0.0),
        ));
    }
}
