// Tile and workgroup indices, cast-first divisions and integer
// downsampling stay silent.
struct Params {
    resolution: vec2<u32>,
    tile_size: u32,
}

@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(1) var<uniform> params: Params;
@group(0) @binding(2) var input: texture_2d<f32>;

@compute @workgroup_size(8, 8)
fn cast_first(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    let uv = (vec2<f32>(gid.xy) + 0.5) / vec2<f32>(dims);
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}

@compute @workgroup_size(8, 8)
fn tiles(@builtin(global_invocation_id) gid: vec3<u32>) {
    let tile = gid.xy / params.tile_size;
    let shade = f32(tile.x + tile.y) * 0.1;
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(shade));
}

@compute @workgroup_size(8, 8)
fn downsample(@builtin(global_invocation_id) gid: vec3<u32>) {
    let src = gid.xy * 2u;
    let c = textureLoad(input, vec2<i32>(src), 0);
    let half_res = params.resolution / 2u;
    let aspect = f32(half_res.x) / f32(half_res.y);
    textureStore(output, vec2<i32>(gid.xy), c * aspect);
}

@compute @workgroup_size(64)
fn flat_index(@builtin(global_invocation_id) gid: vec3<u32>) {
    let width = params.resolution.x;
    let x = gid.x % width;
    let y = gid.x / width;
    textureStore(output, vec2<i32>(i32(x), i32(y)), vec4<f32>(f32(y)));
}

@compute @workgroup_size(8, 8)
fn checker(@builtin(global_invocation_id) gid: vec3<u32>) {
    let cell = f32((gid.x / 8u + gid.y / 8u) & 1u);
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(cell));
}

@compute @workgroup_size(8, 8)
fn workgroup_count(@builtin(workgroup_id) wid: vec3<u32>, @builtin(num_workgroups) n: vec3<u32>) {
    let progress = f32(wid.x) / f32(n.x);
    let groups = f32((params.resolution.x + 7u) / 8u);
    textureStore(output, vec2<i32>(wid.xy), vec4<f32>(progress, groups, 0.0, 1.0));
}
