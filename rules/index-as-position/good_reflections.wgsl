// Look-alike: a position centered in one branch and mirrored in the other.
// `size - xy` is a reflection, not a shift: pixel i's corner mirrors to the
// far edge `size - i`, and its center to `size - i - 0.5`, so the half is
// subtracted after the flip, here in a helper.
struct Params { mode: u32, origin: vec2<f32> }
@group(0) @binding(0) var out_tex: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(1) var<uniform> params: Params;

fn mirrored_center(far_edge: vec2<f32>) -> vec2<f32> {
    return far_edge - 0.5;
}

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let size = vec2<f32>(textureDimensions(out_tex));
    let xy = vec2<f32>(gid.xy);
    var d: f32;
    if params.mode == 0u {
        d = distance(xy + 0.5, params.origin);
    } else {
        d = distance(mirrored_center(size - xy), params.origin);
    }
    textureStore(out_tex, vec2<i32>(gid.xy), vec4<f32>(d / 64.0));
}
