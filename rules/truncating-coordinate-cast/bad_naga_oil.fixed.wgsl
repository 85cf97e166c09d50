// An infinite ground grid in the naga_oil dialect: the cell under a world
// position on the XZ plane.
#define_import_path my_app::ground_grid

struct Grid {
    origin: vec2<f32>,
    cell_size: f32,
    line_width: f32,
}

@group(2) @binding(0) var<uniform> grid: Grid;

struct VertexOutput {
    @builtin(position) position: vec4<f32>,
    @location(0) world_position: vec4<f32>,
}

@fragment
fn fragment(in: VertexOutput) -> @location(0) vec4<f32> {
    let cell = vec2<i32>(floor((in.world_position.xz - grid.origin) / grid.cell_size)); //~ truncating-coordinate-cast
#ifdef CHECKER_MAJOR
    let major = (cell / 10) & vec2<i32>(1);
#else
    let major = cell & vec2<i32>(1);
#endif
    return vec4<f32>(vec3<f32>(f32(major.x ^ major.y)), 1.0);
}
