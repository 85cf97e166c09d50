//! The language server's incremental lint (`halfpixel::incremental`) gives
//! what a fresh `lint_with` of the same text gives, after every edit of a
//! sequence: edits inside a function, of a helper other functions call (its
//! summary changes their findings), that add and remove functions and
//! calls, that move everything after them, that break the parse, and that
//! add suppressions and `use`s.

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
                let source = SourceFile::new(format!("{name}.rs"), Language::Rust, text.as_str());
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
