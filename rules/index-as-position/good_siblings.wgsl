// Look-alikes: a position offset to the pixel center in one branch and
// used for integer addressing or as a neighbour offset in the other.
struct Params { mode: u32, origin: vec2<f32> }
@group(0) @binding(0) var out_tex: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(1) var src_tex: texture_2d<f32>;
@group(0) @binding(2) var<uniform> params: Params;

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let xy = vec2<f32>(gid.xy);
    var c: vec4<f32>;
    if params.mode == 0u {
        c = vec4<f32>(distance(xy + 0.5, params.origin));
    } else if params.mode == 1u {
        c = textureLoad(src_tex, vec2<i32>(xy), 0);
    } else {
        c = textureLoad(src_tex, vec2<i32>(xy - 1.0), 0);
    }
    textureStore(out_tex, vec2<i32>(gid.xy), c);
}
