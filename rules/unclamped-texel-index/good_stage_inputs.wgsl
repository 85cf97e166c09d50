// Look-alikes: a fragment varying read as is is interpolated at pixel
// centers and never reaches 1.0 (also as a whole vector, also flipped);
// vertex UVs clamped to the last texel or wrapped.
@group(0) @binding(0) var heightmap: texture_2d<f32>;
@group(0) @binding(1) var albedo: texture_2d<f32>;

struct VertexInput {
    @location(0) position: vec3<f32>,
    @location(1) uv: vec2<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@vertex
fn vs_clamped(in: VertexInput) -> VertexOutput {
    let dims = vec2<i32>(textureDimensions(heightmap));
    let texel = clamp(vec2<i32>(in.uv * vec2<f32>(dims)), vec2<i32>(0), dims - 1);
    let height = textureLoad(heightmap, texel, 0).r;
    var out: VertexOutput;
    out.clip_position = vec4<f32>(in.position.xy, in.position.z + height, 1.0);
    out.uv = in.uv;
    return out;
}

@vertex
fn vs_wrapped(in: VertexInput) -> VertexOutput {
    let dims = textureDimensions(heightmap);
    let height = textureLoad(heightmap, vec2<u32>(fract(in.uv) * vec2<f32>(dims)), 0).r;
    var out: VertexOutput;
    out.clip_position = vec4<f32>(in.position.xy, in.position.z + height, 1.0);
    out.uv = in.uv;
    return out;
}

@fragment
fn fs_varying(in: VertexOutput) -> @location(0) vec4<f32> {
    let dims = textureDimensions(albedo);
    return textureLoad(albedo, vec2<i32>(in.uv * vec2<f32>(dims)), 0);
}

@fragment
fn fs_flipped(in: VertexOutput) -> @location(0) vec4<f32> {
    let dims = textureDimensions(albedo);
    let uv = vec2<f32>(in.uv.x, 1.0 - in.uv.y);
    return textureLoad(albedo, vec2<i32>(uv * vec2<f32>(dims)), 0);
}

@fragment
fn fs_guarded(in: VertexOutput) -> @location(0) vec4<f32> {
    let dims = textureDimensions(albedo);
    let uv = in.uv * 0.5 + 0.5;
    if any(uv >= vec2<f32>(1.0)) {
        discard;
    }
    return textureLoad(albedo, vec2<u32>(uv * vec2<f32>(dims)), 0);
}
