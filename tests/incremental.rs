//! The language server's incremental lint (`halfpixel::incremental`) gives
//! what a fresh `lint_with` of the same text gives, after every edit of a
//! sequence: edits inside a function, of a helper other functions call (its
//! summary changes their findings), that add and remove functions and
//! calls, that move everything after them, that break the parse, and that
//! add suppressions and `use`s; and for shaders, whose analysis is redone
//! only for the groups of functions whose text changed.

use halfpixel::frontend::wgsl::ShaderLibrary;
use halfpixel::incremental::{Incremental, Reuse};
use halfpixel::source::{Language, SourceFile};
use halfpixel::{FileReport, NameHints, RuleFilter};

fn same(a: &FileReport, b: &FileReport) -> bool {
    a.diagnostics == b.diagnostics
        && a.problems == b.problems
        && a.analysed == b.analysed
        && a.depth == b.depth
        && a.lines == b.lines
}

/// Lints every text with one [`Incremental`] and fresh, asserting they
/// agree; returns the number of findings at each step.
fn check_sequence(
    name: &str,
    texts: &[String],
    filter: &RuleFilter,
) -> Vec<(usize, Option<Reuse>)> {
    let texts = texts.to_vec();
    let name = name.to_string();
    let filter = filter.clone();
    std::thread::Builder::new()
        .stack_size(halfpixel::driver::STACK_SIZE)
        .spawn(move || {
            let library = ShaderLibrary::new();
            let mut inc = Incremental::new();
            let mut counts = Vec::new();
            for (step, text) in texts.iter().enumerate() {
                let source = match name.strip_suffix(".wgsl") {
                    Some(_) => SourceFile::new(&name, Language::Wgsl, text.as_str()),
                    None => SourceFile::new(format!("{name}.rs"), Language::Rust, text.as_str()),
                };
                let fresh = halfpixel::lint_with(&source, &filter, &library);
                proc_macro2::extra::invalidate_current_thread_spans();
                let got = inc.lint(&source, &filter, &library);
                assert!(
                    same(&got, &fresh),
                    "{name}, step {step}: incremental\n{:#?}\n{:#?}\nfresh\n{:#?}\n{:#?}\ntext:\n{text}",
                    got.diagnostics,
                    got.problems,
                    fresh.diagnostics,
                    fresh.problems
                );
                counts.push((fresh.diagnostics.len(), inc.reuse()));
            }
            counts
        })
        .unwrap()
        .join()
        .unwrap()
}

const HELPERS: &str = "use std::f32::consts::PI;

/// The center of pixel `i`.
fn center(i: u32) -> f32 {
    i as f32 + 0.5
}

fn norm(x: u32, w: u32) -> f32 {
    x as f32 / w as f32
}

pub fn render(width: u32, height: u32, out: &mut Vec<f32>) {
    for y in 0..height {
        for x in 0..width {
            let u = center(x) / width as f32;
            let v = norm(y, height);
            out.push((u * PI).sin() * v);
        }
    }
}

pub fn sample(data: &[f32], size: usize, s: f32) -> f32 {
    let i = (s * size as f32).round() as usize;
    data[i.min(size - 1)]
}

impl Grid {
    fn cell(&self, x: u32) -> f32 {
        x as f32 / self.w as f32
    }
}

pub fn paint(img: &mut image::RgbImage) {
    for x in 0..img.width() {
        let u = center(x) / img.width() as f32;
        let r = ratio(x, img.width());
        img.put_pixel(x, 0, image::Rgb([(u * r * 255.0) as u8, 0, 0]));
    }
}

fn ratio(p: u32, n: u32) -> f32 {
    p as f32 / n as f32
}
";

/// Applies `edit` to the text of the last step and records the result.
fn step(texts: &mut Vec<String>, edit: impl FnOnce(&str) -> String) {
    let next = edit(texts.last().unwrap());
    texts.push(next);
}

#[test]
fn helper_edits_reach_their_callers() {
    let mut t = vec![HELPERS.to_string()];
    // The helper loses its half: the caller's mapping misses it now.
    step(&mut t, |s| s.replace("i as f32 + 0.5", "i as f32"));
    step(&mut t, |s| s.replace("i as f32\n}", "i as f32 + 0.5\n}"));
    // A line above everything: every span moves.
    step(&mut t, |s| format!("\n// moved\n{s}"));
    // The helper renamed: the call no longer reaches it.
    step(&mut t, |s| s.replacen("fn center(", "fn centre(", 1));
    step(&mut t, |s| s.replacen("fn centre(", "fn center(", 1));
    // A second helper of the same name after the first: calls reach it.
    step(&mut t, |s| {
        format!("{s}\nfn center(i: u32) -> f32 {{\n    i as f32\n}}\n")
    });
    step(&mut t, |s| {
        s.replace("\nfn center(i: u32) -> f32 {\n    i as f32\n}\n", "")
    });
    // The caller passes a constant: the helper's parameter is no index.
    step(&mut t, |s| {
        s.replace("ratio(x, img.width())", "ratio(3, img.width())")
    });
    step(&mut t, |s| {
        s.replace("ratio(3, img.width())", "ratio(x, img.width())")
    });
    // A new caller of `norm` that passes another index.
    step(&mut t, |s| {
        format!("{s}\npub fn shade(cols: u32) {{\n    for c in 0..cols {{\n        let _ = norm(c, cols);\n    }}\n}}\n")
    });
    // Inside a function, growing and shrinking the text.
    step(&mut t, |s| {
        s.replace(
            "let v = norm(y, height);",
            "let v = norm(y, height) * 1.0 + 0.0;",
        )
    });
    step(&mut t, |s| {
        s.replace("(s * size as f32).round()", "(s * size as f32).floor()")
    });
    // A parse error, and back.
    step(&mut t, |s| s.replace("pub fn sample(", "pub fn sample(("));
    step(&mut t, |s| s.replace("pub fn sample((", "pub fn sample("));
    // A suppression, used and unused.
    step(&mut t, |s| {
        s.replace(
            "    let i = (s * size",
            "    // halfpixel: allow(round-to-pixel)\n    let i = (s * size",
        )
    });
    step(&mut t, |s| {
        s.replace("allow(round-to-pixel)", "allow(missing-half-offset)")
    });
    // A `use` changes what paths mean everywhere.
    step(&mut t, |s| format!("use image::ImageBuffer as Buf;\n{s}"));
    // Two items on one line, and an item after a comment on the line.
    step(&mut t, |s| {
        s.replace("impl Grid {", "struct Grid { w: u32 } impl Grid {")
    });
    step(&mut t, |s| s.replace("fn norm(", "/* n */ fn norm("));
    // Inner attributes after an item make the file unreadable.
    step(&mut t, |s| format!("{s}\n#![allow(dead_code)]\n"));
    step(&mut t, |s| {
        format!(
            "#![allow(dead_code)]\n{}",
            s.replace("\n#![allow(dead_code)]\n", "")
        )
    });
    // Embedded WGSL is linted whole.
    step(&mut t, |s| {
        format!("{s}\nconst SHADER: &str = \"fn f() {{}}\";\nfn pipeline() {{ let _ = ShaderSource::Wgsl(SHADER.into()); }}\n")
    });
    let steps = check_sequence("helpers", &t, &RuleFilter::default());
    let counts: Vec<usize> = steps.iter().map(|s| s.0).collect();
    // An edit of the helper alone changed what its caller gets, and one of
    // the caller alone what the helper gets.
    assert_eq!(counts[1], counts[0] + 1, "{counts:?}");
    assert_eq!(counts[2], counts[0], "{counts:?}");
    assert_eq!(counts[8] + 1, counts[0], "{counts:?}");
    assert_eq!(counts[9], counts[0], "{counts:?}");
    let reuse: Vec<Option<Reuse>> = steps.iter().map(|s| s.1).collect();
    // The first lint lints every group; the helper's edit, the helper and
    // its callers; moving everything, nothing.
    assert_eq!(reuse[0].map(|r| r.kept), Some(0), "{reuse:?}");
    assert!(
        reuse[1].is_some_and(|r| r.kept > 0 && r.linted == 1),
        "{reuse:?}"
    );
    assert!(reuse[3].is_some_and(|r| r.linted == 1), "{reuse:?}");
    // Parse errors, inner attributes after items and embedded WGSL: whole.
    assert_eq!(reuse[13], None, "{reuse:?}");
    assert!(reuse[14].is_some(), "{reuse:?}");
    assert_eq!(reuse[20], None, "{reuse:?}");
    assert_eq!(reuse[22], None, "{reuse:?}");
    let hinted = RuleFilter {
        names: NameHints {
            extents: vec!["cols".into()],
            pixel_indices: vec!["c".into()],
        },
        ..RuleFilter::default()
    };
    check_sequence("helpers-hinted", &t, &hinted);
}

/// A cheap deterministic generator.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self, n: usize) -> usize {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 33) as usize) % n.max(1)
    }
}

/// Random line edits over the rule corpus's Rust files, one file after
/// another as one text: literals changed, lines duplicated, removed and
/// inserted.
const PAINTER: &str = "pub trait Painter {
    fn fill(&mut self, x: i32, y: i32, w: u32, h: u32);
}

pub fn strike<P: Painter>(p: &mut P, base: f32, offset: f32, em: f32) {
    let top = base - offset * em;
    p.fill(0, top as i32, 4, 1);
}
";

/// A method call on a receiver of unknown type reaches the one method of
/// the file of its name, a trait's bodiless declaration too: edits of the
/// declaration, and a second one of the same name, reach the caller.
#[test]
fn method_declarations_reach_their_callers() {
    let mut t = vec![PAINTER.to_string()];
    // A second trait declares `fill` too: the call could be either.
    step(&mut t, |s| {
        format!("{s}\npub trait Border {{\n    fn fill(&mut self, x: i32, y: i32, w: u32, h: u32);\n}}\n")
    });
    step(&mut t, |s| {
        s.replace("pub trait Border", "pub trait Outline")
    });
    step(&mut t, |s| {
        s.replace(
            "\npub trait Outline {\n    fn fill(&mut self, x: i32, y: i32, w: u32, h: u32);\n}\n",
            "",
        )
    });
    // The declaration loses its size: a colour follows the position.
    step(&mut t, |s| s.replacen("w: u32, h: u32", "argb: u32", 1));
    step(&mut t, |s| s.replacen("argb: u32", "w: u32, h: u32", 1));
    // The caller alone changes.
    step(&mut t, |s| {
        s.replace("let top = base", "let top = 2.0 * base")
    });
    let counts: Vec<usize> = check_sequence("painter", &t, &RuleFilter::default())
        .into_iter()
        .map(|(n, _)| n)
        .collect();
    assert_eq!(counts, [1, 0, 0, 1, 0, 1, 1]);
}

const NOISE: &str =
    "static PERM: [u8; 16] = [7, 12, 0, 9, 3, 15, 1, 10, 5, 14, 2, 8, 11, 4, 13, 6];

fn hash(i: usize) -> f32 {
    PERM[i & 15] as f32 / 15.0
}

pub fn noise(image: &mut image::GrayImage, scale: f32) {
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let t = x as f32 / scale;
            let c = t as usize;
            let w = t.fract();
            let v = hash(c) + (hash(c + 1) - hash(c)) * w;
            image.put_pixel(x, y, image::Luma([(v * 255.0) as u8]));
        }
    }
}
";

/// A read of a permutation table is a hash: edits of the table's
/// literal (an entry repeated, the table renamed) reach the function that
/// reads it through a helper.
#[test]
fn table_edits_reach_their_readers() {
    let mut t = vec![NOISE.to_string()];
    // An entry repeated: a table of data, the cell grid is reported.
    step(&mut t, |s| s.replacen("[7, 12,", "[7, 7,", 1));
    step(&mut t, |s| s.replacen("[7, 7,", "[7, 12,", 1));
    // The table renamed: `PERM` is no item of the file.
    step(&mut t, |s| s.replacen("static PERM", "static TABLE", 1));
    step(&mut t, |s| s.replacen("static TABLE", "static PERM", 1));
    // The reader alone changes.
    step(&mut t, |s| s.replace("t.fract()", "t - t.floor()"));
    let counts: Vec<usize> = check_sequence("noise", &t, &RuleFilter::default())
        .into_iter()
        .map(|(n, _)| n)
        .collect();
    assert_eq!(counts, [0, 1, 0, 1, 0, 0]);
}

#[test]
fn random_edits_of_the_corpus_agree() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("rules");
    let mut files: Vec<_> = walkdir::WalkDir::new(root)
        .into_iter()
        .filter_map(Result::ok)
        .map(|e| e.into_path())
        .filter(|p| p.extension().is_some_and(|e| e == "rs"))
        .filter(|p| !p.to_string_lossy().ends_with(".fixed.rs"))
        .collect();
    files.sort();
    let mut rng = Lcg(7);
    let mut kept = 0;
    for chunk in files.chunks(6) {
        let mut text = String::new();
        for f in chunk {
            let t = std::fs::read_to_string(f).unwrap();
            // Embedded shaders are linted whole: not what this tests.
            if t.contains("Wgsl") {
                continue;
            }
            // Inner attributes belong at the top of a file only.
            for line in t.lines().filter(|l| !l.starts_with("#![")) {
                text.push_str(line);
                text.push('\n');
            }
        }
        let mut texts = vec![text.clone()];
        for _ in 0..12 {
            let lines: Vec<&str> = text.lines().collect();
            let at = rng.next(lines.len());
            let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
            match rng.next(7) {
                6 => out.insert(at, "// halfpixel: allow(missing-half-offset)".to_string()),
                0 => out[at] = out[at].replace("0.5", "0.25").replace("1.0", "2.0"),
                1 => out.insert(at, out[at].clone()),
                2 => {
                    out.remove(at);
                }
                3 => out.insert(at, String::new()),
                4 => out[at] = out[at].replace(" + 0.5", ""),
                _ => out[at] = out[at].replace("round()", "floor()").replace("- 1", "- 2"),
            }
            text = out.join("\n") + "\n";
            texts.push(text.clone());
        }
        let name = chunk[0].file_stem().unwrap().to_string_lossy().to_string();
        let steps = check_sequence(&name, &texts, &RuleFilter::default());
        kept += steps
            .iter()
            .filter_map(|s| s.1)
            .map(|r| r.kept)
            .sum::<usize>();
    }
    assert!(kept > 0);
}

const SHADER: &str = "@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var dst: texture_storage_2d<rgba8unorm, write>;

struct Params {
    scale: f32,
}

fn center(i: u32) -> f32 {
    return f32(i) + 0.5;
}

fn norm(x: u32, w: u32) -> f32 {
    return f32(x) / f32(w);
}

fn tone(c: vec3<f32>, k: f32) -> vec3<f32> {
    let m = max(c, vec3<f32>(0.0));
    return m / (m + vec3<f32>(k)) * 1.0;
}

// halfpixel: allow(missing-half-offset)
fn quiet(x: u32, w: u32) -> f32 {
    return f32(x) / f32(w);
}

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(src);
    if (gid.x >= dims.x || gid.y >= dims.y) {
        return;
    }
    let u = center(gid.x) / f32(dims.x);
    let v = f32(gid.y) / f32(dims.y);
    let c = textureLoad(src, vec2<i32>(gid.xy), 0);
    textureStore(dst, vec2<i32>(gid.xy), vec4<f32>(tone(c.rgb, 1.0) * u * v, 1.0));
}

@fragment
fn frag(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {
    let q = p.xy + 0.5;
    return vec4<f32>(q, norm(u32(q.x), 8u), 1.0);
}
";

#[test]
fn shader_edits_agree_and_reuse_unchanged_groups() {
    let mut t = vec![SHADER.to_string()];
    // Inside one function: the others' findings are kept.
    step(&mut t, |s| s.replace("* 1.0;", "* 1.25;"));
    step(&mut t, |s| s.replace("* 1.25;", "* 1.0;"));
    // The helper loses its half: its caller's finding changes.
    step(&mut t, |s| s.replace("f32(i) + 0.5", "f32(i)"));
    step(&mut t, |s| s.replace("f32(i);", "f32(i) + 0.5;"));
    // Lines added inside a function: everything after it moves.
    step(&mut t, |s| {
        s.replace("    let m = max(", "    let z = 1.0;\n\n    let m = max(")
    });
    // Between functions, and in a declaration: everything is redone.
    step(&mut t, |s| format!("\n// moved\n{s}"));
    step(&mut t, |s| {
        s.replace("scale: f32", "scale: f32,\n    bias: f32")
    });
    // A new call joins two groups, and goes again.
    step(&mut t, |s| {
        s.replace(
            "let v = f32(gid.y) / f32(dims.y);",
            "let v = norm(gid.y, dims.y);",
        )
    });
    step(&mut t, |s| {
        s.replace(
            "let v = norm(gid.y, dims.y);",
            "let v = f32(gid.y) / f32(dims.y);",
        )
    });
    // A function renamed, removed and put back.
    step(&mut t, |s| {
        s.replace("fn tone(", "fn tone2(")
            .replace("tone(c.rgb", "tone2(c.rgb")
    });
    step(&mut t, |s| {
        s.replace("fn tone2(", "fn tone(")
            .replace("tone2(c.rgb", "tone(c.rgb")
    });
    // The suppressed function's finding stays suppressed when it moves.
    step(&mut t, |s| {
        s.replace(
            "fn quiet(x: u32, w: u32) -> f32 {",
            "fn quiet(x: u32, w: u32) -> f32 {\n    let unused = 0u;",
        )
    });
    // A parse error, an undefined name (stubbed), then fixed.
    step(&mut t, |s| {
        s.replace(
            "return f32(x) / f32(w);\n}\n\nfn tone",
            "return f32(x) / f32(w)\n}\n\nfn tone",
        )
    });
    step(&mut t, |s| {
        s.replace(
            "return f32(x) / f32(w)\n}\n\nfn tone",
            "return f32(x) / f32(w);\n}\n\nfn tone",
        )
    });
    step(&mut t, |s| {
        s.replace(
            "let c = textureLoad(src",
            "let c = undefined_fn() + textureLoad(src",
        )
    });
    step(&mut t, |s| {
        s.replace(
            "let c = undefined_fn() + textureLoad(src",
            "let c = textureLoad(src",
        )
    });
    step(&mut t, |s| s.replace("* 1.0;", "* 1.25;"));
    let counts = check_sequence("shader.wgsl", &t, &RuleFilter::default());
    assert!(counts[0].0 >= 2, "{counts:?}");
    // Edits inside one function redo only its group.
    for i in [1, 2, counts.len() - 1] {
        let reuse = counts[i].1.expect("analysed by groups");
        assert_eq!(reuse.linted, 1, "step {i}: {counts:?}");
        assert!(reuse.kept >= 2, "step {i}: {counts:?}");
    }
    // The helper's edit redoes its callers' group only.
    assert_eq!(counts[3].1.map(|r| r.linted), Some(1), "{counts:?}");
    // Changes between functions redo everything.
    assert_eq!(counts[6].1.map(|r| r.kept), Some(0), "{counts:?}");
    assert_eq!(counts[7].1.map(|r| r.kept), Some(0), "{counts:?}");
}

#[test]
fn random_edits_of_the_shader_corpus_agree() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("rules");
    let mut files: Vec<_> = walkdir::WalkDir::new(root)
        .into_iter()
        .filter_map(Result::ok)
        .map(|e| e.into_path())
        .filter(|p| p.extension().is_some_and(|e| e == "wgsl"))
        .filter(|p| !p.to_string_lossy().ends_with(".fixed.wgsl"))
        .collect();
    files.sort();
    assert!(files.len() > 10, "{files:?}");
    let mut rng = Lcg(11);
    let (mut kept, mut relowered) = (0, 0);
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        let mut texts = vec![text.clone()];
        for _ in 0..4 {
            let lines: Vec<&str> = texts.last().unwrap().lines().collect();
            let at = rng.next(lines.len());
            let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
            match rng.next(5) {
                0 => out[at] = out[at].replace("0.5", "0.25").replace("1.0", "2.0"),
                1 => out.insert(at, String::new()),
                2 => out[at] = out[at].replace(" + 0.5", ""),
                3 => out.insert(at, "// halfpixel: allow(missing-half-offset)".to_string()),
                _ => out[at] = out[at].replace("floor(", "round(").replace("- 1", "- 2"),
            }
            texts.push(out.join("\n") + "\n");
        }
        let name = f.display().to_string();
        let counts = check_sequence(&name, &texts, &RuleFilter::default());
        kept += counts
            .iter()
            .filter_map(|c| c.1)
            .map(|r| r.kept)
            .sum::<usize>();
        let all = counts.iter().filter_map(|c| c.1).map(|r| r.lowered).max();
        relowered += counts
            .iter()
            .filter_map(|c| c.1)
            .filter(|r| Some(r.lowered) < all)
            .count();
    }
    assert!(kept > 0, "no group was ever kept");
    assert!(relowered > 0, "no group was ever lowered alone");
}

/// The functions naga lowered at each step.
fn lowered(counts: &[(usize, Option<Reuse>)]) -> Vec<usize> {
    counts
        .iter()
        .map(|c| c.1.map_or(0, |r| r.lowered))
        .collect()
}

#[test]
fn an_edited_shader_function_is_relowered_alone_and_agrees() {
    // Groups: {center, tone, main}, {norm, frag}, {quiet}.
    let all = 6;
    let mut t = vec![SHADER.to_string()];
    // 1, 2: inside `tone`, inside `quiet` (a line more): their groups only.
    step(&mut t, |s| s.replace("* 1.0;", "* 1.25;"));
    step(&mut t, |s| {
        s.replace(
            "fn quiet(x: u32, w: u32) -> f32 {",
            "fn quiet(x: u32, w: u32) -> f32 {\n    let unused = 0u;\n",
        )
    });
    // 3, 4: a call of a function of another group joins them (whole),
    // and goes (the joined group, which splits).
    step(&mut t, |s| {
        s.replace("let q = p.xy + 0.5;", "let q = p.xy + 0.5 + quiet(1u, 2u);")
    });
    step(&mut t, |s| {
        s.replace("let q = p.xy + 0.5 + quiet(1u, 2u);", "let q = p.xy + 0.5;")
    });
    // 5, 6: `main` stops calling `tone` (its group splits), then calls it
    // again (it is in another group now: whole).
    step(&mut t, |s| s.replace("tone(c.rgb, 1.0) * u", "c.rgb * u"));
    step(&mut t, |s| s.replace("c.rgb * u", "tone(c.rgb, 1.0) * u"));
    // 7, 8: a type error (whole: a problem), fixed (whole: nothing kept).
    step(&mut t, |s| {
        s.replace("return f32(i) + 0.5;", "return i + 0.5;")
    });
    step(&mut t, |s| {
        s.replace("return i + 0.5;", "return f32(i) + 0.5;")
    });
    // 9-12: a comment naming a function, a block comment, a rename, an
    // attribute between functions: whole.
    step(&mut t, |s| {
        s.replace("let m = max(", "// fn norm\n    let m = max(")
    });
    step(&mut t, |s| s.replace("// fn norm\n", "/* x */\n"));
    step(&mut t, |s| {
        s.replace("/* x */\n", "")
            .replace("fn quiet(", "fn quiet2(")
    });
    step(&mut t, |s| {
        s.replace("@workgroup_size(8, 8)", "@workgroup_size(8, 4)")
    });
    // 13, 14: a suppression inside a function, its finding moved; a local
    // named as another group's function (whole, to be safe).
    step(&mut t, |s| {
        s.replace(
            "    let q = p.xy + 0.5;",
            "    // halfpixel: allow(missing-half-offset)\n    let q = p.xy + 0.5;",
        )
    });
    step(&mut t, |s| {
        s.replace("let u = center(", "let quiet2 = 1.0;\n    let u = center(")
    });
    // 15: back inside `tone`.
    step(&mut t, |s| s.replace("* 1.25;", "* 1.0;"));
    let counts = check_sequence("shader.wgsl", &t, &RuleFilter::default());
    assert_eq!(
        lowered(&counts),
        [all, 3, 1, all, 3, 3, all, 0, all, all, all, all, all, 2, all, 3],
        "{counts:?}"
    );
    // The split group is linted as two.
    assert_eq!(
        counts[5].1.map(|r| (r.linted, r.kept)),
        Some((2, 2)),
        "{counts:?}"
    );
    // A byte-order mark, and a file of many functions.
    let bom = format!("\u{feff}{SHADER}");
    let mut t = vec![bom];
    step(&mut t, |s| s.replace("* 1.0;", "* 1.25;\n\n"));
    let counts = check_sequence("bom.wgsl", &t, &RuleFilter::default());
    assert_eq!(lowered(&counts), [all, 3], "{counts:?}");
}
