// halfpixel-test: unsafe-fixes
// A tile-map shader written inline in Rust, passed to wgpu.
use std::borrow::Cow;

const TILEMAP_SHADER: &str = r#"
const TILE_SIZE: f32 = 16.0;

@group(0) @binding(0) var tiles: texture_2d<u32>;

@fragment
fn fs_tiles(@location(0) world_pos: vec2<f32>) -> @location(0) vec4<f32> {
    let tile = vec2<i32>(world_pos / TILE_SIZE); //~ truncating-coordinate-cast
    return vec4<f32>(textureLoad(tiles, tile, 0)) / 255.0;
}
"#;

pub fn tilemap(device: &wgpu::Device) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("tilemap"),
        source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(TILEMAP_SHADER)),
    })
}
