// halfpixel-test: unsafe-fixes
// "Ray Tracing in One Weekend" v3: the first image and the camera loop.

fn write_gradient(image_width: u32, image_height: u32) {
    for j in (0..image_height).rev() {
        for i in 0..image_width {
            let r = i as f64 / (image_width - 1) as f64; //~ corner-aligned-extent
            let g = j as f64 / (image_height - 1) as f64; //~ corner-aligned-extent
            let b = 0.25;
            write_color(r, g, b);
        }
    }
}

fn render(cam: &Camera, world: &World, image_width: usize, image_height: usize, samples: usize) {
    for j in (0..image_height).rev() {
        for i in 0..image_width {
            let mut pixel_color = Color::zero();
            for _s in 0..samples {
                let u = (i as f64 + random_double()) / (image_width - 1) as f64; //~ corner-aligned-extent
                let v = (j as f64 + random_double()) / (image_height - 1) as f64; //~ corner-aligned-extent
                let r = cam.get_ray(u, v);
                pixel_color += ray_color(&r, world, 50);
            }
            write_color(pixel_color, samples);
        }
    }
}
