//! The only place names count: a weak prior that tips an undecided case
//! (a counter over its own loop bound) towards a pixel index. No finding
//! rests on a name alone, and one whose extent is tied to its index by
//! nothing but a name gets no safe fix (`tests/renamed.rs` measures how
//! much the findings lean on names).

/// The words of an identifier: `dst_x` → `dst`, `x`; `imageWidth` →
/// `image`, `width`.
fn words(name: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut prev_lower = false;
    for c in name.chars() {
        if c == '_' || c.is_ascii_digit() {
            if !cur.is_empty() {
                out.push(std::mem::take(&mut cur));
            }
            prev_lower = false;
            continue;
        }
        if c.is_uppercase() && prev_lower && !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
        prev_lower = c.is_lowercase();
        cur.extend(c.to_lowercase());
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

const INDEX_WORDS: &[&str] = &[
    "x", "y", "px", "py", "ix", "iy", "col", "column", "row", "pixel", "texel", "tx", "ty", "sx",
    "sy", "dx", "dy",
];
const EXTENT_WORDS: &[&str] = &[
    "width",
    "height",
    "w",
    "h",
    "cols",
    "columns",
    "rows",
    "dim",
    "dims",
    "dimensions",
    "res",
    "resolution",
    "nx",
    "ny",
    "size",
];

/// `x`, `dst_x`, `col`, `py`: named like a pixel coordinate.
pub fn is_pixel_index_name(name: &str) -> bool {
    words(name)
        .last()
        .is_some_and(|w| INDEX_WORDS.contains(&w.as_str()))
}

/// `width`, `dst_w`, `cols`, `image_height`: named like a pixel extent.
pub fn is_extent_name(name: &str) -> bool {
    words(name)
        .iter()
        .any(|w| EXTENT_WORDS.contains(&w.as_str()))
}

/// `u`, `v`, `uv.x`, `tex_coords`, `in.uv`: named like a texture
/// coordinate in [0, 1] (the last segment of a path counts).
pub fn is_unit_coordinate_name(name: &str) -> bool {
    let last = name.rsplit(['.', ':']).next().unwrap_or(name);
    let ws = words(last);
    let coordish =
        |w: &String| matches!(w.as_str(), "uv" | "uvs" | "texcoord" | "texcoords" | "tc");
    matches!(
        ws.last().map(String::as_str),
        Some("u" | "v" | "uv" | "tu" | "tv" | "s" | "t" | "texcoord")
    ) || ws.iter().any(coordish)
        || (ws.iter().any(|w| w == "tex" || w == "texture")
            && ws.iter().any(|w| w == "coord" || w == "coords"))
}

/// `scale`, `inv_scale`, `scale_x`, `x_ratio`: named like a scale between
/// two pixel grids, not a zoom of a size (`dpi_scale`, `scale_factor`,
/// `ui_scale`).
pub fn is_grid_scale_name(name: &str) -> bool {
    let ws = words(name);
    ws.iter().any(|w| matches!(w.as_str(), "scale" | "ratio"))
        && !ws.iter().any(|w| {
            matches!(
                w.as_str(),
                "dpi" | "ui" | "font" | "text" | "zoom" | "window" | "display" | "factor"
            )
        })
}

/// Words of an extent that belongs to one axis of an image: `width`,
/// `image_height`, `cols`. A generic `size` or `n` may count anything.
const AXIS_EXTENT_WORDS: &[&str] = &[
    "width", "height", "w", "h", "cols", "columns", "rows", "nx", "ny",
];
/// Words of a size that is not an image's: a tile, a cell, a block.
const TILE_WORDS: &[&str] = &[
    "tile", "tiles", "cell", "cells", "block", "blocks", "chunk", "glyph", "group", "bin", "bins",
    "kernel", "patch", "step", "stride",
];

/// `width`, `image_height`, `cols`: named like one axis of an image.
pub fn is_axis_extent_name(name: &str) -> bool {
    let ws = words(name);
    ws.iter().any(|w| AXIS_EXTENT_WORDS.contains(&w.as_str()))
        && !ws.iter().any(|w| TILE_WORDS.contains(&w.as_str()))
}

/// Named like an image's extent, not a tile's or a cell's (`size`,
/// `resolution`, `dst_w`; not `tile_size`).
pub fn is_image_extent_name(name: &str) -> bool {
    is_extent_name(name) && !words(name).iter().any(|w| TILE_WORDS.contains(&w.as_str()))
}

/// The axis an extent's name measures: `width`, `cols` → `x`; `height`,
/// `rows` → `y`.
pub fn axis_of_extent_name(name: &str) -> Option<&'static str> {
    let ws = words(name);
    if ws.iter().any(|w| TILE_WORDS.contains(&w.as_str())) {
        return None;
    }
    ws.iter().find_map(|w| match w.as_str() {
        "width" | "w" | "cols" | "columns" | "nx" => Some("x"),
        "height" | "h" | "rows" | "ny" => Some("y"),
        _ => None,
    })
}

/// `width`, `map_width`, `CHUNK_SIZE`, `tiles_x`: named like what a
/// coordinate wraps around, an image's side or a tile map's.
pub fn is_wrap_extent_name(name: &str) -> bool {
    is_extent_name(name) || words(name).iter().any(|w| w == "chunk")
}

/// `TILE_SIZE`, `cell_width`, `voxel_size`, `chunk`: named like the size
/// of a tile, cell or chunk.
pub fn is_cell_size_name(name: &str) -> bool {
    let last_part = name
        .rsplit(['.', ':'])
        .find(|s| !s.is_empty())
        .unwrap_or(name);
    let ws = words(last_part);
    let Some(last) = ws.last() else {
        return false;
    };
    let tileish = |w: &String| {
        matches!(
            w.as_str(),
            "tile" | "cell" | "chunk" | "grid" | "voxel" | "sector" | "block" | "region"
        )
    };
    let sizeish = matches!(
        last.as_str(),
        "size" | "width" | "height" | "w" | "h" | "dim" | "side" | "extent" | "spacing" | "pitch"
    );
    (sizeish && ws[..ws.len() - 1].iter().any(tileish)) || (ws.len() == 1 && tileish(last))
}

/// `world_x`, `pos`, `player.position`, `translation.x`: named like a
/// position in an unbounded space; not a screen, cursor or pixel position,
/// nor a size.
pub fn is_world_position_name(name: &str) -> bool {
    let ws = words(&name.replace(['.', ':'], "_"));
    let worldish = ws.iter().any(|w| {
        matches!(
            w.as_str(),
            "world" | "translation" | "pos" | "position" | "camera" | "cam" | "player" | "entity"
        )
    });
    let screenish = ws.iter().any(|w| {
        matches!(
            w.as_str(),
            "screen"
                | "window"
                | "cursor"
                | "mouse"
                | "pixel"
                | "viewport"
                | "ui"
                | "texel"
                | "size"
                | "width"
                | "height"
                | "len"
                | "count"
                | "index"
                | "idx"
        )
    });
    worldish && !screenish
}

/// `dx`, `shadow_offset`, `shift_y`: named like an offset, which points
/// either way; not a size or a count.
pub fn is_offset_name(name: &str) -> bool {
    let ws = words(&name.replace(['.', ':'], "_"));
    let offsetish = ws.iter().any(|w| {
        matches!(
            w.as_str(),
            "dx" | "dy" | "offset" | "shift" | "delta" | "displacement"
        )
    });
    let sizeish = ws.iter().any(|w| {
        matches!(
            w.as_str(),
            "size" | "width" | "height" | "len" | "length" | "count" | "index" | "idx"
        )
    });
    offsetish && !sizeish
}

/// `x, y`, `x0, y0`, `dst_x, dst_y`, `left, top`: a pair of parameters
/// named like a point's coordinates (not an offset's, `dx, dy`).
pub fn is_position_pair(a: &str, b: &str) -> bool {
    if is_offset_name(a) || is_offset_name(b) {
        return false;
    }
    let axes = |a: &str, b: &str, x: &str, y: &str| {
        [
            ("", ""),
            ("_", ""),
            ("", "0"),
            ("", "1"),
            ("_", "0"),
            ("_", "1"),
        ]
        .iter()
        .any(|(sep, n)| {
            a.strip_suffix(&format!("{sep}{x}{n}"))
                .zip(b.strip_suffix(&format!("{sep}{y}{n}")))
                .is_some_and(|(p, q)| p == q && (p.is_empty() || !sep.is_empty()))
        })
    };
    axes(a, b, "x", "y") || axes(a, b, "left", "top")
}

/// `w, h`, `width, height`, `dst_w, dst_h`: a pair of parameters named
/// like a box's size.
pub fn is_size_pair(a: &str, b: &str) -> bool {
    [("w", "h"), ("width", "height")].iter().any(|(w, h)| {
        a == *w && b == *h
            || a.strip_suffix(&format!("_{w}"))
                .zip(b.strip_suffix(&format!("_{h}")))
                .is_some_and(|(p, q)| p == q)
    })
}

/// `tx, ty, tw, th`, `sx, sy, sw, sh`: a rectangle's position and size
/// named with one letter before each axis, the same letter for all four
/// (`vx, vy` beside `w, h` is a velocity, `rx, ry` radii).
pub fn is_lettered_rectangle(x: &str, y: &str, w: &str, h: &str) -> bool {
    let letter = |name: &str, axis: char| {
        let mut c = name.chars();
        match (c.next(), c.next(), c.next()) {
            (Some(l), Some(a), None) if a == axis && l.is_ascii_lowercase() => Some(l),
            _ => None,
        }
    };
    let l = letter(x, 'x');
    l.is_some()
        && [letter(y, 'y'), letter(w, 'w'), letter(h, 'h')]
            .iter()
            .all(|o| *o == l)
}

/// `tile_x`, `cell_y`, `chunk_x`: named like the coordinate of a tile or
/// cell, not of a pixel.
pub fn is_tile_coordinate_name(name: &str) -> bool {
    words(name).iter().any(|w| TILE_WORDS.contains(&w.as_str()))
}

/// `bounds.max.x - bounds.min.x`, `rect.right - rect.left`: the size of a
/// box, not a position.
pub fn is_span_pair(hi: &str, lo: &str) -> bool {
    const PAIRS: [(&str, &str); 4] = [
        ("max", "min"),
        ("right", "left"),
        ("bottom", "top"),
        ("far", "near"),
    ];
    let ws = words(&hi.replace('.', "_"));
    PAIRS
        .iter()
        .any(|(h, l)| ws.iter().any(|w| w == h) && hi.replace(h, l) == lo)
}

/// `i`, `j`, `idx`, `offset`: a counter's name, not a coordinate's.
pub fn is_counter_name(name: &str) -> bool {
    words(name).last().is_some_and(|w| {
        matches!(
            w.as_str(),
            "i" | "j" | "k" | "n" | "idx" | "index" | "offset" | "linear" | "flat"
        )
    })
}

/// Names a project's configuration adds (`[names]` in `halfpixel.toml`),
/// matched whole. A finding they decide never gets a safe fix.
#[derive(Clone, Debug, Default)]
pub struct Configured {
    pub extents: Vec<String>,
    pub pixel_indices: Vec<String>,
}

/// `width`, `image_height`, `canvasWidth`: named like an image's side, a
/// prior strong enough to tip a counter over that very bound.
pub fn is_image_side_name(name: &str) -> bool {
    words(name)
        .iter()
        .any(|w| matches!(w.as_str(), "width" | "height"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_split() {
        assert!(is_pixel_index_name("dst_x"));
        assert!(is_pixel_index_name("x"));
        assert!(!is_pixel_index_name("i"));
        assert!(is_extent_name("imageWidth"));
        assert!(is_extent_name("dst_w"));
        assert!(!is_extent_name("count"));
        assert!(is_unit_coordinate_name("in.tex_coords"));
        assert!(is_unit_coordinate_name("sample_uv"));
        assert!(!is_unit_coordinate_name("position"));
        assert!(is_grid_scale_name("inv_scale"));
        assert!(!is_grid_scale_name("scale_factor"));
        assert!(is_axis_extent_name("image_width"));
        assert!(!is_axis_extent_name("tile_width"));
        assert!(!is_axis_extent_name("size"));
        assert!(is_image_extent_name("resolution"));
        assert!(!is_image_extent_name("TILE_SIZE"));
        assert!(is_wrap_extent_name("CHUNK_SIZE"));
        assert!(is_wrap_extent_name("map_width"));
        assert!(!is_wrap_extent_name("period"));
        assert!(is_cell_size_name("TILE_SIZE"));
        assert!(is_cell_size_name("self.cell_size"));
        assert!(!is_cell_size_name("zoom"));
        assert!(is_world_position_name("world_x"));
        assert!(is_world_position_name("transform.translation.x"));
        assert!(!is_world_position_name("cursor_x"));
        assert!(is_span_pair("bounds.max.x", "bounds.min.x"));
        assert!(!is_span_pair("end.x", "start.x"));
        assert!(is_tile_coordinate_name("tile_x"));
        assert!(!is_tile_coordinate_name("dst_x"));
        assert!(is_counter_name("i"));
        assert!(!is_counter_name("x"));
    }
}
