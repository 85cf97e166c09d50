use halfpixel::frontend::wgsl;
use halfpixel::model::{ExprKind, Function, Origin};
use halfpixel::source::{Language, SourceFile};
use std::collections::BTreeMap;

fn dump(f: &Function, text: &str) -> String {
    let mut s = format!("fn {} {:?}\n", f.name, f.stage);
    for (i, b) in f.bindings.iter().enumerate() {
        s += &format!(
            "  b{i} {} {:?} {:?} mut={} `{}`\n",
            b.name,
            b.origin,
            b.ty,
            b.mutated,
            &text[b.span.start..b.span.end]
        );
    }
    for (i, e) in f.exprs.iter().enumerate() {
        s += &format!(
            "  e{i} {:?} {:?}/{} p={:?} `{}`\n",
            e.kind,
            e.ty.scalar,
            e.ty.width,
            e.parent,
            &text[e.span.start..e.span.end]
        );
    }
    s
}

#[test]
fn dump_compute() {
    let text = r#"
@group(0) @binding(0) var img: texture_storage_2d<rgba8unorm, write>;
struct U { resolution: vec2<f32>, }
@group(0) @binding(1) var<uniform> u: U;
@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(img);
    if (gid.x >= dims.x || gid.y >= dims.y) { return; }
    let uv = vec2<f32>(gid.xy) / vec2<f32>(dims);
    let p = (uv + 0.5) * 2.0 - (1.0);
    var acc = 0.0;
    for (var i = 0u; i < 4u; i++) { acc += f32(i) * 0.25 + floor(p.x); }
    let q = p * u.resolution + vec2(acc, round(uv.y));
    textureStore(img, vec2<i32>(gid.xy), vec4<f32>(q, 0.0, 1.0));
}
"#;
    let src = SourceFile::new("a.wgsl", Language::Wgsl, text);
    let l = wgsl::lower(&src);
    for f in &l.model.functions {
        println!("{}", dump(f, text));
    }
    println!("{:?}", l.problems);
    let _ = (ExprKind::Var(0), Origin::Param);
}

/// Corpus statistics (not a unit test): `cargo test --test wgsl_frontend
/// corpus -- --ignored --nocapture` after `make-corpus.sh`.
#[test]
#[ignore]
fn corpus_statistics() {
    let root = std::env::var("HALFPIXEL_CORPUS").unwrap_or("/tmp/halfpixel-corpus".into());
    let lib = wgsl::ShaderLibrary::from_paths(&[&root]);
    let mut files: Vec<_> = walkdir::WalkDir::new(&root)
        .into_iter()
        .flatten()
        .filter(|e| {
            matches!(
                e.path().extension().and_then(|x| x.to_str()),
                Some("wgsl" | "wesl")
            )
        })
        .map(|e| e.path().to_path_buf())
        .collect();
    files.sort();
    let (mut ok, mut skipped, mut fns) = (0, 0, 0);
    let mut reasons: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for p in &files {
        let text = std::fs::read_to_string(p).unwrap();
        let src = SourceFile::new(p, Language::Wgsl, text);
        let l = wgsl::lower_with_library(&src, &lib);
        if l.analysed {
            ok += 1;
            fns += l.model.functions.len();
        } else {
            skipped += 1;
            let msg = l
                .problems
                .first()
                .map(|p| p.message.clone())
                .unwrap_or_default();
            println!("skipped {}: {msg}", p.display());
            let key: String = msg
                .split(" at ")
                .next()
                .unwrap_or("")
                .chars()
                .take(60)
                .collect();
            reasons
                .entry(key)
                .or_default()
                .push(p.display().to_string());
        }
    }
    for (r, v) in &reasons {
        println!("{:4} {r}", v.len());
    }
    println!("wgsl: {ok} analysed, {skipped} skipped ({fns} functions)");
}
