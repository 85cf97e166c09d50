// A compute pass that bins world-space points into chunks and voxels.
const CHUNK_SIZE: f32 = 32.0;
const VOXEL_SIZE: f32 = 0.25;

@group(0) @binding(0) var<storage, read> world_points: array<vec3<f32>>;
@group(0) @binding(1) var<storage, read_write> chunk_ids: array<i32>;
@group(0) @binding(2) var<storage, read_write> voxels: array<vec3<i32>>;

@compute @workgroup_size(64)
fn bin_chunks(@builtin(global_invocation_id) gid: vec3<u32>) {
    let world = world_points[gid.x];
    let chunk_x = i32(world.x / CHUNK_SIZE); //~ truncating-coordinate-cast
    let chunk_z = i32(world.z / CHUNK_SIZE); //~ truncating-coordinate-cast
    chunk_ids[gid.x] = chunk_z * 1024 + chunk_x;
}

@compute @workgroup_size(64)
fn voxelize(@builtin(global_invocation_id) gid: vec3<u32>) {
    let world_pos = world_points[gid.x];
    voxels[gid.x] = vec3<i32>(world_pos / VOXEL_SIZE); //~ truncating-coordinate-cast
}
