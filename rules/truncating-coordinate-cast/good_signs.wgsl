// Look-alikes: positions the shader proves non-negative, floored first, or
// clamped at zero.
@group(0) @binding(0) var stripes: texture_2d<f32>;

@fragment
fn fs_floor(@location(0) world: vec3<f32>) -> @location(0) vec4<f32> {
    let axis = normalize(vec3<f32>(1.0, 0.0, 1.0));
    let t = i32(floor(dot(world, axis) * 8.0)) & 63;
    return textureLoad(stripes, vec2<i32>(t, 0), 0);
}

@fragment
fn fs_screen(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let t = vec2<i32>(pos.xy * 0.25) & vec2<i32>(63);
    return textureLoad(stripes, t, 0);
}

@fragment
fn fs_distance(@location(0) world: vec3<f32>, @location(1) center: vec3<f32>) -> @location(0) vec4<f32> {
    let r = i32(distance(world, center) * 4.0) & 63;
    return textureLoad(stripes, vec2<i32>(r, 0), 0);
}

@fragment
fn fs_clamped(@location(0) world: vec3<f32>) -> @location(0) vec4<f32> {
    let t = max(i32(world.x * 8.0), 0) & 63;
    return textureLoad(stripes, vec2<i32>(t, 0), 0);
}

@fragment
fn fs_saturated(@location(0) world: vec3<f32>) -> @location(0) vec4<f32> {
    let t = i32(saturate(world.x) * 63.0);
    return textureLoad(stripes, vec2<i32>(t, 0), 0);
}

struct Blur { samples: u32 }
@group(0) @binding(1) var<uniform> blur: Blur;

@fragment
fn fs_motion_blur(@location(0) uv: vec2<f32>, @location(1) motion: vec2<f32>) -> @location(0) vec4<f32> {
    // Off-screen samples are skipped: the rest is inside [0, 1].
    let n = i32(blur.samples);
    var sum = vec4<f32>(0.0);
    for (var i = -n; i < n; i++) {
        let sample_uv = uv + motion * f32(i) / f32(n);
        if sample_uv.x < 0.0 || sample_uv.x >= 1.0 || sample_uv.y < 0.0 || sample_uv.y >= 1.0 {
            continue;
        }
        let coords = vec2<i32>(sample_uv * 64.0) & vec2<i32>(63);
        sum += textureLoad(stripes, coords, 0);
    }
    return sum;
}
