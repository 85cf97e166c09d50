// Look-alikes: floored world positions, fragment and invocation positions
// (never negative), integer division, tile counts, `abs` and a clamp at 0.
const TILE_SIZE: f32 = 16.0;

struct Lights {
    tile_size: f32,
    tiles_per_row: u32,
}

@group(0) @binding(0) var<uniform> lights: Lights;
@group(0) @binding(1) var tiles: texture_2d<u32>;
@group(0) @binding(2) var<storage, read_write> counts: array<atomic<u32>>;
@group(0) @binding(3) var<storage, read> world_points: array<vec2<f32>>;

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) world_position: vec3<f32>,
}

@fragment
fn fs_floor(in: VertexOutput) -> @location(0) vec4<f32> {
    let tile = vec2<i32>(floor(in.world_position.xy / TILE_SIZE));
    return vec4<f32>(textureLoad(tiles, tile, 0)) / 255.0;
}

@fragment
fn fs_light_tile(in: VertexOutput) -> @location(0) vec4<f32> {
    // forward+ light culling: the screen tile under the fragment
    let tile = vec2<i32>(in.clip_position.xy / lights.tile_size);
    let i = u32(tile.y) * lights.tiles_per_row + u32(tile.x);
    return vec4<f32>(f32(atomicLoad(&counts[i])) / 16.0);
}

@compute @workgroup_size(8, 8)
fn cs_invocation_tile(@builtin(global_invocation_id) gid: vec3<u32>) {
    let tile = vec2<i32>(vec2<f32>(gid.xy) / TILE_SIZE);
    let coarse = i32(gid.x) / 16;
    atomicAdd(&counts[u32(tile.x + coarse)], 1u);
}

@compute @workgroup_size(1)
fn cs_tile_count() {
    let dims = textureDimensions(tiles);
    let tiles_x = i32(ceil(f32(dims.x) / TILE_SIZE));
    let tiles_y = i32(f32(dims.y) / TILE_SIZE);
    atomicStore(&counts[0], u32(tiles_x * tiles_y));
}

@compute @workgroup_size(64)
fn cs_ring(@builtin(global_invocation_id) gid: vec3<u32>) {
    let world_pos = world_points[gid.x];
    // distance rings around the origin are symmetric: truncation is intended
    let ring = i32(abs(world_pos.x) / TILE_SIZE);
    atomicAdd(&counts[u32(ring)], 1u);
}

@compute @workgroup_size(64)
fn cs_clamped(@builtin(global_invocation_id) gid: vec3<u32>) {
    let world_pos = world_points[gid.x];
    let tile = max(vec2<i32>(world_pos / TILE_SIZE), vec2<i32>(0));
    atomicAdd(&counts[u32(tile.x)], 1u);
}
