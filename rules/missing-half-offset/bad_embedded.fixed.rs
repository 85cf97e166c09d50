// WGSL written inline in Rust, passed to wgpu.
use std::borrow::Cow;

const GRADIENT_SHADER: &str = r#"
@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    if (gid.x >= dims.x || gid.y >= dims.y) {
        return;
    }
    let uv = (vec2<f32>(gid.xy) + 0.5) / vec2<f32>(dims); //~ missing-half-offset
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}
"#;

pub fn pipeline(device: &wgpu::Device) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("gradient"),
        source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(GRADIENT_SHADER)),
    })
}
