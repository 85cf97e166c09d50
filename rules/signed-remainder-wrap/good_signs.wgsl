// Look-alikes: WGSL's `fract` is `x - floor(x)`, and wraps of invocation ids
// and floored distances stay silent.
@group(0) @binding(0) var stripes: texture_2d<f32>;
@group(0) @binding(1) var samp: sampler;

@fragment
fn fs_fract(@location(0) world: vec3<f32>, @location(1) origin: vec3<f32>) -> @location(0) vec4<f32> {
    let u = fract(world.x - origin.x);
    return textureSample(stripes, samp, vec2<f32>(u, 0.5));
}

@fragment
fn fs_distance(@location(0) world: vec3<f32>) -> @location(0) vec4<f32> {
    let n = i32(textureDimensions(stripes).x);
    let t = i32(length(world) * 8.0) % n;
    return textureLoad(stripes, vec2<i32>(t, 0), 0);
}

@fragment
fn fs_screen(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let n = i32(textureDimensions(stripes).x);
    let t = i32(pos.x - 0.5) % n;
    return textureLoad(stripes, vec2<i32>(t, 0), 0);
}
