// A post-processing pass and a compute pass with the classic shader slips.
@group(0) @binding(0) var screen: texture_2d<f32>;
@group(0) @binding(1) var output: texture_storage_2d<rgba8unorm, write>;

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@fragment
fn fragment(in: VertexOutput) -> @location(0) vec4<f32> {
    // `@builtin(position)` is already at pixel centers in a fragment shader.
    let texel = in.clip_position.xy + 0.5;
    let dims = vec2<f32>(textureDimensions(screen));
    let pixel = vec2<i32>(round(in.clip_position.xy));
    return textureLoad(screen, pixel, 0) * (texel.x / dims.x);
}

@compute @workgroup_size(8, 8)
fn gradient(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    if (gid.x >= dims.x || gid.y >= dims.y) {
        return;
    }
    let uv = vec2<f32>(gid.xy) / vec2<f32>(dims);
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}
