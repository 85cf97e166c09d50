use halfpixel::frontend::wgsl;
use halfpixel::source::{Language, SourceFile};
use halfpixel_flow::dump;
use halfpixel_flow::ir::{BinOp, Builtin, Callee, Function, Op, Scalar, Stage, Value};
use std::collections::BTreeMap;

/// `f` in the IR, each value followed by its text.
fn dump(f: &Function, text: &str) -> String {
    let mut s = format!("fn {} {:?}\n", f.name, f.stage);
    for p in &f.params {
        let t = &text[p.span.start..p.span.end];
        s += &format!("  param {} {:?} {:?} `{t}`\n", p.name, p.builtin, p.ty);
    }
    for (i, v) in f.values.iter().enumerate() {
        let t = &text[v.span.start..v.span.end];
        s += &format!("  v{i} = {} {:?} `{t}`\n", dump::op(&v.op), v.name);
    }
    s
}

fn lower(text: &str) -> halfpixel::frontend::Lowered {
    wgsl::lower(&SourceFile::new("a.wgsl", Language::Wgsl, text))
}

fn find<'a>(l: &'a halfpixel::frontend::Lowered, name: &str) -> &'a Function {
    l.flow
        .functions
        .iter()
        .find(|f| f.name == name)
        .expect("function")
}

/// The text of each value of `f`.
fn texts<'a>(f: &Function, text: &'a str) -> Vec<&'a str> {
    f.values
        .iter()
        .map(|v| &text[v.span.start..v.span.end])
        .collect()
}

/// The value of `f` whose text is `what`.
fn value<'a>(f: &'a Function, text: &str, what: &str) -> &'a Value {
    f.values
        .iter()
        .find(|v| &text[v.span.start..v.span.end] == what)
        .unwrap_or_else(|| panic!("no value `{what}`:\n{}", dump(f, text)))
}

const COMPUTE: &str = r#"
@group(0) @binding(0) var img: texture_storage_2d<rgba8unorm, write>;
@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(img);
    if (gid.x >= dims.x) { return; }
    let uv = vec2<f32>(gid.xy) / vec2<f32>(dims);
    textureStore(img, vec2<i32>(gid.xy), vec4<f32>(uv, 0.0, 1.0));
}
"#;

#[test]
fn compute_shader_builtins_and_spans() {
    let l = lower(COMPUTE);
    assert!(l.analysed, "{:?}", l.problems);
    let f = find(&l, "main");
    assert_eq!(f.stage, Some(Stage::Compute));
    let gid = f.params.iter().find(|p| p.name == "gid").unwrap();
    assert_eq!(gid.builtin, Some(Builtin::InvocationId));
    let t = texts(f, COMPUTE);
    assert!(
        t.contains(&"vec2<f32>(gid.xy) / vec2<f32>(dims)"),
        "{}",
        dump(f, COMPUTE)
    );
    assert!(t.contains(&"textureDimensions(img)"));
    let div = f
        .values
        .iter()
        .find(|v| matches!(v.op, Op::Binary(BinOp::Div, ..)))
        .unwrap();
    let Op::Binary(_, a, b) = div.op else {
        unreachable!()
    };
    assert!(matches!(f.op(a), Op::Cast(_)));
    assert!(f.value(a).ty.is_float());
    let Op::Cast(dims) = *f.op(b) else { panic!() };
    // `dims` is the value of its `let`, spanned by its initializer
    let dims = f.value(dims);
    assert_eq!(dims.name.as_deref(), Some("dims"));
    assert_eq!(
        &COMPUTE[dims.span.start..dims.span.end],
        "textureDimensions(img)"
    );
    assert!(matches!(&dims.op, Op::Call(Callee::Path(n), _) if n == "textureDimensions"));
    assert!(dims.ty.is_unsigned());
    // every span lies inside the function
    for v in &f.values {
        assert!(f.span.contains(v.span), "{v:?}\n{}", dump(f, COMPUTE));
    }
}

const FRAGMENT: &str = r#"
struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}
@fragment
fn fs(in: VertexOutput) -> @location(0) vec4<f32> {
    let p = in.clip_position.xy + 0.5;
    return vec4<f32>(p, in.uv);
}
@fragment
fn fs2(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(round(pos.xy), 0.0, 1.0);
}
"#;

#[test]
fn fragment_position_param_and_struct_member() {
    let l = lower(FRAGMENT);
    assert!(l.analysed, "{:?}", l.problems);
    let f = find(&l, "fs");
    assert_eq!(f.stage, Some(Stage::Fragment));
    // a struct parameter is one parameter per member: `in.clip_position`
    // is the fragment position, `in.uv` an ordinary parameter
    let position = f
        .params
        .iter()
        .position(|p| p.builtin == Some(Builtin::FragPosition))
        .expect("in.clip_position is a FragPosition builtin");
    assert_eq!(f.params[position].name, "in.clip_position");
    let uv = f.params.iter().find(|p| p.name == "in.uv").unwrap();
    assert_eq!(uv.builtin, None);
    let xy = value(f, FRAGMENT, "in.clip_position.xy");
    let Op::Field(member, _) = xy.op else {
        panic!("{}", dump(f, FRAGMENT))
    };
    assert_eq!(f.op(member), &Op::Param(position));
    assert!(texts(f, FRAGMENT).contains(&"in.clip_position.xy + 0.5"));
    let f2 = find(&l, "fs2");
    let pos = f2.params.iter().find(|p| p.name == "pos").unwrap();
    assert_eq!(pos.builtin, Some(Builtin::FragPosition));
    assert!(texts(f2, FRAGMENT).contains(&"round(pos.xy)"));
}

#[test]
fn naga_oil_file_keeps_spans() {
    let mut lib = wgsl::ShaderLibrary::new();
    lib.add(
        "lib/view.wgsl",
        "#define_import_path my::view\nstruct View { viewport: vec4<f32>, }\n@group(0) @binding(0) var<uniform> view: View;\nfn size() -> vec2<f32> { return view.viewport.zw; }\n",
    );
    let text = "#import my::view::{view, View}\n#import my::view as v\n#ifdef FEATURE\nfn nope() -> i32 { return undefined_thing; }\n#else\n@fragment\nfn fs(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {\n    let uv = (p.xy + 0.5) / view.viewport.zw * v::size();\n    return vec4<f32>(uv, 0.0, 1.0);\n}\n#endif\n";
    let src = SourceFile::new("shader.wgsl", Language::Wgsl, text);
    let l = wgsl::lower_with_library(&src, &lib);
    assert!(l.analysed, "{:?}", l.problems);
    assert_eq!(l.flow.functions.len(), 1);
    let f = find(&l, "fs");
    let t = texts(f, text);
    assert!(
        t.contains(&"(p.xy + 0.5) / view.viewport.zw * v::size()"),
        "{t:?}"
    );
    assert!(t.contains(&"view.viewport"));
    assert!(t.contains(&"v::size()"));
}

#[test]
fn unresolved_import_is_reported() {
    let text = "#import nowhere::thing\nfn f() -> f32 { return thing(1.0); }\n";
    let l = lower(text);
    assert!(!l.analysed);
    assert_eq!(l.problems.len(), 1);
    assert!(
        l.problems[0].message.contains("nowhere::thing"),
        "{:?}",
        l.problems
    );
    let broken = lower("fn f( { let");
    assert!(!broken.analysed);
    assert_eq!(broken.problems.len(), 1);
}

#[test]
fn embedded_spans_are_shifted() {
    let rust = "const S: &str = r#\"@fragment fn fs(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> { return p + 0.5; }\"#;";
    let start = rust.find("@fragment").unwrap();
    let end = rust.rfind("\"#").unwrap();
    let l = wgsl::lower_embedded(&rust[start..end], start, &wgsl::ShaderLibrary::new());
    assert!(l.analysed, "{:?}", l.problems);
    let f = find(&l, "fs");
    assert!(texts(f, rust).contains(&"p + 0.5"));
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
            fns += l.flow.functions.len();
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

fn lower_in(lib: &wgsl::ShaderLibrary, path: &str, text: &str) -> halfpixel::frontend::Lowered {
    wgsl::lower_with_library(&SourceFile::new(path, Language::Wgsl, text), lib)
}

#[test]
fn naga_oil_virtual_and_override_fn() {
    let mut lib = wgsl::ShaderLibrary::new();
    let m = "#define_import_path m\nvirtual fn inner(a: f32) -> f32 { return a * 2.0; }\nfn outer() -> f32 { return inner(1.0); }\n";
    lib.add("lib/m.wgsl", m);
    assert!(lower_in(&lib, "lib/m.wgsl", m).analysed);
    let top = "#import m\noverride fn m::inner(a: f32) -> f32 { return a * 3.0; }\nfn top() -> f32 { return m::outer(); }\n";
    let l = lower_in(&lib, "top.wgsl", top);
    assert!(l.analysed, "{:?}", l.problems);
    let f = find(&l, "m__inner");
    assert!(texts(f, top).contains(&"a * 3.0"));
    // overriding a function that is not virtual is naga_oil's error too
    let bad = "#import m\noverride fn m::outer() -> f32 { return 9.0; }\n";
    let l = lower_in(&lib, "bad.wgsl", bad);
    assert!(!l.analysed);
    assert!(l.problems[0].message.contains("is not a `virtual fn`"));
}

#[test]
fn legacy_item_import_syntax() {
    let mut lib = wgsl::ShaderLibrary::new();
    lib.add(
        "lib/consts.wgsl",
        "#define_import_path consts\nconst X: u32 = 1u;\nfn double(v: u32) -> u32 { return v * 2u; }\n",
    );
    let text = "#import consts X, double\nfn main() -> u32 { return double(X); }\n";
    let l = lower_in(&lib, "top.wgsl", text);
    assert!(l.analysed, "{:?}", l.problems);
}

#[test]
fn def_search_picks_a_configuration_that_declares_the_missing_names() {
    let lib = wgsl::ShaderLibrary::new();
    // neither "no defs" (no `T`) nor "all defs" (`T` twice) compiles
    let text = "#ifdef LOW\nconst T: f32 = 0.1;\n#endif\n#ifdef HIGH\nconst T: f32 = 0.2;\n#endif\n@compute @workgroup_size(8)\nfn main(@builtin(global_invocation_id) gid: vec3<u32>) {\n    let x = f32(gid.x) * T;\n}\n";
    let l = lower_in(&lib, "a.wgsl", text);
    assert!(l.analysed, "{:?}", l.problems);
    let f = find(&l, "main");
    assert!(texts(f, text).contains(&"f32(gid.x) * T"));
}

#[test]
fn names_from_include_files_next_to_the_shader() {
    // iced joins `quad.wgsl` and `quad/solid.wgsl` at run time
    let mut lib = wgsl::ShaderLibrary::new();
    lib.add(
        "shader/quad.wgsl",
        "struct Globals { scale: f32, }\n@group(0) @binding(0) var<uniform> globals: Globals;\n",
    );
    let text = "@fragment\nfn fs(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {\n    return vec4<f32>(p.xy * globals.scale, 0.0, 1.0);\n}\n";
    lib.add("shader/quad/solid.wgsl", text);
    let l = lower_in(&lib, "shader/quad/solid.wgsl", text);
    assert!(l.analysed, "{:?}", l.problems);
    assert!(texts(find(&l, "fs"), text).contains(&"p.xy * globals.scale"));
    // a name nothing defines is stubbed: the file is analysed partially,
    // and says which names were stubbed
    let l = lower_in(&lib, "other/x.wgsl", "fn f() -> f32 { return zdd; }\n");
    assert!(l.analysed && l.problems.is_empty(), "{:?}", l.problems);
    assert_eq!(
        l.depth,
        halfpixel::frontend::Depth::Partial("undefined names stubbed: `zdd`".into())
    );
}

#[test]
fn for_loop_variable_is_a_header_phi() {
    let text = "@group(0) @binding(0) var<storage, read_write> out: array<f32>;\nfn f(n: u32) {\n    for (var i = 0u; i < n; i++) {\n        out[i] = f32(i) / f32(n);\n    }\n    for (var j = 0u; j < n; j++) {\n        j += 1u;\n    }\n}\n";
    let l = lower(text);
    assert!(l.analysed, "{:?}", l.problems);
    // `i` is a header phi of its initializer and `i++`, branching on
    // `i < n`; `j` mutated in the body too
    assert_eq!(
        dump::module(&l.flow),
        "fn f(n: u32) {
bb0:
  v0 = param 0 `n`: u32
  v1 = const 0 `i`: u32
  v2 = const 0 `j`: u32
  jump bb1
bb1: ; preds bb0, bb3
  v3 = phi [bb0: v1] [bb3: v12] `i`: u32
  v4 = v3 < v0: bool
  branch v4 bb3 bb2
bb2: ; preds bb1
  jump bb4
bb3: ; preds bb1
  v5 = cast v3: f32
  v6 = cast v0: f32
  v7 = v5 / v6: f32
  v8 = global out: ?
  v9 = v8[v3]: f32
  v10 = opaque(v9, v7): ?
  v11 = const 1: u32
  v12 = v3 + v11 `i`: u32
  jump bb1
bb4: ; preds bb2, bb6
  v13 = phi [bb2: v2] [bb6: v18] `j`: u32
  v14 = v13 < v0: bool
  branch v14 bb6 bb5
bb5: ; preds bb4
  return
bb6: ; preds bb4
  v15 = const 1: u32
  v16 = v13 + v15 `j`: u32
  v17 = const 1: u32
  v18 = v16 + v17 `j`: u32
  jump bb4
}
"
    );
    let f = find(&l, "f");
    let t = texts(f, text);
    assert_eq!((t[1], t[4], t[7]), ("0u", "i < n", "f32(i) / f32(n)"));
}

fn lint_wgsl(text: &str) -> halfpixel::FileReport {
    halfpixel::lint(
        &SourceFile::new("a.wgsl", Language::Wgsl, text),
        &halfpixel::RuleFilter::default(),
    )
}

fn finding_lines(text: &str, r: &halfpixel::FileReport) -> Vec<(usize, &'static str)> {
    let src = SourceFile::new("a.wgsl", Language::Wgsl, text);
    r.diagnostics
        .iter()
        .map(|d| (src.line_col(d.primary.span.start).line, d.rule))
        .collect()
}

const BRANCHES: &str = "@group(0) @binding(0) var<storage, read_write> out: array<f32>;
@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = vec2<u32>(640u, 480u);
#ifdef HIGH_QUALITY
    let uv = vec2<f32>(gid.xy) / vec2<f32>(dims);
#else ifdef LOW_QUALITY
    let uv = vec2<f32>(gid.xy) / vec2<f32>(dims - 1u);
#else
    let uv = (vec2<f32>(gid.xy) + 0.5) / vec2<f32>(dims);
#endif
#ifndef NO_EXTRA
    let extra = vec2<f32>(gid.xy) / vec2<f32>(dims);
#else
    let extra = vec2<f32>(0.0);
#endif
#if SAMPLES == 4
    let s = vec2<f32>(gid.xy) / vec2<f32>(dims);
#else
    let s = vec2<f32>(0.5);
#endif
    out[gid.x] = uv.x + extra.x + s.x;
}
";

#[test]
fn every_ifdef_branch_is_linted_once() {
    let r = lint_wgsl(BRANCHES);
    assert!(r.analysed, "{:?}", r.problems);
    // line 6 (`#ifdef`), 8 (`#else ifdef`), 13 (outside the `#else` of
    // `#ifndef`, shared by most configurations: reported once) and 18
    // (`#if SAMPLES == 4`)
    assert_eq!(
        finding_lines(BRANCHES, &r),
        vec![
            (6, "missing-half-offset"),
            (8, "corner-aligned-extent"),
            (13, "missing-half-offset"),
            (18, "missing-half-offset"),
        ]
    );
    assert_eq!(r.lines.conditional, 7);
    assert_eq!(r.lines.covered, 7);
    assert!(r.lines.configurations >= 4, "{:?}", r.lines);
}

#[test]
fn a_branch_that_does_not_compile_stays_uncovered() {
    let text = "fn f(x: u32) -> f32 {\n#ifdef BROKEN\n    return undefined_thing;\n#endif\n    return f32(x);\n}\n";
    let r = lint_wgsl(text);
    assert!(r.analysed && r.problems.is_empty(), "{:?}", r.problems);
    assert_eq!((r.lines.conditional, r.lines.covered), (1, 0));
}

#[test]
fn push_constant_address_space_is_accepted() {
    let text = "struct P { size: vec2<u32> }\nvar<push_constant> pc: P;\n@compute @workgroup_size(8, 8)\nfn main(@builtin(global_invocation_id) gid: vec3<u32>) {\n    let uv = vec2<f32>(gid.xy) / vec2<f32>(pc.size);\n}\n";
    let r = lint_wgsl(text);
    assert!(r.analysed && r.problems.is_empty(), "{:?}", r.problems);
    assert_eq!(finding_lines(text, &r), vec![(5, "missing-half-offset")]);
}

#[test]
fn undefined_names_are_stubbed_and_the_rest_is_linted() {
    // a fragment joined at run time: `effect`, `params` and `CALL_EFFECTS`
    // are defined by the host program
    let text = "@compute @workgroup_size(8, 8)\nfn main(@builtin(global_invocation_id) gid: vec3<u32>) {\n    let c = effect(gid.x) * params[0].x * cam.exposure.x * lights[1].color.y;\n    let uv = vec2<f32>(gid.xy) / vec2<f32>(textureDimensions(img));\n    CALL_EFFECTS;\n}\n@group(0) @binding(0) var img: texture_2d<f32>;\n";
    let r = lint_wgsl(text);
    assert!(r.analysed && r.problems.is_empty(), "{:?}", r.problems);
    let halfpixel::frontend::Depth::Partial(why) = &r.depth else {
        panic!("{:?}", r.depth);
    };
    for n in [
        "`effect`",
        "`params`",
        "`cam`",
        "`lights`",
        "`CALL_EFFECTS`",
    ] {
        assert!(why.contains(n), "{why}");
    }
    assert_eq!(finding_lines(text, &r), vec![(4, "missing-half-offset")]);
}

#[test]
fn templates_and_fixtures_that_do_not_compile_are_skipped_not_errors() {
    let lib = wgsl::ShaderLibrary::new();
    let template = "@group(0) @binding(0) var<storage, read> a: array<{{type}}>;\n";
    let l = lower_in(&lib, "shaders/copy.wgsl", template);
    assert!(!l.analysed && l.problems.is_empty(), "{:?}", l.problems);
    let halfpixel::frontend::Depth::Skipped(why) = &l.depth else {
        panic!("{:?}", l.depth);
    };
    assert!(why.starts_with("a shader template"), "{why}");
    assert!(why.contains("1:"), "{why}");
    let fixture = "fn f() -> f32 { return 1.0 +; }\n";
    let l = lower_in(&lib, "crate/tests/error_test/parse_err.wgsl", fixture);
    assert!(l.problems.is_empty(), "{:?}", l.problems);
    assert!(
        matches!(&l.depth, halfpixel::frontend::Depth::Skipped(w) if w.starts_with("a test fixture")),
        "{:?}",
        l.depth
    );
    // the same text elsewhere is a parse error
    let l = lower_in(&lib, "src/shader.wgsl", fixture);
    assert!(!l.analysed && l.problems.len() == 1, "{:?}", l.problems);
    assert_eq!(l.depth, halfpixel::frontend::Depth::Full);
}

#[test]
fn a_statement_naga_rejects_is_left_out_and_the_rest_keeps_its_types() {
    // a built-in called with too few arguments: naga's front end rejects
    // the statement, not the declarations around it
    let text = "var<workgroup> n: atomic<u32>;\n@compute @workgroup_size(8)\nfn main(@builtin(global_invocation_id) gid: vec3<u32>) {\n    let x = f32(gid.x) * 0.5;\n    atomicAdd(&n);\n    let y = x + 1.0;\n}\n";
    let l = lower(text);
    assert!(l.analysed && l.problems.is_empty(), "{:?}", l.problems);
    let halfpixel::frontend::Depth::Partial(why) = &l.depth else {
        panic!("{:?}", l.depth)
    };
    assert!(why.contains("statements left out: 5:5 ("), "{why}");
    let f = find(&l, "main");
    // the statement after the left-out one
    assert_eq!(value(f, text, "x + 1.0").ty.scalar, Scalar::Float);
    assert!(!texts(f, text).iter().any(|t| t.contains("atomicAdd")));
}

#[test]
fn atomics_read_without_atomic_load_are_read_as_values() {
    let text = "var<workgroup> h: array<atomic<u32>, 4>;\n@compute @workgroup_size(4)\nfn main(@builtin(local_invocation_index) i: u32) {\n    let a = h[i] + atomicLoad(&h[0]);\n    atomicAdd(&h[i], a);\n}\n";
    let l = lower(text);
    assert!(l.analysed && l.problems.is_empty(), "{:?}", l.problems);
    let halfpixel::frontend::Depth::Partial(why) = &l.depth else {
        panic!("{:?}", l.depth)
    };
    assert!(why.contains("atomics read as plain values"), "{why}");
    assert!(why.contains("statements left out: 5:5"), "{why}");
    let f = find(&l, "main");
    // the direct read
    let read = value(f, text, "h[i]");
    assert_eq!(read.ty.scalar, Scalar::Int { signed: false });
}

#[test]
fn a_shader_the_validator_rejects_is_typed_by_naga_and_says_why() {
    // the helper returns a vector where a scalar is declared: the
    // validator rejects the module; every expression naga can type keeps
    // its type
    let text = "fn lum(c: vec3<f32>) -> f32 {\n    return c;\n}\n@compute @workgroup_size(8)\nfn main(@builtin(global_invocation_id) gid: vec3<u32>) {\n    let x = f32(gid.x) / 64.0;\n}\n";
    let l = lower(text);
    assert!(l.analysed && l.problems.is_empty(), "{:?}", l.problems);
    let halfpixel::frontend::Depth::Unvalidated(why) = &l.depth else {
        panic!("{:?}", l.depth)
    };
    assert!(
        why.starts_with("naga's validator rejects it: 1:8: Function [0] 'lum' is invalid"),
        "{why}"
    );
    assert!(
        why.contains("does not match the declared return type"),
        "{why}"
    );
    let f = find(&l, "main");
    let div = value(f, text, "f32(gid.x) / 64.0");
    assert_eq!(div.ty.scalar, Scalar::Float);
}

#[test]
fn colliding_bindings_do_not_make_a_shader_unvalidated() {
    let text = "@group(0) @binding(0) var<uniform> a: vec4<f32>;\n@group(0) @binding(0) var<uniform> b: vec4<f32>;\n@fragment\nfn fs() -> @location(0) vec4<f32> {\n    return a + b;\n}\n";
    let l = lower(text);
    assert!(l.analysed && l.problems.is_empty(), "{:?}", l.problems);
    assert_eq!(l.depth, halfpixel::frontend::Depth::Full);
    // still counted as a shader naga rejects: a fix must not add one
    assert_eq!(l.invalid_shaders, 1);
}

#[test]
fn a_rejected_statement_that_writes_a_local_is_not_left_out() {
    // leaving out the assignment would hide the write to `p`: the file is
    // not analysed rather than analysed wrongly
    let text = "@compute @workgroup_size(8)\nfn main(@builtin(global_invocation_id) gid: vec3<u32>) {\n    var p = vec2<f32>(gid.xy);\n    p = select(p + 0.5);\n    let uv = p / 64.0;\n}\n";
    let l = lower(text);
    assert!(!l.analysed, "{:?}", l.depth);
    assert!(l.problems[0].message.contains("wrong number of arguments"));
    // nor a call that writes a local through a pointer
    let text = "@compute @workgroup_size(8)\nfn main(@builtin(global_invocation_id) gid: vec3<u32>) {\n    var x = gid.x;\n    atomicAdd(&x, 1u);\n}\n";
    let l = lower(text);
    assert!(!l.analysed, "{:?}", l.depth);
}

/// Imported functions are named by their import path however the file
/// names them, so the API table knows bevy_pbr's samplers: a neighbour
/// picked by `sample_disk` around a pixel's corner and truncated is
/// reported, one picked around its center is not.
#[test]
fn imported_samplers_are_known_by_import_path() {
    let mut lib = wgsl::ShaderLibrary::new();
    lib.add(
        "bevy_pbr/utils.wgsl",
        "#define_import_path bevy_pbr::utils\n\
         fn rand_f(state: ptr<function, u32>) -> f32 {\n    *state = *state * 1664525u + 1013904223u;\n    return f32(*state >> 8u) / 16777216.0;\n}\n\
         fn sample_disk(radius: f32, state: ptr<function, u32>) -> vec2<f32> {\n    let angle = rand_f(state) * 6.2831853;\n    return vec2(cos(angle), sin(angle)) * sqrt(rand_f(state)) * radius;\n}\n",
    );
    let text = "#import bevy_pbr::utils::{rand_f, sample_disk}\n\
                #import bevy_pbr::utils as u\n\
                @group(0) @binding(0) var history: texture_2d<f32>;\n\
                fn pick(pixel: vec2<u32>, radius: f32, rng: ptr<function, u32>) -> vec2<u32> {\n    \
                    let corner = vec2<u32>(max(vec2<f32>(pixel) + sample_disk(radius, rng), vec2(0.0)));\n    \
                    let center = vec2<u32>(vec2<f32>(pixel) + 0.5 + u::sample_disk(radius, rng));\n    \
                    return corner + center;\n}\n\
                @compute @workgroup_size(8, 8)\n\
                fn main(@builtin(global_invocation_id) gid: vec3<u32>) {\n    \
                    var rng = gid.x * 7u + gid.y;\n    \
                    let texel = textureLoad(history, pick(gid.xy, 3.0, &rng), 0);\n}\n";
    let source = SourceFile::new("a.wgsl", Language::Wgsl, text);
    let r = halfpixel::lint_with(&source, &halfpixel::RuleFilter::default(), &lib);
    assert!(r.problems.is_empty(), "{:?}", r.problems);
    assert_eq!(
        finding_lines(text, &r),
        [(5, "corner-centered-jitter")],
        "{:?}",
        r.diagnostics
    );
    let l = lower_in(&lib, "a.wgsl", text);
    let paths: Vec<&str> = l.flow.functions[0]
        .values
        .iter()
        .filter_map(|v| match &v.op {
            halfpixel_flow::ir::Op::Call(halfpixel_flow::ir::Callee::Path(p), _) => {
                Some(p.as_str())
            }
            _ => None,
        })
        .filter(|p| p.contains("sample_disk"))
        .collect();
    assert_eq!(
        paths,
        [
            "bevy_pbr::utils::sample_disk",
            "bevy_pbr::utils::sample_disk"
        ]
    );
}
