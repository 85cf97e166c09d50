//! `halfpixel server` driven as built, over raw JSON-RPC on stdio.

#[path = "support/lsp_client.rs"]
mod client;

use std::fs;
use std::path::Path;
use std::process::Command;

use client::{apply_edits, edits_for, uri, Client};
use serde_json::{json, Value};

const BIN: &str = env!("CARGO_BIN_EXE_halfpixel");

/// Three findings: `missing-half-offset` (unsafe fix: `x` is a parameter),
/// `corner-aligned-extent` (unsafe fix), `round-to-pixel` (safe fix).
const BUGGY_RS: &str = "pub fn ndc_of(x: u32, y: u32, width: u32, height: u32) -> (f32, f32) {
    let nx = x as f32 / width as f32 * 2.0 - 1.0;
    let ny = 2.0 * y as f32 / (height - 1) as f32 - 1.0;
    (nx, ny)
}

pub fn height_at(data: &[f32], size: usize, s: f32) -> f32 {
    let i = (s * size as f32).round() as usize;
    data[i.min(size - 1)]
}
";

const CLEAN_RS: &str = "pub fn f() -> i32 {\n    1\n}\n";

/// `double-half-offset` (safe fix) on line 3, using an imported helper.
fn buggy_wgsl(import: &str) -> String {
    format!(
        "#import {import}::half

@fragment
fn fs(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {{
    let p = pos.xy + 0.5;
    return vec4<f32>(p, half(), 1.0);
}}
"
    )
}

fn util_wgsl(path: &str) -> String {
    format!("#define_import_path {path}\n\nfn half() -> f32 {{\n    return 0.5;\n}}\n")
}

fn write(dir: &Path, rel: &str, text: &str) {
    let p = dir.join(rel);
    fs::create_dir_all(p.parent().unwrap()).unwrap();
    fs::write(p, text).unwrap();
}

fn caps() -> Value {
    json!({
        "workspace": {
            "workspaceEdit": {"documentChanges": true},
            "didChangeWatchedFiles": {"dynamicRegistration": true},
        },
        "textDocument": {"codeAction": {
            "resolveSupport": {"properties": ["edit"]},
            "codeActionLiteralSupport": {"codeActionKind": {"valueSet": ["quickfix", "source.fixAll"]}},
        }},
    })
}

fn start(root: &Path) -> Client {
    let mut c = Client::start(BIN, root);
    let init = c.initialize(root, caps(), json!({"debounceMs": 5}));
    let cap = &init["result"]["capabilities"];
    assert_eq!(cap["textDocumentSync"]["change"], 2, "incremental: {init}");
    assert_eq!(cap["positionEncoding"], "utf-16", "{init}");
    let kinds = cap["codeActionProvider"]["codeActionKinds"].to_string();
    assert!(kinds.contains("source.fixAll.halfpixel"), "{init}");
    c
}

fn codes(diags: &[Value]) -> Vec<String> {
    let mut v: Vec<String> = diags
        .iter()
        .map(|d| d["code"].as_str().unwrap().to_string())
        .collect();
    v.sort();
    v
}

fn problems(diags: &[Value]) -> Vec<&Value> {
    diags
        .iter()
        .filter(|d| d["code"] == "parse-error")
        .collect()
}

fn code_actions(c: &mut Client, uri: &str, line: u32, only: Option<&[&str]>) -> Vec<Value> {
    let mut ctx = json!({"diagnostics": []});
    if let Some(only) = only {
        ctx["only"] = json!(only);
    }
    let r = c.request(
        "textDocument/codeAction",
        json!({
            "textDocument": {"uri": uri},
            "range": {"start": {"line": line, "character": 0}, "end": {"line": line, "character": 200}},
            "context": ctx,
        }),
    );
    assert!(r.get("error").is_none(), "{r}");
    r["result"].as_array().cloned().unwrap_or_default()
}

#[test]
fn lifecycle_and_bad_messages() {
    let d = tempfile::tempdir().unwrap();
    let mut c = Client::start(BIN, d.path());
    let r = c.request("textDocument/codeAction", json!({}));
    assert_eq!(r["error"]["code"], -32002, "before initialize: {r}");
    let _ = c.initialize(d.path(), json!({}), Value::Null);

    // Not JSON: a parse error with a null id.
    c.send_body("{\"jsonrpc\": \"2.0\", \"id\": 99, \"method\": ");
    let r = c.wait_for(|m| m["error"]["code"] == -32700);
    assert_eq!(r["id"], Value::Null, "{r}");
    // JSON, but not a JSON-RPC message: an invalid request, with its id.
    c.send_body(r#"{"jsonrpc": "2.0", "id": 7, "method": 5}"#);
    let r = c.wait_for(|m| m["error"]["code"] == -32600);
    assert_eq!(r["id"], 7, "{r}");
    // A frame without Content-Length, then one with a bad one.
    c.send_bytes(b"Content-Type: x\r\n\r\n");
    c.wait_for(|m| m["error"]["code"] == -32700);
    c.send_bytes(b"Content-Length: many\r\n\r\n");
    c.wait_for(|m| m["error"]["code"] == -32700);
    // Unknown methods and bad params.
    let r = c.request("textDocument/hover", json!({}));
    assert_eq!(r["error"]["code"], -32601, "{r}");
    let r = c.request("textDocument/codeAction", json!({"textDocument": 3}));
    assert_eq!(r["error"]["code"], -32602, "{r}");
    c.notify("textDocument/didOpen", json!({"textDocument": "nonsense"}));
    c.notify("$/unknownNotification", json!({}));
    // A second initialize is refused.
    let r = c.request("initialize", json!({"capabilities": {}}));
    assert_eq!(r["error"]["code"], -32600, "{r}");

    // Still serving: a document is linted.
    let u = uri(&d.path().join("a.rs"));
    c.open(&u, "rust", 1, BUGGY_RS);
    assert_eq!(c.diagnostics(&u, 1).len(), 3);
    let status = c.shutdown();
    assert_eq!(status.code(), Some(0));
}

#[test]
fn exit_without_shutdown_is_status_1() {
    let d = tempfile::tempdir().unwrap();
    let mut c = Client::start(BIN, d.path());
    let _ = c.initialize(d.path(), json!({}), Value::Null);
    c.notify("exit", Value::Null);
    assert_eq!(c.close_stdin().code(), Some(1));
}

#[test]
fn diagnostics_follow_open_change_and_close() {
    let d = tempfile::tempdir().unwrap();
    let mut c = start(d.path());
    let u = uri(&d.path().join("src/lib.rs"));
    c.open(&u, "rust", 1, BUGGY_RS);
    let diags = c.diagnostics(&u, 1);
    assert_eq!(
        codes(&diags),
        [
            "corner-aligned-extent",
            "missing-half-offset",
            "round-to-pixel"
        ]
    );
    let m = diags
        .iter()
        .find(|d| d["code"] == "missing-half-offset")
        .unwrap();
    assert_eq!(m["severity"], 2, "warning: {m}");
    assert_eq!(m["source"], "halfpixel");
    assert_eq!(
        m["range"],
        json!({"start": {"line": 1, "character": 13}, "end": {"line": 1, "character": 21}})
    );
    let href = m["codeDescription"]["href"].as_str().unwrap();
    assert!(
        href.ends_with("/rules/missing-half-offset/README.md"),
        "{href}"
    );
    let docs = href.split_once("/blob/main/").unwrap().1;
    assert!(
        Path::new(env!("CARGO_MANIFEST_DIR")).join(docs).is_file(),
        "the docs link names a file of the repository: {href}"
    );
    let related = m["relatedInformation"].as_array().unwrap();
    assert!(
        related
            .iter()
            .any(|r| r["message"].as_str().unwrap().contains("width")
                && r["location"]["uri"] == u.as_str()),
        "evidence labels: {related:#?}"
    );

    // An incremental edit: `x as f32` becomes `(x as f32 + 0.5)`.
    c.change_range(
        &u,
        2,
        json!({"start": {"line": 1, "character": 13}, "end": {"line": 1, "character": 21}}),
        "(x as f32 + 0.5)",
    );
    assert_eq!(
        codes(&c.diagnostics(&u, 2)),
        ["corner-aligned-extent", "round-to-pixel"]
    );
    // Positions past the end of the document land at its end.
    c.change_range(
        &u,
        3,
        json!({"start": {"line": 500, "character": 9}, "end": {"line": 900, "character": 0}}),
        "\npub fn g() {}\n",
    );
    assert_eq!(codes(&c.diagnostics(&u, 3)).len(), 2);
    c.change_range(
        &u,
        4,
        json!({"start": {"line": 2, "character": 999}, "end": {"line": 2, "character": 999}}),
        " // end of line 3",
    );
    assert_eq!(codes(&c.diagnostics(&u, 4)).len(), 2);
    // A text that does not parse: an error where syn stops, and serving on.
    c.change_full(&u, 5, "pub fn broken( {\n");
    let diags = c.diagnostics(&u, 5);
    assert_eq!(problems(&diags).len(), 1, "{diags:#?}");
    assert_eq!(problems(&diags)[0]["severity"], 1);
    assert!(code_actions(&mut c, &u, 0, None).is_empty());
    c.change_full(&u, 6, CLEAN_RS);
    assert!(c.diagnostics(&u, 6).is_empty());
    c.change_full(&u, 7, BUGGY_RS);
    assert_eq!(c.diagnostics(&u, 7).len(), 3);
    // Closing clears them.
    c.notify("textDocument/didClose", json!({"textDocument": {"uri": u}}));
    let p = c.next_publish(&u);
    assert_eq!(p["diagnostics"], json!([]), "{p}");
    // A closed document has no code actions and takes no changes.
    assert!(code_actions(&mut c, &u, 1, None).is_empty());
    c.change_full(&u, 8, BUGGY_RS);
    assert_eq!(c.shutdown().code(), Some(0));
}

/// Edits in a burst: whatever is published for a version matches that
/// version's text, versions only go up, and the last one is published.
#[test]
fn no_stale_diagnostics() {
    let d = tempfile::tempdir().unwrap();
    let mut c = start(d.path());
    let u = uri(&d.path().join("a.rs"));
    c.open(&u, "rust", 1, CLEAN_RS);
    assert!(c.diagnostics(&u, 1).is_empty());
    let last = 40;
    for v in 2..=last {
        let text = if v % 2 == 0 { BUGGY_RS } else { CLEAN_RS };
        c.change_full(&u, v, text);
    }
    let mut seen = Vec::new();
    loop {
        let p = c.next_publish(&u);
        let v = p["version"].as_i64().unwrap();
        let n = p["diagnostics"].as_array().unwrap().len();
        let expected = if v % 2 == 0 { 3 } else { 0 };
        assert_eq!(
            n, expected,
            "version {v} published another version's findings"
        );
        assert!(seen.last().is_none_or(|&l| l < v), "{seen:?} then {v}");
        seen.push(v);
        if v == last {
            break;
        }
    }
    assert_eq!(c.shutdown().code(), Some(0));
}

#[test]
fn code_actions_fix_and_suppress() {
    let d = tempfile::tempdir().unwrap();
    let mut c = start(d.path());
    let u = uri(&d.path().join("a.rs"));
    c.open(&u, "rust", 1, BUGGY_RS);
    assert_eq!(c.diagnostics(&u, 1).len(), 3);

    // Line 8: round-to-pixel, a safe fix.
    let actions = code_actions(&mut c, &u, 7, Some(&["quickfix"]));
    let titles: Vec<&str> = actions
        .iter()
        .map(|a| a["title"].as_str().unwrap())
        .collect();
    assert_eq!(actions.len(), 2, "{titles:?}");
    let fix = &actions[0];
    assert_eq!(fix["kind"], "quickfix");
    assert_eq!(fix["isPreferred"], true, "{fix}");
    assert_eq!(fix["diagnostics"][0]["code"], "round-to-pixel");
    assert!(!fix["title"].as_str().unwrap().contains("unsafe"), "{fix}");
    let doc = &fix["edit"]["documentChanges"][0];
    assert_eq!(doc["textDocument"]["version"], 1, "versioned: {fix}");
    let fixed = apply_edits(BUGGY_RS, &edits_for(&fix["edit"], &u));
    assert!(
        fixed.contains("(s * size as f32).floor() as usize"),
        "{fixed}"
    );
    let suppress = &actions[1];
    assert_eq!(suppress["kind"], "quickfix");
    let suppressed = apply_edits(BUGGY_RS, &edits_for(&suppress["edit"], &u));
    assert!(
        suppressed.contains("    // halfpixel: allow(round-to-pixel)\n    let i = (s * size"),
        "{suppressed}"
    );
    c.change_full(&u, 2, &suppressed);
    assert_eq!(
        codes(&c.diagnostics(&u, 2)),
        ["corner-aligned-extent", "missing-half-offset"]
    );
    c.change_full(&u, 3, &fixed);
    assert_eq!(
        codes(&c.diagnostics(&u, 3)),
        ["corner-aligned-extent", "missing-half-offset"]
    );

    // Line 3: corner-aligned-extent, an unsafe fix.
    c.change_full(&u, 4, BUGGY_RS);
    assert_eq!(c.diagnostics(&u, 4).len(), 3);
    let actions = code_actions(&mut c, &u, 2, None);
    let unsafe_fix = actions
        .iter()
        .find(|a| {
            a["diagnostics"][0]["code"] == "corner-aligned-extent"
                && a.get("edit").is_some()
                && a["title"].as_str().unwrap().contains("(unsafe)")
        })
        .unwrap_or_else(|| panic!("{actions:#?}"));
    assert_eq!(unsafe_fix["isPreferred"], false);
    // With no `only`, fix-all comes too, to be resolved.
    let fix_all = actions
        .iter()
        .find(|a| a["kind"] == "source.fixAll.halfpixel")
        .unwrap_or_else(|| panic!("{actions:#?}"));
    assert!(fix_all.get("edit").is_none(), "resolved lazily: {fix_all}");

    // source.fixAll: every safe fix, nothing unsafe.
    let actions = code_actions(&mut c, &u, 0, Some(&["source.fixAll"]));
    assert_eq!(actions.len(), 1, "{actions:#?}");
    let r = c.request("codeAction/resolve", actions[0].clone());
    let edit = &r["result"]["edit"];
    let all = apply_edits(BUGGY_RS, &edits_for(edit, &u));
    assert_eq!(all, fixed, "fix-all applies the one safe fix");
    // Quick fixes only: no fix-all.
    assert!(code_actions(&mut c, &u, 7, Some(&["quickfix"]))
        .iter()
        .all(|a| a["kind"] == "quickfix"));
    assert!(code_actions(&mut c, &u, 7, Some(&["refactor"])).is_empty());
    assert_eq!(c.shutdown().code(), Some(0));
}

/// Shaders: `#import`s resolve against the workspace's shaders (on disk,
/// and open ones as edited) and, through cargo, its dependencies'.
#[test]
fn wgsl_imports_follow_the_workspace() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("ws");
    write(&root, "shaders/util.wgsl", &util_wgsl("my::util"));
    let mut c = start(&root);
    c.wait_for(|m| m["method"] == "client/registerCapability");
    // Never saved: the unsaved text is what is linted.
    let main = uri(&root.join("shaders/main.wgsl"));
    c.open(&main, "wgsl", 1, &buggy_wgsl("my::util"));
    let diags = c.diagnostics(&main, 1);
    assert_eq!(codes(&diags), ["double-half-offset"], "{diags:#?}");

    // Editing the imported shader (unsaved) re-lints the importer.
    let util = uri(&root.join("shaders/util.wgsl"));
    c.open(&util, "wgsl", 1, &util_wgsl("my::util"));
    assert!(c.diagnostics(&util, 1).is_empty());
    c.change_full(&util, 2, &util_wgsl("my::renamed"));
    let p = loop {
        let p = c.next_publish(&main);
        if !problems(p["diagnostics"].as_array().unwrap()).is_empty() {
            break p;
        }
    };
    assert!(
        p["diagnostics"].to_string().contains("my::util"),
        "the unresolved import is named: {p}"
    );
    c.change_full(&util, 3, &util_wgsl("my::util"));
    loop {
        let p = c.next_publish(&main);
        if codes(p["diagnostics"].as_array().unwrap()) == ["double-half-offset"] {
            break;
        }
    }
    // Closed, the shader is what is on disk again; a change on disk comes
    // through the file watcher.
    c.notify(
        "textDocument/didClose",
        json!({"textDocument": {"uri": util}}),
    );
    write(&root, "shaders/util.wgsl", &util_wgsl("my::moved"));
    c.notify(
        "workspace/didChangeWatchedFiles",
        json!({"changes": [{"uri": util, "type": 2}]}),
    );
    loop {
        let p = c.next_publish(&main);
        if !problems(p["diagnostics"].as_array().unwrap()).is_empty() {
            break;
        }
    }

    // The quick fix of the shader's finding.
    c.change_full(&main, 2, &buggy_wgsl("my::moved"));
    assert_eq!(codes(&c.diagnostics(&main, 2)), ["double-half-offset"]);
    let actions = code_actions(&mut c, &main, 4, Some(&["quickfix"]));
    let fixed = apply_edits(
        &buggy_wgsl("my::moved"),
        &edits_for(&actions[0]["edit"], &main),
    );
    assert!(fixed.contains("let p = pos.xy;"), "{fixed}");
    // A shader that does not parse: an error, and serving on.
    c.change_full(&main, 3, "fn broken( {");
    let diags = c.diagnostics(&main, 3);
    assert_eq!(problems(&diags).len(), diags.len(), "{diags:#?}");
    assert!(!diags.is_empty());
    assert_eq!(c.shutdown().code(), Some(0));
}

#[test]
fn wgsl_imports_resolve_in_dependencies() {
    let d = tempfile::tempdir().unwrap();
    write(
        d.path(),
        "dep/Cargo.toml",
        "[package]\nname = \"dep\"\nversion = \"0.1.0\"\nedition = \"2021\"\n",
    );
    write(d.path(), "dep/src/lib.rs", CLEAN_RS);
    write(d.path(), "dep/src/util.wgsl", &util_wgsl("dep::util"));
    write(
        d.path(),
        "app/Cargo.toml",
        "[package]\nname = \"app\"\nversion = \"0.1.0\"\nedition = \"2021\"\n\n[dependencies]\ndep = { path = \"../dep\" }\n",
    );
    write(d.path(), "app/src/lib.rs", CLEAN_RS);
    let app = d.path().join("app");
    let lock = Command::new("cargo")
        .args(["generate-lockfile", "--offline"])
        .current_dir(&app)
        .output()
        .expect("run cargo");
    assert!(
        lock.status.success(),
        "{}",
        String::from_utf8_lossy(&lock.stderr)
    );
    let mut c = start(&app);
    let main = uri(&app.join("src/main.wgsl"));
    c.open(&main, "wgsl", 1, &buggy_wgsl("dep::util"));
    let diags = c.diagnostics(&main, 1);
    assert_eq!(codes(&diags), ["double-half-offset"], "{diags:#?}");
    assert_eq!(c.shutdown().code(), Some(0));
}

#[test]
fn utf8_positions_when_the_client_offers_them() {
    let d = tempfile::tempdir().unwrap();
    let mut c = Client::start(BIN, d.path());
    let init = c.initialize(
        d.path(),
        json!({"general": {"positionEncodings": ["utf-8", "utf-16"]}}),
        Value::Null,
    );
    assert_eq!(init["result"]["capabilities"]["positionEncoding"], "utf-8");
    let u = uri(&d.path().join("a.rs"));
    // `é` is 2 bytes, 1 UTF-16 unit.
    let text = BUGGY_RS
        .replace("let nx =", "let é =")
        .replace("(nx, ny)", "(é, ny)");
    c.open(&u, "rust", 1, &text);
    let diags = c.diagnostics(&u, 1);
    let m = diags
        .iter()
        .find(|d| d["code"] == "missing-half-offset")
        .unwrap();
    assert_eq!(m["range"]["start"], json!({"line": 1, "character": 13}));
    assert_eq!(c.shutdown().code(), Some(0));
}

/// The configuration applies as in `halfpixel check`: levels, ignored
/// rules, excluded files; a change to it (through the file watcher)
/// re-lints the open documents.
#[test]
fn configuration_files_apply() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("ws");
    write(
        &root,
        "halfpixel.toml",
        "ignore = [\"corner-aligned-extent\"]\nexclude = [\"generated\"]\n\n[rules]\nround-to-pixel = \"deny\"\n",
    );
    let mut c = start(&root);
    let u = uri(&root.join("src/lib.rs"));
    c.open(&u, "rust", 1, BUGGY_RS);
    let diags = c.diagnostics(&u, 1);
    assert_eq!(codes(&diags), ["missing-half-offset", "round-to-pixel"]);
    let round = diags
        .iter()
        .find(|d| d["code"] == "round-to-pixel")
        .unwrap();
    assert_eq!(round["severity"], 1, "deny is an error: {round}");
    let generated = uri(&root.join("generated/out.rs"));
    c.open(&generated, "rust", 1, BUGGY_RS);
    assert!(c.diagnostics(&generated, 1).is_empty(), "excluded");

    write(
        &root,
        "halfpixel.toml",
        "select = [\"corner-aligned-extent\"]\n",
    );
    c.notify(
        "workspace/didChangeWatchedFiles",
        json!({"changes": [{"uri": uri(&root.join("halfpixel.toml")), "type": 2}]}),
    );
    loop {
        let p = c.next_publish(&u);
        if codes(p["diagnostics"].as_array().unwrap()) == ["corner-aligned-extent"] {
            break;
        }
    }
    loop {
        let p = c.next_publish(&generated);
        if codes(p["diagnostics"].as_array().unwrap()) == ["corner-aligned-extent"] {
            break;
        }
    }
    // A broken configuration is shown, and linting goes on unconfigured.
    write(
        &root,
        "halfpixel.toml",
        "[rules]\nround-to-pixl = \"deny\"\n",
    );
    c.notify(
        "workspace/didChangeWatchedFiles",
        json!({"changes": [{"uri": uri(&root.join("halfpixel.toml")), "type": 2}]}),
    );
    let m = c.wait_for(|m| m["method"] == "window/showMessage");
    assert!(
        m["params"]["message"]
            .as_str()
            .unwrap()
            .contains("round-to-pixl"),
        "{m}"
    );
    loop {
        let p = c.next_publish(&u);
        if p["diagnostics"].as_array().unwrap().len() == 3 {
            break;
        }
    }
    assert_eq!(c.shutdown().code(), Some(0));
}

/// An open Rust document is linted as part of its crate, as `halfpixel
/// check` lints it: the signature and the sign come from two other files
/// on disk, and a change to one of them (saved, or seen by the watcher)
/// lints the document again.
#[test]
fn rust_documents_are_linted_in_their_crate() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path();
    write(
        root,
        "Cargo.toml",
        "[package]\nname = \"scrolled\"\nversion = \"0.1.0\"\nedition = \"2021\"\n",
    );
    write(
        root,
        "src/lib.rs",
        "pub mod editor;\npub mod layout;\npub mod render;\n",
    );
    write(
        root,
        "src/render.rs",
        "pub trait Renderer {\n    fn rectangle(&mut self, x: i32, y: i32, w: u32, h: u32, color: u32);\n}\n",
    );
    let negative = "pub struct Run {\n    pub top: f32,\n}\n\npub fn run(top: f32, scroll: f32) -> Run {\n    Run { top: top - scroll }\n}\n";
    write(root, "src/layout.rs", negative);
    let editor = "use crate::layout::Run;\nuse crate::render::Renderer;\n\npub fn draw<R: Renderer>(r: &mut R, run: &Run) {\n    r.rectangle(0, run.top as i32, 1, 1, 0);\n}\n";
    write(root, "src/editor.rs", editor);
    let mut c = start(root);
    let u = uri(&root.join("src/editor.rs"));
    c.open(&u, "rust", 1, editor);
    let diags = c.diagnostics(&u, 1);
    assert_eq!(codes(&diags), ["truncating-coordinate-cast"], "{diags:#?}");
    let related = diags[0]["relatedInformation"].to_string();
    assert!(
        related.contains("layout.rs:6"),
        "the write is named: {related}"
    );

    // The layout no longer scrolls above the top: the watcher tells.
    write(
        root,
        "src/layout.rs",
        "pub struct Run {\n    pub top: f32,\n}\n\npub fn run(top: f32) -> Run {\n    Run { top }\n}\n",
    );
    let layout = uri(&root.join("src/layout.rs"));
    c.notify(
        "workspace/didChangeWatchedFiles",
        json!({"changes": [{"uri": layout, "type": 2}]}),
    );
    loop {
        let p = c.next_publish(&u);
        if p["diagnostics"].as_array().unwrap().is_empty() {
            break;
        }
    }
    // Written negative again, and saved from the editor.
    write(root, "src/layout.rs", negative);
    c.open(&layout, "rust", 1, negative);
    c.notify(
        "textDocument/didSave",
        json!({"textDocument": {"uri": layout}}),
    );
    loop {
        let p = c.next_publish(&u);
        if !p["diagnostics"].as_array().unwrap().is_empty() {
            break;
        }
    }
    assert_eq!(c.shutdown().code(), Some(0));
}

/// A document of a `no_std` crate (its `src/lib.rs` says so) is linted as
/// `check` lints it: a fix that calls `floor` is no safe fix there.
#[test]
fn no_std_crates_get_no_safe_float_fixes() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path();
    write(
        root,
        "Cargo.toml",
        "[package]\nname = \"bare\"\nversion = \"0.1.0\"\nedition = \"2021\"\n",
    );
    write(root, "src/lib.rs", "#![no_std]\npub mod height;\n");
    let text = "pub fn height_at(data: &[f32], size: usize, s: f32) -> f32 {\n    let i = (s * size as f32).round() as usize;\n    data[i.min(size - 1)]\n}\n";
    write(root, "src/height.rs", text);
    let mut c = start(root);
    let u = uri(&root.join("src/height.rs"));
    c.open(&u, "rust", 1, text);
    let diags = c.diagnostics(&u, 1);
    assert_eq!(codes(&diags), ["round-to-pixel"], "{diags:#?}");
    let actions = code_actions(&mut c, &u, 1, Some(&["quickfix"]));
    let fix = actions
        .iter()
        .find(|a| a["title"].as_str().is_some_and(|t| t.contains("floor")))
        .unwrap_or_else(|| panic!("a floor fix: {actions:#?}"));
    assert!(
        fix["title"].as_str().unwrap().contains("(unsafe)"),
        "no safe fix in a no_std crate: {fix}"
    );
    assert_eq!(fix["isPreferred"], false, "{fix}");
    assert_eq!(c.shutdown().code(), Some(0));
}
