//! Names that say what a value is: extents, pixel indices, normalized
//! coordinates, tile sizes, constructors and conversions.

use super::*;
pub(super) use crate::model::last_segment;

pub(super) fn is_splat(name: &str) -> bool {
    name.ends_with("splat")
}

pub fn is_vector_constructor(name: &str) -> bool {
    let last = last_segment(name);
    matches!(
        name,
        "vec2"
            | "vec3"
            | "vec4"
            | "dvec2"
            | "dvec3"
            | "uvec2"
            | "ivec2"
            | "Vec2::new"
            | "Vec3::new"
            | "DVec2::new"
            | "DVec3::new"
            | "UVec2::new"
            | "IVec2::new"
    ) || (last == "new" && (name.starts_with("Vec") || name.starts_with("DVec")))
}

/// `x`/`0` → X, `y`/`1` → Y, `xy` → Any.
pub fn component_axis(comp: &str) -> Option<Axis> {
    match comp {
        "x" | "0" | "r" => Some(Axis::X),
        "y" | "1" | "g" => Some(Axis::Y),
        "xy" => Some(Axis::Any),
        _ => None,
    }
}

/// Splits `image_width`, `imageWidth`, `IMAGE_WIDTH` into lowercase words.
pub fn words(name: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut prev_lower = false;
    for c in name.trim_start_matches("r#").chars() {
        if c == '_' || !c.is_alphanumeric() {
            if !cur.is_empty() {
                out.push(std::mem::take(&mut cur));
            }
            prev_lower = false;
            continue;
        }
        if c.is_uppercase() && prev_lower && !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
        prev_lower = c.is_lowercase() || c.is_ascii_digit();
        cur.extend(c.to_lowercase());
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// Words that say "this is a pixel extent", and the axis they name.
pub(super) fn extent_word_axis(word: &str) -> Option<Axis> {
    match word {
        // `nwidth`/`nheight`: image's `resize(image, nwidth, nheight, …)`.
        "width" | "w" | "nx" | "xres" | "nwidth" => Some(Axis::X),
        "height" | "h" | "ny" | "yres" | "nheight" => Some(Axis::Y),
        "size" | "dims" | "dimensions" | "dim" | "resolution" | "res" | "extent" => Some(Axis::Any),
        _ => None,
    }
}

/// Prefix words that make a width or size something other than the extent
/// of a pixel grid being indexed (a tile's width, a glyph's size, a brush).
pub(super) const NOT_GRID: &[&str] = &[
    "tile",
    "cell",
    "block",
    "chunk",
    "char",
    "glyph",
    "font",
    "line",
    "stroke",
    "border",
    "brush",
    "kernel",
    "cursor",
    "icon",
    "button",
    "item",
    "step",
    "stride",
    "pixel",
    "texel",
    "sample",
    "samples",
    "batch",
    "group",
    "workgroup",
    "wg",
    "buffer",
    "bytes",
    "byte",
    "row",
    "col",
    "column",
    "page",
    "word",
    "bit",
    "bits",
    "vec",
    "vector",
    "half",
    "max",
    "min",
    "sprite",
    "box",
    "rect",
    "radius",
    "filter",
    "blur",
    "window",
    "patch",
    "quad",
    "bin",
    "bucket",
    "key",
    "hash",
    "table",
    "list",
    "array",
    "slice",
    "len",
    "num",
    "count",
    "total",
    "padding",
    "pad",
    "margin",
    "gap",
    "spacing",
    "offset",
    "thickness",
    "point",
    "dot",
    "marker",
    "arrow",
    "tab",
    "scroll",
    "bar",
    "handle",
    "knob",
    "wave",
    "shadow",
    "outline",
    "mesh",
    "atlas",
    "inner",
    "outer",
    "world",
    "unit",
    "block",
    "cluster",
    "probe",
    "light",
    "shape",
    "node",
    "region",
    "mip",
];

/// The axis of a name that says it is a pixel extent: `width`, `w`,
/// `image_width`, `screen_size`, `dims`, `nx`; `None` otherwise.
pub fn extent_name_axis(name: &str) -> Option<Axis> {
    let mut ws = words(name);
    // `width_out`, `height_src`: the grid named after the extent.
    if ws.len() > 1 && matches!(ws[ws.len() - 1].as_str(), "out" | "in" | "src" | "dst") {
        ws.pop();
    }
    let last = ws.last()?;
    let axis = extent_word_axis(last)?;
    if ws[..ws.len() - 1]
        .iter()
        .any(|w| NOT_GRID.contains(&w.as_str()))
    {
        return None;
    }
    // A lone `w`/`h` is an extent; `new_w`, `scaled_h` too; but `xw`-style
    // fragments are not words.
    Some(axis)
}

/// The axis a variable's name suggests (`x`, `px`, `col` → X).
pub fn name_axis(name: &str) -> Axis {
    let ws = words(name);
    match ws.last().map(|s| s.as_str()) {
        Some(
            "x" | "px" | "ix" | "i" | "col" | "column" | "u" | "tx" | "sx" | "dx" | "cx" | "gx",
        ) => Axis::X,
        Some("y" | "py" | "iy" | "j" | "row" | "v" | "ty" | "sy" | "dy" | "cy" | "gy") => Axis::Y,
        _ => Axis::Any,
    }
}

/// Integer parameter names that are pixel coordinates.
pub fn is_pixel_index_name(name: &str) -> bool {
    let ws = words(name);
    let Some(last) = ws.last() else { return false };
    matches!(
        last.as_str(),
        "x" | "y"
            | "px"
            | "py"
            | "ix"
            | "iy"
            | "col"
            | "row"
            | "column"
            | "i"
            | "j"
            | "tx"
            | "ty"
            | "xi"
            | "yi"
    ) && !ws.iter().any(|w| {
        NOT_GRID.contains(&w.as_str())
            && w != "pixel"
            && w != "texel"
            && w != "col"
            && w != "row"
            && w != "column"
    })
}

/// Integer vector parameter names that are pixel coordinates.
pub fn is_pixel_vector_name(name: &str) -> bool {
    let ws = words(name);
    ws.iter().any(|w| {
        matches!(
            w.as_str(),
            "pixel"
                | "texel"
                | "coord"
                | "coords"
                | "pos"
                | "position"
                | "xy"
                | "p"
                | "id"
                | "gid"
                | "idx"
                | "index"
        )
    })
}

pub(super) fn same_last_word(a: &str, b: &str) -> bool {
    let wa = words(a.rsplit(['.', ':']).next().unwrap_or(a));
    let wb = words(b.rsplit(['.', ':']).next().unwrap_or(b));
    match (wa.last(), wb.last()) {
        (Some(x), Some(y)) => x == y || extent_word_axis(x) == extent_word_axis(y),
        _ => false,
    }
}
