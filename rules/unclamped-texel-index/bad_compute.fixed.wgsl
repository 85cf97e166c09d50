// halfpixel-test: unsafe-fixes
// Point lookups from UVs that can be exactly 1.0: particles splatted into a
// texture, a grid of samples in a storage buffer, and a helper that takes
// any UV.
@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var dst: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(2) var<storage, read> grid: array<f32>;
@group(0) @binding(3) var<storage, read_write> heights: array<f32>;

struct Particle {
    uv: vec2<f32>,
    color: vec4<f32>,
}

@group(0) @binding(4) var<storage, read> particles: array<Particle>;
@group(0) @binding(5) var<storage, read_write> colors: array<vec4<f32>>;

struct Params {
    width: u32,
    height: u32,
    size: vec2<u32>,
}

@group(0) @binding(6) var<uniform> params: Params;

@compute @workgroup_size(64)
fn cs_splat(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(dst);
    let uv = particles[gid.x].uv;
    textureStore(dst, min(vec2<i32>(uv * vec2<f32>(dims)), vec2<i32>(dims) - 1), particles[gid.x].color); //~ unclamped-texel-index
}

@compute @workgroup_size(64)
fn cs_height(@builtin(global_invocation_id) gid: vec3<u32>) {
    let p = particles[gid.x];
    let x = min(u32(p.uv.x * f32(params.width)), u32(params.width) - 1); //~ unclamped-texel-index
    let y = min(u32(p.uv.y * f32(params.height)), u32(params.height) - 1); //~ unclamped-texel-index
    heights[gid.x] = grid[y * params.width + x];
}

fn load_nearest(uv: vec2<f32>) -> vec4<f32> {
    return textureLoad(src, min(vec2<u32>(uv * vec2<f32>(params.size)), vec2<u32>(params.size) - 1), 0); //~ unclamped-texel-index
}

@compute @workgroup_size(64)
fn cs_gather(@builtin(global_invocation_id) gid: vec3<u32>) {
    colors[gid.x] = load_nearest(particles[gid.x].uv);
}
