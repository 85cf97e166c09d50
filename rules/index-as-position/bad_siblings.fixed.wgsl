// One position built from the invocation id, offset to the pixel center in
// one branch and used as the pixel's corner in another.
struct Params { mode: u32, origin: vec2<f32>, dir: vec2<f32>, xform: mat2x2<f32> }
@group(0) @binding(0) var out_tex: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(1) var<uniform> params: Params;

@compute @workgroup_size(8, 8)
fn gradient(@builtin(global_invocation_id) gid: vec3<u32>) {
    let xy = vec2<f32>(f32(gid.x * 4u), f32(gid.y));
    var t: f32;
    if params.mode == 0u {
        t = length(xy + 0.5 - params.origin);
    } else {
        t = dot(xy - params.origin, params.dir); //~ index-as-position
    }
    textureStore(out_tex, vec2<i32>(i32(gid.x * 4u), i32(gid.y)), vec4<f32>(t, 0.0, 0.0, 1.0));
}

@compute @workgroup_size(8, 8)
fn warped(@builtin(global_invocation_id) gid: vec3<u32>) {
    let p = vec2<f32>(gid.xy);
    var q: vec2<f32>;
    switch params.mode {
        case 0u: {
            q = p + 0.5;
        }
        default: {
            q = params.xform * p; //~ index-as-position
        }
    }
    textureStore(out_tex, vec2<i32>(gid.xy), vec4<f32>(q, 0.0, 1.0));
}
