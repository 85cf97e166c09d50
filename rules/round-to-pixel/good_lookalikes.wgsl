// Look-alikes: rounding a size, a time or a colour; floor of a scaled UV
// clamped to the last texel; filtered sampling; floor of the fragment
// position in a struct.
@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var src_sampler: sampler;
@group(0) @binding(2) var dst: texture_storage_2d<rgba8unorm, write>;

struct Globals {
    time: f32,
    scale: f32,
}

@group(0) @binding(3) var<uniform> globals: Globals;

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@compute @workgroup_size(8, 8)
fn cs_thumbnail(@builtin(global_invocation_id) gid: vec3<u32>) {
    // the output size is rounded, not an index
    let out_size = vec2<u32>(round(vec2<f32>(textureDimensions(src)) * globals.scale));
    if any(gid.xy >= out_size) {
        return;
    }
    textureStore(dst, gid.xy, vec4<f32>(1.0));
}

@fragment
fn fs_flipbook(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let frame = round(globals.time * 12.0);
    let shade = fract(frame / 8.0);
    return textureSample(src, src_sampler, uv) * shade;
}

@fragment
fn fs_posterize(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let c = textureSample(src, src_sampler, uv);
    return round(c * 255.0) / 255.0;
}

@fragment
fn fs_point_clamped(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let dims = vec2<i32>(textureDimensions(src));
    let texel = min(vec2<i32>(floor(uv * vec2<f32>(dims))), dims - 1);
    return textureLoad(src, texel, 0);
}

@fragment
fn fs_member_floor(in: VertexOutput) -> @location(0) vec4<f32> {
    return textureLoad(src, vec2<i32>(floor(in.clip_position.xy)), 0);
}

@fragment
fn fs_snap(in: VertexOutput) -> @location(0) vec4<f32> {
    // snapping a position to the nearest grid line is not an index
    let snapped = round(in.clip_position.xy / 16.0) * 16.0;
    let d = length(in.clip_position.xy - snapped);
    return vec4<f32>(vec3<f32>(step(d, 1.0)), 1.0);
}
