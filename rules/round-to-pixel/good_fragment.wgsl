// Look-alikes: floor of the fragment position, rounding colours, and
// rounding a value that is not used as an index.
@group(0) @binding(0) var src: texture_2d<f32>;

@fragment
fn fs_floor(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    return textureLoad(src, vec2<i32>(floor(position.xy)), 0);
}

@fragment
fn fs_quantize(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let c = textureLoad(src, vec2<i32>(position.xy), 0);
    return round(c * 255.0) / 255.0;
}

@fragment
fn fs_grid(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let cell = round(position.xy / 8.0) * 8.0;
    return vec4<f32>(distance(cell, position.xy) / 8.0, 0.0, 0.0, 1.0);
}
