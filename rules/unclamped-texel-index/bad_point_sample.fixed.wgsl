// halfpixel-test: unsafe-fixes
// Point sampling with textureLoad from a UV that can reach 1.0: an offset
// UV kept when `<= 1.0` (a motion-blur tap), and UVs from a storage buffer.
@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var<storage, read> points: array<vec2<f32>>;
@group(0) @binding(2) var<storage, read_write> colors: array<vec4<f32>>;

@fragment
fn fs_tap(@location(0) uv: vec2<f32>, @location(1) step_uv: vec2<f32>) -> @location(0) vec4<f32> {
    let dims = textureDimensions(src);
    let sample_uv = uv + step_uv;
    if sample_uv.x < 0.0 || sample_uv.x > 1.0 || sample_uv.y < 0.0 || sample_uv.y > 1.0 {
        return vec4<f32>(0.0);
    }
    let x = min(u32(sample_uv.x * f32(dims.x)), u32(dims.x) - 1); //~ unclamped-texel-index
    let y = min(u32(sample_uv.y * f32(dims.y)), u32(dims.y) - 1); //~ unclamped-texel-index
    return textureLoad(src, vec2<u32>(x, y), 0);
}

@compute @workgroup_size(64)
fn cs_gather(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(src);
    let uv = points[gid.x];
    let texel = vec2<u32>(min(u32(uv.x * f32(dims.x)), u32(dims.x) - 1), min(u32(uv.y * f32(dims.y)), u32(dims.y) - 1)); //~ unclamped-texel-index
    colors[gid.x] = textureLoad(src, texel, 0);
}
