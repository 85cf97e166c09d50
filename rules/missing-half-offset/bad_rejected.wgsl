// Shaders naga 30 rejects, still linted: reads of atomics without
// `atomicLoad` (older naga accepted them), and a helper whose return type
// does not match (a validation error elsewhere in the file).
@group(0) @binding(0) var tex_color: texture_2d<f32>;
@group(0) @binding(1) var<storage, read_write> histogram: array<atomic<u32>, 64>;
@group(0) @binding(2) var output: texture_storage_2d<rgba8unorm, write>;

var<workgroup> histogram_shared: array<atomic<u32>, 64>;

fn bin_of(uv: vec2<f32>) -> u32 {
    return u32(saturate(uv.x) * 63.0);
}

@compute @workgroup_size(16, 16, 1)
fn compute_histogram(
    @builtin(global_invocation_id) global_invocation_id: vec3<u32>,
    @builtin(local_invocation_index) local_invocation_index: u32
) {
    let dim = vec2<u32>(textureDimensions(tex_color));
    let uv = vec2<f32>(global_invocation_id.xy) / vec2<f32>(dim); //~ missing-half-offset
    atomicAdd(&histogram_shared[bin_of(uv)], 1u);
    workgroupBarrier();
    atomicAdd(&histogram[local_invocation_index], histogram_shared[local_invocation_index]);
}

@compute @workgroup_size(1, 1, 1)
fn compute_average(@builtin(local_invocation_index) local_index: u32) {
    var sum = 0u;
    for (var i = 1u; i < 64u; i += 1u) {
        let count = histogram_shared[i] - histogram_shared[i - 1u];
        sum += count;
    }
}

fn luminance(c: vec3<f32>) -> f32 {
    return c;
}

@compute @workgroup_size(8, 8)
fn grade(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    let uv = vec2<f32>(gid.xy) / vec2<f32>(dims); //~ missing-half-offset
    let l = luminance(textureLoad(tex_color, vec2<i32>(gid.xy), 0).rgb);
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, l, 1.0));
}
