//! Snapshots of the WGSL front end's control-flow IR
//! (`halfpixel_flow::dump`): each one read and checked by hand.

use halfpixel::frontend::wgsl::{lower_embedded, lower_with_library, ShaderLibrary};
use halfpixel::frontend::Lowered;
use halfpixel::source::{Language, SourceFile};
use halfpixel_flow::ir::{Builtin, Callee, Module, Op, Stage};

fn lower_ir(source: &SourceFile, library: &ShaderLibrary) -> (Lowered, Module) {
    let mut l = lower_with_library(source, library);
    let m = std::mem::take(&mut l.flow);
    (l, m)
}

fn lower_ir_embedded(text: &str, at: usize, library: &ShaderLibrary) -> (Lowered, Module) {
    let mut l = lower_embedded(text, at, library);
    let m = std::mem::take(&mut l.flow);
    (l, m)
}

fn ir(text: &str) -> Module {
    let source = SourceFile::new("t.wgsl", Language::Wgsl, text);
    let (lowered, module) = lower_ir(&source, &ShaderLibrary::new());
    assert!(lowered.analysed, "{:?}", lowered.problems);
    module
}

fn dump(text: &str) -> String {
    halfpixel_flow::dump::module(&ir(text))
}

/// The text of value `v` of function `f`.
fn text_of<'a>(text: &'a str, m: &Module, f: usize, v: usize) -> &'a str {
    let s = m.functions[f].values[v].span;
    &text[s.start..s.end]
}

/// `f32(gid.x) / f32(dims.x)`: the invocation id is a builtin parameter, `textureDimensions` a path call, the division spans its text.
#[test]
fn compute_normalized_invocation_id() {
    assert_eq!(
        dump(COMPUTE),
        "@Compute fn main(gid: vec3<u32> @InvocationId) {
bb0:
  v0 = param 0 `gid`: vec3<u32>
  v1 = global src: ?
  v2 = call textureDimensions(v1) `dims`: vec2<u32>
  v3 = v0.x: u32
  v4 = cast v3: f32
  v5 = v2.x: u32
  v6 = cast v5: f32
  v7 = v4 / v6 `u`: f32
  return
}
"
    );
}

/// A struct-typed entry-point parameter is one parameter per member; `in.position` is the `@FragPosition` member itself.
#[test]
fn fragment_struct_position() {
    assert_eq!(
        dump(FRAGMENT),
        "@Fragment fn fs(in.position: vec4<f32> @FragPosition, in.uv: vec2<f32>) {
bb0:
  v0 = param 0 `in.position`: vec4<f32>
  v1 = param 1 `in.uv`: vec2<f32>
  v2 = construct(v0, v1) `in`: ?
  v3 = v0.xy: vec2<f32>
  v4 = const 0.5: f32
  v5 = construct(v4, v4): vec2<f32>
  v6 = v3 + v5 `p`: vec2<f32>
  v7 = construct(v6, v1): vec4<f32>
  return v7
}
"
    );
}

/// `for (var i = 0u; i <= 7u; i++)`: a header phi for `i`, branching on `i <= 7u` (naga's `if !(cond) { break; }` goes straight to the exit); the store to a global is opaque.
#[test]
fn inclusive_for_loop() {
    assert_eq!(
        dump(FOR_LOOP),
        "@Compute fn main() {
bb0:
  v0 = const 0 `i`: u32
  jump bb1
bb1: ; preds bb0, bb3
  v1 = phi [bb0: v0] [bb3: v11] `i`: u32
  v2 = const 7: u32
  v3 = v1 <= v2: bool
  branch v3 bb3 bb2
bb2: ; preds bb1
  return
bb3: ; preds bb1
  v4 = cast v1: f32
  v5 = const 7: f32
  v6 = v4 / v5: f32
  v7 = global out: ?
  v8 = v7[v1]: f32
  v9 = opaque(v8, v6): ?
  v10 = const 1: u32
  v11 = v1 + v10 `i`: u32
  jump bb1
}
"
    );
}

/// `var x: u32;` is zero until stored: the first `f32(x)` reads `const 0`, the second `gid.x`.
#[test]
fn load_before_store_sees_zero() {
    assert_eq!(
        dump(STORE_ORDER),
        "@Compute fn main(gid: vec3<u32> @InvocationId) {
bb0:
  v0 = param 0 `gid`: vec3<u32>
  v1 = const 0 `x`: u32
  v2 = global src: ?
  v3 = call textureDimensions(v2) `dims`: vec2<u32>
  v4 = cast v1: f32
  v5 = v3.x: u32
  v6 = cast v5: f32
  v7 = v4 / v6 `u`: f32
  v8 = v0.x `x`: u32
  v9 = cast v8: f32
  v10 = v3.x: u32
  v11 = cast v10: f32
  v12 = v9 / v11 `w`: f32
  return
}
"
    );
}

/// Stores in both branches of an `if` meet in a phi.
#[test]
fn if_else_joins_with_phi() {
    assert_eq!(
        dump(IF_ELSE),
        "@Fragment fn fs(pos: vec4<f32> @FragPosition) {
bb0:
  v0 = param 0 `pos`: vec4<f32>
  v1 = const 0 `c`: f32
  v2 = v0.x: f32
  v3 = const 10: f32
  v4 = v2 < v3: bool
  branch v4 bb2 bb3
bb1: ; preds bb2, bb3
  v8 = phi [bb2: v6] [bb3: v7] `c`: f32
  v9 = construct(v8, v8, v8, v8): vec4<f32>
  return v9
bb2: ; preds bb0
  v5 = v0.x: f32
  v6 = call floor(v5) `c`: f32
  jump bb1
bb3: ; preds bb0
  v7 = const 1 `c`: f32
  jump bb1
}
"
    );
}

/// A helper called from the entry point is `Callee::Local`, its parameters plain.
#[test]
fn helper_call_is_local() {
    assert_eq!(
        dump(HELPER),
        "fn norm(i: u32, n: u32) {
bb0:
  v0 = param 0 `i`: u32
  v1 = param 1 `n`: u32
  v2 = cast v0: f32
  v3 = cast v1: f32
  v4 = v2 / v3: f32
  return v4
}

@Compute fn main(gid: vec3<u32> @InvocationId, groups: vec3<u32> @NumWorkgroups) {
bb0:
  v0 = param 0 `gid`: vec3<u32>
  v1 = param 1 `groups`: vec3<u32>
  v2 = v0.x: u32
  v3 = v1.x: u32
  v4 = const 8: u32
  v5 = v3 * v4: u32
  v6 = call fn#0(v2, v5): f32
  return
}
"
    );
}

/// `loop` with `continue`, `discard` and `break if`, then a `while` with a `break`.
#[test]
fn loop_continue_break_if_discard_while() {
    assert_eq!(
        dump(LOOPS),
        "@Fragment fn fs(pos: vec4<f32> @FragPosition) {
bb0:
  v0 = param 0 `pos`: vec4<f32>
  v1 = const 0 `n`: i32
  v2 = const 0 `acc`: f32
  jump bb1
bb1: ; preds bb0, bb4
  v8 = phi [bb0: v2] [bb4: v16] `acc`: f32
  v3 = phi [bb0: v1] [bb4: v5] `n`: i32
  v4 = const 1: i32
  v5 = v3 + v4 `n`: i32
  v6 = const 3: i32
  v7 = v5 == v6: bool
  branch v7 bb4 bb3
bb2: ; preds bb4
  jump bb7
bb3: ; preds bb1
  v9 = v0.x: f32
  v10 = v8 > v9: bool
  branch v10 bb6 bb5
bb4: ; preds bb1, bb5
  v16 = phi [bb1: v8] [bb5: v12] `acc`: f32
  v14 = const 8: i32
  v15 = v5 >= v14: bool
  branch v15 bb2 bb1
bb5: ; preds bb3
  v11 = const 0.25: f32
  v12 = v8 + v11 `acc`: f32
  jump bb4
bb6: ; preds bb3
  unreachable
bb7: ; preds bb2, bb10
  v17 = phi [bb2: v16] [bb10: v23] `acc`: f32
  v18 = const 100: f32
  v19 = v17 < v18: bool
  branch v19 bb9 bb8
bb8: ; preds bb7, bb9
  v25 = construct(v17, v17, v17, v17): vec4<f32>
  return v25
bb9: ; preds bb7
  v20 = const 50: f32
  v21 = v17 > v20: bool
  branch v21 bb8 bb10
bb10: ; preds bb9
  v22 = const 2: f32
  v23 = v17 * v22 `acc`: f32
  jump bb7
}
"
    );
}

/// A switch dispatches by equality tests; `case 0u, 1u` falls through; a case may return.
#[test]
fn switch_dispatch_and_fallthrough() {
    assert_eq!(
        dump(SWITCH),
        "fn pick(k: u32) {
bb0:
  v0 = param 0 `k`: u32
  v1 = const 0 `r`: f32
  v2 = const 0: u32
  v3 = v0 == v2: bool
  branch v3 bb2 bb6
bb1: ; preds bb3, bb5
  v11 = phi [bb3: v8] [bb5: v10] `r`: f32
  return v11
bb2: ; preds bb0
  jump bb3
bb3: ; preds bb6, bb2
  v8 = const 1 `r`: f32
  jump bb1
bb4: ; preds bb7
  v9 = const 2 `r`: f32
  return v9
bb5: ; preds bb7
  v10 = const 3 `r`: f32
  jump bb1
bb6: ; preds bb0
  v4 = const 1: u32
  v5 = v0 == v4: bool
  branch v5 bb3 bb7
bb7: ; preds bb6
  v6 = const 2: u32
  v7 = v0 == v6: bool
  branch v7 bb4 bb5
}
"
    );
}

/// A struct `var` is a variable per member; a vector store `p.y = 2.0` rebuilds the vector.
#[test]
fn struct_vars_are_field_sensitive() {
    assert_eq!(
        dump(FIELDS),
        "fn area(b: ?) {
bb0:
  v0 = param 0 `b`: ?
  v1 = const 0: f32
  v2 = construct(v1, v1): vec2<f32>
  v3 = global params: ?
  v4 = v3.hi `p`: vec2<f32>
  v5 = construct(v2, v4) `s`: ?
  v6 = v0.hi: vec2<f32>
  v7 = v6.y: f32
  v8 = v2.y: f32
  v9 = construct(v7, v8): vec2<f32>
  v10 = const 2: f32
  v11 = v4.x: f32
  v12 = construct(v11, v10): vec2<f32>
  v13 = v9.x: f32
  v14 = v4.y: f32
  v15 = v13 * v14: f32
  v16 = v12.y: f32
  v17 = v15 + v16: f32
  v18 = v9.y: f32
  v19 = v17 + v18: f32
  return v19
}
"
    );
}

/// Values, parameters and functions span the user's text.
#[test]
fn spans_are_the_files() {
    let m = ir(COMPUTE);
    let f = &m.functions[0];
    let texts: Vec<&str> = (0..f.values.len())
        .map(|v| text_of(COMPUTE, &m, 0, v))
        .collect();
    assert_eq!(
        texts,
        [
            "gid",
            "src",
            "textureDimensions(src)",
            "gid.x",
            "f32(gid.x)",
            "dims.x",
            "f32(dims.x)",
            "f32(gid.x) / f32(dims.x)"
        ]
    );
    assert_eq!(
        &COMPUTE[f.params[0].span.start..f.params[0].span.end],
        "gid"
    );
    let body = &COMPUTE[f.span.start..f.span.end];
    assert!(
        body.starts_with("fn main(") && body.ends_with("}"),
        "{body}"
    );
    let m = ir(HELPER);
    let norm = &m.functions[0].span;
    assert_eq!(
        &HELPER[norm.start..norm.end],
        "fn norm(i: u32, n: u32) -> f32 {\n    return f32(i) / f32(n);\n}"
    );
    // naga spans `floor` by its name: the call spans its arguments.
    let m = ir(IF_ELSE);
    let floor = m.functions[0]
        .values
        .iter()
        .position(|v| matches!(&v.op, Op::Call(_, _)))
        .unwrap();
    assert_eq!(text_of(IF_ELSE, &m, 0, floor), "floor(pos.x)");
}

/// WGSL in a Rust raw string: every IR span is shifted into the `.rs` file.
#[test]
fn embedded_spans_are_shifted() {
    let rust = "const S: &str = r#\"@fragment fn fs(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> { return p + 0.5; }\"#;";
    let start = rust.find("@fragment").unwrap();
    let end = rust.rfind("\"#").unwrap();
    let (l, m) = lower_ir_embedded(&rust[start..end], start, &ShaderLibrary::new());
    assert!(l.analysed, "{:?}", l.problems);
    let f = &m.functions[0];
    let ret = f
        .values
        .iter()
        .find(|v| matches!(v.op, Op::Binary(..)))
        .unwrap();
    assert_eq!(&rust[ret.span.start..ret.span.end], "p + 0.5");
    assert_eq!(&rust[f.params[0].span.start..f.params[0].span.end], "p");
}

/// Imported functions are not lowered; calls of them are paths, the
/// import path however the file names the function. naga_oil directives
/// are blanked without moving the user's spans.
#[test]
fn imported_functions_are_paths() {
    let mut lib = ShaderLibrary::new();
    lib.add(
        "lib/util.wgsl",
        "#define_import_path my::util\nfn texel(p: vec2<f32>) -> vec2<f32> { return floor(p); }\n",
    );
    let text = "#import my::util::texel\n#import my::util as u\n@fragment\nfn fs(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {\n    let t = texel(p.xy) + u::texel(p.xy);\n    return vec4<f32>(t, 0.0, 1.0);\n}\n";
    let source = SourceFile::new("shader.wgsl", Language::Wgsl, text);
    let (l, m) = lower_ir(&source, &lib);
    assert!(l.analysed, "{:?}", l.problems);
    assert_eq!(m.functions.len(), 1, "{m}");
    let f = &m.functions[0];
    let calls: Vec<(&Callee, &str)> = f
        .values
        .iter()
        .filter_map(|v| match &v.op {
            Op::Call(c, _) => Some((c, &text[v.span.start..v.span.end])),
            _ => None,
        })
        .collect();
    assert_eq!(
        calls,
        [
            (&Callee::Path("my::util::texel".into()), "texel(p.xy)"),
            (&Callee::Path("my::util::texel".into()), "u::texel(p.xy)")
        ]
    );
}

/// A module naga's validator rejects is still lowered, typed by naga's
/// typifier; a file naga cannot parse has no IR.
#[test]
fn invalid_modules() {
    let text = "@fragment\nfn fs(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {\n    let i = i32(p.x);\n    let bad: u32 = u32(i) + 1u;\n    return p * f32(bad);\n}\nfn twice() {}\nfn missing_return() -> u32 { let a = 1u; }\n";
    let source = SourceFile::new("t.wgsl", Language::Wgsl, text);
    let (l, m) = lower_ir(&source, &ShaderLibrary::new());
    assert!(l.analysed, "{:?}", l.problems);
    assert_eq!(l.invalid_shaders, 1);
    assert_eq!(m.functions.len(), 3, "{m}");
    let fs = m.functions.iter().find(|f| f.name == "fs").unwrap();
    let bad = fs
        .values
        .iter()
        .find(|v| v.name.as_deref() == Some("bad"))
        .unwrap();
    assert!(bad.ty.is_unsigned(), "{m}");
    let broken = SourceFile::new("t.wgsl", Language::Wgsl, "fn f( { let");
    let (l, m) = lower_ir(&broken, &ShaderLibrary::new());
    assert!(!l.analysed);
    assert!(m.functions.is_empty());
}

/// A vertex index is a builtin; instance indices and vertex attributes
/// are plain parameters.
#[test]
fn vertex_builtins() {
    let text = "@vertex\nfn vs(@builtin(vertex_index) v: u32, @builtin(instance_index) i: u32, @location(0) pos: vec2<i32>) -> @builtin(position) vec4<f32> {\n    return vec4<f32>(f32(v), f32(i), vec2<f32>(pos));\n}\n";
    let m = ir(text);
    let builtins: Vec<_> = m.functions[0].params.iter().map(|p| p.builtin).collect();
    assert_eq!(builtins, [Some(Builtin::VertexIndex), None, None]);
    assert_eq!(m.functions[0].stage, Some(Stage::Vertex));
}

/// Code after a `return` or `break` is dead: it is not lowered, and a loop
/// whose body never reaches its continuing block has no back edge.
#[test]
fn dead_code_is_dropped() {
    assert_eq!(
        dump(DEAD),
        "fn f(c: bool) {
bb0:
  v0 = param 0 `c`: bool
  v1 = const 1 `x`: f32
  branch v0 bb2 bb1
bb1: ; preds bb0
  jump bb3
bb2: ; preds bb0
  return v1
bb3: ; preds bb1
  v2 = const 2 `x`: f32
  jump bb4
bb4: ; preds bb3
  return v2
}
"
    );
}

/// Every WGSL file of the rule corpus lowers into well-formed IR: each
/// operand is a value of the function still in a block, each phi has one
/// input per predecessor, and predecessor lists match the terminators.
#[test]
fn corpus_lowers_to_well_formed_ir() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("rules");
    let library = ShaderLibrary::from_paths(&[&root]);
    let mut files = 0;
    let mut functions = 0;
    for entry in walkdir::WalkDir::new(&root) {
        let entry = entry.unwrap();
        if entry.path().extension().and_then(|e| e.to_str()) != Some("wgsl") {
            continue;
        }
        let text = std::fs::read_to_string(entry.path()).unwrap();
        let source = SourceFile::new(entry.path(), Language::Wgsl, text.as_str());
        let (_, m) = lower_ir(&source, &library);
        files += 1;
        for f in &m.functions {
            functions += 1;
            let at = format!("{} fn {}", entry.path().display(), f.name);
            let mut placed = vec![false; f.values.len()];
            for (b, block) in f.blocks.iter().enumerate() {
                for &v in &block.values {
                    assert_eq!(f.values[v].block, b, "{at}");
                    placed[v] = true;
                }
                for s in block.terminator.successors() {
                    assert!(f.blocks[s].preds.contains(&b), "{at}");
                }
            }
            for (b, block) in f.blocks.iter().enumerate() {
                for &v in &block.values {
                    for o in f.values[v].op.operands() {
                        assert!(
                            placed[o],
                            "{at}: v{v} uses v{o}\n{}",
                            halfpixel_flow::dump::function(f)
                        );
                    }
                    if let Op::Phi(ins) = &f.values[v].op {
                        let mut from: Vec<_> = ins.iter().map(|(p, _)| *p).collect();
                        let mut preds = block.preds.clone();
                        from.sort();
                        preds.sort();
                        assert_eq!(from, preds, "{at}: phi v{v} in bb{b}");
                    }
                }
                let s = f.span;
                assert!(s.start <= s.end && s.end <= text.len(), "{at}");
            }
            for v in &f.values {
                assert!(
                    v.span.start <= v.span.end && v.span.end <= text.len(),
                    "{at}"
                );
            }
        }
    }
    assert!(
        files >= 40 && functions >= 60,
        "{files} files, {functions} functions"
    );
}

/// A shader embedded in a Rust file joins the file's IR after its Rust
/// functions; its local calls are renumbered to match.
#[test]
fn embedded_shader_calls_point_into_the_file() {
    let rust = "fn host(w: u32) -> u32 {\n    let _s = wgpu::ShaderSource::Wgsl(r#\"fn norm(i: u32, n: u32) -> f32 { return f32(i) / f32(n); }\n@compute @workgroup_size(8) fn main(@builtin(global_invocation_id) gid: vec3<u32>) { let u = norm(gid.x, 4u); }\"#.into());\n    w\n}\n";
    let source = SourceFile::new("lib.rs", Language::Rust, rust);
    let l = halfpixel::lower(&source, &ShaderLibrary::new());
    let names: Vec<&str> = l.flow.functions.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names, ["host", "norm", "main"]);
    let main = &l.flow.functions[2];
    let callee = main
        .values
        .iter()
        .find_map(|v| match v.op {
            Op::Call(Callee::Local(id), _) => Some(id),
            _ => None,
        })
        .unwrap();
    assert_eq!(l.flow.functions[callee].name, "norm");
    let div = l.flow.functions[1]
        .values
        .iter()
        .find(|v| matches!(v.op, Op::Binary(..)))
        .unwrap();
    assert_eq!(&rust[div.span.start..div.span.end], "f32(i) / f32(n)");
}

/// Every `#ifdef` branch is lowered once: a function only another
/// configuration has joins the IR, its calls pointing at the functions
/// already there.
#[test]
fn ifdef_branches_join_the_ir() {
    let text = "fn norm(i: u32, n: u32) -> f32 { return f32(i) / f32(n); }\n#ifdef WIDE\n@compute @workgroup_size(8) fn main(@builtin(global_invocation_id) gid: vec3<u32>) { let u = norm(gid.x, 8u); }\n#else\n@compute @workgroup_size(8) fn main(@builtin(global_invocation_id) gid: vec3<u32>) { let u = norm(gid.y, 4u); }\n#endif\n";
    let m = ir(text);
    let names: Vec<&str> = m.functions.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names, ["norm", "main", "main"], "{m}");
    for f in &m.functions[1..] {
        let call = f
            .values
            .iter()
            .find(|v| matches!(v.op, Op::Call(..)))
            .unwrap();
        assert!(matches!(call.op, Op::Call(Callee::Local(0), _)), "{m}");
    }
    let wide = &m.functions[2].span;
    assert!(text[wide.start..wide.end].contains("gid.x, 8u"), "{m}");
}

const COMPUTE: &str = "@group(0) @binding(0) var src: texture_2d<f32>;

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(src);
    let u = f32(gid.x) / f32(dims.x);
}
";

const FRAGMENT: &str = "struct VertexOutput {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@fragment
fn fs(in: VertexOutput) -> @location(0) vec4<f32> {
    let p = in.position.xy + 0.5;
    return vec4<f32>(p, in.uv);
}
";

const FOR_LOOP: &str = "@group(0) @binding(0) var<storage, read_write> out: array<f32>;

@compute @workgroup_size(1)
fn main() {
    for (var i = 0u; i <= 7u; i++) {
        out[i] = f32(i) / 7.0;
    }
}
";

const STORE_ORDER: &str = "@group(0) @binding(0) var src: texture_2d<f32>;

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let dims = textureDimensions(src);
    var x: u32;
    let u = f32(x) / f32(dims.x);
    x = gid.x;
    let w = f32(x) / f32(dims.x);
}
";

const IF_ELSE: &str = "@fragment
fn fs(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    var c: f32;
    if pos.x < 10.0 {
        c = floor(pos.x);
    } else {
        c = 1.0;
    }
    return vec4<f32>(c);
}
";

const HELPER: &str = "fn norm(i: u32, n: u32) -> f32 {
    return f32(i) / f32(n);
}

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let u = norm(gid.x, groups.x * 8u);
}
";

const LOOPS: &str = "@fragment
fn fs(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    var n = 0i;
    var acc = 0.0;
    loop {
        n += 1;
        if n == 3 { continue; }
        if acc > pos.x { discard; }
        acc += 0.25;
        continuing {
            break if n >= 8;
        }
    }
    while acc < 100.0 {
        if acc > 50.0 { break; }
        acc *= 2.0;
    }
    return vec4<f32>(acc);
}
";

const SWITCH: &str = "fn pick(k: u32) -> f32 {
    var r = 0.0;
    switch k {
        case 0u, 1u: { r = 1.0; }
        case 2u: { r = 2.0; return r; }
        default: { r = 3.0; }
    }
    return r;
}
";

const FIELDS: &str = "struct Box { lo: vec2<f32>, hi: vec2<f32> };
@group(0) @binding(0) var<uniform> params: Box;

fn area(b: Box) -> f32 {
    var s = Box(vec2<f32>(0.0), params.hi);
    s.lo.x = b.hi.y;
    var p = s.hi;
    p.y = 2.0;
    return s.lo.x * s.hi.y + p.y + s.lo.y;
}
";

const DEAD: &str = "fn f(c: bool) -> f32 {
    var x = 1.0;
    if c {
        return x;
        x = 5.0;
    }
    loop {
        x = 2.0;
        break;
    }
    return x;
}
";
