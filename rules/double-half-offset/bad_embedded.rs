// A fragment shader written inline in Rust, passed to wgpu.
use std::borrow::Cow;

const POST_SHADER: &str = r#"
@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var samp: sampler;

@fragment
fn fs_main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let size = vec2<f32>(textureDimensions(src));
    let uv = (position.xy + 0.5) / size; //~ double-half-offset
    return textureSample(src, samp, uv);
}
"#;

pub fn post(device: &wgpu::Device) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("post"),
        source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(POST_SHADER)),
    })
}
