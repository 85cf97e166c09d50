// halfpixel-test: unsafe-fixes
// Aspect ratios divided in integers: the texture's own size (a safe fix),
// and a uniform's size known by its name (an unsafe one).
struct Params {
    resolution: vec2<u32>,
}

@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var samp: sampler;
@group(0) @binding(2) var<uniform> params: Params;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let dims = textureDimensions(src);
    let aspect = f32(dims.x) / f32(dims.y); //~ integer-division-before-cast
    let screen = f32(params.resolution.x) / f32(params.resolution.y); //~ integer-division-before-cast
    let p = (uv - 0.5) * vec2<f32>(aspect * screen, 1.0);
    return textureSample(src, samp, p + 0.5);
}
