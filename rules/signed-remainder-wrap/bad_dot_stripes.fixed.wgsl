// Stripes along an axis: `%` keeps the sign of the distance, so behind the
// origin the texel index is negative (`textureLoad` returns zero there).
@group(0) @binding(0) var stripes: texture_2d<f32>;

@fragment
fn fs_stripes(@location(0) world: vec3<f32>) -> @location(0) vec4<f32> {
    let axis = normalize(vec3<f32>(1.0, 0.0, 1.0));
    let n = i32(textureDimensions(stripes).x);
    let t = ((i32(floor(dot(world, axis) * 8.0)) % n) + n) % n; //~ signed-remainder-wrap
    return textureLoad(stripes, vec2<i32>(t, 0), 0);
}
