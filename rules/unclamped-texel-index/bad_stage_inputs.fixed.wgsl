// halfpixel-test: unsafe-fixes
// Texel indices from stage inputs that can be exactly 1.0: a vertex's UV
// (the last vertex of a grid mesh has u == 1.0) displacing a heightmap,
// and a fragment varying moved by a per-instance offset.
@group(0) @binding(0) var heightmap: texture_2d<f32>;
@group(0) @binding(1) var albedo: texture_2d<f32>;

struct VertexInput {
    @location(0) position: vec3<f32>,
    @location(1) uv: vec2<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) atlas_offset: vec2<f32>,
}

@vertex
fn vs_displace(in: VertexInput) -> VertexOutput {
    let dims = textureDimensions(heightmap);
    let height = textureLoad(heightmap, min(vec2<i32>(in.uv * vec2<f32>(dims)), vec2<i32>(dims) - 1), 0).r; //~ unclamped-texel-index
    var out: VertexOutput;
    out.clip_position = vec4<f32>(in.position.xy, in.position.z + height, 1.0);
    out.uv = in.uv;
    out.atlas_offset = vec2<f32>(0.0);
    return out;
}

@fragment
fn fs_atlas(in: VertexOutput) -> @location(0) vec4<f32> {
    let dims = textureDimensions(albedo);
    let uv = in.uv * 0.5 + in.atlas_offset;
    return textureLoad(albedo, min(vec2<u32>(uv * vec2<f32>(dims)), vec2<u32>(dims) - 1), 0); //~ unclamped-texel-index
}
