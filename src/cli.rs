//! The command lines of `halfpixel` and `cargo halfpixel`. The binaries call
//! [`main`] and [`cargo_main`]; everything else is here and in
//! [`crate::driver`].

use std::ffi::OsString;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::{Args, CommandFactory, FromArgMatches, Parser, Subcommand};

use crate::baseline::{self, Baseline};
use crate::changed::ChangedLines;
use crate::config;
use crate::driver::{
    self, CheckOptions, CheckRun, DependencyShaders, ExitPolicy, FixMode, Outcome, Statistics,
};
use crate::emit::{self, ColorChoice, FileOutput, Format};
use crate::rules::Rule;
use crate::suppress;
use crate::{FileReport, RuleFilter};

const EXIT_HELP: &str = "\
Exit status:
  0  nothing found, or only findings at level `warn` with --exit-zero
  1  findings at level `deny` (always) or `warn` (unless --exit-zero), or a
     file that could not be checked: a parse error, a file that is not
     UTF-8, an unreadable file or broken symlink found while walking a
     folder, a file nested too deeply, fixes that could not be applied; with
     --diff: some file would change; with --fix --exit-non-zero-on-fix: some
     fix was applied
  2  usage error (bad option, unknown rule id, bad --exclude glob, a
     --baseline file that cannot be read, a --diff-base outside a git
     repository or naming no revision), an invalid configuration file
     (named with its line and key), a path given on the command line that
     does not exist or cannot be read, or an internal error (the linter
     panicked on a file; the file is named, the run goes on and the status
     is 2 at the end)

Levels: every rule is `warn` unless the configuration's [rules] table says
`deny` or `allow` (halfpixel.toml, .halfpixel.toml, or [package.metadata.
halfpixel] / [workspace.metadata.halfpixel] in Cargo.toml, the nearest to
each file; `halfpixel config FILE` shows what applies and why).

A file that does not parse is reported as an error with its path, line,
column and the parser's message; the rest of the run goes on, the file's
findings (if any part was analysed) are reported, and the exit status is at
least 1. Shader templates and test fixtures that naga rejects, and files
named on the command line that are not .rs/.wgsl/.wesl, are skipped with a
message on stderr instead (errors with --strict for the shaders).

Suppressions: `// halfpixel: allow(rule-id) reason` on the offending line or
alone on the line above; `// halfpixel: allow-file(rule-id) reason` at the
top level silences a rule in the whole file. Several ids: `allow(a, b)`.";

/// A static-analysis linter for pixel math (half-pixel / pixel-center bugs)
/// in Rust and WGSL.
#[derive(Debug, Parser)]
#[command(name = "halfpixel", version, after_help = EXIT_HELP)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Lint files and folders (default: the current folder).
    #[command(after_help = EXIT_HELP)]
    Check(Box<CheckArgs>),
    /// List every rule: id, default level, fix availability, summary.
    Rules,
    /// Print a rule's documentation.
    Explain {
        /// The rule id, e.g. `missing-half-offset`.
        id: String,
    },
    /// Print the settings that apply to a file and where each came from.
    Config(ConfigArgs),
    /// Run the language server on stdin/stdout (LSP), for `.rs`, `.wgsl`
    /// and `.wesl` files.
    Server,
}

/// The options of `halfpixel config`.
#[derive(Debug, Args, Clone)]
pub struct ConfigArgs {
    /// The file (or folder) whose settings to print.
    pub file: PathBuf,
    /// Use this configuration file instead of discovering one.
    #[arg(long, value_name = "PATH")]
    pub config: Option<PathBuf>,
}

/// The options of `halfpixel check` (shared with `cargo halfpixel`).
#[derive(Debug, Args, Clone, Default)]
pub struct CheckArgs {
    /// Files or folders to lint. Folders are walked, skipping `target/`,
    /// hidden folders and `--exclude` matches; `.rs`, `.wgsl` and `.wesl`
    /// files are linted. A file named explicitly is always linted.
    pub paths: Vec<PathBuf>,
    /// Output format.
    #[arg(long, value_parser = format_values(), default_value = "human")]
    pub format: Format,
    /// Colour the human output.
    #[arg(long, value_parser = color_values(), default_value = "auto")]
    pub color: ColorChoice,
    /// Run only these rules (comma-separated, repeatable).
    #[arg(long, value_delimiter = ',', value_name = "ID")]
    pub select: Vec<String>,
    /// Do not run these rules (comma-separated, repeatable); applies after
    /// --select.
    #[arg(long, value_delimiter = ',', value_name = "ID")]
    pub ignore: Vec<String>,
    /// Skip files and folders matching this glob (repeatable). Matched
    /// against the path relative to the walked folder, the path as walked
    /// and the file name; `*` also matches `/`.
    #[arg(long, value_name = "GLOB")]
    pub exclude: Vec<String>,
    /// Apply safe fixes and write the files; report what is left.
    #[arg(long)]
    pub fix: bool,
    /// With --fix or --diff, also apply unsafe fixes.
    #[arg(long)]
    pub unsafe_fixes: bool,
    /// Print a unified diff of the fixes (see --fix) and write nothing.
    #[arg(long, conflicts_with = "fix")]
    pub diff: bool,
    /// Print, per language, the files analysed and skipped (with reasons),
    /// and the findings per rule. The summary lines read
    /// `rust: N analysed, M skipped` and `wgsl: N analysed, M skipped`.
    #[arg(long)]
    pub statistics: bool,
    /// Report only the findings not recorded in this baseline file (made
    /// with --write-baseline). Findings are matched by fingerprint, not by
    /// line, so moved code stays baselined.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["fix", "diff"])]
    pub baseline: Option<PathBuf>,
    /// Record every finding of this run in FILE (a baseline for
    /// --baseline) and report none of them.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["fix", "diff"])]
    pub write_baseline: Option<PathBuf>,
    /// Report only findings on lines changed since the git revision REV:
    /// staged, unstaged and untracked changes count.
    #[arg(long, value_name = "REV", conflicts_with_all = ["fix", "diff"])]
    pub diff_base: Option<String>,
    /// With `-` as the path: lint standard input as if it were the file
    /// PATH (its language from the extension, its configuration and
    /// shader imports from its folder). With --fix the fixed text goes to
    /// standard output and the findings left to standard error.
    #[arg(long, value_name = "PATH")]
    pub stdin_filename: Option<PathBuf>,
    /// Print the findings only: not `All checks passed.`, `no files to
    /// check`, fix counts or the baseline written.
    #[arg(short, long)]
    pub quiet: bool,
    /// Use this configuration file (halfpixel.toml syntax, or a Cargo.toml
    /// with a metadata table) for every file, instead of the nearest one.
    #[arg(long, value_name = "PATH")]
    pub config: Option<PathBuf>,
    /// Do not read `.gitignore` files (nor .git/info/exclude, nor git's
    /// global excludes) while walking folders.
    #[arg(long)]
    pub no_ignore: bool,
    /// Skip files excluded by --exclude or the configuration's `exclude`
    /// even when they are named on the command line (for pre-commit).
    #[arg(long)]
    pub force_exclude: bool,
    /// Exit 0 when the only findings are at level `warn`; findings at level
    /// `deny` and files that could not be checked still exit 1.
    #[arg(long)]
    pub exit_zero: bool,
    /// With --fix: exit 1 when a fix was applied, even if no finding is left
    /// (for pre-commit hooks that should stop the commit).
    #[arg(long)]
    pub exit_non_zero_on_fix: bool,
    /// Print the settings that apply to each PATH and where each came from
    /// (as `halfpixel config PATH`); lint nothing.
    #[arg(long)]
    pub show_settings: bool,
    /// Shaders skipped on purpose (templates such as `{{type}}`, test
    /// fixtures that do not compile) are errors too: exit status 1.
    #[arg(long)]
    pub strict: bool,
    /// The Rust edition of every file (2015, 2018, 2021, 2024), instead of
    /// each file's from its nearest Cargo.toml (`package.edition`).
    #[arg(long, value_name = "YEAR", value_parser = parse_edition)]
    pub edition: Option<crate::source::Edition>,
    /// Set by `cargo halfpixel`, not a command-line option.
    #[arg(skip)]
    pub cargo: Option<CargoContext>,
}

/// What `cargo halfpixel` adds to a check.
#[derive(Debug, Clone, Default)]
pub struct CargoContext {
    /// `--message-format json…`: cargo's JSON message stream on stdout.
    pub stream: Option<emit::cargo::CargoStream>,
    /// `--message-format json-render-diagnostics`: the findings rendered
    /// for humans on stderr.
    pub render_to_stderr: bool,
    /// The selected packages' boundaries.
    pub walk: crate::walk::WalkOptions,
    /// The workspace's root `Cargo.toml`, whose dependencies' shaders
    /// `#import`s resolve against.
    pub root_manifest: PathBuf,
}

/// `cargo halfpixel [check options]`.
#[derive(Debug, Parser)]
#[command(name = "cargo halfpixel", bin_name = "cargo halfpixel", version, before_help = CARGO_EXCLUDE_HELP, after_help = EXIT_HELP)]
pub struct CargoCli {
    /// Path to the `Cargo.toml` whose package or workspace to lint
    /// (default: the nearest one at or above the current folder).
    #[arg(long, value_name = "PATH")]
    pub manifest_path: Option<PathBuf>,
    /// Lint only this workspace member (a name, a glob such as `app-*`,
    /// `name@version` or a package id; repeatable).
    #[arg(short = 'p', long = "package", value_name = "SPEC")]
    pub package: Vec<String>,
    /// Lint every workspace member.
    #[arg(long, alias = "all")]
    pub workspace: bool,
    /// cargo's output formats: `human`, `short`, or `json` (cargo's JSON
    /// message stream, for rust-analyzer), `json-diagnostic-short`,
    /// `json-diagnostic-rendered-ansi`, `json-render-diagnostics`
    /// (comma-separated, repeatable).
    #[arg(long, value_delimiter = ',', value_name = "FMT")]
    pub message_format: Vec<String>,
    #[command(flatten)]
    pub check: CheckArgs,
    #[command(flatten)]
    pub cargo_check: CargoCheckFlags,
}

/// `cargo check` options tools pass to any check command (rust-analyzer's
/// `check.command = "halfpixel"` runs `cargo halfpixel --workspace
/// --message-format=json-diagnostic-rendered-ansi --manifest-path …
/// --keep-going --all-targets`). Accepted and ignored (halfpixel reads
/// sources, not builds, and lints every target's files), except that
/// `--target-dir` is never linted.
#[derive(Debug, Args, Clone, Default)]
#[command(next_help_heading = "Accepted for compatibility with cargo check (ignored)")]
pub struct CargoCheckFlags {
    #[arg(long)]
    pub keep_going: bool,
    #[arg(long)]
    pub all_targets: bool,
    #[arg(long)]
    pub all_features: bool,
    #[arg(long)]
    pub no_default_features: bool,
    #[arg(short = 'F', long, value_name = "FEATURES")]
    pub features: Vec<String>,
    #[arg(long, value_name = "TRIPLE")]
    pub target: Vec<String>,
    #[arg(long, value_name = "DIR")]
    pub target_dir: Option<PathBuf>,
    #[arg(long)]
    pub locked: bool,
    #[arg(long)]
    pub offline: bool,
    #[arg(long)]
    pub frozen: bool,
}

const CARGO_EXCLUDE_HELP: &str = "\
Package selection, as cargo's: with no -p/--workspace, the package of the
nearest Cargo.toml, or at a workspace root its default members (every member
of a virtual workspace). --exclude SPEC removes the member SPEC names; an
--exclude value that names no member is a file glob, as in `halfpixel check`.
Only workspace members are linted; a folder with its own Cargo.toml inside a
package is another package.";

pub use crate::listed_rules;

/// `--format`'s values, described in `--help`.
fn format_values() -> impl clap::builder::TypedValueParser<Value = Format> {
    let values = Format::ALL.map(|f| PossibleValue::new(f.name()).help(f.description()));
    PossibleValuesParser::new(values).map(|name| {
        Format::ALL
            .into_iter()
            .find(|f| f.name() == name)
            .expect("a possible value")
    })
}

/// `--color`'s values, described in `--help`.
fn color_values() -> impl clap::builder::TypedValueParser<Value = ColorChoice> {
    let values = ColorChoice::ALL.map(|c| match c {
        ColorChoice::Auto => PossibleValue::new(c.name())
            .help("Colour when standard output is a terminal and `NO_COLOR` is not set"),
        _ => PossibleValue::new(c.name()),
    });
    PossibleValuesParser::new(values).map(|name| {
        ColorChoice::ALL
            .into_iter()
            .find(|c| c.name() == name)
            .expect("a possible value")
    })
}

fn find_rule(id: &str) -> Option<&'static Rule> {
    listed_rules().into_iter().find(|r| r.id == id)
}

/// Runs `halfpixel` with these arguments; returns the exit status.
pub fn main(args: impl IntoIterator<Item = OsString>) -> i32 {
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => return clap_exit(e),
    };
    let stdout = io::stdout();
    let mut out = stdout.lock();
    match cli.command {
        Command::Check(args) => {
            let paths = if args.paths.is_empty() {
                vec![PathBuf::from(".")]
            } else {
                args.paths.clone()
            };
            run_check(&args, &paths, &[], &mut out)
        }
        Command::Rules => finish(print_rules(&mut out), 0),
        Command::Explain { id } => explain(&id, &mut out),
        Command::Config(args) => {
            let check = CheckArgs {
                paths: vec![args.file.clone()],
                config: args.config.clone(),
                ..CheckArgs::default()
            };
            show_settings(&check, &check.paths, &mut out)
        }
        Command::Server => {
            drop(out);
            crate::lsp::run()
        }
    }
}

/// Runs `cargo-halfpixel` (as cargo calls it: `cargo-halfpixel halfpixel
/// [options]`, or directly); returns the exit status.
pub fn cargo_main(args: impl IntoIterator<Item = OsString>) -> i32 {
    let mut args: Vec<OsString> = args.into_iter().collect();
    if args.get(1).is_some_and(|a| a == "halfpixel") {
        args.remove(1);
    }
    match args.get(1).and_then(|a| a.to_str()) {
        Some("rules") | Some("explain") | Some("config") => {
            let mut a = vec![OsString::from("halfpixel")];
            a.extend(args.into_iter().skip(1));
            return main(a);
        }
        Some("check") => {
            args.remove(1);
        }
        _ => {}
    }
    let matches = match CargoCli::command().try_get_matches_from(args) {
        Ok(m) => m,
        Err(e) => return clap_exit(e),
    };
    let explicit_format =
        matches.value_source("format") == Some(clap::parser::ValueSource::CommandLine);
    let mut cli = match CargoCli::from_arg_matches(&matches) {
        Ok(c) => c,
        Err(e) => return clap_exit(e),
    };
    let cwd = match std::env::current_dir() {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: cannot read the current folder: {e}");
            return 2;
        }
    };
    let selection = crate::cargo::Selection {
        packages: cli.package.clone(),
        workspace: cli.workspace,
        exclude: cli.check.exclude.clone(),
    };
    let (ws, globs) = match crate::cargo::load(cli.manifest_path.as_deref(), &selection, &cwd) {
        Ok(w) => w,
        Err(e) => {
            eprintln!("error: cannot read the cargo workspace: {e}");
            return 2;
        }
    };
    cli.check.exclude = globs;
    let mut context = CargoContext {
        walk: crate::walk::WalkOptions {
            stop_at_packages: true,
            packages: ws.roots.iter().map(|r| crate::cargo::absolute(r)).collect(),
            skip_dirs: std::iter::once(&ws.target_dir)
                .chain(&cli.cargo_check.target_dir)
                .map(|d| crate::cargo::absolute(d))
                .collect(),
            ..Default::default()
        },
        // Shaders of the workspace's dependencies (bevy's, say) are what
        // the workspace's own shaders `#import`.
        root_manifest: ws.root_manifest.clone(),
        ..CargoContext::default()
    };
    match message_format(&cli.message_format, &ws) {
        Ok(MessageFormat::Unset) => {}
        Ok(MessageFormat::Format(f)) => {
            if explicit_format && f != cli.check.format {
                eprintln!("error: --message-format and --format disagree; give one of them");
                return 2;
            }
            cli.check.format = f;
        }
        Ok(MessageFormat::Stream {
            stream,
            render_to_stderr,
        }) => {
            if explicit_format {
                eprintln!("error: --message-format json cannot be combined with --format");
                return 2;
            }
            context.stream = Some(stream);
            context.render_to_stderr = render_to_stderr;
        }
        Err(e) => {
            eprintln!("error: {e}");
            return 2;
        }
    }
    let paths = if cli.check.paths.is_empty() {
        if ws.roots.is_empty() {
            eprintln!("error: no workspace member selected");
            return 2;
        }
        ws.roots.clone()
    } else {
        cli.check.paths.clone()
    };
    cli.check.cargo = Some(context);
    let stdout = io::stdout();
    let mut out = stdout.lock();
    run_check(&cli.check, &paths, &[], &mut out)
}

enum MessageFormat {
    Unset,
    Format(Format),
    Stream {
        stream: emit::cargo::CargoStream,
        render_to_stderr: bool,
    },
}

/// cargo's `--message-format` values (`json,json-diagnostic-short`, ...).
fn message_format(
    values: &[String],
    ws: &crate::cargo::Workspace,
) -> Result<MessageFormat, String> {
    use emit::cargo::{CargoStream, Rendered};
    let mut human = None;
    let mut json = false;
    let mut rendered = Rendered::Plain;
    let mut render_to_stderr = false;
    for v in values {
        match v.trim() {
            "human" => human = Some(Format::Human),
            "short" => human = Some(Format::Concise),
            "json" => json = true,
            "json-diagnostic-short" => {
                json = true;
                rendered = Rendered::Short;
            }
            "json-diagnostic-rendered-ansi" => {
                json = true;
                rendered = Rendered::Ansi;
            }
            "json-render-diagnostics" => {
                json = true;
                render_to_stderr = true;
            }
            other => {
                return Err(format!(
                    "invalid --message-format `{other}`: expected human, short, json, \
                     json-diagnostic-short, json-diagnostic-rendered-ansi or json-render-diagnostics"
                ))
            }
        }
    }
    match (human, json) {
        (Some(_), true) => Err("--message-format: cannot combine human or short with json".into()),
        (Some(f), false) => Ok(MessageFormat::Format(f)),
        (None, false) => Ok(MessageFormat::Unset),
        (None, true) => Ok(MessageFormat::Stream {
            stream: CargoStream {
                packages: ws.members.clone(),
                rendered,
                omit_diagnostics: render_to_stderr,
            },
            render_to_stderr,
        }),
    }
}

/// The folders of the packages the workspace depends on (`cargo metadata
/// --frozen`), for resolving shader imports. Empty when cargo cannot list
/// them (no lock file, sources not downloaded): see
/// [`crate::cargo::dependency_dirs`] for the reason.
pub fn dependency_dirs(manifest_path: Option<&Path>) -> Vec<PathBuf> {
    let manifest = match manifest_path {
        Some(p) => Some(p.to_path_buf()),
        None => std::env::current_dir()
            .ok()
            .and_then(|d| crate::cargo::nearest_manifest(&d)),
    };
    manifest
        .and_then(|m| crate::cargo::dependency_dirs(&m).ok())
        .map(|(dirs, _)| dirs)
        .unwrap_or_default()
}

fn clap_exit(e: clap::Error) -> i32 {
    let code = e.exit_code();
    let _ = e.print();
    code
}

/// Exit status `code`, or 0 for a closed pipe, or 2 for another write error.
fn finish(r: io::Result<()>, code: i32) -> i32 {
    match r {
        Ok(()) => code,
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => code,
        Err(e) => {
            eprintln!("error: cannot write output: {e}");
            2
        }
    }
}

fn rule_filter(args: &CheckArgs) -> Result<RuleFilter, String> {
    for (flag, ids) in [("--select", &args.select), ("--ignore", &args.ignore)] {
        for id in ids {
            if id != config::ALL && !suppress::is_known_rule(id) {
                return Err(format!(
                    "unknown rule id `{id}` in {flag}; `halfpixel rules` lists the rules"
                ));
            }
        }
    }
    let all = |ids: &[String]| ids.iter().any(|x| x == config::ALL);
    let ignore = if all(&args.ignore) {
        listed_rules().iter().map(|r| r.id.to_string()).collect()
    } else {
        args.ignore.clone()
    };
    Ok(RuleFilter {
        select: (!args.select.is_empty() && !all(&args.select)).then(|| args.select.clone()),
        ignore,
        ..RuleFilter::default()
    })
}

/// The configuration resolver for `args`: `--config`, or discovery; the
/// command line's `--select` and `--ignore` over it.
fn resolver(args: &CheckArgs) -> Result<config::Resolver, config::ConfigError> {
    config::Resolver::new(
        args.config.as_deref(),
        config::Overrides {
            select: (!args.select.is_empty()).then(|| args.select.clone()),
            ignore: args.ignore.clone(),
        },
    )
}

/// `halfpixel config FILE`, `check --show-settings FILE`.
fn show_settings(args: &CheckArgs, paths: &[PathBuf], out: &mut dyn Write) -> i32 {
    if let Err(e) = rule_filter(args) {
        eprintln!("error: {e}");
        return 2;
    }
    let r = match resolver(args) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return 2;
        }
    };
    let mut text = String::new();
    for p in paths {
        text.push_str(&r.describe(p, !args.no_ignore, &args.exclude));
    }
    let errors = r.errors();
    if !errors.is_empty() {
        for e in errors {
            eprintln!("error: {e}");
        }
        return 2;
    }
    finish(out.write_all(text.as_bytes()), 0)
}

/// Lints `paths` with `args` and prints the results to `out`; returns the
/// exit status.
/// `shader_roots`: more folders for WGSL `#import`s to resolve against.
pub fn run_check(
    args: &CheckArgs,
    paths: &[PathBuf],
    shader_roots: &[PathBuf],
    out: &mut dyn Write,
) -> i32 {
    let filter = match rule_filter(args) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("error: {e}");
            return 2;
        }
    };
    if args.unsafe_fixes && !args.fix && !args.diff {
        eprintln!("error: --unsafe-fixes needs --fix or --diff");
        return 2;
    }
    if args.show_settings {
        return show_settings(args, paths, out);
    }
    if args.exit_non_zero_on_fix && !args.fix {
        eprintln!("error: --exit-non-zero-on-fix needs --fix");
        return 2;
    }
    let resolver = match resolver(args) {
        Ok(r) => std::sync::Arc::new(r),
        Err(e) => {
            eprintln!("error: {e}");
            return 2;
        }
    };
    let fix = if args.diff {
        FixMode::Diff
    } else if args.fix {
        FixMode::Write
    } else {
        FixMode::Off
    };
    let mut opts = CheckOptions {
        filter,
        exclude: args.exclude.clone(),
        fix,
        unsafe_fixes: args.unsafe_fixes,
        slow_file_warning: Some(std::time::Duration::from_secs(20)),
        shader_roots: shader_roots.to_vec(),
        walk: crate::walk::WalkOptions {
            no_ignore: args.no_ignore,
            force_exclude: args.force_exclude,
            ..args
                .cargo
                .as_ref()
                .map(|c| c.walk.clone())
                .unwrap_or_default()
        },
        dependencies: match &args.cargo {
            Some(c) => {
                let manifest = c.root_manifest.clone();
                DependencyShaders::Listed(Arc::new(move |_| {
                    crate::cargo::dependency_shaders(&manifest)
                }))
            }
            None => DependencyShaders::Listed(Arc::new(crate::cargo::dependency_dirs_near)),
        },
        config: Some(resolver),
        strict: args.strict,
        edition: args.edition,
    };
    let stdin = args.paths.iter().any(|p| p.as_os_str() == "-")
        || (args.paths.is_empty() && args.stdin_filename.is_some());
    if stdin && args.paths.len() > 1 {
        eprintln!("error: `-` (standard input) cannot be combined with other paths");
        return 2;
    }
    let old_baseline = match &args.baseline {
        Some(p) => match Baseline::read(p) {
            Ok(b) => Some(b),
            Err(e) => {
                eprintln!("error: --baseline: {e}");
                return 2;
            }
        },
        None => None,
    };
    let changed = match &args.diff_base {
        Some(rev) => match ChangedLines::since(rev) {
            Ok(c) => Some(c),
            Err(e) => {
                eprintln!("error: {e}");
                return 2;
            }
        },
        None => None,
    };
    if stdin {
        // The configuration of the file standard input stands for.
        if let (Some(c), Some(p)) = (&opts.config, &args.stdin_filename) {
            c.config_for(p);
            let errors = c.errors();
            if !errors.is_empty() {
                eprintln!("error: {}", driver::CheckError::Config(errors));
                return 2;
            }
            opts.shader_roots.extend(c.import_roots());
        }
        // `--force-exclude` with an excluded `--stdin-filename`: nothing to
        // lint; with --fix the text goes back as it came.
        if let (true, Some(p)) = (args.force_exclude, &args.stdin_filename) {
            let excludes = match crate::walk::build_excludes(&args.exclude) {
                Ok(g) => g,
                Err(e) => {
                    eprintln!("error: invalid --exclude glob: {e}");
                    return 2;
                }
            };
            let walk = crate::walk::WalkOptions {
                config: opts.config.clone(),
                ..opts.walk.clone()
            };
            if crate::walk::explicitly_excluded(p, &excludes, &walk) {
                let mut bytes = Vec::new();
                if let Err(e) = io::Read::read_to_end(&mut io::stdin().lock(), &mut bytes) {
                    eprintln!("error: cannot read standard input: {e}");
                    return 2;
                }
                let r = if args.fix {
                    out.write_all(&bytes)
                } else {
                    Ok(())
                };
                return finish(r.and_then(|()| out.flush()), 0);
            }
        }
    }
    let (mut run, fixed) = if stdin {
        match read_stdin(args, &opts) {
            Ok(r) => r,
            Err(e) => {
                eprintln!("error: cannot read standard input: {e}");
                return 2;
            }
        }
    } else {
        match driver::check_paths(paths, &opts) {
            Ok(r) => (r, None),
            Err(e) => {
                eprintln!("error: {e}");
                return 2;
            }
        }
    };
    if let Some(path) = &args.write_baseline {
        let recorded = Baseline::from_run(&run);
        if let Err(e) = recorded.write(path) {
            eprintln!("error: cannot write the baseline {}: {e}", display(path));
            return 2;
        }
        if !args.quiet {
            eprintln!(
                "recorded {} {} in {}",
                recorded.len(),
                plural(recorded.len(), "finding", "findings"),
                display(path)
            );
        }
        baseline::retain_findings(&mut run, |_, _, _| false);
    }
    if let Some(changed) = &changed {
        baseline::retain_findings(&mut run, |source, d, _| {
            let span = emit::clamp_span(source, d.primary.span);
            let first = source.line_col(span.start).line;
            let last = source.line_col(span.end).line;
            changed.touches(&source.path, first, last)
        });
    }
    if let Some(old) = &old_baseline {
        baseline::retain_findings(&mut run, |_, _, fingerprint| !old.contains(fingerprint));
    }
    let code = run.exit_code_with(ExitPolicy {
        exit_zero: args.exit_zero,
        exit_non_zero_on_fix: args.exit_non_zero_on_fix,
    });
    let r = match fixed {
        // `check - --fix`: standard output is the fixed text.
        Some(bytes) => out.write_all(&bytes).and_then(|()| {
            let stderr = io::stderr();
            report(args, paths, &run, &mut stderr.lock())
        }),
        None => report(args, paths, &run, out),
    };
    finish(r, code)
}

/// `check -`: lints standard input; with `--fix`, also the fixed text.
fn read_stdin(args: &CheckArgs, opts: &CheckOptions) -> io::Result<(CheckRun, Option<Vec<u8>>)> {
    let mut bytes = Vec::new();
    io::Read::read_to_end(&mut io::stdin().lock(), &mut bytes)?;
    let path = args
        .stdin_filename
        .clone()
        .unwrap_or_else(|| PathBuf::from("<stdin>"));
    match String::from_utf8(bytes) {
        Ok(text) => {
            let r = driver::check_stdin(&path, text, opts);
            Ok((r.run, r.fixed.map(String::into_bytes)))
        }
        Err(e) => {
            let at = e.utf8_error().valid_up_to();
            let error = emit::InputError::new(
                &path,
                emit::InputErrorKind::NotUtf8,
                format!("not valid UTF-8 (first invalid byte at offset {at})"),
            );
            let run = CheckRun {
                files: vec![driver::FileResult {
                    language: crate::source::Language::from_path(&path)
                        .unwrap_or(crate::source::Language::Rust),
                    path,
                    explicit: true,
                    outcome: Outcome::Failed(error),
                }],
                path_errors: Vec::new(),
                fix_mode: opts.fix,
                ..CheckRun::default()
            };
            // Nothing could be fixed: the bytes go back as they came.
            let fixed = (opts.fix == FixMode::Write).then(|| e.into_bytes());
            Ok((run, fixed))
        }
    }
}

fn report(
    args: &CheckArgs,
    paths: &[PathBuf],
    run: &CheckRun,
    out: &mut dyn Write,
) -> io::Result<()> {
    let stderr = io::stderr();
    let mut err = stderr.lock();
    print_skipped(run, args.strict, &mut err)?;
    let errors = run.input_errors();
    if run.fix_mode == FixMode::Diff {
        for f in &run.files {
            if let Outcome::Linted { diff: Some(d), .. } = &f.outcome {
                out.write_all(d.as_bytes())?;
            }
        }
        // Only what could not be checked, on stderr: stdout is a patch.
        let reports: Vec<(&crate::source::SourceFile, FileReport)> = run
            .files
            .iter()
            .filter_map(|f| match &f.outcome {
                Outcome::Linted { source, report, .. } if !report.problems.is_empty() => Some((
                    source,
                    FileReport {
                        diagnostics: Vec::new(),
                        ..report.clone()
                    },
                )),
                _ => None,
            })
            .collect();
        let outputs: Vec<FileOutput> = reports
            .iter()
            .map(|(source, report)| FileOutput { source, report })
            .collect();
        if !outputs.is_empty() || !errors.is_empty() {
            emit::emit_with_errors(
                Format::Concise,
                &outputs,
                &errors,
                ColorChoice::Never,
                &mut err,
            )?;
        }
        print_fix_errors(run, &mut err)?;
        let n = run.diffs();
        if !args.quiet {
            writeln!(
                err,
                "{} {} would be applied to {} {}",
                run.fixes(),
                plural(run.fixes(), "fix", "fixes"),
                n,
                plural(n, "file", "files")
            )?;
        }
    } else {
        let outputs = run.outputs();
        match args.cargo.as_ref() {
            Some(CargoContext {
                stream: Some(stream),
                render_to_stderr,
                ..
            }) => {
                if *render_to_stderr {
                    emit::emit_with_errors(Format::Human, &outputs, &errors, args.color, &mut err)?;
                }
                let success = run.exit_code() == 0;
                emit::cargo::emit(&outputs, &errors, stream, success, out)?;
            }
            _ => emit::emit_with_errors(args.format, &outputs, &errors, args.color, out)?,
        }
        print_fix_errors(run, &mut err)?;
        if run.fix_mode == FixMode::Write && !args.quiet {
            let files = run
                .files
                .iter()
                .filter(|f| matches!(&f.outcome, Outcome::Linted { fixes, .. } if *fixes > 0))
                .count();
            writeln!(
                err,
                "applied {} {} in {} {}",
                run.fixes(),
                plural(run.fixes(), "fix", "fixes"),
                files,
                plural(files, "file", "files")
            )?;
        }
        let machine =
            args.format.is_machine() || args.cargo.as_ref().is_some_and(|c| c.stream.is_some());
        if !args.quiet {
            if run.files.is_empty() && errors.is_empty() {
                let looked: Vec<String> = paths.iter().map(|p| display(p)).collect();
                let target: &mut dyn Write = if machine { &mut err } else { out };
                writeln!(target, "no files to check in {}", looked.join(", "))?;
            } else if !machine && run.findings() == 0 && run.errors() == 0 && !run.has_fatal() {
                writeln!(out, "All checks passed.")?;
            }
        }
    }
    if args.statistics {
        let stats = run.statistics();
        let machine =
            args.format.is_machine() || args.cargo.as_ref().is_some_and(|c| c.stream.is_some());
        if machine || run.fix_mode == FixMode::Diff {
            print_statistics(&stats, &mut err)?;
        } else {
            print_statistics(&stats, out)?;
        }
    }
    out.flush()
}

fn parse_edition(s: &str) -> Result<crate::source::Edition, String> {
    crate::source::Edition::parse(s)
        .ok_or_else(|| format!("`{s}` is not a Rust edition (2015, 2018, 2021 or 2024)"))
}

/// One line per file skipped on purpose: a file named on the command line
/// that is not linted, a shader template or fixture that does not compile
/// (with `--strict` those are errors, reported as such).
fn print_skipped(run: &CheckRun, strict: bool, err: &mut dyn Write) -> io::Result<()> {
    for (path, why) in &run.skipped {
        writeln!(err, "{}: skipped: {why}", display(path))?;
    }
    if strict {
        return Ok(());
    }
    for f in &run.files {
        if let Outcome::Linted { report, .. } = &f.outcome {
            if let Some(why) = report.skipped() {
                writeln!(err, "{}: skipped: {why}", display(&f.path))?;
            }
        }
    }
    Ok(())
}

fn print_fix_errors(run: &CheckRun, err: &mut dyn Write) -> io::Result<()> {
    for f in &run.files {
        if let Outcome::Linted {
            fix_error: Some(e), ..
        } = &f.outcome
        {
            writeln!(
                err,
                "{}:{}:{}: error: fixes not applied: {e}",
                display(&f.path),
                e.line,
                e.column
            )?;
        }
    }
    Ok(())
}

fn plural(n: usize, one: &'static str, many: &'static str) -> &'static str {
    if n == 1 {
        one
    } else {
        many
    }
}

fn display(p: &Path) -> String {
    let s = p.to_string_lossy();
    s.strip_prefix("./").unwrap_or(&s).to_string()
}

/// Prints the `--statistics` block:
///
/// ```text
/// rust: 12 analysed, 1 skipped
///   skipped src/bad.rs: 3:5: expected `;`
/// wgsl: 5 analysed, 0 skipped (3 fully, 1 partially, 1 unvalidated)
///   partially shaders/a.wgsl: undefined names stubbed: `CALL_EFFECTS`
///   unvalidated shaders/b.wgsl: naga's validator rejects it: 9:5: …
///   lines: 120 of 130 linted; #ifdef branches: 40 of 50 lines in 6 configurations (30 in the first)
/// findings per rule:
///   missing-half-offset: 2
///   total: 2
/// ```
pub fn print_statistics(stats: &Statistics, out: &mut dyn Write) -> io::Result<()> {
    for (name, lang) in [("rust", &stats.rust), ("wgsl", &stats.wgsl)] {
        write!(
            out,
            "{name}: {} analysed, {} skipped",
            lang.analysed,
            lang.skipped.len()
        )?;
        let (partial, unvalidated) = (lang.partial.len(), lang.unvalidated.len());
        if partial + unvalidated == 0 {
            writeln!(out)?;
        } else {
            let fully = lang.analysed - partial - unvalidated;
            write!(out, " ({fully} fully, {partial} partially")?;
            if unvalidated > 0 {
                write!(out, ", {unvalidated} unvalidated")?;
            }
            writeln!(out, ")")?;
        }
        for (path, reason) in &lang.partial {
            writeln!(out, "  partially {}: {reason}", display(path))?;
        }
        for (path, reason) in &lang.unvalidated {
            writeln!(out, "  unvalidated {}: {reason}", display(path))?;
        }
        for (path, reason) in &lang.skipped {
            writeln!(out, "  skipped {}: {reason}", display(path))?;
        }
        let l = &lang.lines;
        if l.total > 0 {
            writeln!(
                out,
                "  lines: {} of {} linted; #ifdef branches: {} of {} lines in {} {} ({} in the first)",
                l.linted,
                l.total,
                l.covered,
                l.conditional,
                l.configurations,
                plural(l.configurations, "configuration", "configurations"),
                l.first
            )?;
        }
    }
    if !stats.other.is_empty() {
        writeln!(out, "other: {} skipped", stats.other.len())?;
        for (path, reason) in &stats.other {
            writeln!(out, "  skipped {}: {reason}", display(path))?;
        }
    }
    writeln!(out, "findings per rule:")?;
    for (rule, n) in &stats.findings {
        writeln!(out, "  {rule}: {n}")?;
    }
    writeln!(out, "  total: {}", stats.findings.values().sum::<usize>())
}

fn print_rules(out: &mut dyn Write) -> io::Result<()> {
    let rules = listed_rules();
    let w = rules.iter().map(|r| r.id.len()).max().unwrap_or(2).max(2);
    writeln!(out, "{:<w$}  {:<7}  {:<9}  SUMMARY", "ID", "LEVEL", "FIX")?;
    for r in rules {
        writeln!(
            out,
            "{:<w$}  {:<7}  {:<9}  {}",
            r.id,
            r.level.name(),
            r.fix.name(),
            r.summary()
        )?;
    }
    Ok(())
}

fn explain(id: &str, out: &mut dyn Write) -> i32 {
    match find_rule(id) {
        Some(rule) => {
            let mut docs = rule.docs.to_string();
            if !docs.ends_with('\n') {
                docs.push('\n');
            }
            let r = out.write_all(docs.as_bytes());
            finish(r, 0)
        }
        None => {
            eprintln!("error: unknown rule id `{id}`; `halfpixel rules` lists the rules");
            2
        }
    }
}
