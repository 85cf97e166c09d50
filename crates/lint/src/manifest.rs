//! Each Rust file's edition, from the nearest `Cargo.toml` (the driver's
//! IO; the front end gets it in [`SourceFile::edition`]).
//!
//! The nearest manifest with a `[package]` above a file decides:
//! `package.edition`, or with `edition.workspace = true` the
//! `workspace.package.edition` of the nearest manifest above it with a
//! `[workspace]`; a package without `edition` is 2015, as for cargo. A file
//! under no package, or whose manifest cannot be read, has no edition (the
//! newest grammar).
//!
//! [`SourceFile::edition`]: crate::source::SourceFile::edition

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use crate::source::Edition;

/// Editions, packages and `no_std` crates by folder, cached for a run;
/// `fixed` (`--edition`) wins.
#[derive(Debug, Default)]
pub struct Editions {
    fixed: Option<Edition>,
    /// By package folder: its edition.
    editions: Mutex<HashMap<PathBuf, Option<Edition>>>,
    /// By absolute folder: the package it is in.
    packages: Mutex<HashMap<PathBuf, Option<PathBuf>>>,
    /// By folder as given: its package and its absolute path.
    folders: Mutex<HashMap<PathBuf, (Option<PathBuf>, PathBuf)>>,
    /// By package folder: its library or binary root says `no_std`.
    no_std: Mutex<HashMap<PathBuf, bool>>,
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

impl Editions {
    pub fn new(fixed: Option<Edition>) -> Self {
        Editions {
            fixed,
            ..Default::default()
        }
    }

    /// The folder of the package (the nearest `Cargo.toml` with a
    /// `[package]`) the file at `path` belongs to: its crate, for the
    /// crate-wide summary.
    pub fn package_of(&self, path: &Path) -> Option<PathBuf> {
        self.package_and_folder(path).0
    }

    /// The package of the file at `path` is `no_std`, by its `src/lib.rs`
    /// or `src/main.rs` ([`crate::source::text_is_no_std`]).
    pub fn no_std_of(&self, path: &Path) -> bool {
        let Some(package) = self.package_of(path) else {
            return false;
        };
        if let Some(found) = lock(&self.no_std).get(&package) {
            return *found;
        }
        let found = ["src/lib.rs", "src/main.rs"].iter().any(|root| {
            std::fs::read_to_string(package.join(root))
                .is_ok_and(|t| crate::source::text_is_no_std(&t))
        });
        lock(&self.no_std).insert(package, found);
        found
    }

    /// [`Editions::package_of`], and the file's folder as an absolute path.
    pub fn package_and_folder(&self, path: &Path) -> (Option<PathBuf>, PathBuf) {
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        if let Some(found) = lock(&self.folders).get(dir).cloned() {
            return found;
        }
        let absolute = std::fs::canonicalize(dir).unwrap_or_else(|_| dir.to_path_buf());
        let found = (self.package_dir(&absolute), absolute);
        lock(&self.folders).insert(dir.to_path_buf(), found.clone());
        found
    }

    fn package_dir(&self, dir: &Path) -> Option<PathBuf> {
        if let Some(p) = lock(&self.packages).get(dir).cloned() {
            return p;
        }
        let p = match read(&dir.join("Cargo.toml")) {
            Some(manifest) if manifest.get("package").is_some() => Some(dir.to_path_buf()),
            _ => dir.parent().and_then(|p| self.package_dir(p)),
        };
        lock(&self.packages).insert(dir.to_path_buf(), p.clone());
        p
    }

    /// The edition of the Rust file at `path`: its package's.
    pub fn for_file(&self, path: &Path) -> Option<Edition> {
        if self.fixed.is_some() {
            return self.fixed;
        }
        let package = self.package_of(path)?;
        if let Some(e) = lock(&self.editions).get(&package) {
            return *e;
        }
        let e = read(&package.join("Cargo.toml")).and_then(|m| package_edition(&m, &package));
        lock(&self.editions).insert(package, e);
        e
    }
}

fn read(path: &Path) -> Option<toml::Table> {
    let text = std::fs::read_to_string(path).ok()?;
    text.parse::<toml::Table>().ok()
}

fn package_edition(manifest: &toml::Table, dir: &Path) -> Option<Edition> {
    match manifest.get("package")?.get("edition") {
        None => Some(Edition::E2015),
        Some(toml::Value::String(s)) => Edition::parse(s),
        Some(toml::Value::Table(t))
            if t.get("workspace").and_then(|w| w.as_bool()) == Some(true) =>
        {
            dir.ancestors().find_map(|d| {
                let m = read(&d.join("Cargo.toml"))?;
                let edition = m.get("workspace")?.get("package")?.get("edition")?;
                Edition::parse(edition.as_str()?)
            })
        }
        Some(_) => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_package_decides() {
        let d = tempfile::tempdir().unwrap();
        let w = |rel: &str, text: &str| {
            let p = d.path().join(rel);
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(p, text).unwrap();
        };
        w(
            "Cargo.toml",
            "[workspace]\nmembers = [\"*\"]\n[workspace.package]\nedition = \"2018\"\n",
        );
        w("old/Cargo.toml", "[package]\nname = \"old\"\n");
        w(
            "new/Cargo.toml",
            "[package]\nname = \"new\"\nedition = \"2021\"\n",
        );
        w(
            "inh/Cargo.toml",
            "[package]\nname = \"inh\"\nedition.workspace = true\n",
        );
        let e = Editions::new(None);
        let at = |rel: &str| e.for_file(&d.path().join(rel));
        assert_eq!(at("old/src/deep/lib.rs"), Some(Edition::E2015));
        assert_eq!(at("new/src/lib.rs"), Some(Edition::E2021));
        assert_eq!(at("inh/src/lib.rs"), Some(Edition::E2018));
        assert_eq!(
            Editions::new(Some(Edition::E2024)).for_file(&d.path().join("old/a.rs")),
            Some(Edition::E2024)
        );
    }
}
