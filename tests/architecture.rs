//! The workspace's dependency invariants (ARCHITECTURE.md, "Invariants"),
//! read from `cargo metadata`'s resolved graph: the lint library needs no
//! command line, Cargo or editor protocol crate, so an editor integration
//! can use it; the dataflow crate depends on nothing.

use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

use serde_json::Value;

/// Crates only the `halfpixel` shell may depend on.
const SHELL_ONLY: [&str; 4] = ["clap", "cargo_metadata", "lsp-server", "lsp-types"];

/// The workspace's resolved graph: package id → (name, normal dependencies'
/// ids, on every platform).
struct Graph {
    names: BTreeMap<String, String>,
    normal: BTreeMap<String, Vec<String>>,
}

impl Graph {
    fn read() -> Graph {
        let out = Command::new(env!("CARGO"))
            .args(["metadata", "--format-version", "1", "--locked"])
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .expect("cargo runs");
        assert!(
            out.status.success(),
            "cargo metadata: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let meta: Value = serde_json::from_slice(&out.stdout).expect("cargo metadata is JSON");
        let names = meta["packages"]
            .as_array()
            .expect("packages")
            .iter()
            .map(|p| (str_at(p, "id"), str_at(p, "name")))
            .collect();
        let normal = meta["resolve"]["nodes"]
            .as_array()
            .expect("a resolved graph")
            .iter()
            .map(|node| {
                let deps = node["deps"]
                    .as_array()
                    .expect("deps")
                    .iter()
                    .filter(|d| {
                        d["dep_kinds"]
                            .as_array()
                            .expect("dep_kinds")
                            .iter()
                            .any(|k| k["kind"].is_null())
                    })
                    .map(|d| str_at(d, "pkg"))
                    .collect();
                (str_at(node, "id"), deps)
            })
            .collect();
        Graph { names, normal }
    }

    fn id(&self, name: &str) -> String {
        let ids: Vec<&String> = self
            .names
            .iter()
            .filter(|(_, n)| *n == name)
            .map(|(id, _)| id)
            .collect();
        assert_eq!(ids.len(), 1, "one package named {name}: {ids:?}");
        ids[0].clone()
    }

    /// The names of every package `name` needs to build, through normal
    /// dependencies (not itself).
    fn closure(&self, name: &str) -> BTreeSet<String> {
        let root = self.id(name);
        let mut seen = BTreeSet::new();
        let mut todo = vec![root.clone()];
        while let Some(id) = todo.pop() {
            for dep in &self.normal[&id] {
                if seen.insert(dep.clone()) {
                    todo.push(dep.clone());
                }
            }
        }
        seen.iter().map(|id| self.names[id].clone()).collect()
    }
}

fn str_at(v: &Value, key: &str) -> String {
    v[key]
        .as_str()
        .unwrap_or_else(|| panic!("{key}: {v}"))
        .to_string()
}

#[test]
fn the_lint_library_needs_no_command_line_cargo_or_editor_protocol() {
    let graph = Graph::read();
    let lint = graph.closure("halfpixel-lint");
    // The walk reaches the library's real dependencies.
    for needed in ["halfpixel-flow", "syn", "naga", "unicode-ident"] {
        assert!(lint.contains(needed), "{needed} not in {lint:?}");
    }
    let shell: Vec<&str> = SHELL_ONLY
        .into_iter()
        .filter(|c| lint.contains(*c))
        .collect();
    assert!(
        shell.is_empty(),
        "halfpixel-lint depends on {shell:?} (directly or through another crate); \
         those belong to the `halfpixel` package (src/cli.rs, src/cargo.rs, src/lsp.rs)"
    );
    // The shell is where they are.
    let root = graph.closure("halfpixel");
    for c in SHELL_ONLY.into_iter().chain(["halfpixel-lint"]) {
        assert!(root.contains(c), "{c} not in halfpixel's dependencies");
    }
}

#[test]
fn the_dataflow_crate_depends_on_nothing() {
    let graph = Graph::read();
    let flow = graph.closure("halfpixel-flow");
    assert!(
        flow.is_empty(),
        "halfpixel-flow (IR, analysis, queries) depends on {flow:?}; it never sees syn or naga"
    );
}
