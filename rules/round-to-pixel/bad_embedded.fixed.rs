// A blit shader written inline in Rust, passed to wgpu.
use std::borrow::Cow;

const BLIT_SHADER: &str = r#"
@group(0) @binding(0) var src: texture_2d<f32>;

@fragment
fn fs_blit(@builtin(position) frag_coord: vec4<f32>) -> @location(0) vec4<f32> {
    return textureLoad(src, vec2<i32>(floor(frag_coord.xy)), 0); //~ round-to-pixel
}
"#;

pub fn blit(device: &wgpu::Device) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("blit"),
        source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(BLIT_SHADER)),
    })
}
