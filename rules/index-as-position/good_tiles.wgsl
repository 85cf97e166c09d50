// Look-alikes: tile renderers whose commands all evaluate at the pixel
// centers, or whose other commands address pixels (integer loads, a
// neighbour, the pixel to write), or use the corner on the same path as
// the center, one after the other.
const PIXELS_PER_THREAD = 4u;

struct Cmd { line_x: f32, line_y: f32, line_c: f32, matrx: vec4<f32>, xlat: vec2<f32> }

@group(0) @binding(0) var<storage> ptcl: array<u32>;
@group(0) @binding(1) var<storage> cmds: array<Cmd>;
@group(0) @binding(2) var output: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(3) var gradients: texture_2d<f32>;
@group(0) @binding(4) var image_atlas: texture_2d<f32>;

@compute @workgroup_size(4, 16)
fn centers(@builtin(global_invocation_id) global_id: vec3<u32>) {
    let xy = vec2(f32(global_id.x * PIXELS_PER_THREAD), f32(global_id.y));
    var rgba: array<vec4<f32>, PIXELS_PER_THREAD>;
    var cmd_ix = 0u;
    while true {
        let tag = ptcl[cmd_ix];
        if tag == 0u {
            break;
        }
        let cmd = cmds[cmd_ix];
        switch tag {
            case 1u: {
                let d = cmd.line_x * (xy.x + 0.5) + cmd.line_y * (xy.y + 0.5) + cmd.line_c;
                for (var i = 0u; i < PIXELS_PER_THREAD; i += 1u) {
                    let x = i32(round(fract(d + cmd.line_x * f32(i)) * 511.0));
                    rgba[i] = textureLoad(gradients, vec2(x, 0), 0);
                }
            }
            case 2u: {
                for (var i = 0u; i < PIXELS_PER_THREAD; i += 1u) {
                    let my_xy = vec2(xy.x + f32(i) + 0.5, xy.y + 0.5);
                    let local_xy = cmd.matrx.xy * my_xy.x + cmd.matrx.zw * my_xy.y + cmd.xlat;
                    rgba[i] = textureLoad(image_atlas, vec2<i32>(local_xy), 0);
                }
            }
            default: {}
        }
        cmd_ix += 3u;
    }
    for (var i = 0u; i < PIXELS_PER_THREAD; i += 1u) {
        textureStore(output, vec2<i32>(i32(global_id.x * PIXELS_PER_THREAD + i), i32(global_id.y)), rgba[i]);
    }
}

@compute @workgroup_size(4, 16)
fn addressing(@builtin(global_invocation_id) global_id: vec3<u32>) {
    let xy = vec2(f32(global_id.x * PIXELS_PER_THREAD), f32(global_id.y));
    var rgba: array<vec4<f32>, PIXELS_PER_THREAD>;
    var cmd_ix = 0u;
    while true {
        let tag = ptcl[cmd_ix];
        if tag == 0u {
            break;
        }
        let cmd = cmds[cmd_ix];
        switch tag {
            case 1u: {
                for (var i = 0u; i < PIXELS_PER_THREAD; i += 1u) {
                    let my_xy = vec2(xy.x + f32(i), xy.y);
                    rgba[i] = textureLoad(image_atlas, vec2<i32>(my_xy), 0);
                }
            }
            case 2u: {
                for (var i = 0u; i < PIXELS_PER_THREAD; i += 1u) {
                    let left = vec2(xy.x + f32(i) - 1.0, xy.y);
                    rgba[i] = textureLoad(image_atlas, vec2<i32>(left), 0);
                }
            }
            case 3u: {
                for (var i = 0u; i < PIXELS_PER_THREAD; i += 1u) {
                    let my_xy = vec2(xy.x + f32(i) + 0.5, xy.y + 0.5);
                    let atlas_uv = cmd.matrx.xy * my_xy.x + cmd.matrx.zw * my_xy.y + cmd.xlat;
                    let edge = cmd.line_x * (xy.x + f32(i)) + cmd.line_c;
                    rgba[i] = textureLoad(image_atlas, vec2<i32>(atlas_uv), 0) * clamp(edge, 0.0, 1.0);
                }
            }
            default: {}
        }
        cmd_ix += 3u;
    }
    for (var i = 0u; i < PIXELS_PER_THREAD; i += 1u) {
        textureStore(output, vec2<i32>(i32(global_id.x * PIXELS_PER_THREAD + i), i32(global_id.y)), rgba[i]);
    }
}
