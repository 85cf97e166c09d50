//! The Cargo side of `cargo halfpixel` (and of `halfpixel check` finding the
//! packages its shaders import from): which packages to lint, where they
//! are, and where the workspace's dependencies are, all from `cargo
//! metadata`.
//!
//! Package selection follows `cargo check` / `cargo clippy`:
//! - `-p/--package SPEC` (repeatable; a name, a name glob such as `app-*`,
//!   `name@version` or a package id) selects those workspace members;
//! - `--workspace` selects every member;
//! - otherwise the manifest (`--manifest-path`, or the nearest `Cargo.toml`
//!   at or above the current folder) decides: at the workspace root, the
//!   workspace's default members (`workspace.default-members`, else the root
//!   package, else every member of a virtual workspace); in a member's
//!   folder, that member;
//! - `--exclude SPEC` then removes members.
//!
//! Only workspace members are ever linted: a spec naming a dependency is an
//! error, and a folder below a package's that has its own `Cargo.toml` (a
//! nested member, a `workspace.exclude`d package, a fixture) is another
//! package, not walked as part of this one.

use std::path::{Component, Path, PathBuf};

use cargo_metadata::{Metadata, MetadataCommand, Package};

use crate::emit::cargo as stream;

/// `-p`, `--workspace`, `--exclude`.
#[derive(Clone, Debug, Default)]
pub struct Selection {
    pub packages: Vec<String>,
    pub workspace: bool,
    pub exclude: Vec<String>,
}

/// The workspace as `cargo halfpixel` lints it.
#[derive(Clone, Debug)]
pub struct Workspace {
    /// The workspace root's `Cargo.toml`.
    pub root_manifest: PathBuf,
    /// Every member, for the JSON message stream: the selected ones first.
    pub members: Vec<stream::Package>,
    /// Names of the selected members, sorted.
    pub selected: Vec<String>,
    /// The selected members' folders, relative to the current folder.
    pub roots: Vec<PathBuf>,
    /// Cargo's target folder (never linted, whatever its name).
    pub target_dir: PathBuf,
}

fn metadata(manifest: &Path, no_deps: bool) -> Result<Metadata, String> {
    let mut cmd = MetadataCommand::new();
    cmd.manifest_path(manifest);
    if no_deps {
        cmd.no_deps();
    } else {
        // Only what cargo already has and the lock file says: linting never
        // downloads anything nor writes Cargo.lock.
        cmd.other_options(vec!["--frozen".to_string()]);
    }
    cmd.exec().map_err(|e| match e {
        cargo_metadata::Error::CargoMetadata { stderr } => cargo_error(&stderr),
        other => other.to_string(),
    })
}

/// The line of cargo's stderr that says what went wrong.
fn cargo_error(stderr: &str) -> String {
    let lines: Vec<&str> = stderr.lines().map(str::trim).collect();
    let first_error = lines.iter().position(|l| l.starts_with("error:"));
    let mut msg = match first_error {
        Some(i) => {
            // cargo puts the cause on the following `Caused by:` lines.
            let mut m = lines[i].trim_start_matches("error:").trim().to_string();
            if let Some(cause) = lines[i + 1..]
                .iter()
                .skip_while(|l| !l.starts_with("Caused by:"))
                .nth(1)
            {
                m = format!("{m}: {cause}");
            }
            m
        }
        None => lines
            .iter()
            .find(|l| !l.is_empty())
            .unwrap_or(&"cargo metadata failed")
            .to_string(),
    };
    if let Some((cut, _)) = msg.char_indices().nth(300) {
        msg.truncate(cut);
        msg.push('…');
    }
    msg
}

/// The first `Cargo.toml` at or above `dir`.
pub fn nearest_manifest(dir: &Path) -> Option<PathBuf> {
    let dir = absolute(dir);
    dir.ancestors()
        .map(|d| d.join("Cargo.toml"))
        .find(|m| m.is_file())
}

pub use crate::walk::absolute;

/// `path` relative to `base` (both made [`absolute`]): `.` for `base`
/// itself, `../x` beside it; `path` absolute when they share no root.
pub fn relative_to(path: &Path, base: &Path) -> PathBuf {
    let (p, b) = (absolute(path), absolute(base));
    let pc: Vec<Component> = p.components().collect();
    let bc: Vec<Component> = b.components().collect();
    let common = pc.iter().zip(&bc).take_while(|(a, b)| a == b).count();
    if common == 0 {
        return p;
    }
    let mut out = PathBuf::new();
    for _ in common..bc.len() {
        out.push("..");
    }
    for c in &pc[common..] {
        out.push(c);
    }
    if out.as_os_str().is_empty() {
        out.push(".");
    }
    out
}

fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => absolute(a) == absolute(b),
    }
}

/// Whether `spec` (`name`, a name glob, `name@version`, `name:version` or a
/// package id) names `p`.
pub fn matches_spec(p: &Package, spec: &str) -> bool {
    if p.id.repr == spec {
        return true;
    }
    if spec.contains("://") || spec.contains('#') {
        // A package id spec URL: `path+file:///ws/a#0.1.0`, `…#a@0.1.0`.
        let (url, frag) = spec.split_once('#').unwrap_or((spec, ""));
        let (id_url, id_frag) = p.id.repr.split_once('#').unwrap_or((&p.id.repr, ""));
        let strip = |u: &str| {
            u.trim_start_matches("path+")
                .trim_start_matches("registry+")
                .trim_start_matches("git+")
                .to_string()
        };
        if strip(url) != strip(id_url) {
            return false;
        }
        return frag.is_empty() || frag == id_frag || name_version(p, frag);
    }
    name_version(p, spec)
}

fn name_version(p: &Package, spec: &str) -> bool {
    let (name, version) = match spec.split_once('@').or_else(|| spec.split_once(':')) {
        Some((n, v)) => (n, Some(v)),
        None => (spec, None),
    };
    let name_ok = if name.contains(['*', '?', '[']) {
        globset::Glob::new(name).is_ok_and(|g| g.compile_matcher().is_match(p.name.as_str()))
    } else {
        // `0.1.0` alone (a URL fragment) is a version.
        name == p.name.as_str()
            || (version.is_none()
                && name.starts_with(|c: char| c.is_ascii_digit())
                && version_matches(p, name))
    };
    name_ok && version.is_none_or(|v| version_matches(p, v))
}

fn version_matches(p: &Package, v: &str) -> bool {
    let have = p.version.to_string();
    have == v || have.starts_with(&format!("{v}."))
}

/// Loads the workspace the manifest (`--manifest-path`, or the nearest
/// `Cargo.toml` above `cwd`) belongs to and applies the selection.
/// Also returns the `--exclude` values that name no member: those are
/// file globs.
pub fn load(
    manifest_path: Option<&Path>,
    selection: &Selection,
    cwd: &Path,
) -> Result<(Workspace, Vec<String>), String> {
    let manifest = match manifest_path {
        Some(p) => {
            let p = absolute(p);
            if !p.is_file() {
                return Err(format!("manifest path `{}` does not exist", p.display()));
            }
            p
        }
        None => nearest_manifest(cwd).ok_or_else(|| {
            format!(
                "could not find `Cargo.toml` in `{}` or any parent directory",
                cwd.display()
            )
        })?,
    };
    let meta = metadata(&manifest, true)?;
    let members: Vec<&Package> = meta.workspace_packages();
    let root_manifest = meta.workspace_root.as_std_path().join("Cargo.toml");
    let mut unknown = Vec::new();
    let mut selected: Vec<&Package> = if !selection.packages.is_empty() {
        let mut v = Vec::new();
        for spec in &selection.packages {
            let found: Vec<&Package> = members
                .iter()
                .copied()
                .filter(|p| matches_spec(p, spec))
                .collect();
            if found.is_empty() {
                unknown.push(spec.clone());
            }
            v.extend(found);
        }
        v
    } else if selection.workspace {
        members.clone()
    } else if same_file(&manifest, &root_manifest) {
        let defaults = &meta.workspace_default_members;
        if defaults.is_available() {
            members
                .iter()
                .copied()
                .filter(|p| defaults.contains(&p.id))
                .collect()
        } else {
            let root: Vec<&Package> = members
                .iter()
                .copied()
                .filter(|p| same_file(p.manifest_path.as_std_path(), &root_manifest))
                .collect();
            if root.is_empty() {
                members.clone()
            } else {
                root
            }
        }
    } else {
        members
            .iter()
            .copied()
            .filter(|p| same_file(p.manifest_path.as_std_path(), &manifest))
            .collect()
    };
    if !unknown.is_empty() {
        let names: Vec<&str> = members.iter().map(|p| p.name.as_str()).collect();
        return Err(format!(
            "package ID specification {} matched no member of the workspace at `{}` \
             (members: {}); `cargo halfpixel` lints workspace members only",
            unknown
                .iter()
                .map(|s| format!("`{s}`"))
                .collect::<Vec<_>>()
                .join(", "),
            meta.workspace_root,
            names.join(", ")
        ));
    }
    let mut globs = Vec::new();
    for spec in &selection.exclude {
        if members.iter().any(|p| matches_spec(p, spec)) {
            selected.retain(|p| !matches_spec(p, spec));
        } else {
            globs.push(spec.clone());
        }
    }
    selected.sort_by(|a, b| a.manifest_path.cmp(&b.manifest_path));
    selected.dedup_by(|a, b| a.id == b.id);
    let to_stream = |p: &Package| stream::Package {
        id: p.id.clone(),
        manifest_path: p.manifest_path.clone().into_std_path_buf(),
        targets: p.targets.clone(),
    };
    let mut all: Vec<stream::Package> = selected.iter().map(|p| to_stream(p)).collect();
    all.extend(
        members
            .iter()
            .filter(|p| !selected.iter().any(|s| s.id == p.id))
            .map(|p| to_stream(p)),
    );
    let mut roots: Vec<PathBuf> = selected
        .iter()
        .filter_map(|p| p.manifest_path.parent())
        .map(|d| relative_to(d.as_std_path(), cwd))
        .collect();
    roots.dedup();
    let mut names: Vec<String> = selected.iter().map(|p| p.name.to_string()).collect();
    names.sort();
    Ok((
        Workspace {
            root_manifest,
            members: all,
            selected: names,
            roots,
            target_dir: meta.target_directory.into_std_path_buf(),
        },
        globs,
    ))
}

/// The folders of the packages a workspace depends on, for resolving
/// shader imports (`cargo metadata --frozen`), and the manifests of its
/// members. An error when cargo cannot list them without the network or
/// without writing `Cargo.lock` (no lock file, sources not downloaded).
pub fn dependency_dirs(manifest: &Path) -> Result<(Vec<PathBuf>, Vec<PathBuf>), String> {
    let meta = metadata(manifest, false)?;
    let members = &meta.workspace_members;
    let mut dirs: Vec<PathBuf> = meta
        .packages
        .iter()
        .filter(|p| !members.contains(&p.id))
        .filter_map(|p| p.manifest_path.parent())
        .map(|d| d.as_std_path().to_path_buf())
        .collect();
    dirs.sort();
    dirs.dedup();
    let manifests = meta
        .workspace_packages()
        .iter()
        .map(|p| p.manifest_path.clone().into_std_path_buf())
        .collect();
    Ok((dirs, manifests))
}

/// What an unresolved `#import` says when the dependencies' sources could
/// not be listed.
pub fn missing_dependencies_hint(manifest: &Path, error: &str) -> String {
    format!(
        "the sources of the dependencies of `{}` are not on disk or not locked \
         (`cargo metadata --frozen`: {error}); run `cargo fetch` to download them",
        manifest.display()
    )
}

/// The dependency folders of the workspace of `manifest`, or none and the
/// hint for unresolved imports.
pub fn dependency_shaders(manifest: &Path) -> (Vec<PathBuf>, Option<String>) {
    match dependency_dirs(manifest) {
        Ok((dirs, _)) => (dirs, None),
        Err(e) => (Vec::new(), Some(missing_dependencies_hint(manifest, &e))),
    }
}

/// Dependency shader folders for files under `roots` that are not linted
/// through `cargo halfpixel` (the pre-commit hook): the nearest `Cargo.toml`
/// above each root names a workspace; its dependencies' folders are
/// returned, with a hint for unresolved imports when some workspace's
/// could not be listed.
pub fn dependency_dirs_near(roots: &[PathBuf]) -> (Vec<PathBuf>, Option<String>) {
    let mut manifests: Vec<PathBuf> = roots
        .iter()
        .filter_map(|r| {
            let dir = if r.is_file() {
                r.parent().map(Path::to_path_buf).unwrap_or_default()
            } else {
                r.clone()
            };
            nearest_manifest(&dir)
        })
        .collect();
    manifests.sort();
    manifests.dedup();
    let mut dirs = Vec::new();
    let mut done: Vec<PathBuf> = Vec::new();
    let mut hint = None;
    for m in manifests {
        if done.iter().any(|d| same_file(d, &m)) {
            continue;
        }
        match dependency_dirs(&m) {
            Ok((d, members)) => {
                dirs.extend(d);
                done.extend(members);
            }
            Err(e) => {
                hint.get_or_insert_with(|| missing_dependencies_hint(&m, &e));
            }
        }
        done.push(m);
    }
    dirs.sort();
    dirs.dedup();
    (dirs, hint)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_paths() {
        let r = |p: &str, b: &str| relative_to(Path::new(p), Path::new(b));
        assert_eq!(r("/ws/crates/a", "/ws"), Path::new("crates/a"));
        assert_eq!(r("/ws", "/ws"), Path::new("."));
        assert_eq!(r("/ws/crates/a", "/ws/crates/b"), Path::new("../a"));
        assert_eq!(r("/ws/./crates/../x", "/ws/y/z"), Path::new("../../x"));
        assert_eq!(r("/other/p", "/ws"), Path::new("../other/p"));
    }

    #[test]
    fn cargo_error_lines() {
        let stderr = "error: failed to load manifest\n\nCaused by:\n  no such file\n";
        assert_eq!(cargo_error(stderr), "failed to load manifest: no such file");
        assert_eq!(cargo_error("warning: x\nerror: y\n"), "y");
    }
}
