// Look-alikes: a UV of pixel centers scaled to another grid (it stays
// below 1.0), a wrap with `%`, a bounds guard, `fract`, `clamp` and `min`,
// flipped varyings, and filtered sampling.
@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var src_sampler: sampler;
@group(0) @binding(2) var dst: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(3) var<storage, read> grid: array<f32>;
@group(0) @binding(4) var<storage, read_write> heights: array<f32>;
@group(0) @binding(5) var<storage, read> points: array<vec2<f32>>;

struct Params {
    width: u32,
    height: u32,
}

@group(0) @binding(6) var<uniform> params: Params;

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@compute @workgroup_size(8, 8)
fn cs_resize(@builtin(global_invocation_id) gid: vec3<u32>) {
    let out_dims = textureDimensions(dst);
    if any(gid.xy >= out_dims) {
        return;
    }
    // (x + 0.5) / out is at most 1 - 0.5 / out: the index stays below in_dims
    let uv = (vec2<f32>(gid.xy) + 0.5) / vec2<f32>(out_dims);
    let in_dims = textureDimensions(src);
    let texel = vec2<i32>(uv * vec2<f32>(in_dims));
    textureStore(dst, gid.xy, textureLoad(src, texel, 0));
}

@compute @workgroup_size(64)
fn cs_wrap(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(src);
    let uv = points[gid.x];
    let texel = vec2<u32>(uv * vec2<f32>(dims)) % dims;
    textureStore(dst, gid.xy, textureLoad(src, texel, 0));
}

@compute @workgroup_size(64)
fn cs_guard(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(src);
    let uv = points[gid.x];
    let texel = vec2<u32>(uv * vec2<f32>(dims));
    if any(texel >= dims) {
        return;
    }
    textureStore(dst, gid.xy, textureLoad(src, texel, 0));
}

@compute @workgroup_size(64)
fn cs_tiled(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(src);
    let uv = points[gid.x];
    let texel = vec2<u32>(fract(uv) * vec2<f32>(dims));
    textureStore(dst, gid.xy, textureLoad(src, texel, 0));
}

@compute @workgroup_size(64)
fn cs_clamped(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = vec2<i32>(textureDimensions(src));
    let uv = points[gid.x];
    let texel = clamp(vec2<i32>(uv * vec2<f32>(dims)), vec2<i32>(0), dims - 1);
    textureStore(dst, gid.xy, textureLoad(src, texel, 0));
}

@compute @workgroup_size(64)
fn cs_height(@builtin(global_invocation_id) gid: vec3<u32>) {
    let uv = points[gid.x];
    let x = min(u32(uv.x * f32(params.width)), params.width - 1u);
    let y = min(u32(uv.y * f32(params.height)), params.height - 1u);
    heights[gid.x] = grid[y * params.width + x];
}

@fragment
fn fs_flipped(in: VertexOutput) -> @location(0) vec4<f32> {
    // varyings are interpolated at pixel centers: never exactly 0.0 or 1.0
    let dims = textureDimensions(src);
    let x = u32(in.uv.x * f32(dims.x));
    let y = u32((1.0 - in.uv.y) * f32(dims.y));
    return textureLoad(src, vec2<u32>(x, y), 0);
}

@fragment
fn fs_filtered(in: VertexOutput) -> @location(0) vec4<f32> {
    return textureSample(src, src_sampler, in.uv + vec2<f32>(0.01, 0.0));
}
