// A stripe texture indexed by the distance along an axis: `i32()` truncates
// toward zero, so the stripe through the origin is twice as wide.
@group(0) @binding(0) var stripes: texture_2d<f32>;

@fragment
fn fs_stripes(@location(0) world: vec3<f32>) -> @location(0) vec4<f32> {
    let axis = normalize(vec3<f32>(1.0, 0.0, 1.0));
    let t = i32(dot(world, axis) * 8.0) & 63; //~ truncating-coordinate-cast
    return textureLoad(stripes, vec2<i32>(t, 0), 0);
}

@fragment
fn fs_rings(@location(0) world: vec3<f32>, @location(1) center: vec3<f32>) -> @location(0) vec4<f32> {
    let along = vec2<i32>((world.xz - center.xz) * 4.0); //~ truncating-coordinate-cast
    return textureLoad(stripes, along & vec2<i32>(63), 0);
}
