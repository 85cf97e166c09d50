// A tile renderer, four pixels per invocation at `xy.x + f32(i)`: the
// image command samples at the pixel centers (`+ 0.5`), the gradients and
// the blurred rectangle evaluate their transforms at the pixel's corner.
const PIXELS_PER_THREAD = 4u;

struct Cmd { line_x: f32, line_y: f32, line_c: f32, matrx: vec4<f32>, xlat: vec2<f32>, radius: f32 }

@group(0) @binding(0) var<storage> ptcl: array<u32>;
@group(0) @binding(1) var<storage> cmds: array<Cmd>;
@group(0) @binding(2) var output: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(3) var gradients: texture_2d<f32>;
@group(0) @binding(4) var image_atlas: texture_2d<f32>;

@compute @workgroup_size(4, 16)
fn main(@builtin(global_invocation_id) global_id: vec3<u32>) {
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
                let d = cmd.line_x * xy.x + cmd.line_y * xy.y + cmd.line_c; //~ index-as-position
                for (var i = 0u; i < PIXELS_PER_THREAD; i += 1u) {
                    let my_d = d + cmd.line_x * f32(i);
                    let x = i32(round(fract(my_d) * 511.0));
                    rgba[i] = textureLoad(gradients, vec2(x, 0), 0);
                }
            }
            case 2u: {
                for (var i = 0u; i < PIXELS_PER_THREAD; i += 1u) {
                    let my_xy = vec2(xy.x + f32(i), xy.y); //~ index-as-position
                    let local_xy = cmd.matrx.xy * my_xy.x + cmd.matrx.zw * my_xy.y + cmd.xlat;
                    let t = length(local_xy) / cmd.radius;
                    let x = i32(round(fract(t) * 511.0));
                    rgba[i] = textureLoad(gradients, vec2(x, 1), 0);
                }
            }
            case 3u: {
                for (var i = 0u; i < PIXELS_PER_THREAD; i += 1u) {
                    let my_xy = vec2(xy.x + f32(i), xy.y); //~ index-as-position
                    let local_xy = cmd.matrx.xy * my_xy.x + cmd.matrx.zw * my_xy.y + cmd.xlat;
                    let d = length(max(abs(local_xy) - vec2(cmd.radius), vec2(0.0)));
                    rgba[i] = vec4(clamp(1.0 - d, 0.0, 1.0));
                }
            }
            case 4u: {
                for (var i = 0u; i < PIXELS_PER_THREAD; i += 1u) {
                    // Use pixel centers (+0.5) rather than pixel corners for correct sampling
                    let my_xy = vec2(xy.x + f32(i) + 0.5, xy.y + 0.5);
                    let atlas_uv = cmd.matrx.xy * my_xy.x + cmd.matrx.zw * my_xy.y + cmd.xlat;
                    rgba[i] = textureLoad(image_atlas, vec2<i32>(atlas_uv), 0);
                }
            }
            default: {}
        }
        cmd_ix += 3u;
    }
    for (var i = 0u; i < PIXELS_PER_THREAD; i += 1u) {
        let coords = vec2<i32>(i32(global_id.x * PIXELS_PER_THREAD + i), i32(global_id.y));
        textureStore(output, coords, rgba[i]);
    }
}
