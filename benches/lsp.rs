//! Latency of `halfpixel server`: the time from a `didChange` to the
//! `publishDiagnostics` for that version, on a generated 10,000-line `.rs`
//! file of functions, one of 10,000 lines that is one `impl` block, and a
//! 2,000-line `.wgsl` file, against a baseline measured in the same run: a
//! bare `halfpixel::lint` of the same text in this process.
//!
//! ```sh
//! cargo bench --bench lsp            # optional: -- ROUNDS (default 30) NAME...
//! ```
//!
//! Two servers are measured: one with its default debounce (a change that
//! follows the last within the delay waits for quiet, so a lint faster
//! than the delay is published after it), and one with `debounceMs: 0`,
//! whose figure is the lint and the messages alone.

#[path = "../tests/support/lsp_client.rs"]
mod client;

use std::time::{Duration, Instant};

use halfpixel::source::{Language, SourceFile};
use halfpixel::RuleFilter;
use serde_json::{json, Value};

/// Pixel loops and helpers, with a few findings.
fn rust_text(lines: usize) -> String {
    let mut s = String::from("use std::f32::consts::PI;\n\n");
    let mut i = 0;
    while s.lines().count() < lines {
        // One block in 25 has a finding.
        let round = if i % 25 == 0 { "round" } else { "floor" };
        s.push_str(&format!(
            "pub fn render_{i}(width: u32, height: u32, out: &mut Vec<f32>) {{
    for y in 0..height {{
        for x in 0..width {{
            let u = (x as f32 + 0.5) / width as f32;
            let v = y as f32 / height as f32;
            out.push((u * PI).sin() * v * 1.0);
        }}
    }}
}}

pub fn sample_{i}(data: &[f32], size: usize, s: f32) -> f32 {{
    let i = (s * size as f32).{round}() as usize;
    data[i.min(size - 1)]
}}

pub fn blend_{i}(a: f32, b: f32, t: f32) -> f32 {{
    a + (b - a) * t.clamp(0.0, 1.0)
}}

"
        ));
        i += 1;
    }
    s
}

/// The methods of [`rust_text`]'s blocks, all in one `impl`: the edit falls
/// inside an item as long as the file.
fn impl_text(lines: usize) -> String {
    let mut s = String::from(
        "use std::f32::consts::PI;\n\npub struct Canvas {\n    width: u32,\n    height: u32,\n    data: Vec<f32>,\n}\n\nimpl Canvas {\n",
    );
    let mut i = 0;
    while s.lines().count() + 1 < lines {
        let round = if i % 25 == 0 { "round" } else { "floor" };
        s.push_str(&format!(
            "    pub fn render_{i}(&self, out: &mut Vec<f32>) {{
        for y in 0..self.height {{
            for x in 0..self.width {{
                let u = (x as f32 + 0.5) / self.width as f32;
                let v = y as f32 / self.height as f32;
                out.push((u * PI).sin() * v * 1.0);
            }}
        }}
    }}

    pub fn sample_{i}(&self, s: f32) -> f32 {{
        let size = self.data.len();
        let i = (s * size as f32).{round}() as usize;
        self.data[i.min(size - 1)]
    }}

"
        ));
        i += 1;
    }
    s.push_str("}\n");
    s
}

fn wgsl_text(lines: usize) -> String {
    let mut s = String::from(
        "@group(0) @binding(0) var src: texture_2d<f32>;\n@group(0) @binding(1) var dst: texture_storage_2d<rgba8unorm, write>;\n\n",
    );
    let mut i = 0;
    while s.lines().count() + 12 < lines {
        s.push_str(&format!(
            "fn tone_{i}(c: vec3<f32>, k: f32) -> vec3<f32> {{
    let m = max(c, vec3<f32>(0.0));
    let t = m / (m + vec3<f32>(k));
    return pow(t, vec3<f32>(1.0 / 2.2)) * 1.0;
}}

fn weight_{i}(d: f32) -> f32 {{
    return exp(-d * d * 0.5);
}}

"
        ));
        i += 1;
    }
    s.push_str(
        "@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(src);
    if (gid.x >= dims.x || gid.y >= dims.y) {
        return;
    }
    let uv = vec2<f32>(gid.xy) / vec2<f32>(dims);
    let c = textureLoad(src, vec2<i32>(gid.xy), 0);
    textureStore(dst, vec2<i32>(gid.xy), vec4<f32>(tone_0(c.rgb, 1.0) * uv.x, 1.0));
}
",
    );
    s
}

fn median(v: &mut [Duration]) -> Duration {
    v.sort();
    v[v.len() / 2]
}

/// The 90th percentile (nearest rank) of sorted times.
fn p90(sorted: &[Duration]) -> Duration {
    sorted[(sorted.len() * 9).div_ceil(10).saturating_sub(1)]
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn bare_lint(path: &str, language: Language, text: &str, rounds: usize) -> (Vec<Duration>, usize) {
    let (path, text) = (path.to_string(), text.to_string());
    std::thread::Builder::new()
        .stack_size(halfpixel::driver::STACK_SIZE)
        .spawn(move || {
            let mut times = Vec::new();
            let mut findings = 0;
            for _ in 0..rounds {
                let source = SourceFile::new(&path, language, text.as_str());
                let t = Instant::now();
                let r = halfpixel::lint(&source, &RuleFilter::default());
                times.push(t.elapsed());
                findings = r.diagnostics.len();
                proc_macro2_invalidate(language);
            }
            (times, findings)
        })
        .unwrap()
        .join()
        .unwrap()
}

fn proc_macro2_invalidate(language: Language) {
    if language == Language::Rust {
        proc_macro2::extra::invalidate_current_thread_spans();
    }
}

/// Edits the literal `1.0` at `line`:`col` to `1.25` and back, so every
/// other edit moves the text after it; returns the latency of each round
/// and the findings published last.
fn server_rounds(
    c: &mut client::Client,
    uri: &str,
    line: usize,
    col: usize,
    rounds: usize,
) -> (Vec<Duration>, usize) {
    let mut times = Vec::new();
    let mut findings = 0;
    let mut current = "1.0";
    for v in 2..rounds as i64 + 2 {
        let literal = if v % 2 == 0 { "1.25" } else { "1.0" };
        let range = json!({"start": {"line": line, "character": col}, "end": {"line": line, "character": col + current.len()}});
        let t = Instant::now();
        c.change_range(uri, v, range, literal);
        let d = c.diagnostics(uri, v);
        times.push(t.elapsed());
        findings = d.len();
        current = literal;
    }
    (times, findings)
}

fn main() {
    let rounds: usize = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(30);
    // Other arguments select files by name (`-- 20 wgsl`).
    let only: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a.parse::<usize>().is_err() && !a.starts_with('-'))
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let mut c = client::Client::start(env!("CARGO_BIN_EXE_halfpixel"), dir.path());
    let _ = c.initialize(dir.path(), json!({}), Value::Null);
    let mut quick = client::Client::start(env!("CARGO_BIN_EXE_halfpixel"), dir.path());
    let _ = quick.initialize(dir.path(), json!({}), json!({"debounceMs": 0}));

    println!("halfpixel server: didChange -> publishDiagnostics, {rounds} rounds each, median, p90 (min..max)");
    for (name, language, text) in [
        ("big.rs", Language::Rust, rust_text(10_000)),
        ("impl.rs", Language::Rust, impl_text(10_000)),
        ("big.wgsl", Language::Wgsl, wgsl_text(2_000)),
    ] {
        if !only.is_empty() && !only.iter().any(|o| name.contains(o.as_str())) {
            continue;
        }
        let path = dir.path().join(name);
        let uri = client::uri(&path);
        let lines = text.lines().count();
        // The edited literal: `1.0` on a line in the middle.
        let (line, col) = text
            .lines()
            .enumerate()
            .skip(lines / 2)
            .find_map(|(i, l)| l.find("* 1.0").map(|c| (i, c + 2)))
            .expect("a literal to edit");
        c.open(&uri, language.name(), 1, &text);
        let _ = c.diagnostics(&uri, 1);
        let (mut lsp, published) = server_rounds(&mut c, &uri, line, col, rounds);
        quick.open(&uri, language.name(), 1, &text);
        let _ = quick.diagnostics(&uri, 1);
        let (mut fast, _) = server_rounds(&mut quick, &uri, line, col, rounds);
        let (mut bare, found) = bare_lint(path.to_str().unwrap(), language, &text, rounds);
        let (lsp_min, lsp_max) = (*lsp.iter().min().unwrap(), *lsp.iter().max().unwrap());
        let (bare_min, bare_max) = (*bare.iter().min().unwrap(), *bare.iter().max().unwrap());
        let (fast_min, fast_max) = (*fast.iter().min().unwrap(), *fast.iter().max().unwrap());
        let (lm, bm, fm) = (median(&mut lsp), median(&mut bare), median(&mut fast));
        println!(
            "{name}: {lines} lines, {published} diagnostics published ({found} from the bare lint)\n  \
             server   {:7.1} ms, p90 {:.1} ms ({:.1}..{:.1})\n  \
             no debounce {:4.1} ms, p90 {:.1} ms ({:.1}..{:.1})\n  \
             bare lint {:6.1} ms, p90 {:.1} ms ({:.1}..{:.1})\n  \
             ratio     {:6.2}x the bare lint; goal: under 50 ms",
            ms(lm),
            ms(p90(&lsp)),
            ms(lsp_min),
            ms(lsp_max),
            ms(fm),
            ms(p90(&fast)),
            ms(fast_min),
            ms(fast_max),
            ms(bm),
            ms(p90(&bare)),
            ms(bare_min),
            ms(bare_max),
            lm.as_secs_f64() / bm.as_secs_f64(),
        );
    }
    let _ = c.shutdown();
    let _ = quick.shutdown();
}
