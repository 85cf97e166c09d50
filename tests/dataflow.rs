//! The dataflow analysis: the probes issue 7 lists (forms the expression
//! tree missed because it decided by names), one `check(source, expected)`
//! per case. `expected` is every finding as `line:rule`.

use halfpixel::source::{Language, SourceFile};
use halfpixel::{lint, RuleFilter};

fn findings(language: Language, text: &str) -> Vec<String> {
    let path = match language {
        Language::Rust => "probe.rs",
        Language::Wgsl => "probe.wgsl",
    };
    let source = SourceFile::new(path, language, text);
    let report = lint(&source, &RuleFilter::default());
    assert!(report.problems.is_empty(), "{:?}", report.problems);
    report
        .diagnostics
        .iter()
        .map(|d| format!("{}:{}", source.line_col(d.primary.span.start).line, d.rule))
        .collect()
}

fn check(text: &str, expected: &[&str]) {
    assert_eq!(findings(Language::Rust, text), expected, "\n{text}");
}

#[test]
fn a_loop_bound_is_an_extent_whatever_its_name() {
    check(
        "pub fn f(buf: &mut [f32], cols: usize, rows: usize) {
    for y in 0..rows {
        for x in 0..cols {
            buf[y * cols + x] = x as f32 / cols as f32;
        }
    }
}",
        &["4:missing-half-offset"],
    );
    check(
        "pub fn f(out: &mut Vec<f32>, bar_width: u32) {
    for x in 0..bar_width {
        out.push(x as f32 / bar_width as f32);
    }
}",
        &["3:missing-half-offset"],
    );
}

#[test]
fn a_field_extent_is_the_same_extent_read_twice() {
    check(
        "struct D { a: u32 }
pub fn f(d: &D, img: &mut image::GrayImage) {
    for x in 0..d.a {
        let v = x as f32 / d.a as f32;
        img.put_pixel(x, 0, image::Luma([(v * 255.0) as u8]));
    }
}",
        &["4:missing-half-offset"],
    );
}

#[test]
fn a_while_counter_bounded_by_its_test_is_an_index() {
    check(
        "pub fn f(img: &mut image::GrayImage) {
    let width = img.width();
    let mut x = 0;
    while x < width {
        let u = x as f32 / width as f32;
        img.put_pixel(x, 0, image::Luma([(u * 255.0) as u8]));
        x += 1;
    }
}",
        &["5:missing-half-offset"],
    );
}

#[test]
fn a_helper_normalizing_its_argument_is_reported_with_the_callers_evidence() {
    let text = "fn norm(i: u32, n: u32) -> f32 {
    i as f32 / n as f32
}
pub fn f(img: &mut image::RgbImage) {
    let width = img.width();
    for x in 0..width {
        let u = norm(x, width);
        img.put_pixel(x, 0, image::Rgb([(u * 255.0) as u8, 0, 0]));
    }
}";
    check(text, &["2:missing-half-offset"]);
    let source = SourceFile::new("probe.rs", Language::Rust, text);
    let report = lint(&source, &RuleFilter::default());
    let d = &report.diagnostics[0];
    assert!(
        d.secondary
            .iter()
            .any(|l| l.message.contains("passed to `norm`")),
        "{:?}",
        d.secondary
    );
}

#[test]
fn a_helper_called_with_something_else_is_silent() {
    check(
        "fn norm(i: u32, n: u32) -> f32 {
    i as f32 / n as f32
}
pub fn f(a: u32, b: u32) -> f32 {
    norm(a, b)
}",
        &[],
    );
}

#[test]
fn integer_nearest_neighbour_resampling_without_the_center() {
    check(
        "pub fn f(src: &[u8], src_w: usize, dst: &mut [u8], dst_w: usize) {
    for dst_x in 0..dst_w {
        let src_x = dst_x * src_w / dst_w;
        dst[dst_x] = src[src_x];
    }
}",
        &["3:missing-half-offset"],
    );
    check(
        "pub fn f(src: &[u8], src_w: usize, dst: &mut [u8], dst_w: usize) {
    for dst_x in 0..dst_w {
        let src_x = (2 * dst_x + 1) * src_w / (2 * dst_w);
        dst[dst_x] = src[src_x];
    }
}",
        &[],
    );
}

#[test]
fn an_integer_gradient_to_a_byte_is_not_resampling() {
    check(
        "pub fn f(width: u32) -> Vec<u8> {
    (0..width).map(|x| (x * 255 / width) as u8).collect()
}",
        &[],
    );
}

#[test]
fn use_items_resolve_library_paths() {
    check(
        "use image::ImageBuffer as Buf;
pub fn f(w: u32, h: u32) -> image::GrayImage {
    let cx = w as f32 / 2.0;
    Buf::from_fn(w, h, |x, _y| image::Luma([(x as f32 - cx).abs() as u8]))
}",
        &["4:index-as-position"],
    );
}

#[test]
fn hue_is_periodic() {
    check(
        "pub fn f(img: &mut image::RgbImage) {
    let w = img.width();
    for (x, _y, p) in img.enumerate_pixels_mut() {
        let hue = x as f32 / w as f32 * 360.0;
        *p = image::Rgb([hue as u8, 0, 0]);
    }
}",
        &[],
    );
}

#[test]
fn cell_edges_are_edges() {
    check(
        "pub fn f(img: &image::GrayImage) -> Vec<(f32, f32)> {
    let w = img.width();
    (0..w).map(|i| (i as f32 / w as f32, (i + 1) as f32 / w as f32)).collect()
}",
        &[],
    );
}

#[test]
fn a_minus_half_on_another_value_of_the_same_name_is_no_twin() {
    let text = "@fragment
fn main(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    var acc = 0.0;
    if (pos.x > 10.0) {
        let c = vec2<f32>(1.0, 2.0);
        acc += (c - 0.5).x;
    }
    let c = pos.xy;
    let p = c + 0.5;
    return vec4<f32>(p, acc, 1.0);
}
";
    assert_eq!(findings(Language::Wgsl, text), ["9:double-half-offset"]);
    // The same `c` on both sides: the two edges around its center.
    let twins = "@fragment
fn main(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let c = pos.xy;
    let lo = c - 0.5;
    let hi = c + 0.5;
    return vec4<f32>(lo, hi);
}
";
    assert_eq!(findings(Language::Wgsl, twins), Vec::<String>::new());
}

#[test]
fn a_rust_minus_half_on_a_shadowed_value_is_no_twin() {
    let text = "pub fn f(width: u32) -> Vec<(f32, f32)> {
    (0..width)
        .map(|x| {
            let c = x as f32 + 0.5;
            let left = c - 0.5;
            let c = (x + 1) as f32 + 0.5;
            (left, (c + 0.5) / width as f32)
        })
        .collect()
}";
    check(text, &["7:double-half-offset"]);
    // `c - 0.5` after the shadowing is on the `c` that gets the half.
    check(
        &text.replace(
            "let left = c - 0.5;\n            let c = (x + 1) as f32 + 0.5;",
            "let c = (x + 1) as f32 + 0.5;\n            let left = c - 0.5;",
        ),
        &[],
    );
}

#[test]
fn a_test_against_one_of_another_value_of_the_same_name_is_no_clamp() {
    let text = "pub struct T {
    pub width: usize,
    pub data: Vec<u8>,
}
impl T {
    pub fn value(&self, uv: &[f64]) -> u8 {
        {
            let u = uv[1];
            if u >= 1.0 {
                return 0;
            }
        }
        let u = uv[0].clamp(0.0, 1.0);
        let i = (u * self.width as f64) as usize;
        self.data[i]
    }
}
";
    assert_eq!(findings(Language::Rust, text), ["14:unclamped-texel-index"]);
    // The same `u` tested: 1.0 never reaches the index.
    let tested = "pub struct T {
    pub width: usize,
    pub data: Vec<u8>,
}
impl T {
    pub fn value(&self, uv: &[f64]) -> u8 {
        let u = uv[0].clamp(0.0, 1.0);
        if u >= 1.0 {
            return 0;
        }
        let i = (u * self.width as f64) as usize;
        self.data[i]
    }
}
";
    assert_eq!(findings(Language::Rust, tested), Vec::<String>::new());
}

#[test]
fn a_sign_test_after_the_split_does_not_guard_it() {
    let after = "pub fn sample_row(row: &[f32], world_x: f32, origin_x: f32) -> f32 {
    let sx = world_x - origin_x;
    let i = sx as i32;
    let t = sx.fract();
    let at = |k: i32| row[k.clamp(0, row.len() as i32 - 1) as usize];
    let v = at(i) * (1.0 - t) + at(i + 1) * t;
    if sx < 0.0 {
        return 0.0;
    }
    v
}
";
    assert_eq!(
        findings(Language::Rust, after),
        ["3:truncating-coordinate-cast"]
    );
    // Tested before the truncated pixel is used: the negative branch is
    // handled.
    let before = "pub fn sample_row(row: &[f32], world_x: f32, origin_x: f32) -> f32 {
    let sx = world_x - origin_x;
    let i = sx as i32;
    let t = sx.fract();
    if sx < 0.0 {
        return 0.0;
    }
    let at = |k: i32| row[k.clamp(0, row.len() as i32 - 1) as usize];
    at(i) * (1.0 - t) + at(i + 1) * t
}
";
    assert_eq!(findings(Language::Rust, before), Vec::<String>::new());
}

/// What the numeric part of the lattice says of each `probe(e)` argument,
/// in order: `+` never negative, `-` negative with evidence, `?` unknown.
fn signs(language: Language, text: &str) -> String {
    use halfpixel_flow::ir::{Callee, Op};
    let source = SourceFile::new("probe", language, text);
    let lowered = match language {
        Language::Rust => halfpixel::frontend::rust::lower(&source),
        Language::Wgsl => halfpixel::frontend::wgsl::lower(&source),
    };
    assert!(lowered.problems.is_empty(), "{:?}", lowered.problems);
    let m = &lowered.flow;
    let facts = halfpixel_flow::analysis::analyze(m);
    let mut out = String::new();
    for (f, ff) in m.functions.iter().zip(&facts.functions) {
        for block in &f.blocks {
            for &v in &block.values {
                let Op::Call(callee, args) = &f.values[v].op else {
                    continue;
                };
                let probe = match callee {
                    Callee::Path(p) => p == "probe",
                    Callee::Local(id) => m.functions[*id].name == "probe",
                    _ => false,
                };
                if let (true, Some(&a)) = (probe, args.first()) {
                    let i = ff.interval_at(a, f.values[v].block);
                    out.push(if i.non_negative() {
                        '+'
                    } else if i.negative().is_some() {
                        '-'
                    } else {
                        '?'
                    });
                }
            }
        }
    }
    out
}

fn rust_signs(text: &str) -> String {
    signs(Language::Rust, text)
}

#[test]
fn types_constants_and_library_calls_bound_the_sign() {
    assert_eq!(
        rust_signs(
            "pub fn f(n: u32, x: f32, a: Vec2, b: Vec2) {
    probe(n);
    probe(-1);
    probe(2.5);
    probe(x);
    probe(x.abs());
    probe(x.max(0.0));
    probe(x.clamp(0.0, 1.0));
    probe((a - b).length());
    probe(a.distance(b));
    probe(x.sqrt());
    probe(x * x);
    probe(x.min(-1.0));
    probe(a.dot(b));
    probe(a.dot(a));
    probe(x.sin());
}
"
        ),
        "+-+?+++++++--+-"
    );
}

#[test]
fn a_parameter_is_a_position_that_can_be_negative_not_a_factor() {
    assert_eq!(
        rust_signs(
            "pub fn f(x: i32, s: i32, v: f32, n: u32) {
    probe(x);
    probe(x / s);
    probe(x * s);
    probe(n as i32 * s);
    probe(n as i32 / s);
    probe(x + 1);
    probe(v);
    probe(v - 0.5);
    probe(n);
}
"
        ),
        "--???-?-+"
    );
}

#[test]
fn differences_negations_and_offsets_can_be_negative() {
    assert_eq!(
        rust_signs(
            "pub fn f(x: u32, a: f32, b: f32, w: i32) {
    probe(x as i32 - 1);
    probe(x as i32 + 1);
    probe(a - b);
    probe(-a);
    probe((a - b) * 2.0);
    probe((a - b) / w as f32);
    probe(x as f32 / w as f32);
    probe(w - w);
    probe(x as i32 + -1);
}
"
        ),
        "-+----?+-"
    );
}

#[test]
fn remainders_and_fract_keep_or_drop_the_sign() {
    // Rust's `fract` keeps the sign (`x - x.trunc()`); `rem_euclid` does not.
    assert_eq!(
        rust_signs(
            "pub fn f(x: u32, a: f32, b: f32, w: i32) {
    probe((x as i32) % w);
    probe((x as i32 - 1) % w);
    probe((x as i32 - 1).rem_euclid(w));
    probe((a - b).fract());
    probe(a.abs().fract());
    probe((a - b).floor());
    probe(((a - b) as i32).max(0));
    probe(f32::fract(a - b));
}
"
        ),
        "+-+-+-+-"
    );
    // WGSL's `fract` is `x - floor(x)`: always in [0, 1).
    assert_eq!(
        signs(
            Language::Wgsl,
            "fn probe(v: f32) {}
@fragment
fn fs(@builtin(position) pos: vec4<f32>, @location(0) world: vec2<f32>) -> @location(0) vec4<f32> {
    probe(pos.x);
    probe(world.x - 1.0);
    probe(fract(world.x - 1.0));
    probe(f32(i32(pos.x) % 4));
    return vec4<f32>(0.0);
}
"
        ),
        "+-++"
    );
}

#[test]
fn truncation_of_a_small_negative_is_zero() {
    assert_eq!(
        rust_signs(
            "pub fn f(x: u32) {
    probe((x as f32 - 0.5) as i32);
    probe(x as f32 - 0.5);
    probe((x as f32 - 1.5) as i32);
}
"
        ),
        "+--"
    );
}

#[test]
fn a_dominating_sign_test_bounds_the_value() {
    assert_eq!(
        rust_signs(
            "pub fn f(a: f32, b: f32, v: i32) {
    let rel = a - b;
    probe(rel);
    if rel < 0.0 {
        return;
    }
    probe(rel);
    if v >= 0 {
        probe(v);
    } else {
        probe(v - 1);
    }
    if !(v > -1) {
        return;
    }
    probe(v);
}
"
        ),
        "-++-+"
    );
    // A test placed after the use does not bound it.
    assert_eq!(
        rust_signs(
            "pub fn f(a: f32, b: f32) -> f32 {
    let rel = a - b;
    probe(rel);
    if rel.is_sign_negative() {
        return 0.0;
    }
    probe(rel);
    rel
}
"
        ),
        "-+"
    );
}

#[test]
fn loops_are_widened() {
    assert_eq!(
        rust_signs(
            "pub fn f(n: i32, step: f32, start: f32) {
    let mut i = 0;
    while i < n {
        probe(i);
        i += 2;
    }
    let mut x = start.max(0.0);
    for _ in 0..4 {
        probe(x);
        x -= step;
    }
    let mut k = 10;
    loop {
        probe(k);
        k -= 1;
        if k == 0 { break; }
    }
}
"
        ),
        "+--"
    );
    assert_eq!(
        signs(
            Language::Wgsl,
            "fn probe(v: i32) {}
@compute @workgroup_size(8)
fn cs(@builtin(global_invocation_id) gid: vec3<u32>) {
    for (var dy = -1; dy <= 1; dy++) {
        probe(dy);
        probe(i32(gid.y) + dy);
    }
    for (var i = 0; i < 4; i++) {
        probe(i);
    }
}
"
        ),
        "--+"
    );
}

#[test]
fn centers_spelled_by_half_a_vector_are_centers() {
    check(
        "use glam::{vec2, UVec2, Vec2};
pub fn f(img: &mut image::GrayImage) {
    let (w, h) = img.dimensions();
    let c = vec2(w as f32, h as f32) / 2.0;
    for (x, y, p) in img.enumerate_pixels_mut() {
        let d = Vec2::new(x as f32, y as f32).distance(c);
        *p = image::Luma([d as u8]);
    }
}
pub fn g(size: UVec2) -> Vec<f32> {
    let c = size.as_vec2() / 2.0;
    let mut out = Vec::new();
    for y in 0..size.y {
        for x in 0..size.x {
            out.push((Vec2::new(x as f32, y as f32) - c).length());
        }
    }
    out
}",
        // `g` pushes its values with nothing else to say they are
        // pixels: its names alone are no finding.
        &["6:index-as-position"],
    );
}

#[test]
fn a_position_must_reach_a_pixel_space_use() {
    // Laid out about the center in world units and handed to a transform:
    // silent. The same difference compared with a radius, or stored at the
    // pixel's own place in a buffer: a position in the image.
    check(
        "pub fn layout(dims: glam::UVec2, out: &mut Vec<[f32; 2]>) {
    for y in 0..dims.y {
        for x in 0..dims.x {
            let wx = (x as f32 - dims.x as f32 / 2.0) / 50.0;
            out.push(transform_of(wx));
        }
    }
}
pub fn disc(buf: &mut [u8], w: usize, r: f32) {
    for x in 0..w {
        let dx = (x as f32 - w as f32 / 2.0) / 50.0;
        if dx.abs() < r {
            buf[x] = 255;
        }
    }
}
pub fn ramp(buf: &mut [f32], w: usize, h: usize) {
    for y in 0..h {
        for x in 0..w {
            buf[y * w + x] = (x as f32 - w as f32 / 2.0) / 50.0;
        }
    }
}",
        &["11:index-as-position", "20:index-as-position"],
    );
}

#[test]
fn an_ellipse_test_divides_by_radii_not_by_the_extent() {
    check(
        "use glam::UVec2;
pub fn f(size: UVec2, rx: f32, ry: f32) -> image::GrayImage {
    let cx = size.x as f32 * 0.5;
    let cy = size.y as f32 * 0.5;
    image::ImageBuffer::from_fn(size.x, size.y, |x, y| {
        let e = ((x as f32 - cx) / rx).powi(2) + ((y as f32 - cy) / ry).powi(2);
        image::Luma([if e <= 1.0 { 255 } else { 0 }])
    })
}",
        &["6:index-as-position", "6:index-as-position"],
    );
    // Over the extent itself: a normalized mapping.
    check(
        "pub fn f(img: &mut image::GrayImage) {
    let w = img.width();
    for (x, _y, p) in img.enumerate_pixels_mut() {
        let u = (x as f32 - w as f32 / 2.0) / w as f32;
        *p = image::Luma([(u * 255.0) as u8]);
    }
}",
        &[],
    );
}

/// The fix each finding offers, as `line:message`.
fn fixes(text: &str) -> Vec<String> {
    let source = SourceFile::new("probe.rs", Language::Rust, text);
    let report = lint(&source, &RuleFilter::default());
    report
        .diagnostics
        .iter()
        .map(|d| {
            let fix = d.fix.as_ref().map_or("none", |f| f.message.as_str());
            format!("{}:{fix}", source.line_col(d.primary.span.start).line)
        })
        .collect()
}

const ROTATE: &str = "pub fn f(src: &image::GrayImage, angle: f32) -> image::GrayImage {
    let (w, h) = src.dimensions();
    let (cx, cy) = (w as f32 / 2.0, h as f32 / 2.0);
    let (s, c) = angle.sin_cos();
    let mut out = image::GrayImage::new(w, h);
    for (x, y, p) in out.enumerate_pixels_mut() {
        let dx = x as f32 - cx;
        let sx = (dx * c + cx).READ_X;
        let sy = (dx * s + cy).READ_Y;
        *p = *src.get_pixel(sx as u32, sy as u32);
    }
    out
}";

#[test]
fn a_rotation_read_back_with_integer_centers_moves_the_center() {
    let half = "7:add the half-pixel offset";
    let center = "7:move the center to (extent - 1) / 2, where integer pixel centers put it";
    let probe = |x: &str, y: &str| fixes(&ROTATE.replace("READ_X", x).replace("READ_Y", y));
    assert_eq!(probe("round()", "round()"), [center]);
    assert_eq!(probe("floor()", "floor()"), [half]);
    // The reads disagree: nothing proves integer centers.
    assert_eq!(probe("round()", "floor()"), [half]);
    // Rounding a distance is no read-back of a position.
    assert_eq!(
        fixes(
            "pub fn f(img: &mut image::GrayImage) {
    let (w, h) = img.dimensions();
    let c = glam::vec2(w as f32, h as f32) / 2.0;
    for (x, y, p) in img.enumerate_pixels_mut() {
        let d = (glam::vec2(x as f32, y as f32) - c).length().round();
        *p = image::Luma([d as u8]);
    }
}"
        ),
        ["5:add the half-pixel offset"]
    );
}

#[test]
fn a_corner_use_is_inconsistent_only_in_a_branch_exclusive_of_the_centered_one() {
    let probe = |body: &str| {
        findings(
            Language::Rust,
            &format!(
                "pub fn f(img: &mut image::GrayImage, origin: glam::Vec2, fine: bool) {{
    for (x, y, p) in img.enumerate_pixels_mut() {{
        let pos = glam::Vec2::new(x as f32, y as f32);
        {body}
        *p = image::Luma([t as u8]);
    }}
}}"
            ),
        )
    };
    assert_eq!(
        probe("let t = if fine { (pos + 0.5).length() } else { (pos - origin).length() };"),
        ["4:index-as-position"]
    );
    // After the join, both paths reach the corner use: no branch of its own.
    assert_eq!(
        probe(
            "let mut t = 0.0; if fine { t = (pos + 0.5).length(); } t += (pos - origin).length();"
        ),
        Vec::<String>::new()
    );
    // The same path takes both uses, one after the other.
    assert_eq!(
        probe("let t = (pos - origin).length(); if fine { return; } let _c = pos + 0.5;"),
        Vec::<String>::new()
    );
}

#[test]
fn a_test_below_one_bounds_the_texel_only_where_it_dominates() {
    // Returned early: every later read of `u` is the same value, below 1.0.
    let early = "pub fn f(tex: &[u32], width: usize, u: f32) -> Option<u32> {
    if u >= 1.0 {
        return None;
    }
    Some(tex[(u * width as f32) as usize])
}
";
    assert_eq!(findings(Language::Rust, early), Vec::<String>::new());
    // The test guards another statement, not the lookup.
    let branch = "pub fn f(tex: &[u32], width: usize, u: f32) -> u32 {
    let mut c = 0;
    if u < 1.0 {
        c += 1;
    }
    c + tex[(u * width as f32) as usize]
}
";
    assert_eq!(
        findings(Language::Rust, branch),
        ["6:unclamped-texel-index"]
    );
    // Inside the branch where it holds.
    let inside = "pub fn f(tex: &[u32], width: usize, u: f32) -> u32 {
    if u < 1.0 { tex[(u * width as f32) as usize] } else { 0 }
}
";
    assert_eq!(findings(Language::Rust, inside), Vec::<String>::new());
}

#[test]
fn a_guard_on_every_component_bounds_a_vector_texel() {
    let guarded = "@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var<storage, read> points: array<vec2<f32>>;
@group(0) @binding(2) var<storage, read_write> out: array<vec4<f32>>;
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(src);
    let uv = points[gid.x];
    let texel = vec2<u32>(uv * vec2<f32>(dims));
    if any(texel >= dims) {
        return;
    }
    out[gid.x] = textureLoad(src, texel, 0);
}
";
    assert_eq!(findings(Language::Wgsl, guarded), Vec::<String>::new());
    // `all` is false when one component is past the end: no bound.
    let all = guarded.replace("any(texel >= dims)", "all(texel >= dims)");
    assert_eq!(findings(Language::Wgsl, &all), ["8:unclamped-texel-index"]);
}

#[test]
fn rounding_a_mapping_without_its_half_offers_no_fix_that_keeps_it_wrong() {
    let text = "pub fn resize(src: &image::GrayImage, dst: &mut image::GrayImage) {
    let scale = src.width() as f32 / dst.width() as f32;
    for (x, y, p) in dst.enumerate_pixels_mut() {
        let sx = (x as f32 * scale + 0.5) as u32;
        let cx = ((x as f32 + 0.5) * scale) as u32;
        *p = *src.get_pixel(sx.min(src.width() - 1), cx.min(y));
    }
}
";
    let source = SourceFile::new("probe.rs", Language::Rust, text);
    let report = lint(&source, &RuleFilter::default());
    let rounded: Vec<_> = report
        .diagnostics
        .iter()
        .filter(|d| d.rule == "round-to-pixel")
        .collect();
    assert_eq!(rounded.len(), 1, "{:?}", report.diagnostics);
    assert_eq!(source.line_col(rounded[0].primary.span.start).line, 4);
    assert!(rounded[0].fix.is_none(), "{:?}", rounded[0].fix);
}

#[test]
fn a_corner_aligned_extent_is_the_loop_bound_minus_one_through_a_let() {
    check(
        "pub fn f(out: &mut Vec<f32>, cols: usize) {
    let last = cols - 1;
    for x in 0..cols {
        out.push(x as f32 / last as f32);
    }
}",
        &["4:corner-aligned-extent"],
    );
    // A count of samples, not an image's axis: a linspace.
    check(
        "pub fn f(out: &mut Vec<f32>, count: usize) {
    for i in 0..count {
        out.push(i as f32 / (count - 1) as f32);
    }
}",
        &[],
    );
}

#[test]
fn a_graph_of_the_normalized_index_is_no_pixel_mapping() {
    // The value of `t` picks the row that `x` marks: a plot of `sin`.
    check(
        "pub fn f(buf: &mut [u8], width: usize, height: usize) {
    for x in 0..width {
        let t = x as f32 / (width - 1) as f32;
        let y = (t.sqrt() * (height - 1) as f32) as usize;
        buf[y * width + x] = 255;
    }
}",
        &[],
    );
    // Read from another row of the image: a lookup, reported.
    check(
        "pub fn f(dst: &mut [u8], src: &[u8], width: usize, height: usize) {
    for y in 0..height {
        for x in 0..width {
            let t = x as f32 / (width - 1) as f32;
            let dy = (t.sqrt() * 4.0) as usize;
            dst[y * width + x] = src[(y + dy).min(height - 1) * width + x];
        }
    }
}",
        &["4:corner-aligned-extent"],
    );
}

#[test]
fn an_index_wrapped_into_bins_has_no_pixel_extent() {
    let text = "struct P { bins: u32 }
@group(0) @binding(0) var<uniform> params: P;
@group(0) @binding(1) var<storage, read_write> out: array<f32>;
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let bin = gid.x % params.bins;
    out[gid.x] = f32(bin) / f32(params.bins - 1u);
}
";
    assert_eq!(findings(Language::Wgsl, text), Vec::<String>::new());
}

#[test]
fn an_aspect_ratio_of_one_images_extents_divided_in_integers() {
    check(
        "pub fn f(img: &image::RgbImage) -> f32 {
    let (w, h) = img.dimensions();
    (w / h) as f32
}",
        &["3:integer-division-before-cast"],
    );
    // A count of tiles, and a quotient exact by construction.
    check(
        "const TILE: u32 = 16;
pub fn f(width: u32, height: u32) -> (f32, f32) {
    let w = 2 * height;
    ((width / TILE) as f32, (w / height) as f32)
}",
        &[],
    );
    let wgsl = "@group(0) @binding(0) var t: texture_2d<f32>;
@fragment
fn main(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let dims = textureDimensions(t);
    let aspect = f32(dims.x / dims.y);
    return vec4<f32>(pos.x / 800.0 * aspect);
}
";
    assert_eq!(
        findings(Language::Wgsl, wgsl),
        ["5:integer-division-before-cast"]
    );
}

#[test]
fn a_counter_of_a_slices_items_is_no_pixel() {
    // Plots laid out on a grid whose first and last cells sit on the
    // edges: a layout, not an image (bevy's easing_functions example).
    check(
        "const COLS: usize = 3;
pub fn f(functions: &[u32], width: f32) -> Vec<f32> {
    let mut xs = Vec::new();
    for (row, chunk) in functions.chunks(COLS).enumerate() {
        for (col, _f) in chunk.iter().enumerate() {
            xs.push(width / (COLS - 1) as f32 * col as f32 + row as f32);
        }
    }
    xs
}",
        &[],
    );
}

#[test]
fn a_wgsl_helper_gets_the_invocation_id_and_the_dimensions_from_its_caller() {
    let text = "@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;
fn shade(p: vec2<u32>, n: vec2<u32>) -> vec4<f32> {
    let uv = vec2<f32>(p) / vec2<f32>(n);
    return vec4<f32>(uv, 0.0, 1.0);
}
@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    textureStore(output, vec2<i32>(gid.xy), shade(gid.xy, textureDimensions(output)));
}
";
    assert_eq!(findings(Language::Wgsl, text), ["3:missing-half-offset"]);
    // Another caller passes something else: `n` is no longer an extent.
    let two_callers = text.replace(
        "    textureStore(output, vec2<i32>(gid.xy), shade(gid.xy, textureDimensions(output)));",
        "    textureStore(output, vec2<i32>(gid.xy), shade(gid.xy, textureDimensions(output)));
    textureStore(output, vec2<i32>(gid.xy), shade(gid.xy, vec2<u32>(7u, 9u)));",
    );
    assert_eq!(findings(Language::Wgsl, &two_callers), Vec::<String>::new());
}

#[test]
fn integer_vertex_attributes_are_not_pixel_indices() {
    let text = "struct P { size: vec2<u32> }
@group(0) @binding(0) var<uniform> params: P;
@vertex
fn vs(@location(0) x: vec2<i32>) -> @builtin(position) vec4<f32> {
    let p = vec2<f32>(x) / vec2<f32>(params.size);
    return vec4<f32>(p * 2.0 - 1.0, 0.0, 1.0);
}
";
    assert_eq!(findings(Language::Wgsl, text), Vec::<String>::new());
}

#[test]
fn an_index_over_another_bound_is_not_normalized_by_a_width() {
    check(
        "pub fn f(out: &mut Vec<f32>, cols: u32, width: u32) {
    for x in 0..cols {
        out.push(x as f32 / width as f32);
    }
}",
        &[],
    );
}

#[test]
fn the_top_edge_of_a_row_is_an_edge() {
    check(
        "pub fn row_top(y: u32, total: f32, height: u32) -> f32 {
    y as f32 * total / height as f32
}
pub fn tops(height: u32, total: f32) -> Vec<f32> {
    (0..height).map(|y| y as f32 * total / height as f32).collect()
}",
        &[],
    );
}

#[test]
fn a_divisor_tied_to_its_index_by_a_name_alone_gets_an_unsafe_fix() {
    let safe_fix = |text: &str| {
        let source = SourceFile::new("probe.rs", Language::Rust, text);
        let report = lint(&source, &RuleFilter::default());
        assert_eq!(report.diagnostics.len(), 1, "{:?}", report.diagnostics);
        report.diagnostics[0].fix.as_ref().map(|f| f.applicability)
            == Some(halfpixel::diagnostic::Applicability::Safe)
    };
    // Two integer parameters: only their names say index and extent.
    assert!(!safe_fix(
        "pub fn f(x: u32, width: u32) -> f32 {
    x as f32 / width as f32
}"
    ));
    // A counter over its bound, where only the bound is named like a side.
    assert!(!safe_fix(
        "pub fn f(out: &mut Vec<f32>, width: u32) {
    for i in 0..width {
        out.push(i as f32 / width as f32);
    }
}"
    ));
    // The image's own width: the code says so.
    assert!(safe_fix(
        "pub fn f(img: &image::GrayImage, out: &mut Vec<f32>) {
    for i in 0..img.width() {
        out.push(i as f32 / img.width() as f32);
    }
}"
    ));
}

#[test]
fn a_centered_form_is_normalized_by_one_side_of_its_own_extent() {
    let text = "@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(1) var other: texture_2d<f32>;
@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let res = vec2<f32>(textureDimensions(output));
    let o = vec2<f32>(textureDimensions(other));
    let a = (2.0 * vec2<f32>(gid.xy) - res) / res.y;
    let b = (2.0 * vec2<f32>(gid.xy) - o) / res.y;
    textureStore(output, vec2<i32>(gid.xy), vec4<f32>(a, b));
}
";
    // `b` centers on another texture's extent than it divides by.
    assert_eq!(findings(Language::Wgsl, text), ["7:missing-half-offset"]);
}

#[test]
fn a_value_read_after_an_early_return_is_the_value_tested() {
    // The dead block after `return` joins nothing: `rel` after the `if` is
    // the `rel` the condition tested.
    assert_eq!(
        rust_signs(
            "pub fn f(world: Vec3, camera: Vec3) {
    let rel = world - camera;
    probe(rel.x);
    if rel.x < 0.0 || rel.z < 0.0 {
        return;
    }
    probe(rel.x);
    probe(rel.z * 4.0);
    probe(rel.y);
}
"
        ),
        "-++-"
    );
}

#[test]
fn a_fragment_position_is_a_pixel_center() {
    assert_eq!(
        signs(
            Language::Wgsl,
            "fn probe(v: i32) {}
@fragment
fn fs(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    probe(i32(pos.x - 0.5));
    probe(i32(pos.x - 1.5));
    return vec4<f32>(0.0);
}
"
        ),
        "+-"
    );
}

#[test]
fn a_helper_of_a_helper_returns_its_random_sample() {
    // `unit`'s sample reaches `jitter` one round, `f` the next: the
    // summaries are kept from round to round.
    check(
        "fn unit(rng: &mut impl rand::Rng) -> f32 { rng.gen::<f32>() }
fn jitter(rng: &mut impl rand::Rng) -> f32 { unit(rng) - 0.5 }
pub fn f(img: &mut image::GrayImage, rng: &mut impl rand::Rng) {
    let (w, _h) = img.dimensions();
    for x in 0..w {
        let u = (x as f32 + jitter(rng)) / w as f32;
        img.put_pixel(x, 0, image::Luma([(u * 255.0) as u8]));
    }
}",
        &["6:corner-centered-jitter"],
    );
    // Moved back onto the pixel by its caller: mean 0.5.
    check(
        "fn unit(rng: &mut impl rand::Rng) -> f32 { rng.gen::<f32>() }
fn jitter(rng: &mut impl rand::Rng) -> f32 { unit(rng) - 0.5 }
pub fn f(img: &mut image::GrayImage, rng: &mut impl rand::Rng) {
    let (w, _h) = img.dimensions();
    for x in 0..w {
        let u = (x as f32 + 0.5 + jitter(rng)) / w as f32;
        img.put_pixel(x, 0, image::Luma([(u * 255.0) as u8]));
    }
}",
        &[],
    );
}

#[test]
fn the_bits_of_an_integer_scaled_into_the_unit_interval_are_a_sample() {
    let wgsl = |body: &str| {
        format!(
            "@group(0) @binding(0) var out: texture_storage_2d<rgba16float, write>;
fn noise(p: vec2<u32>) -> f32 {{
    let h = (p.x * 1664525u) ^ (p.y * 1013904223u);
    return {body};
}}
@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {{
    let dims = textureDimensions(out);
    let u = (f32(gid.x) + noise(gid.xy) - 0.5) / f32(dims.x);
    textureStore(out, vec2<i32>(gid.xy), vec4<f32>(u));
}}"
        )
    };
    let run = |body: &str| findings(Language::Wgsl, &wgsl(body));
    assert_eq!(run("f32(h) / 4294967296.0"), ["9:corner-centered-jitter"]);
    assert_eq!(
        run("f32(h >> 8u) / 16777216.0"),
        ["9:corner-centered-jitter"]
    );
    assert_eq!(
        run("f32(h & 0xffffu) / 65536.0"),
        ["9:corner-centered-jitter"]
    );
    // A scale that does not match the bits is no unit sample.
    assert_eq!(run("f32(h >> 8u) / 4294967296.0"), Vec::<String>::new());
    assert_eq!(run("f32(h) / 1000.0"), Vec::<String>::new());
}

#[test]
fn associated_functions_resolve_by_their_impl_type() {
    // `B::norm` is not `A::norm`, whichever comes last in the file.
    let text = "struct A;
struct B;
impl A {
    fn norm(i: u32, n: u32) -> f32 {
        i as f32 / n as f32
    }
    fn row(img: &mut image::GrayImage) {
        let width = img.width();
        for x in 0..width {
            let u = Self::norm(x, width);
            img.put_pixel(x, 0, image::Luma([(u * 255.0) as u8]));
        }
    }
}
impl B {
    fn norm(_i: u32, _n: u32) -> f32 {
        0.5
    }
}
pub fn f(img: &mut image::GrayImage) {
    let width = img.width();
    for x in 0..width {
        let u = B::norm(x, width);
        img.put_pixel(x, 0, image::Luma([(u * 255.0) as u8]));
    }
}";
    check(text, &["5:missing-half-offset"]);
    let called_from_b_only = text.replace("Self::norm(x, width)", "B::norm(x, width)");
    check(&called_from_b_only, &[]);
}

#[test]
fn a_helpers_name_only_tie_needs_an_index_without_a_known_extent() {
    // The caller's index runs over `width`, which the call does not pass:
    // the helper's `line_width` is tied to it by its name alone.
    check(
        "fn phase(x: u32, line_width: f32) -> f32 { x as f32 / line_width }
pub fn f(img: &mut image::GrayImage, line_width: f32) {
    let (width, height) = img.dimensions();
    for y in 0..height {
        for x in 0..width {
            img.put_pixel(x, y, image::Luma([phase(x, line_width) as u8]));
        }
    }
}",
        &[],
    );
    // Passed with its extent, the index is normalized by value.
    check(
        "fn phase(x: u32, width: u32) -> f32 { x as f32 / width as f32 }
pub fn f(img: &mut image::GrayImage) {
    let (width, height) = img.dimensions();
    for y in 0..height {
        for x in 0..width {
            img.put_pixel(x, y, image::Luma([phase(x, width) as u8]));
        }
    }
}",
        &["1:missing-half-offset"],
    );
}

#[test]
fn the_half_after_the_difference_centers_it_but_not_after_a_distance() {
    // `x - cx + 0.5` is `(x + 0.5) - cx`.
    check(
        "pub fn f(img: &mut image::GrayImage) {
    let (w, h) = img.dimensions();
    let cx = w as f32 / 2.0;
    for y in 0..h {
        for x in 0..w {
            let dx = x as f32 - cx + 0.5;
            img.put_pixel(x, y, image::Luma([dx.abs() as u8]));
        }
    }
}",
        &[],
    );
    // `|p - c| + 0.5` is no distance from the pixel center.
    check(
        "pub fn f(img: &mut image::GrayImage) {
    let (w, h) = img.dimensions();
    let c = glam::Vec2::new(w as f32 / 2.0, h as f32 / 2.0);
    for y in 0..h {
        for x in 0..w {
            let d = glam::Vec2::new(x as f32, y as f32).distance(c) + 0.5;
            img.put_pixel(x, y, image::Luma([d as u8]));
        }
    }
}",
        &["6:index-as-position"],
    );
}

#[test]
fn a_distance_divided_by_a_radius_of_the_extent_stays_a_position() {
    check(
        "pub fn f(img: &mut image::GrayImage) {
    let (w, h) = img.dimensions();
    let c = glam::Vec2::new(w as f32 / 2.0, h as f32 / 2.0);
    let max_radius = w.min(h) as f32 / 2.0;
    for y in 0..h {
        for x in 0..w {
            let r = glam::Vec2::new(x as f32, y as f32).distance(c) / max_radius;
            img.put_pixel(x, y, image::Luma([(255.0 * r) as u8]));
        }
    }
}",
        &["7:index-as-position"],
    );
}

#[test]
fn a_self_method_resolves_to_its_own_impl_only() {
    // `Other::pixel` clips, `Canvas::pixel` does not: `self.pixel` in a
    // `Canvas` method calls `Canvas::pixel`.
    let text = "pub struct Canvas { data: Vec<u32>, width: i32 }
pub struct Other { data: Vec<u32>, width: i32 }
impl Other {
    fn pixel(&mut self, x: i32, c: u32) {
        if x >= 0 && x < self.width { self.data[x as usize] = c; }
    }
}
impl Canvas {
    fn pixel(&mut self, x: i32, c: u32) {
        self.data[x as usize] = c;
    }
    pub fn dot(&mut self, cx: f32, c: u32) {
        self.pixel(cx as i32, c);
    }
}
impl Other {
    pub fn dot(&mut self, cx: f32, c: u32) {
        self.pixel(cx as i32, c);
    }
}";
    check(text, &["18:truncating-coordinate-cast"]);
}

#[test]
fn a_helper_truncates_only_its_own_parameter() {
    let text = "pub struct Canvas { data: Vec<u32>, width: i32 }
impl Canvas {
    fn pixel(&mut self, x: i32, c: u32) {
        if x >= 0 && x < self.width { self.data[x as usize] = c; }
    }
    pub fn line(&mut self, y: f64, c: u32) {
        fn shifted(x: f64) -> i32 {
            (x + 1.0) as i32
        }
        fn ipart(x: f64) -> i32 {
            x.trunc() as i32
        }
        self.pixel(shifted(y), c);
        self.pixel(ipart(y), c);
    }
}";
    check(text, &["14:truncating-coordinate-cast"]);
}
