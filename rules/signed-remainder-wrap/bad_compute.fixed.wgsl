// Wrapping neighbour lookups in compute shaders: `%` keeps the sign, so
// the pixel left of column 0 is -1, not the last column.
struct Params {
    size: vec2<i32>,
    scroll: vec2<i32>,
}

@group(0) @binding(0) var input: texture_2d<f32>;
@group(0) @binding(1) var output: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(2) var<uniform> params: Params;

@compute @workgroup_size(8, 8)
fn blur(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(input);
    let left = (((i32(gid.x) - 1) % i32(dims.x)) + i32(dims.x)) % i32(dims.x); //~ signed-remainder-wrap
    let up = (((i32(gid.y) - 1) % i32(dims.y)) + i32(dims.y)) % i32(dims.y); //~ signed-remainder-wrap
    let c = textureLoad(input, vec2<i32>(left, up), 0);
    textureStore(output, vec2<i32>(gid.xy), c);
}

@compute @workgroup_size(8, 8)
fn life(@builtin(global_invocation_id) gid: vec3<u32>) {
    let coord = vec2<i32>(gid.xy);
    var alive = 0.0;
    for (var dy = -1; dy <= 1; dy++) {
        for (var dx = -1; dx <= 1; dx++) {
            let offset = vec2<i32>(dx, dy);
            let n = (((coord + offset) % params.size) + params.size) % params.size; //~ signed-remainder-wrap
            alive += textureLoad(input, n, 0).r;
        }
    }
    textureStore(output, coord, vec4<f32>(alive / 9.0));
}

@compute @workgroup_size(8, 8)
fn scroll(@builtin(global_invocation_id) gid: vec3<u32>) {
    let tex_size = vec2<i32>(textureDimensions(input));
    let p = (((vec2<i32>(gid.xy) - params.scroll) % tex_size) + tex_size) % tex_size; //~ signed-remainder-wrap
    textureStore(output, vec2<i32>(gid.xy), textureLoad(input, p, 0));
}

@compute @workgroup_size(64)
fn shift(@builtin(global_invocation_id) gid: vec3<u32>) {
    let width = i32(textureDimensions(input).x);
    var x = i32(gid.x);
    x -= 3;
    x = ((x % width) + width) % width; //~ signed-remainder-wrap
    textureStore(output, vec2<i32>(x, 0), textureLoad(input, vec2<i32>(x, 0), 0));
}
