//! Configuration files: discovery, loading, validation, and the settings
//! that apply to one file.
//!
//! - A file's configuration is the nearest of `halfpixel.toml`,
//!   `.halfpixel.toml`, or a `Cargo.toml` with a `[package.metadata.halfpixel]`
//!   or `[workspace.metadata.halfpixel]` table, found by walking up from the
//!   file's folder (in that order of precedence within one folder); nothing
//!   is merged across folders. `--config PATH` replaces discovery.
//! - `extend = "PATH"` (relative to the file) inherits another file: the
//!   extending file's keys win; the `rules` and `per-file-ignores` tables
//!   merge entry by entry.
//! - Paths and globs (`exclude`, `per-file-ignores`, `import-roots`) are
//!   relative to the folder of the file that sets them.
//! - Every key is checked: an unknown key, a wrong type, an unknown rule id,
//!   a bad glob or a missing import root is a [`ConfigError`] naming the
//!   file, line, column and key.
//!
//! The driver loads configuration through a [`Resolver`] and hands each file
//! its [`RuleFilter`]; the lint core never reads a configuration file.

use std::collections::{BTreeMap, HashMap};
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use globset::{Glob, GlobSet, GlobSetBuilder};
use serde::Deserialize;
use toml::Spanned;

use crate::diagnostic::Level;
use crate::{NameHints, RuleFilter};

/// The configuration file names, by precedence within one folder (then
/// `Cargo.toml`).
pub const FILE_NAMES: [&str; 2] = ["halfpixel.toml", ".halfpixel.toml"];

/// Selects (or ignores) every rule.
pub const ALL: &str = "ALL";

/// An invalid configuration file: where, which key, what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ConfigError {
    pub path: PathBuf,
    /// 1-based; 0 when the error is about the file as a whole.
    pub line: usize,
    pub column: usize,
    /// The dotted key, when known (`rules.round-to-pixel`).
    pub key: Option<String>,
    pub message: String,
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let path = show(&self.path);
        if self.line > 0 {
            write!(f, "{path}:{}:{}: ", self.line, self.column)?;
        } else {
            write!(f, "{path}: ")?;
        }
        write!(f, "invalid configuration: ")?;
        if let Some(k) = &self.key {
            write!(f, "`{k}`: ")?;
        }
        write!(f, "{}", self.message)
    }
}

impl std::error::Error for ConfigError {}

/// A rule's level in a configuration file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RuleLevel {
    /// The rule does not run.
    Allow,
    /// Findings are warnings: they fail the run unless `--exit-zero`.
    Warn,
    /// Findings are errors: they always fail the run.
    Deny,
}

impl RuleLevel {
    pub fn name(self) -> &'static str {
        match self {
            RuleLevel::Allow => "allow",
            RuleLevel::Warn => "warn",
            RuleLevel::Deny => "deny",
        }
    }

    fn of(level: Level) -> RuleLevel {
        match level {
            Level::Warning => RuleLevel::Warn,
            Level::Error => RuleLevel::Deny,
        }
    }
}

type Ids = Spanned<Vec<Spanned<String>>>;

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawConfig {
    extend: Option<Spanned<String>>,
    select: Option<Ids>,
    ignore: Option<Ids>,
    rules: Option<BTreeMap<Spanned<String>, Spanned<RuleLevel>>>,
    exclude: Option<Ids>,
    per_file_ignores: Option<BTreeMap<Spanned<String>, Ids>>,
    import_roots: Option<Ids>,
    names: Option<RawNames>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawNames {
    extents: Option<Ids>,
    pixel_indices: Option<Ids>,
}

#[derive(Deserialize)]
struct CargoManifest {
    package: Option<CargoSection>,
    workspace: Option<CargoSection>,
}

#[derive(Deserialize)]
struct CargoSection {
    metadata: Option<CargoMetadata>,
}

#[derive(Deserialize)]
struct CargoMetadata {
    halfpixel: Option<RawConfig>,
}

/// Where a setting came from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Source {
    Default,
    /// A command-line flag.
    CommandLine(&'static str),
    /// A key of a configuration file, at a line.
    File {
        path: PathBuf,
        line: usize,
        key: String,
    },
}

impl fmt::Display for Source {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Source::Default => write!(f, "default"),
            Source::CommandLine(flag) => write!(f, "command line {flag}"),
            Source::File { path, line, key } => {
                write!(f, "`{key}` at {}:{line}", show(path))
            }
        }
    }
}

/// A value with its source.
#[derive(Clone, Debug)]
pub struct Setting<T> {
    pub value: T,
    pub source: Source,
}

/// A glob relative to the folder of the file that set it.
#[derive(Clone, Debug)]
struct RelGlob {
    pattern: String,
    base: PathBuf,
    set: GlobSet,
    source: Source,
}

impl RelGlob {
    /// Matches `path` (absolute) relative to the glob's folder, or by a
    /// name of the path or of one of its folders below the glob's folder.
    fn matches(&self, path: &Path) -> bool {
        let Ok(rel) = path.strip_prefix(&self.base) else {
            return false;
        };
        self.set.is_match(rel)
            || rel
                .components()
                .any(|c| self.set.is_match(Path::new(c.as_os_str())))
    }
}

#[derive(Clone, Debug)]
struct PerFileIgnore {
    glob: RelGlob,
    rules: Vec<String>,
}

/// One configuration file with the files it extends, merged.
#[derive(Clone, Debug)]
pub struct Config {
    /// The file found (or given with `--config`).
    pub path: PathBuf,
    /// The files it extends, nearest first.
    pub extends: Vec<PathBuf>,
    select: Option<Setting<Vec<String>>>,
    ignore: Option<Setting<Vec<String>>>,
    levels: BTreeMap<String, Setting<RuleLevel>>,
    exclude: Vec<RelGlob>,
    per_file_ignores: BTreeMap<String, PerFileIgnore>,
    import_roots: Option<Setting<Vec<PathBuf>>>,
    extents: Option<Setting<Vec<String>>>,
    pixel_indices: Option<Setting<Vec<String>>>,
}

/// 1-based line and column of byte `offset` in `text`.
fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[start..].chars().count() + 1)
}

/// The dotted key whose key or value covers `offset`, deepest first.
fn key_at(text: &str, offset: usize) -> Option<String> {
    fn walk(t: &toml::de::DeTable<'_>, offset: usize, path: &mut Vec<String>) -> bool {
        for (k, v) in t {
            path.push(k.get_ref().to_string());
            // A `[table]`'s span is its header's: look inside every table.
            if let Some(inner) = v.get_ref().as_table() {
                if walk(inner, offset, path) {
                    return true;
                }
            }
            let (ks, vs) = (k.span(), v.span());
            if ks.contains(&offset) || vs.contains(&offset) {
                return true;
            }
            path.pop();
        }
        false
    }
    let doc = toml::de::DeTable::parse(text).ok()?;
    let mut path = Vec::new();
    walk(doc.get_ref(), offset, &mut path).then(|| path.join("."))
}

struct Loader<'a> {
    path: &'a Path,
    text: &'a str,
    /// `package.metadata.halfpixel.` in a Cargo.toml.
    prefix: &'static str,
}

impl Loader<'_> {
    fn error(
        &self,
        span: std::ops::Range<usize>,
        key: Option<String>,
        message: String,
    ) -> ConfigError {
        let (line, column) = line_col(self.text, span.start);
        ConfigError {
            path: self.path.to_path_buf(),
            line,
            column,
            key,
            message,
        }
    }

    fn key(&self, k: &str) -> String {
        format!("{}{k}", self.prefix)
    }

    fn source(&self, span: std::ops::Range<usize>, key: &str) -> Source {
        Source::File {
            path: self.path.to_path_buf(),
            line: line_col(self.text, span.start).0,
            key: self.key(key),
        }
    }

    fn base(&self) -> PathBuf {
        self.path
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_default()
    }

    fn rule_ids(&self, key: &str, ids: &Ids) -> Result<Vec<String>, ConfigError> {
        let mut out = Vec::new();
        for id in ids.get_ref() {
            let s = id.get_ref().trim();
            if s != ALL && !crate::suppress::is_known_rule(s) {
                return Err(self.error(id.span(), Some(self.key(key)), unknown_rule(s)));
            }
            out.push(s.to_string());
        }
        Ok(out)
    }

    fn glob(&self, key: &str, pattern: &Spanned<String>) -> Result<RelGlob, ConfigError> {
        let p = pattern.get_ref().trim_end_matches('/');
        let set = Glob::new(p)
            .and_then(|g| GlobSetBuilder::new().add(g).build())
            .map_err(|e| {
                self.error(
                    pattern.span(),
                    Some(self.key(key)),
                    format!("invalid glob `{p}`: {}", e.kind()),
                )
            })?;
        Ok(RelGlob {
            pattern: p.to_string(),
            base: self.base(),
            set,
            source: self.source(pattern.span(), key),
        })
    }

    fn names(&self, key: &str, ids: &Ids) -> Setting<Vec<String>> {
        Setting {
            value: ids.get_ref().iter().map(|s| s.get_ref().clone()).collect(),
            source: self.source(ids.span(), key),
        }
    }

    /// Applies `raw` over `cfg` (what it extends).
    fn apply(&self, raw: &RawConfig, cfg: &mut Config) -> Result<(), ConfigError> {
        if let Some(ids) = &raw.select {
            cfg.select = Some(Setting {
                value: self.rule_ids("select", ids)?,
                source: self.source(ids.span(), "select"),
            });
        }
        if let Some(ids) = &raw.ignore {
            cfg.ignore = Some(Setting {
                value: self.rule_ids("ignore", ids)?,
                source: self.source(ids.span(), "ignore"),
            });
        }
        if let Some(rules) = &raw.rules {
            for (id, level) in rules {
                let key = format!("rules.{}", id.get_ref());
                let name = id.get_ref().as_str();
                if name != ALL && !crate::suppress::is_known_rule(name) {
                    return Err(self.error(id.span(), Some(self.key(&key)), unknown_rule(name)));
                }
                cfg.levels.insert(
                    name.to_string(),
                    Setting {
                        value: *level.get_ref(),
                        source: self.source(id.span(), &key),
                    },
                );
            }
        }
        if let Some(globs) = &raw.exclude {
            cfg.exclude = globs
                .get_ref()
                .iter()
                .map(|g| self.glob("exclude", g))
                .collect::<Result<_, _>>()?;
        }
        if let Some(table) = &raw.per_file_ignores {
            for (pattern, ids) in table {
                let key = format!("per-file-ignores.\"{}\"", pattern.get_ref());
                let glob = self.glob(&key, pattern)?;
                let rules = self.rule_ids(&key, ids)?;
                cfg.per_file_ignores
                    .insert(pattern.get_ref().clone(), PerFileIgnore { glob, rules });
            }
        }
        if let Some(roots) = &raw.import_roots {
            let mut dirs = Vec::new();
            for r in roots.get_ref() {
                let dir = self.base().join(r.get_ref());
                if !dir.is_dir() {
                    return Err(self.error(
                        r.span(),
                        Some(self.key("import-roots")),
                        format!("`{}` is not a folder", dir.display()),
                    ));
                }
                dirs.push(dir);
            }
            cfg.import_roots = Some(Setting {
                value: dirs,
                source: self.source(roots.span(), "import-roots"),
            });
        }
        if let Some(names) = &raw.names {
            if let Some(ids) = &names.extents {
                cfg.extents = Some(self.names("names.extents", ids));
            }
            if let Some(ids) = &names.pixel_indices {
                cfg.pixel_indices = Some(self.names("names.pixel-indices", ids));
            }
        }
        Ok(())
    }
}

fn unknown_rule(id: &str) -> String {
    let mut msg = format!("unknown rule id `{id}`");
    if let Some(s) = suggest(id) {
        msg.push_str(&format!("; did you mean `{s}`?"));
    }
    msg.push_str(" (`halfpixel rules` lists the rules)");
    msg
}

/// The known rule id nearest to `id`, if it is close.
fn suggest(id: &str) -> Option<&'static str> {
    fn distance(a: &str, b: &str) -> usize {
        let b: Vec<char> = b.chars().collect();
        let mut prev: Vec<usize> = (0..=b.len()).collect();
        for (i, ca) in a.chars().enumerate() {
            let mut cur = vec![i + 1];
            for (j, cb) in b.iter().enumerate() {
                let sub = prev[j] + usize::from(ca != *cb);
                cur.push(sub.min(prev[j + 1] + 1).min(cur[j] + 1));
            }
            prev = cur;
        }
        prev[b.len()]
    }
    crate::listed_rules()
        .into_iter()
        .map(|r| (distance(id, r.id), r.id))
        .filter(|(d, _)| *d <= 3.max(id.len() / 4))
        .min()
        .map(|(_, id)| id)
}

/// Reads the halfpixel table of `path` (a configuration file, or a
/// `Cargo.toml`'s metadata table): `None` for a `Cargo.toml` without one.
fn read_raw(path: &Path) -> Result<Option<(String, RawConfig, &'static str)>, ConfigError> {
    let text = std::fs::read_to_string(path).map_err(|e| ConfigError {
        path: path.to_path_buf(),
        line: 0,
        column: 0,
        key: None,
        message: format!("cannot read: {}", crate::walk::io_message(&e)),
    })?;
    let de_error = |e: toml::de::Error| {
        let span = e.span().unwrap_or(0..0);
        let (line, column) = line_col(&text, span.start);
        ConfigError {
            path: path.to_path_buf(),
            line,
            column,
            key: key_at(&text, span.start),
            message: e.message().trim().to_string(),
        }
    };
    if path.file_name().is_some_and(|n| n == "Cargo.toml") {
        // A Cargo.toml that is not ours to judge (a template with
        // placeholders, say) is no configuration: cargo reports it.
        let Ok(table) = text.parse::<toml::Table>() else {
            return Ok(None);
        };
        let has_table = |section: &str| {
            table
                .get(section)
                .and_then(|s| s.get("metadata"))
                .and_then(|m| m.get("halfpixel"))
                .is_some()
        };
        if !has_table("package") && !has_table("workspace") {
            return Ok(None);
        }
        let m: CargoManifest = toml::from_str(&text).map_err(de_error)?;
        let pkg = m.package.and_then(|s| s.metadata).and_then(|m| m.halfpixel);
        if let Some(raw) = pkg {
            return Ok(Some((text, raw, "package.metadata.halfpixel.")));
        }
        let ws = m
            .workspace
            .and_then(|s| s.metadata)
            .and_then(|m| m.halfpixel);
        return Ok(ws.map(|raw| (text, raw, "workspace.metadata.halfpixel.")));
    }
    let raw: RawConfig = toml::from_str(&text).map_err(de_error)?;
    Ok(Some((text, raw, "")))
}

impl Config {
    fn empty(path: &Path) -> Config {
        Config {
            path: path.to_path_buf(),
            extends: Vec::new(),
            select: None,
            ignore: None,
            levels: BTreeMap::new(),
            exclude: Vec::new(),
            per_file_ignores: BTreeMap::new(),
            import_roots: None,
            extents: None,
            pixel_indices: None,
        }
    }

    /// Loads `path` and what it extends; `None` for a `Cargo.toml` without
    /// a halfpixel table.
    pub fn load(path: &Path) -> Result<Option<Config>, ConfigError> {
        let path = absolute(path);
        let Some(first) = read_raw(&path)? else {
            return Ok(None);
        };
        // The chain, nearest first.
        let mut chain = vec![(path.clone(), first)];
        loop {
            let (p, (text, raw, prefix)) = chain.last().expect("not empty");
            let Some(ext) = &raw.extend else { break };
            let loader = Loader {
                path: p,
                text,
                prefix,
            };
            let target = absolute(&loader.base().join(ext.get_ref()));
            let err =
                |message: String| loader.error(ext.span(), Some(loader.key("extend")), message);
            if chain.iter().any(|(q, _)| *q == target) {
                return Err(err(format!("`{}` extends itself (a cycle)", ext.get_ref())));
            }
            if !target.is_file() {
                return Err(err(format!("`{}` is not a file", target.display())));
            }
            match read_raw(&target)? {
                Some(next) => chain.push((target, next)),
                None => {
                    return Err(err(format!(
                        "`{}` has no [package.metadata.halfpixel] or [workspace.metadata.halfpixel] table",
                        target.display()
                    )))
                }
            }
        }
        let mut cfg = Config::empty(&path);
        cfg.extends = chain.iter().skip(1).map(|(p, _)| p.clone()).collect();
        for (p, (text, raw, prefix)) in chain.iter().rev() {
            Loader {
                path: p,
                text,
                prefix,
            }
            .apply(raw, &mut cfg)?;
        }
        Ok(Some(cfg))
    }

    /// The exclude glob that matches `path` (absolute), if any.
    fn exclusion(&self, path: &Path) -> Option<&RelGlob> {
        self.exclude.iter().find(|g| g.matches(path))
    }

    /// The import roots this file adds.
    pub fn import_roots(&self) -> &[PathBuf] {
        self.import_roots.as_ref().map_or(&[], |s| &s.value)
    }
}

/// `p` relative to the current folder when below it.
fn show(p: &Path) -> String {
    let rel = std::env::current_dir()
        .ok()
        .and_then(|c| p.strip_prefix(c).ok().map(Path::to_path_buf))
        .filter(|r| !r.as_os_str().is_empty());
    crate::emit::display_path(rel.as_deref().unwrap_or(p))
}

fn absolute(p: &Path) -> PathBuf {
    let p = std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
    // `a/./b` and `a/b` are one folder for the caches.
    p.components().collect()
}

/// What the command line sets over the configuration.
#[derive(Clone, Debug, Default)]
pub struct Overrides {
    /// `--select`: replaces the configuration's `select`.
    pub select: Option<Vec<String>>,
    /// `--ignore`: added to the configuration's `ignore`.
    pub ignore: Vec<String>,
}

/// The effective state of one rule for one file, with why.
#[derive(Clone, Debug)]
pub struct RuleState {
    pub id: &'static str,
    /// `Allow` when the rule does not run.
    pub level: RuleLevel,
    pub source: Source,
}

/// Finds and caches the configuration of every folder, and turns it into
/// each file's [`RuleFilter`]. Shared by the walk and the linting threads.
pub struct Resolver {
    explicit: Option<Arc<Config>>,
    overrides: Overrides,
    dirs: Mutex<HashMap<PathBuf, Option<Arc<Config>>>>,
    errors: Mutex<Vec<ConfigError>>,
}

impl fmt::Debug for Resolver {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Resolver")
            .field("explicit", &self.explicit.as_ref().map(|c| &c.path))
            .field("overrides", &self.overrides)
            .finish_non_exhaustive()
    }
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

impl Resolver {
    /// A resolver that discovers configuration files, or uses `explicit`
    /// (`--config`) for every file.
    pub fn new(explicit: Option<&Path>, overrides: Overrides) -> Result<Resolver, ConfigError> {
        let explicit = match explicit {
            Some(p) => match Config::load(p)? {
                Some(c) => Some(Arc::new(c)),
                None => return Err(ConfigError {
                    path: p.to_path_buf(),
                    line: 0,
                    column: 0,
                    key: None,
                    message:
                        "no [package.metadata.halfpixel] or [workspace.metadata.halfpixel] table"
                            .into(),
                }),
            },
            None => None,
        };
        Ok(Resolver {
            explicit,
            overrides,
            dirs: Mutex::new(HashMap::new()),
            errors: Mutex::new(Vec::new()),
        })
    }

    /// The configuration that applies to files in folder `dir`; errors are
    /// recorded (see [`Resolver::errors`]) and the folder treated as
    /// unconfigured.
    fn for_dir(&self, dir: &Path) -> Option<Arc<Config>> {
        if let Some(c) = &self.explicit {
            return Some(c.clone());
        }
        let dir = absolute(dir);
        if let Some(hit) = lock(&self.dirs).get(&dir) {
            return hit.clone();
        }
        let found = match self.in_dir(&dir) {
            Some(c) => Some(c),
            None => dir.parent().and_then(|p| self.for_dir(p)),
        };
        lock(&self.dirs).insert(dir, found.clone());
        found
    }

    /// The configuration file of `dir` itself, if it has one.
    fn in_dir(&self, dir: &Path) -> Option<Arc<Config>> {
        let candidates = FILE_NAMES.iter().copied().chain(["Cargo.toml"]);
        for name in candidates {
            let p = dir.join(name);
            if !p.is_file() {
                continue;
            }
            match Config::load(&p) {
                Ok(Some(c)) => return Some(Arc::new(c)),
                Ok(None) => continue,
                Err(e) => {
                    let mut errs = lock(&self.errors);
                    if !errs.contains(&e) {
                        errs.push(e);
                    }
                    return None;
                }
            }
        }
        None
    }

    /// The configuration that applies to `file`.
    pub fn config_for(&self, file: &Path) -> Option<Arc<Config>> {
        let abs = absolute(file);
        self.for_dir(abs.parent().unwrap_or(Path::new("/")))
    }

    /// The configuration of the files in `path`, a folder, or of `path`, a
    /// file.
    fn config_at(&self, path: &Path) -> Option<Arc<Config>> {
        if path.is_dir() {
            self.for_dir(path)
        } else {
            self.config_for(path)
        }
    }

    /// Errors met so far, sorted.
    pub fn errors(&self) -> Vec<ConfigError> {
        let mut v = lock(&self.errors).clone();
        v.sort_by(|a, b| (&a.path, a.line).cmp(&(&b.path, b.line)));
        v
    }

    /// The `exclude` glob of the configuration that excludes `path` (a file
    /// or folder), if any; with `ancestors`, a folder of it that is
    /// excluded counts too (for paths named on the command line).
    pub fn excluded_by(&self, path: &Path, ancestors: bool) -> Option<Setting<String>> {
        let cfg = self.config_for(path)?;
        let abs = absolute(path);
        let hit = if ancestors {
            abs.ancestors().find_map(|a| cfg.exclusion(a))
        } else {
            cfg.exclusion(&abs)
        };
        hit.map(|g| Setting {
            value: g.pattern.clone(),
            source: g.source.clone(),
        })
    }

    /// Every import root of the configurations loaded so far.
    pub fn import_roots(&self) -> Vec<PathBuf> {
        let mut v: Vec<PathBuf> = self
            .explicit
            .iter()
            .chain(lock(&self.dirs).values().flatten())
            .flat_map(|c| c.import_roots().iter().cloned())
            .collect();
        v.sort();
        v.dedup();
        v
    }

    /// Each rule's state for `file`, in `halfpixel rules` order.
    pub fn rule_states(&self, file: &Path) -> Vec<RuleState> {
        let cfg = self.config_at(file);
        let abs = absolute(file);
        crate::listed_rules()
            .into_iter()
            .map(|rule| {
                let id = rule.id;
                let default = RuleLevel::of(rule.level);
                let mut state = RuleState {
                    id,
                    level: default,
                    source: Source::Default,
                };
                let names = |ids: &[String]| ids.iter().any(|x| x == id || x == ALL);
                if let Some(cfg) = &cfg {
                    for key in [ALL, id] {
                        if let Some(l) = cfg.levels.get(key) {
                            state.level = l.value;
                            state.source = l.source.clone();
                        }
                    }
                }
                let allow = |state: &mut RuleState, source: Source| {
                    state.level = RuleLevel::Allow;
                    state.source = source;
                };
                // `--select` replaces the configuration's `select` and
                // `ignore`, as ruff's does.
                match (&self.overrides.select, cfg.as_ref()) {
                    (Some(sel), _) => {
                        if !names(sel) {
                            allow(&mut state, Source::CommandLine("--select"));
                        }
                    }
                    (None, Some(cfg)) => {
                        if let Some(sel) = &cfg.select {
                            if !names(&sel.value) {
                                allow(&mut state, sel.source.clone());
                            }
                        }
                        if let Some(ign) = &cfg.ignore {
                            if names(&ign.value) {
                                allow(&mut state, ign.source.clone());
                            }
                        }
                    }
                    (None, None) => {}
                }
                if let Some(cfg) = &cfg {
                    for pfi in cfg.per_file_ignores.values() {
                        if names(&pfi.rules) && pfi.glob.matches(&abs) {
                            allow(&mut state, pfi.glob.source.clone());
                        }
                    }
                }
                if names(&self.overrides.ignore) {
                    allow(&mut state, Source::CommandLine("--ignore"));
                }
                state
            })
            .collect()
    }

    /// The [`RuleFilter`] for `file`.
    pub fn filter_for(&self, file: &Path) -> RuleFilter {
        let states = self.rule_states(file);
        let cfg = self.config_for(file);
        let mut filter = RuleFilter {
            select: None,
            ignore: Vec::new(),
            ..Default::default()
        };
        for s in &states {
            match s.level {
                RuleLevel::Allow => filter.ignore.push(s.id.to_string()),
                RuleLevel::Warn => {
                    filter.levels.insert(s.id.to_string(), Level::Warning);
                }
                RuleLevel::Deny => {
                    filter.levels.insert(s.id.to_string(), Level::Error);
                }
            }
        }
        if let Some(cfg) = cfg {
            filter.names = NameHints {
                extents: cfg
                    .extents
                    .as_ref()
                    .map(|s| s.value.clone())
                    .unwrap_or_default(),
                pixel_indices: cfg
                    .pixel_indices
                    .as_ref()
                    .map(|s| s.value.clone())
                    .unwrap_or_default(),
            };
        }
        filter
    }

    /// What `halfpixel config FILE` prints: every setting that applies to
    /// `file` and where it came from.
    pub fn describe(&self, file: &Path, gitignore: bool, cli_excludes: &[String]) -> String {
        use std::fmt::Write as _;
        let mut s = String::new();
        let cfg = self.config_at(file);
        let _ = writeln!(s, "settings for {}", show(file));
        match &cfg {
            Some(c) => {
                let how = if self.explicit.is_some() {
                    " (--config)"
                } else {
                    ""
                };
                let _ = writeln!(s, "config file: {}{how}", show(&c.path));
                for e in &c.extends {
                    let _ = writeln!(s, "  extends: {}", show(e));
                }
            }
            None => {
                let _ = writeln!(s, "config file: none found (defaults)");
            }
        }
        let _ = writeln!(s, "rules:");
        let states = self.rule_states(file);
        let w = states.iter().map(|r| r.id.len()).max().unwrap_or(0);
        for r in &states {
            let _ = writeln!(s, "  {:<w$}  {:<5}  {}", r.id, r.level.name(), r.source);
        }
        let excluded = self.excluded_by(file, true);
        match &excluded {
            Some(g) => {
                let _ = writeln!(s, "excluded: yes, by `{}` ({})", g.value, g.source);
            }
            None => {
                let _ = writeln!(s, "excluded: no");
            }
        }
        let list = |v: &[String]| {
            if v.is_empty() {
                "(none)".to_string()
            } else {
                v.join(", ")
            }
        };
        if let Some(c) = &cfg {
            for g in &c.exclude {
                let _ = writeln!(s, "exclude: {} ({})", g.pattern, g.source);
            }
            for p in c.per_file_ignores.values() {
                let hit = if p.glob.matches(&absolute(file)) {
                    "matches"
                } else {
                    "does not match"
                };
                let _ = writeln!(
                    s,
                    "per-file-ignores: \"{}\" = [{}], {hit} this file ({})",
                    p.glob.pattern,
                    p.rules.join(", "),
                    p.glob.source
                );
            }
        }
        for g in cli_excludes {
            let _ = writeln!(s, "exclude: {g} (command line --exclude)");
        }
        let _ = writeln!(
            s,
            "gitignore: {}",
            if gitignore {
                "respected (default)"
            } else {
                "not read (command line --no-ignore)"
            }
        );
        let setting = |v: Option<&Setting<Vec<String>>>| match v {
            Some(v) => format!("{} ({})", list(&v.value), v.source),
            None => "(none) (default)".to_string(),
        };
        let roots = cfg
            .as_ref()
            .and_then(|c| c.import_roots.as_ref())
            .map(|r| Setting {
                value: r.value.iter().map(|p| show(p)).collect(),
                source: r.source.clone(),
            });
        let _ = writeln!(s, "import-roots: {}", setting(roots.as_ref()));
        let _ = writeln!(
            s,
            "names.extents: {}",
            setting(cfg.as_ref().and_then(|c| c.extents.as_ref()))
        );
        let _ = writeln!(
            s,
            "names.pixel-indices: {}",
            setting(cfg.as_ref().and_then(|c| c.pixel_indices.as_ref()))
        );
        s
    }
}
