// halfpixel-test: unsafe-fixes
// A compute shader written inline in Rust, passed to wgpu.
use std::borrow::Cow;

const RAMP_SHADER: &str = r#"
@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(output);
    let t = (f32(gid.x) + 0.5) / f32(dims.x); //~ corner-aligned-extent
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(t, t, t, 1.0));
}
"#;

pub fn ramp(device: &wgpu::Device) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("ramp"),
        source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(RAMP_SHADER)),
    })
}
