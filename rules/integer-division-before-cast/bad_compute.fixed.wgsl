// halfpixel-test: unsafe-fixes
// Integer division before the conversion: the quotient is 0 for every
// pixel but the last.
struct Params {
    resolution: vec2<u32>,
    size: vec2<i32>,
}

@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(1) var<uniform> params: Params;

@compute @workgroup_size(8, 8)
fn gradient(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    let u = (f32(gid.x) + 0.5) / f32(dims.x); //~ integer-division-before-cast
    let v = (f32(gid.y) + 0.5) / f32(dims.y); //~ integer-division-before-cast
    let uv = (vec2<f32>(gid.xy) + 0.5) / vec2<f32>(dims); //~ integer-division-before-cast
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(u, v, uv));
}

@compute @workgroup_size(16, 16)
fn ndc(@builtin(global_invocation_id) id: vec3<u32>) {
    let x = 2.0 * (f32(id.x) + 0.5) / f32(params.resolution.x) - 1.0; //~ integer-division-before-cast
    let p = vec2<i32>(id.xy);
    let st = (vec2<f32>(p) + 0.5) / vec2<f32>(params.size); //~ integer-division-before-cast
    textureStore(output, p, vec4<f32>(x, st, 1.0));
}

@compute @workgroup_size(64)
fn row(@builtin(global_invocation_id) gid: vec3<u32>) {
    let width = textureDimensions(output).x;
    for (var x = 0u; x < width; x++) {
        let t = (f32(x) + 0.5) / f32(width); //~ integer-division-before-cast
        textureStore(output, vec2<i32>(i32(x), i32(gid.y)), vec4<f32>(t));
    }
}
