// A center offset twice through a compound assignment: no fix, since
// dropping the term would leave `p;`.
@group(0) @binding(0) var dst: texture_storage_2d<rgba8unorm, write>;

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = vec2<f32>(textureDimensions(dst));
    var p = vec2<f32>(gid.xy) + 0.5;
    p += 0.5; //~ double-half-offset
    let uv = p / dims;
    textureStore(dst, gid.xy, vec4<f32>(uv, 0.0, 1.0));
}
