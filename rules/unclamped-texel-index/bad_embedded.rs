// halfpixel-test: unsafe-fixes
// A picking shader written inline in Rust, passed to wgpu.
use std::borrow::Cow;

const PICK_SHADER: &str = r#"
struct Picker {
    cursor_uv: vec2<f32>,
}

@group(0) @binding(0) var<uniform> picker: Picker;
@group(0) @binding(1) var ids: texture_2d<u32>;
@group(0) @binding(2) var<storage, read_write> picked: array<u32>;

@compute @workgroup_size(1)
fn pick() {
    let dims = textureDimensions(ids);
    let x = u32(picker.cursor_uv.x * f32(dims.x)); //~ unclamped-texel-index
    picked[0] = textureLoad(ids, vec2<u32>(x, 0u), 0).r;
}
"#;

pub fn pick(device: &wgpu::Device) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("pick"),
        source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(PICK_SHADER)),
    })
}
