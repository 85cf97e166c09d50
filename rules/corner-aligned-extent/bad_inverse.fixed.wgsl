// halfpixel-test: unsafe-fixes
// A texture coordinate scaled by the texture's size minus one to load a
// texel: texel centers land on 0 and 1, the edge texels are half as wide.
@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var samp: sampler;
@group(0) @binding(2) var dst: texture_storage_2d<rgba8unorm, write>;

struct VsOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    let dims = textureDimensions(src);
    let filtered = textureSample(src, samp, in.uv);
    let texel = vec2<i32>(in.uv * vec2<f32>(dims - 1u)); //~ corner-aligned-extent
    let exact = textureLoad(src, texel, 0);
    return mix(filtered, exact, 0.5);
}

@compute @workgroup_size(8, 8)
fn downsample(@builtin(global_invocation_id) gid: vec3<u32>) {
    let out_dims = textureDimensions(dst);
    let src_dims = textureDimensions(src);
    let uv = (vec2<f32>(gid.xy) + 0.5) / vec2<f32>(out_dims);
    let p = vec2<u32>(uv * vec2<f32>(src_dims - 1u)); //~ corner-aligned-extent
    textureStore(dst, vec2<i32>(gid.xy), textureLoad(src, p, 0));
}
