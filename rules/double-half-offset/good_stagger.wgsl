// Staggers in a compute shader: odd rows shift x by half a cell.
@group(0) @binding(0) var dst: texture_storage_2d<rgba8unorm, write>;

// `select` is how WGSL writes a branch.
@compute @workgroup_size(8, 8)
fn hex_select(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = vec2<f32>(textureDimensions(dst));
    let c = f32(gid.x) + 0.5;
    let cx = select(c, c + 0.5, (gid.y & 1u) == 1u);
    let cy = f32(gid.y) + 0.5;
    textureStore(dst, gid.xy, vec4<f32>(cx / dims.x, cy / dims.y, 0.0, 1.0));
}

// A component shifted on one branch.
@compute @workgroup_size(8, 8)
fn hex_component(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = vec2<f32>(textureDimensions(dst));
    var p = vec2<f32>(gid.xy) + 0.5;
    if (gid.y & 1u) == 1u {
        p.x += 0.5;
    }
    let uv = p / dims;
    textureStore(dst, gid.xy, vec4<f32>(uv, 0.0, 1.0));
}
