// halfpixel-test: unsafe-fixes
// A compute pass that bins world-space points into chunks and voxels.
const CHUNK_SIZE: f32 = 32.0;

@group(0) @binding(0) var<storage, read> world_points: array<vec3<f32>>;
@group(0) @binding(1) var<storage, read_write> chunk_ids: array<i32>;

@compute @workgroup_size(64)
fn bin_chunks(@builtin(global_invocation_id) gid: vec3<u32>) {
    let world = world_points[gid.x];
    let chunk_x = i32(world.x / CHUNK_SIZE); //~ truncating-coordinate-cast
    let chunk_z = i32(world.z / CHUNK_SIZE); //~ truncating-coordinate-cast
    chunk_ids[gid.x] = chunk_z * 1024 + chunk_x;
}
