//! What library functions do in pixel terms: one table for std, glam,
//! image, rand, rayon and progress-bar adapters, num-traits, libm and the
//! WGSL builtins. The front ends resolve paths (through `use` items) and
//! leave the meaning to this table; the analysis asks it through
//! [`path_effect`] and [`method_effect`].

use crate::ir::{Scalar, Ty};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Effect {
    Floor,
    Ceil,
    Round,
    Trunc,
    /// `x - x.trunc()`, in `(-1, 1)` with the sign of `x`: Rust's
    /// `f32::fract`, nalgebra-glm's `fract` (and glam's `fract` since 0.27).
    FractTrunc,
    /// `x - floor(x)`, always in `[0, 1)`: WGSL's `fract`, glam's `fract_gl`.
    FractFloor,
    RemEuclid,
    Clamp,
    Min,
    Max,
    Abs,
    /// Never negative: a length, a square root, an exponential.
    NonNegative,
    /// In `[0, 1]`: WGSL `saturate`, `smoothstep`, `step`.
    UnitInterval,
    /// A dot product: negative when the vectors point apart.
    Dot,
    /// `x.is_sign_negative()` (`true`) or `x.is_sign_positive()` (`false`).
    SignTest {
        negative: bool,
    },
    /// A numeric conversion to the call's type.
    Convert,
    /// `x.unwrap()` of a fallible conversion: the converted value.
    Unwrap,
    /// A dimension of an image, texture or buffer.
    Dimension(Dim),
    /// An iterator adapter or source.
    Iter(Iter),
    /// `ImageBuffer::from_fn(w, h, |x, y| …)`.
    FromFn,
    /// `ImageBuffer::new(w, h)`: an image whose extents are `w` and `h`.
    NewImage,
    /// A uniform random sample in `[0, 1)` (`rng.gen::<f32>()`, `random()`).
    RandomUnit,
    /// `rng.gen_range(lo..hi)`.
    RandomRange,
    /// A uniform random point of the disk whose radius is the first
    /// argument, around the origin: each component has mean 0 and lies
    /// in `[-r, r]` (bevy_pbr's `sample_disk(r, rng)`).
    RandomDisk,
    /// A vector constructor (`Vec2::new`, `vec2`, `vec2<f32>`).
    VectorNew,
    /// `Vec2::splat(v)`.
    Splat,
    /// `a.distance(b)`, `distance(a, b)`, `length(a - b)`.
    Distance,
    /// Periodic functions: their argument's half pixel changes nothing
    /// visible at pixel scale. Their values lie in `[-1, 1]`.
    Periodic,
    /// A colour built from a hue, its first argument (`Hsva::new(h, s, v, a)`,
    /// or the hue field of a struct literal, see [`hue_field`]): the hue is
    /// periodic, the other arguments are not.
    Hue,
    /// Reads a pixel or texel at an integer position (`get_pixel(x, y)`,
    /// `textureLoad(t, p, 0)`).
    Load,
    /// Samples a texture at a normalized coordinate.
    Sample,
    /// Writes a pixel (`put_pixel(x, y, c)`, `textureStore`).
    Store,
    /// Integer arithmetic that wraps on overflow (`a.wrapping_mul(b)`): the
    /// operator, receiver first.
    Wrapping(crate::ir::BinOp),
    /// A hash of its arguments (`v.hash(&mut hasher)`): what it returns or
    /// writes says nothing about where they lie.
    Hash,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Dim {
    Width,
    Height,
    /// `(width, height)` or a vector of them.
    Both,
    /// A buffer's length.
    Len,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Iter {
    /// `iter`, `into_iter`, `par_iter`, `progress`: the same elements.
    Same,
    /// `(index, element)`.
    Enumerate,
    Rev,
    /// `step_by(n)`: every n-th element; an index stays an index.
    StepBy,
    /// `enumerate_pixels(_mut)`: `(x, y, pixel)`.
    EnumeratePixels,
    /// `chunks_exact(n)`, `par_chunks_mut(n)`: rows of `n` elements.
    Chunks,
    /// `map(|e| …)`, `for_each(|e| …)`, `filter`: the closure gets each element.
    Visit,
}

/// Free functions and associated functions, matched against the end of the
/// resolved path segment by segment (`f32::floor` matches `std::f32::floor`
/// and `f32::floor`).
const PATHS: &[(&str, Effect)] = &[
    ("floor", Effect::Floor),
    ("f32::floor", Effect::Floor),
    ("f64::floor", Effect::Floor),
    ("libm::floorf", Effect::Floor),
    ("libm::floor", Effect::Floor),
    ("ceil", Effect::Ceil),
    ("f32::ceil", Effect::Ceil),
    ("round", Effect::Round),
    ("f32::round", Effect::Round),
    ("f64::round", Effect::Round),
    ("libm::roundf", Effect::Round),
    ("trunc", Effect::Trunc),
    ("f32::trunc", Effect::Trunc),
    ("f64::trunc", Effect::Trunc),
    ("libm::truncf", Effect::Trunc),
    ("libm::trunc", Effect::Trunc),
    ("fract", Effect::FractFloor),
    ("f32::fract", Effect::FractTrunc),
    ("f64::fract", Effect::FractTrunc),
    ("glm::fract", Effect::FractTrunc),
    ("nalgebra_glm::fract", Effect::FractTrunc),
    ("rem_euclid", Effect::RemEuclid),
    ("clamp", Effect::Clamp),
    ("min", Effect::Min),
    ("max", Effect::Max),
    ("abs", Effect::Abs),
    ("length", Effect::NonNegative),
    ("sqrt", Effect::NonNegative),
    ("f32::sqrt", Effect::NonNegative),
    ("f64::sqrt", Effect::NonNegative),
    ("libm::sqrtf", Effect::NonNegative),
    ("libm::sqrt", Effect::NonNegative),
    ("exp", Effect::NonNegative),
    ("exp2", Effect::NonNegative),
    ("saturate", Effect::UnitInterval),
    ("smoothstep", Effect::UnitInterval),
    ("step", Effect::UnitInterval),
    ("dot", Effect::Dot),
    ("f32::from", Effect::Convert),
    ("f64::from", Effect::Convert),
    ("NumCast::from", Effect::Convert),
    ("num_traits::cast", Effect::Convert),
    ("cast", Effect::Convert),
    ("ImageBuffer::from_fn", Effect::FromFn),
    ("RgbImage::from_fn", Effect::FromFn),
    ("RgbaImage::from_fn", Effect::FromFn),
    ("GrayImage::from_fn", Effect::FromFn),
    ("GrayAlphaImage::from_fn", Effect::FromFn),
    ("Rgb32FImage::from_fn", Effect::FromFn),
    ("Rgba32FImage::from_fn", Effect::FromFn),
    ("ImageBuffer::new", Effect::NewImage),
    ("RgbImage::new", Effect::NewImage),
    ("RgbaImage::new", Effect::NewImage),
    ("GrayImage::new", Effect::NewImage),
    ("GrayAlphaImage::new", Effect::NewImage),
    ("Rgb32FImage::new", Effect::NewImage),
    ("Rgba32FImage::new", Effect::NewImage),
    ("rand::random", Effect::RandomUnit),
    ("random", Effect::RandomUnit),
    ("fastrand::f32", Effect::RandomUnit),
    ("fastrand::f64", Effect::RandomUnit),
    // bevy_pbr's shader utilities, reached through naga_oil `#import`s
    // (the front end names them by import path): `rand_f` and
    // `rand_vec2f` in `[0, 1]`, `sample_disk(r, rng)` in the disk of
    // radius `r`.
    ("bevy_pbr::utils::rand_f", Effect::RandomUnit),
    ("bevy_pbr::utils::rand_vec2f", Effect::RandomUnit),
    ("bevy_pbr::utils::sample_disk", Effect::RandomDisk),
    ("Vec2::new", Effect::VectorNew),
    ("Vec3::new", Effect::VectorNew),
    ("DVec2::new", Effect::VectorNew),
    ("UVec2::new", Effect::VectorNew),
    ("IVec2::new", Effect::VectorNew),
    ("UVec3::new", Effect::VectorNew),
    ("IVec3::new", Effect::VectorNew),
    ("Point2::new", Effect::VectorNew),
    ("Vector2::new", Effect::VectorNew),
    ("vec2", Effect::VectorNew),
    ("vec3", Effect::VectorNew),
    ("vec4", Effect::VectorNew),
    ("dvec2", Effect::VectorNew),
    ("uvec2", Effect::VectorNew),
    ("ivec2", Effect::VectorNew),
    ("Vec2::splat", Effect::Splat),
    ("distance", Effect::Distance),
    ("sin", Effect::Periodic),
    ("cos", Effect::Periodic),
    ("hash", Effect::Hash),
    (HUE_FIELD, Effect::Hue),
    ("Hsva::new", Effect::Hue),
    ("HsvaGamma::new", Effect::Hue),
    ("Hsv::new", Effect::Hue),
    ("Hsl::new", Effect::Hue),
    ("Hsla::new", Effect::Hue),
    ("Hwb::new", Effect::Hue),
    ("Okhsv::new", Effect::Hue),
    ("Okhsl::new", Effect::Hue),
    ("textureDimensions", Effect::Dimension(Dim::Both)),
    ("textureLoad", Effect::Load),
    ("textureSample", Effect::Sample),
    ("textureSampleLevel", Effect::Sample),
    ("textureSampleBias", Effect::Sample),
    ("textureSampleGrad", Effect::Sample),
    ("textureSampleCompare", Effect::Sample),
    ("textureSampleCompareLevel", Effect::Sample),
    ("textureGather", Effect::Sample),
    ("textureStore", Effect::Store),
];

/// Methods, by name; the receiver is the first argument.
const METHODS: &[(&str, Effect)] = &[
    ("floor", Effect::Floor),
    ("ceil", Effect::Ceil),
    ("round", Effect::Round),
    ("trunc", Effect::Trunc),
    ("fract", Effect::FractTrunc),
    ("fract_gl", Effect::FractFloor),
    ("rem_euclid", Effect::RemEuclid),
    ("clamp", Effect::Clamp),
    ("min", Effect::Min),
    ("max", Effect::Max),
    ("abs", Effect::Abs),
    ("length", Effect::NonNegative),
    ("length_squared", Effect::NonNegative),
    ("norm", Effect::NonNegative),
    ("norm_squared", Effect::NonNegative),
    ("magnitude", Effect::NonNegative),
    ("magnitude_squared", Effect::NonNegative),
    ("sqrt", Effect::NonNegative),
    ("exp", Effect::NonNegative),
    ("hypot", Effect::NonNegative),
    ("abs_diff", Effect::NonNegative),
    ("dot", Effect::Dot),
    ("is_sign_negative", Effect::SignTest { negative: true }),
    ("is_sign_positive", Effect::SignTest { negative: false }),
    ("as_vec2", Effect::Convert),
    ("as_vec3", Effect::Convert),
    ("as_dvec2", Effect::Convert),
    ("as_uvec2", Effect::Convert),
    ("as_uvec3", Effect::Convert),
    ("as_ivec2", Effect::Convert),
    ("as_ivec3", Effect::Convert),
    ("to_f32", Effect::Convert),
    ("to_f64", Effect::Convert),
    ("into", Effect::Convert),
    ("unwrap", Effect::Unwrap),
    ("expect", Effect::Unwrap),
    ("width", Effect::Dimension(Dim::Width)),
    ("height", Effect::Dimension(Dim::Height)),
    ("dimensions", Effect::Dimension(Dim::Both)),
    ("size", Effect::Dimension(Dim::Both)),
    ("len", Effect::Dimension(Dim::Len)),
    ("iter", Effect::Iter(Iter::Same)),
    ("iter_mut", Effect::Iter(Iter::Same)),
    ("into_iter", Effect::Iter(Iter::Same)),
    ("par_iter", Effect::Iter(Iter::Same)),
    ("par_iter_mut", Effect::Iter(Iter::Same)),
    ("into_par_iter", Effect::Iter(Iter::Same)),
    ("progress", Effect::Iter(Iter::Same)),
    ("progress_with", Effect::Iter(Iter::Same)),
    ("progress_count", Effect::Iter(Iter::Same)),
    ("pixels", Effect::Iter(Iter::Same)),
    ("pixels_mut", Effect::Iter(Iter::Same)),
    ("enumerate", Effect::Iter(Iter::Enumerate)),
    ("rev", Effect::Iter(Iter::Rev)),
    ("step_by", Effect::Iter(Iter::StepBy)),
    ("enumerate_pixels", Effect::Iter(Iter::EnumeratePixels)),
    ("enumerate_pixels_mut", Effect::Iter(Iter::EnumeratePixels)),
    ("chunks_exact", Effect::Iter(Iter::Chunks)),
    ("chunks_exact_mut", Effect::Iter(Iter::Chunks)),
    ("chunks", Effect::Iter(Iter::Chunks)),
    ("chunks_mut", Effect::Iter(Iter::Chunks)),
    ("par_chunks", Effect::Iter(Iter::Chunks)),
    ("par_chunks_mut", Effect::Iter(Iter::Chunks)),
    ("par_chunks_exact_mut", Effect::Iter(Iter::Chunks)),
    ("rows", Effect::Iter(Iter::Same)),
    ("map", Effect::Iter(Iter::Visit)),
    ("for_each", Effect::Iter(Iter::Visit)),
    ("flat_map", Effect::Iter(Iter::Visit)),
    ("filter_map", Effect::Iter(Iter::Visit)),
    ("gen", Effect::RandomUnit),
    ("r#gen", Effect::RandomUnit),
    ("random", Effect::RandomUnit),
    ("gen_range", Effect::RandomRange),
    ("random_range", Effect::RandomRange),
    ("distance", Effect::Distance),
    ("sin", Effect::Periodic),
    ("cos", Effect::Periodic),
    ("sin_cos", Effect::Periodic),
    ("hash", Effect::Hash),
    ("wrapping_add", Effect::Wrapping(crate::ir::BinOp::Add)),
    ("wrapping_sub", Effect::Wrapping(crate::ir::BinOp::Sub)),
    ("wrapping_mul", Effect::Wrapping(crate::ir::BinOp::Mul)),
    ("wrapping_shl", Effect::Wrapping(crate::ir::BinOp::Shl)),
    ("wrapping_shr", Effect::Wrapping(crate::ir::BinOp::Shr)),
    ("get_pixel", Effect::Load),
    ("get_pixel_mut", Effect::Load),
    ("put_pixel", Effect::Store),
    ("unsafe_get_pixel", Effect::Load),
    ("unsafe_put_pixel", Effect::Store),
    // bevy's `Image`: `pixel_bytes_mut(UVec3::new(x, y, 0))`.
    ("pixel_bytes", Effect::Load),
    ("pixel_bytes_mut", Effect::Load),
];

/// Methods of one library type, which mean what they say only on a
/// receiver of that type: a front end that resolves the receiver's type to
/// `(crate, type)` (its path's first and last segments) calls the method
/// `type::method` (`Image::get_color_at`). The same name on any other
/// receiver (a colour ramp's `get_color_at(i, ..)`) means nothing here.
const TYPED_METHODS: &[(&str, &str, &str, Effect)] = &[
    // bevy's `Image`: `get_color_at(x, y)`, `set_color_at(x, y, color)`.
    ("bevy", "Image", "get_color_at", Effect::Load),
    ("bevy", "Image", "set_color_at", Effect::Store),
];

/// Colour types whose struct literal has a hue field (egui's `Hsva { h, .. }`,
/// palette's `Hsv { hue, .. }`).
const HUE_FIELDS: &[(&str, &str)] = &[
    ("Hsva", "h"),
    ("HsvaGamma", "h"),
    ("Hsv", "hue"),
    ("Hsl", "hue"),
    ("Hsla", "hue"),
    ("Hwb", "hue"),
    ("Lch", "hue"),
    ("Okhsv", "hue"),
    ("Okhsl", "hue"),
    ("Oklch", "hue"),
];

/// The callee a front end wraps a struct literal's hue field in, so the
/// field's value has a [`Effect::Hue`] use like a constructor's argument.
pub const HUE_FIELD: &str = "{hue}";

/// The hue field of the colour type `path` names, if it has one.
pub fn hue_field(path: &str) -> Option<&'static str> {
    HUE_FIELDS
        .iter()
        .find(|(ty, _)| path_matches(path, ty))
        .map(|(_, field)| *field)
}

fn path_matches(path: &str, pattern: &str) -> bool {
    path == pattern
        || path
            .strip_suffix(pattern)
            .is_some_and(|head| head.ends_with("::"))
}

/// The effect of the longest entry of [`PATHS`] that `path` ends with,
/// segment by segment (of entries spelled alike, the last). The table is
/// looked up by each of `path`'s tails, longest first, in a map built once:
/// scanning it per call cost a twentieth of a lint.
pub fn path_effect(path: &str) -> Option<Effect> {
    static BY_PATH: std::sync::OnceLock<std::collections::HashMap<&str, Effect>> =
        std::sync::OnceLock::new();
    // Collecting keeps the last entry of a spelling.
    let by_path = BY_PATH.get_or_init(|| PATHS.iter().copied().collect());
    let bytes = path.as_bytes();
    std::iter::once(0)
        .chain((2..=bytes.len()).filter(|&i| &bytes[i - 2..i] == b"::"))
        .find_map(|i| by_path.get(&path[i..]).copied())
}

/// Texture functions that read the 2×2 texels around a coordinate: the
/// point they take is a texel corner.
const GATHERS: &[&str] = &["textureGather", "textureGatherCompare"];

pub fn is_gather(path: &str) -> bool {
    GATHERS.iter().any(|p| path_matches(path, p))
}

/// The effect of the method `name` (`floor`, or `Image::width` from
/// [`typed_method`]): of entries spelled alike, the first. Looked up in
/// maps built once: scanning the tables per call cost a thirtieth of a
/// lint.
pub fn method_effect(name: &str) -> Option<Effect> {
    type ByName = crate::hash::HashMap<&'static str, Effect>;
    type ByTyped = crate::hash::HashMap<(&'static str, &'static str), Effect>;
    static BY_NAME: std::sync::OnceLock<ByName> = std::sync::OnceLock::new();
    static BY_TYPED: std::sync::OnceLock<ByTyped> = std::sync::OnceLock::new();
    // `split_once("::")` built a substring searcher per call.
    let b = name.as_bytes();
    let sep = (1..b.len()).find(|&i| b[i - 1] == b':' && b[i] == b':');
    match sep.map(|i| (&name[..i - 1], &name[i + 1..])) {
        None => {
            let by_name = BY_NAME.get_or_init(|| {
                let mut map = ByName::default();
                for &(m, e) in METHODS {
                    map.entry(m).or_insert(e);
                }
                map
            });
            by_name.get(name).copied()
        }
        Some((ty, method)) => {
            let by_typed = BY_TYPED.get_or_init(|| {
                let mut map = ByTyped::default();
                for &(_, t, m, e) in TYPED_METHODS {
                    map.entry((t, m)).or_insert(e);
                }
                map
            });
            by_typed.get(&(ty, method)).copied()
        }
    }
}

/// The method `recv.name(…)` calls when the receiver's type is the
/// resolved path `ty` (`bevy::prelude::Image`, `bevy_image::Image`), if
/// it is one of [`TYPED_METHODS`]: its name for [`method_effect`].
pub fn typed_method(ty: &str, name: &str) -> Option<String> {
    let first = ty.split("::").next().unwrap_or(ty);
    let last = ty.rsplit("::").next().unwrap_or(ty);
    TYPED_METHODS
        .iter()
        .find(|(krate, t, m, _)| {
            *m == name && *t == last && (first == *krate || first.starts_with(&format!("{krate}_")))
        })
        .map(|(_, t, m, _)| format!("{t}::{m}"))
}

/// A type written by name: Rust's numeric types, glam's vectors, WGSL's
/// scalars and vector aliases.
pub fn type_named(name: &str) -> Ty {
    let vector = |scalar, width| Ty { scalar, width };
    match name {
        "u8" | "u16" | "u32" | "u64" | "u128" | "usize" => Ty::int(false),
        "i8" | "i16" | "i32" | "i64" | "i128" | "isize" => Ty::int(true),
        "f32" | "f64" | "f16" => Ty::FLOAT,
        "bool" => Ty::BOOL,
        _ => {
            let (prefix, width) = match name.strip_suffix(['2', '3', '4']) {
                Some(prefix) => (prefix, name.as_bytes()[name.len() - 1] - b'0'),
                None => match name.strip_suffix("3A") {
                    Some("Vec") => return vector(Scalar::Float, 3),
                    _ => return Ty::UNKNOWN,
                },
            };
            match prefix {
                "Vec" | "DVec" | "vec" | "dvec" | "Point" | "Vector" => {
                    vector(Scalar::Float, width)
                }
                "UVec" | "U64Vec" | "USizeVec" | "U16Vec" | "U8Vec" | "uvec" => {
                    vector(Scalar::Int { signed: false }, width)
                }
                "IVec" | "I64Vec" | "I16Vec" | "I8Vec" | "ivec" => {
                    vector(Scalar::Int { signed: true }, width)
                }
                _ => Ty::UNKNOWN,
            }
        }
    }
}

/// Methods and functions that draw an image at a signed pixel position,
/// with the arguments that are the position (the receiver is argument 0):
/// the image may lie left of or above the canvas, so the position is meant
/// to go below zero (tiny-skia's `draw_pixmap(x, y, …)`, image's
/// `imageops::overlay(bottom, top, x, y)`).
const SIGNED_POSITION_METHODS: &[(&str, &[usize])] = &[("draw_pixmap", &[1, 2])];
const SIGNED_POSITION_PATHS: &[(&str, &[usize])] = &[
    ("imageops::overlay", &[2, 3]),
    ("imageops::replace", &[2, 3]),
];

/// The arguments of a call of `callee` that are a signed drawing position.
pub fn signed_position_args(callee: &crate::ir::Callee) -> &'static [usize] {
    let found = match callee {
        crate::ir::Callee::Method(m) => SIGNED_POSITION_METHODS.iter().find(|(n, _)| n == m),
        crate::ir::Callee::Path(p) => SIGNED_POSITION_PATHS
            .iter()
            .find(|(n, _)| path_matches(p, n)),
        _ => None,
    };
    found.map_or(&[], |(_, args)| args)
}

/// Methods of libraries that return a float bounding box in a space whose
/// content can extend left of or above the origin: usvg's node boxes in
/// canvas space, ab_glyph's glyph pixel bounds (`min.x` is the left
/// bearing, negative for a glyph that overhangs its origin), kurbo's and
/// lyon's shape boxes, tiny-skia's path bounds.
const FLOAT_BOUNDS_METHODS: &[&str] = &[
    "abs_layer_bounding_box",
    "abs_bounding_box",
    "abs_stroke_bounding_box",
    "bounding_box",
    "stroke_bounding_box",
    "px_bounds",
    "glyph_bounds",
    "compute_tight_bounds",
];

/// The accessors of a bounding box that are a corner's coordinate
/// (`bbox.x()`, `rect.left()`, `bounds.min.x`, kurbo's `x0`), as methods
/// or fields.
const BOUNDS_CORNERS: &[&str] = &[
    "x", "y", "left", "top", "right", "bottom", "min_x", "min_y", "max_x", "max_y", "x0", "y0",
    "x1", "y1",
];

/// Free functions that return such a box, matched like [`PATHS`]: lyon's
/// `aabb::bounding_box(path.iter())`.
const FLOAT_BOUNDS_PATHS: &[&str] = &[
    "lyon::algorithms::aabb::bounding_box",
    "lyon_algorithms::aabb::bounding_box",
];

/// The crates whose bounding-box methods [`FLOAT_BOUNDS_METHODS`] lists:
/// a file that brings none of them in calls some other `bounding_box`.
const FLOAT_BOUNDS_CRATES: &[&str] = &[
    "usvg",
    "resvg",
    "ab_glyph",
    "kurbo",
    "lyon",
    "lyon_geom",
    "lyon_algorithms",
    "tiny_skia",
    "tiny_skia_path",
    "vello",
    "peniko",
];

/// A call of `path` returns a float bounding box ([`FLOAT_BOUNDS_PATHS`]).
pub fn is_float_bounds_path(path: &str) -> bool {
    FLOAT_BOUNDS_PATHS.iter().any(|p| path_matches(path, p))
}

/// A path that starts with `krate` can bring in a bounding-box method.
pub fn is_float_bounds_crate(krate: &str) -> bool {
    FLOAT_BOUNDS_CRATES.contains(&krate)
}

/// `recv.name()` returns a float bounding box that can lie at negative
/// coordinates ([`FLOAT_BOUNDS_METHODS`]).
pub fn is_float_bounds_method(name: &str) -> bool {
    FLOAT_BOUNDS_METHODS.contains(&name)
}

/// `name` reads a corner coordinate of a bounding box.
pub fn is_bounds_corner(name: &str) -> bool {
    BOUNDS_CORNERS.contains(&name)
}

/// Fields that hold a size by a library's layout, read at these
/// components: Bevy's `View.viewport` is `(x, y, width, height)`.
const EXTENT_FIELDS: &[(&str, &str)] = &[("viewport", "zw"), ("viewport", "z"), ("viewport", "w")];

/// `view.viewport.zw`: the components `swizzle` of a field `field` are an
/// extent.
pub fn is_extent_field(field: &str, swizzle: &str) -> bool {
    EXTENT_FIELDS.contains(&(field, swizzle))
}

/// The type of a struct field read by name, when the name fixes it.
pub fn field_type(name: &str) -> Ty {
    match name {
        "x" | "y" | "z" | "w" => Ty {
            scalar: Scalar::Unknown,
            width: 1,
        },
        _ => Ty::UNKNOWN,
    }
}

/// The type of a call of a free or associated function.
pub fn call_type(path: &str, args: &[Ty]) -> Ty {
    let last = path.rsplit("::").next().unwrap_or(path);
    let head = path.rsplit("::").nth(1).unwrap_or("");
    match path_effect(path) {
        Some(Effect::VectorNew | Effect::Splat) => {
            let t = type_named(if last == "new" || last == "splat" {
                head
            } else {
                last
            });
            if t.scalar != Scalar::Unknown {
                return t;
            }
            match args.first() {
                Some(a) if a.width == 1 => a.vector(args.len() as u8),
                _ => Ty::UNKNOWN,
            }
        }
        Some(Effect::Convert) if head == "f32" || head == "f64" => Ty::FLOAT,
        Some(
            Effect::Floor
            | Effect::Ceil
            | Effect::Round
            | Effect::Trunc
            | Effect::FractTrunc
            | Effect::FractFloor
            | Effect::Abs
            | Effect::NonNegative
            | Effect::UnitInterval
            | Effect::Clamp
            | Effect::Min
            | Effect::Max,
        ) => {
            if head == "f32" || head == "f64" || head == "libm" {
                Ty::FLOAT
            } else {
                args.first().copied().unwrap_or(Ty::UNKNOWN)
            }
        }
        Some(Effect::RandomUnit) if path.starts_with("fastrand") => Ty::FLOAT,
        _ => Ty::UNKNOWN,
    }
}

/// The type of `recv.name(…)`.
pub fn method_type(name: &str, recv: Ty, turbofish: Option<Ty>) -> Ty {
    match method_effect(name) {
        Some(
            Effect::Floor
            | Effect::Ceil
            | Effect::Round
            | Effect::Trunc
            | Effect::FractTrunc
            | Effect::FractFloor
            | Effect::Abs
            | Effect::Clamp
            | Effect::Min
            | Effect::Max
            | Effect::RemEuclid,
        ) => recv,
        Some(Effect::Dimension(Dim::Width | Dim::Height | Dim::Len)) => Ty::int(false),
        Some(Effect::Convert) => match name.strip_prefix("as_") {
            Some(t) => type_named(t),
            None if name.starts_with("to_f") => Ty::FLOAT,
            None => Ty::UNKNOWN,
        },
        Some(Effect::RandomUnit | Effect::RandomRange) => turbofish.unwrap_or(Ty::UNKNOWN),
        Some(Effect::Distance) => Ty::FLOAT,
        Some(Effect::Wrapping(_)) => recv,
        _ => match name {
            "clone" | "to_owned" | "saturating_sub" | "saturating_add" | "powi" | "powf"
            | "sqrt" | "signum" | "div_euclid" => recv,
            _ => Ty::UNKNOWN,
        },
    }
}
