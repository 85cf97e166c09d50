//! `halfpixel server`: a language server over stdio for `.rs`, `.wgsl` and
//! `.wesl` files. The only module that knows LSP.
//!
//! - **Transport.** Content-Length framed JSON-RPC on stdin/stdout, read by
//!   our own loop (not `lsp_server::Connection::stdio`, whose reader stops at
//!   the first malformed message): a frame that is not JSON is answered with
//!   a `ParseError`, one that is not a JSON-RPC message with an
//!   `InvalidRequest`, and the server reads on. Messages are `lsp_server`'s,
//!   their parameters and results `lsp_types`'.
//! - **Documents** are kept in memory with incremental sync and linted as
//!   they are (unsaved edits included) with [`crate::lint_with`], through the
//!   driver's guards, on one worker thread. A change is linted once the
//!   client has been quiet for the debounce delay and the worker is free;
//!   changes that arrive meanwhile are coalesced, and a result for a version
//!   older than the document's is dropped, never published.
//! - **Shaders.** At `initialize` a [`ShaderLibrary`] is built from the
//!   workspace folders and, as `cargo halfpixel` does, the folders of the
//!   packages the enclosing Cargo workspace depends on. An open shader's
//!   text replaces its file's in the library (when a lint of another
//!   document next reads it); a change to it (or a watched file changing
//!   on disk) re-lints the open documents that import.
//! - **Code actions**: a `quickfix` per fix (safe ones preferred, unsafe ones
//!   titled so), one that inserts `// halfpixel: allow(<id>)` above the
//!   finding, and `source.fixAll.halfpixel`, which runs
//!   [`crate::fix::fix_source_in`] (passes to a fixpoint, re-parse checked).

use std::collections::HashMap;
use std::io::{self, BufRead, BufReader, Read, Write};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

use crossbeam_channel::{select, Receiver, Sender};
use lsp_server::{ErrorCode, Message, Notification, Request, RequestId, Response};
use lsp_types as lsp;
use serde_json::{json, Value};

use crate::config::{self, Resolver};
use crate::diagnostic::{Applicability, Diagnostic, Fix, Level};
use crate::fix::{self, FixOptions, LineEnding};
use crate::frontend::wgsl::ShaderLibrary;
use crate::incremental::Incremental;
use crate::source::{Language, SourceFile, Span};
use crate::{driver, rules, FileReport, Problem, RuleFilter};

/// The code action kind of "apply every safe fix".
pub const FIX_ALL_KIND: &str = "source.fixAll.halfpixel";

/// How long a document must go without changes before it is linted again,
/// unless the client sets `initializationOptions.debounceMs`.
pub const DEFAULT_DEBOUNCE: Duration = Duration::from_millis(10);

/// The longest frame the server reads; longer ones are skipped.
const MAX_FRAME: usize = 1 << 28;

/// Runs the server on stdin and stdout until `exit` or the end of input;
/// returns the exit status (0 after `shutdown`, 1 otherwise, as LSP says).
pub fn run() -> i32 {
    let server = std::thread::Builder::new()
        .name("halfpixel-lsp".into())
        .stack_size(driver::STACK_SIZE)
        .spawn(|| serve(io::stdin(), io::stdout()));
    match server.map(|h| h.join()) {
        Ok(Ok(code)) => code,
        Ok(Err(_)) => 2,
        Err(e) => {
            eprintln!("error: cannot start the language server: {e}");
            2
        }
    }
}

/// The server loop over any pair of streams (stdin/stdout for [`run`]).
pub fn serve(input: impl Read + Send + 'static, output: impl Write + 'static) -> i32 {
    let (tx, incoming) = crossbeam_channel::unbounded();
    std::thread::Builder::new()
        .name("halfpixel-lsp-reader".into())
        .spawn(move || read_loop(BufReader::new(input), tx))
        .expect("start the reader thread");
    let (jobs, job_rx) = crossbeam_channel::unbounded::<Work>();
    let (done_tx, done) = crossbeam_channel::unbounded::<Done>();
    std::thread::Builder::new()
        .name("halfpixel-lsp-lint".into())
        .stack_size(driver::STACK_SIZE)
        .spawn(move || {
            // What the last lint of each document found, for the next.
            let mut kept: HashMap<String, Incremental> = HashMap::new();
            // The crates of the Rust documents, summarised from disk.
            let mut crates = driver::CrateScopes::new();
            for work in job_rx {
                let job = match work {
                    Work::Lint(job) => job,
                    Work::Forget(uri) => {
                        kept.remove(uri.as_str());
                        continue;
                    }
                    Work::Changed(path) => {
                        crates.changed(&path);
                        continue;
                    }
                };
                let report = if job.excluded {
                    FileReport {
                        analysed: true,
                        ..FileReport::default()
                    }
                } else {
                    let rust = job.source.language == Language::Rust;
                    let krate = match rust {
                        true => crates.for_file(&job.path),
                        false => crate::InCrate::Alone,
                    };
                    // A `no_std` crate's fixes calling `floor` are unsafe,
                    // as `check` says; the published result stays the
                    // document's text.
                    let source = match rust && crates.no_std(&job.path) {
                        true => std::borrow::Cow::Owned((*job.source).clone().with_no_std(true)),
                        false => std::borrow::Cow::Borrowed(&*job.source),
                    };
                    match krate {
                        // What the crate's other files say: linted whole.
                        member @ crate::InCrate::Member(..) => {
                            lint_in_crate(&source, &job.filter, &job.library, member)
                        }
                        _ => {
                            let cache = kept.entry(job.uri.as_str().to_string()).or_default();
                            lint_incrementally(cache, &source, &job.filter, &job.library)
                        }
                    }
                };
                let done = Done {
                    uri: job.uri,
                    version: job.version,
                    source: job.source,
                    report: Arc::new(report),
                };
                if done_tx.send(done).is_err() {
                    break;
                }
            }
        })
        .expect("start the lint thread");
    let mut server = Server::new(Box::new(output), jobs);
    server.main_loop(&incoming, &done)
}

// ------------------------------------------------------------ transport

/// What the reader thread hands to the main loop.
enum Incoming {
    Message(Message),
    /// A frame that is not a JSON-RPC message: the error code and message
    /// to answer with, and the request id when one could be read.
    Malformed(ErrorCode, String, Value),
}

fn read_loop(mut input: impl BufRead, tx: Sender<Incoming>) {
    loop {
        let item = match read_frame(&mut input) {
            Ok(None) | Err(_) => return,
            Ok(Some(Err(e))) => Incoming::Malformed(ErrorCode::ParseError, e, Value::Null),
            Ok(Some(Ok(body))) => parse_message(&body),
        };
        let exit =
            matches!(&item, Incoming::Message(Message::Notification(n)) if n.method == "exit");
        if tx.send(item).is_err() || exit {
            return;
        }
    }
}

fn parse_message(body: &[u8]) -> Incoming {
    let value: Value = match serde_json::from_slice(body) {
        Ok(v) => v,
        Err(e) => {
            return Incoming::Malformed(
                ErrorCode::ParseError,
                format!("not JSON: {e}"),
                Value::Null,
            )
        }
    };
    let id = match value.get("id") {
        Some(id @ (Value::Number(_) | Value::String(_))) => id.clone(),
        _ => Value::Null,
    };
    match serde_json::from_value::<Message>(value) {
        Ok(m) => Incoming::Message(m),
        Err(e) => Incoming::Malformed(
            ErrorCode::InvalidRequest,
            format!("not a JSON-RPC message: {e}"),
            id,
        ),
    }
}

/// Reads one frame's body: `Ok(None)` at the end of input,
/// `Ok(Some(Err(_)))` for a frame whose header is unusable. A header line
/// with `Content-Length:` anywhere in it starts a frame, so after a frame
/// with a missing or wrong length the reader finds the next one.
fn read_frame(input: &mut impl BufRead) -> io::Result<Option<Result<Vec<u8>, String>>> {
    let mut length: Option<Result<usize, String>> = None;
    let mut junk = false;
    let mut line = Vec::new();
    loop {
        line.clear();
        if input.read_until(b'\n', &mut line)? == 0 {
            return Ok(None);
        }
        let text = String::from_utf8_lossy(&line);
        let text = text.trim_end_matches(['\n', '\r']);
        if text.is_empty() {
            match length.take() {
                Some(Ok(n)) if n > MAX_FRAME => {
                    io::copy(&mut input.take(n as u64), &mut io::sink())?;
                    return Ok(Some(Err(format!("frame of {n} bytes is too long"))));
                }
                Some(Ok(n)) => {
                    let mut body = vec![0; n];
                    return match input.read_exact(&mut body) {
                        Ok(()) => Ok(Some(Ok(body))),
                        Err(e) if e.kind() == io::ErrorKind::UnexpectedEof => Ok(None),
                        Err(e) => Err(e),
                    };
                }
                Some(Err(e)) => return Ok(Some(Err(e))),
                None if junk => return Ok(Some(Err("no Content-Length header".into()))),
                None => continue,
            }
        }
        let lower = text.to_ascii_lowercase();
        match lower.find("content-length:") {
            Some(at) => {
                let value = text[at + "content-length:".len()..].trim();
                length = Some(
                    value
                        .parse::<usize>()
                        .map_err(|_| format!("invalid Content-Length {value:?}")),
                );
            }
            None => junk = true,
        }
    }
}

// ------------------------------------------------------------- positions

/// How `character` in an LSP position counts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Encoding {
    Utf8,
    Utf16,
}

fn floor_boundary(text: &str, mut offset: usize) -> usize {
    offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    offset
}

fn position(source: &SourceFile, offset: usize, enc: Encoding) -> lsp::Position {
    let offset = floor_boundary(&source.text, offset);
    let line = source.line_index(offset);
    let before = &source.text[source.line_start(line)..offset];
    let character = match enc {
        Encoding::Utf8 => before.len(),
        Encoding::Utf16 => before.encode_utf16().count(),
    };
    lsp::Position::new(line as u32, character as u32)
}

/// The byte offset of `pos`: a line past the end is the end of the text, a
/// character past the end of its line is the end of the line (before its
/// line break), one inside a character is the end of that character.
fn offset(source: &SourceFile, pos: lsp::Position, enc: Encoding) -> usize {
    let line = pos.line as usize;
    if line >= source.line_count() {
        return source.text.len();
    }
    let start = source.line_start(line);
    let text = source.line_text(line);
    let want = pos.character as usize;
    let mut units = 0;
    for (i, c) in text.char_indices() {
        if units >= want {
            return start + i;
        }
        units += match enc {
            Encoding::Utf8 => c.len_utf8(),
            Encoding::Utf16 => c.len_utf16(),
        };
    }
    start + text.len()
}

fn range(source: &SourceFile, span: Span, enc: Encoding) -> lsp::Range {
    lsp::Range::new(
        position(source, span.start, enc),
        position(source, span.end.max(span.start), enc),
    )
}

fn span_of(source: &SourceFile, r: lsp::Range, enc: Encoding) -> Span {
    let a = offset(source, r.start, enc);
    let b = offset(source, r.end, enc);
    Span::new(a.min(b), a.max(b))
}

// ------------------------------------------------------------------ URIs

#[cfg(test)]
const PATH_SET: &percent_encoding::AsciiSet = &percent_encoding::NON_ALPHANUMERIC
    .remove(b'/')
    .remove(b'-')
    .remove(b'_')
    .remove(b'.')
    .remove(b'~');

#[cfg(test)]
fn path_to_uri_string(path: &std::path::Path) -> String {
    let s = path.to_string_lossy().replace('\\', "/");
    let s = if s.starts_with('/') {
        s
    } else {
        format!("/{s}")
    };
    format!(
        "file://{}",
        percent_encoding::utf8_percent_encode(&s, PATH_SET)
    )
}

/// The file a `file:` URI names; `None` for other schemes.
fn uri_to_path(uri: &lsp::Uri) -> Option<PathBuf> {
    let s = uri.as_str();
    let rest = s
        .strip_prefix("file://")
        .or_else(|| s.strip_prefix("file:"))?;
    let path = &rest[rest.find('/')?..];
    let path = path.split(['?', '#']).next().unwrap_or(path);
    let decoded = percent_encoding::percent_decode_str(path)
        .decode_utf8()
        .ok()?
        .into_owned();
    if cfg!(windows) {
        let b = decoded.as_bytes();
        if b.len() >= 3 && b[0] == b'/' && b[2] == b':' {
            return Some(PathBuf::from(&decoded[1..]));
        }
    }
    Some(PathBuf::from(decoded))
}

fn parse_uri(s: &str) -> Option<lsp::Uri> {
    s.parse().ok()
}

// ---------------------------------------------------------------- linting

/// What the lint thread is asked to do.
enum Work {
    Lint(Job),
    /// The document closed: drop what was kept for it.
    Forget(lsp::Uri),
    /// A Rust file changed on disk: its crate is summarised again.
    Changed(PathBuf),
}

struct Job {
    uri: lsp::Uri,
    /// Where the document is on disk ([`Document::path`]).
    path: PathBuf,
    version: i32,
    source: Arc<SourceFile>,
    library: Arc<ShaderLibrary>,
    filter: RuleFilter,
    /// Excluded by the configuration: reported clean, not linted.
    excluded: bool,
}

struct Done {
    uri: lsp::Uri,
    version: i32,
    source: Arc<SourceFile>,
    report: Arc<FileReport>,
}

/// [`crate::lint_with`] with the driver's guards; a panic becomes a problem.
fn lint_document(source: &SourceFile, filter: &RuleFilter, library: &ShaderLibrary) -> FileReport {
    let report =
        driver::check_source_in(source, filter, library).unwrap_or_else(FileReport::unanalysed);
    if source.language == Language::Rust {
        proc_macro2::extra::invalidate_current_thread_spans();
    }
    report
}

/// [`lint_document`], reusing what `cache` kept of the document's last
/// lint (see [`crate::incremental`]).
fn lint_incrementally(
    cache: &mut Incremental,
    source: &SourceFile,
    filter: &RuleFilter,
    library: &ShaderLibrary,
) -> FileReport {
    driver::check_incrementally(cache, source, filter, library)
        .unwrap_or_else(FileReport::unanalysed)
}

/// [`lint_document`] as a member of its crate ([`crate::lint_in`]).
fn lint_in_crate(
    source: &SourceFile,
    filter: &RuleFilter,
    library: &ShaderLibrary,
    krate: crate::InCrate,
) -> FileReport {
    let report = driver::check_source_in_crate(source, filter, library, krate)
        .unwrap_or_else(FileReport::unanalysed);
    proc_macro2::extra::invalidate_current_thread_spans();
    report
}

/// A lint result and the text it was made from.
#[derive(Clone)]
struct Linted {
    version: i32,
    source: Arc<SourceFile>,
    report: Arc<FileReport>,
}

struct Document {
    version: i32,
    /// Where the text would be on disk (the URI's path, canonical when the
    /// file exists), for `#import` resolution and the shader library.
    path: PathBuf,
    source: Arc<SourceFile>,
    /// The last result for this document, for code actions.
    linted: Option<Linted>,
    /// When the text last changed.
    changed: Option<Instant>,
}

// ----------------------------------------------------------------- server

#[derive(PartialEq, Eq)]
enum Flow {
    Continue,
    Exit,
}

struct Server {
    out: Box<dyn Write>,
    initialized: bool,
    shutdown: bool,
    encoding: Encoding,
    /// The client takes versioned `documentChanges` in workspace edits.
    document_changes: bool,
    /// The client resolves a code action's `edit` lazily.
    resolve_edit: bool,
    watch_files: bool,
    debounce: Duration,
    /// The configuration files (`halfpixel.toml`, ...) of each folder.
    config: Arc<Resolver>,
    /// Configuration errors already shown to the user.
    config_errors: Vec<config::ConfigError>,
    roots: Vec<PathBuf>,
    library: Arc<ShaderLibrary>,
    /// Open shaders whose text changed since it went into `library`: put
    /// in when a lint of another document needs them ([`Server::library_for`]),
    /// not on every keystroke.
    stale_shaders: HashMap<PathBuf, Arc<SourceFile>>,
    docs: HashMap<lsp::Uri, Document>,
    /// Documents waiting to be linted, and when they may be.
    pending: HashMap<lsp::Uri, Instant>,
    jobs: Sender<Work>,
    busy: bool,
}

type Handled = Result<Value, (ErrorCode, String)>;

fn invalid_params(e: serde_json::Error) -> (ErrorCode, String) {
    (ErrorCode::InvalidParams, format!("invalid params: {e}"))
}

impl Server {
    fn new(out: Box<dyn Write>, jobs: Sender<Work>) -> Self {
        Server {
            out,
            initialized: false,
            shutdown: false,
            encoding: Encoding::Utf16,
            document_changes: false,
            resolve_edit: false,
            watch_files: false,
            debounce: DEFAULT_DEBOUNCE,
            config: Arc::new(new_resolver()),
            config_errors: Vec::new(),
            roots: Vec::new(),
            library: Arc::new(ShaderLibrary::new()),
            stale_shaders: HashMap::new(),
            docs: HashMap::new(),
            pending: HashMap::new(),
            jobs,
            busy: false,
        }
    }

    fn main_loop(&mut self, incoming: &Receiver<Incoming>, done: &Receiver<Done>) -> i32 {
        loop {
            let wait = self.next_wakeup();
            select! {
                recv(incoming) -> m => match m {
                    Ok(Incoming::Message(m)) => {
                        if self.handle_guarded(m) == Flow::Exit {
                            return if self.shutdown { 0 } else { 1 };
                        }
                    }
                    Ok(Incoming::Malformed(code, message, id)) => {
                        eprintln!("halfpixel server: {message}");
                        self.send_raw(&json!({
                            "jsonrpc": "2.0",
                            "id": id,
                            "error": { "code": code as i32, "message": message },
                        }));
                    }
                    // The client closed our stdin.
                    Err(_) => return if self.shutdown { 0 } else { 1 },
                },
                recv(done) -> d => {
                    if let Ok(d) = d {
                        self.finish(d);
                    }
                },
                default(wait) => {},
            }
            self.dispatch();
        }
    }

    fn next_wakeup(&self) -> Duration {
        let far = Duration::from_secs(3600);
        if self.busy {
            return far;
        }
        let now = Instant::now();
        self.pending
            .values()
            .map(|due| due.saturating_duration_since(now))
            .min()
            .unwrap_or(far)
    }

    // ------------------------------------------------------------ output

    fn send(&mut self, m: Message) {
        if let Err(e) = m.write(&mut self.out) {
            eprintln!("halfpixel server: cannot write to the client: {e}");
        }
    }

    /// Writes one message serialized straight from `message`.
    fn send_raw(&mut self, message: &impl serde::Serialize) {
        let r = serde_json::to_vec(message)
            .map_err(io::Error::from)
            .and_then(|body| {
                write!(self.out, "Content-Length: {}\r\n\r\n", body.len())?;
                self.out.write_all(&body)?;
                self.out.flush()
            });
        if let Err(e) = r {
            eprintln!("halfpixel server: cannot write to the client: {e}");
        }
    }

    /// Serializes `params` once, into the frame (a [`Notification`] would
    /// build a `Value` tree of them first and then serialize that: for a
    /// large file's diagnostics, most of the main thread's time).
    fn notify(&mut self, method: &str, params: impl serde::Serialize) {
        #[derive(serde::Serialize)]
        struct Frame<'a, P> {
            jsonrpc: &'static str,
            method: &'a str,
            params: P,
        }
        self.send_raw(&Frame {
            jsonrpc: "2.0",
            method,
            params,
        });
    }

    fn log(&mut self, typ: lsp::MessageType, message: String) {
        eprintln!("halfpixel server: {message}");
        self.notify("window/logMessage", lsp::LogMessageParams { typ, message });
    }

    // ---------------------------------------------------------- dispatch

    /// [`Server::handle`], surviving a bug: a panic answers the request with
    /// an internal error and the server reads on.
    fn handle_guarded(&mut self, m: Message) -> Flow {
        let id = match &m {
            Message::Request(r) => Some(r.id.clone()),
            _ => None,
        };
        let method = match &m {
            Message::Request(r) => r.method.clone(),
            Message::Notification(n) => n.method.clone(),
            Message::Response(_) => String::new(),
        };
        match catch_unwind(AssertUnwindSafe(|| self.handle(m))) {
            Ok(flow) => flow,
            Err(_) => {
                let message = format!("internal error while handling `{method}`");
                if let Some(id) = id {
                    self.send(Message::Response(Response::new_err(
                        id,
                        ErrorCode::InternalError as i32,
                        message.clone(),
                    )));
                }
                self.log(lsp::MessageType::ERROR, message);
                Flow::Continue
            }
        }
    }

    fn handle(&mut self, m: Message) -> Flow {
        match m {
            Message::Request(r) => {
                let id = r.id.clone();
                let first = !self.initialized;
                let result = self.request(r);
                let response = match result {
                    Ok(v) => Response::new_ok(id, v),
                    Err((code, message)) => Response::new_err(id, code as i32, message),
                };
                self.send(Message::Response(response));
                if first && self.initialized {
                    self.build_library();
                }
                Flow::Continue
            }
            Message::Notification(n) if n.method == "exit" => Flow::Exit,
            Message::Notification(n) => {
                if self.initialized {
                    let method = n.method.clone();
                    if let Err(e) = self.notification(n) {
                        self.log(
                            lsp::MessageType::ERROR,
                            format!("ignored `{method}`: invalid params: {e}"),
                        );
                    }
                }
                Flow::Continue
            }
            // Replies to our registration requests.
            Message::Response(_) => Flow::Continue,
        }
    }

    fn request(&mut self, r: Request) -> Handled {
        if !self.initialized {
            return match r.method.as_str() {
                "initialize" => self.initialize(r.params),
                _ => Err((
                    ErrorCode::ServerNotInitialized,
                    "the server is not initialized".into(),
                )),
            };
        }
        if self.shutdown {
            return Err((
                ErrorCode::InvalidRequest,
                "the server is shutting down".into(),
            ));
        }
        match r.method.as_str() {
            "initialize" => Err((
                ErrorCode::InvalidRequest,
                "the server is already initialized".into(),
            )),
            "shutdown" => {
                self.shutdown = true;
                Ok(Value::Null)
            }
            "textDocument/codeAction" => {
                let p: lsp::CodeActionParams =
                    serde_json::from_value(r.params).map_err(invalid_params)?;
                Ok(serde_json::to_value(self.code_actions(p)).unwrap_or(Value::Null))
            }
            "codeAction/resolve" => {
                let a: lsp::CodeAction =
                    serde_json::from_value(r.params).map_err(invalid_params)?;
                Ok(serde_json::to_value(self.resolve(a)).unwrap_or(Value::Null))
            }
            m => Err((
                ErrorCode::MethodNotFound,
                format!("halfpixel server does not handle `{m}`"),
            )),
        }
    }

    fn notification(&mut self, n: Notification) -> Result<(), serde_json::Error> {
        match n.method.as_str() {
            "initialized" => self.register_watchers(),
            "textDocument/didSave" => {
                let p: lsp::DidSaveTextDocumentParams = serde_json::from_value(n.params)?;
                let path = self.docs.get(&p.text_document.uri).map(|d| d.path.clone());
                if let Some(path) = path.filter(|p| Language::from_path(p) == Some(Language::Rust))
                {
                    self.rust_changed(path);
                    self.relint_rust();
                }
            }
            "textDocument/didOpen" => {
                let p: lsp::DidOpenTextDocumentParams = serde_json::from_value(n.params)?;
                self.open(p.text_document);
            }
            "textDocument/didChange" => {
                let p: lsp::DidChangeTextDocumentParams = serde_json::from_value(n.params)?;
                self.change(p);
            }
            "textDocument/didClose" => {
                let p: lsp::DidCloseTextDocumentParams = serde_json::from_value(n.params)?;
                self.close(&p.text_document.uri);
            }
            "workspace/didChangeWatchedFiles" => {
                let p: lsp::DidChangeWatchedFilesParams = serde_json::from_value(n.params)?;
                self.files_changed(p);
            }
            // $/cancelRequest, $/setTrace and the rest: nothing to do.
            _ => {}
        }
        Ok(())
    }

    // ---------------------------------------------------------- lifecycle

    fn initialize(&mut self, params: Value) -> Handled {
        let p: lsp::InitializeParams = serde_json::from_value(params).map_err(invalid_params)?;
        let caps = &p.capabilities;
        let offered = caps
            .general
            .as_ref()
            .and_then(|g| g.position_encodings.as_ref());
        if offered.is_some_and(|o| o.contains(&lsp::PositionEncodingKind::UTF8)) {
            self.encoding = Encoding::Utf8;
        }
        let workspace = caps.workspace.as_ref();
        self.document_changes = workspace
            .and_then(|w| w.workspace_edit.as_ref())
            .and_then(|e| e.document_changes)
            .unwrap_or(false);
        self.watch_files = workspace
            .and_then(|w| w.did_change_watched_files.as_ref())
            .and_then(|d| d.dynamic_registration)
            .unwrap_or(false);
        self.resolve_edit = caps
            .text_document
            .as_ref()
            .and_then(|t| t.code_action.as_ref())
            .and_then(|c| c.resolve_support.as_ref())
            .is_some_and(|r| r.properties.iter().any(|p| p == "edit"));
        if let Some(ms) = p
            .initialization_options
            .as_ref()
            .and_then(|o| o.get("debounceMs"))
            .and_then(Value::as_u64)
        {
            self.debounce = Duration::from_millis(ms);
        }
        #[allow(deprecated)]
        let mut roots: Vec<PathBuf> = match (&p.workspace_folders, &p.root_uri, &p.root_path) {
            (Some(f), _, _) if !f.is_empty() => {
                f.iter().filter_map(|f| uri_to_path(&f.uri)).collect()
            }
            (_, Some(u), _) => uri_to_path(u).into_iter().collect(),
            (_, _, Some(p)) => vec![PathBuf::from(p)],
            _ => Vec::new(),
        };
        for r in &mut roots {
            if let Ok(c) = r.canonicalize() {
                *r = c;
            }
        }
        roots.retain(|r| r.is_dir());
        self.roots = roots;

        let capabilities = lsp::ServerCapabilities {
            position_encoding: Some(match self.encoding {
                Encoding::Utf8 => lsp::PositionEncodingKind::UTF8,
                Encoding::Utf16 => lsp::PositionEncodingKind::UTF16,
            }),
            text_document_sync: Some(lsp::TextDocumentSyncCapability::Options(
                lsp::TextDocumentSyncOptions {
                    open_close: Some(true),
                    change: Some(lsp::TextDocumentSyncKind::INCREMENTAL),
                    // A saved Rust file changes its crate's summary.
                    save: Some(lsp::TextDocumentSyncSaveOptions::Supported(true)),
                    ..Default::default()
                },
            )),
            code_action_provider: Some(lsp::CodeActionProviderCapability::Options(
                lsp::CodeActionOptions {
                    code_action_kinds: Some(vec![
                        lsp::CodeActionKind::QUICKFIX,
                        lsp::CodeActionKind::new(FIX_ALL_KIND),
                    ]),
                    resolve_provider: Some(true),
                    ..Default::default()
                },
            )),
            ..Default::default()
        };
        let result = lsp::InitializeResult {
            capabilities,
            server_info: Some(lsp::ServerInfo {
                name: "halfpixel".into(),
                version: Some(env!("CARGO_PKG_VERSION").into()),
            }),
        };
        // Answer first, then read the shaders: messages wait in the channel
        // meanwhile, and the first lint sees the whole library.
        self.initialized = true;
        Ok(serde_json::to_value(result).unwrap_or(Value::Null))
    }

    /// After `initialize` was answered: reads the shader library.
    fn build_library(&mut self) {
        // As the pre-commit hook does: the nearest Cargo workspace's
        // dependencies, with a hint for imports when they are not on disk.
        let (deps, hint) = crate::cargo::dependency_dirs_near(&self.roots);
        let mut dirs = self.roots.clone();
        dirs.extend(deps);
        // The configurations' `import-roots`, of the workspace folders and
        // of the open documents.
        for r in &self.roots {
            self.config.config_for(&r.join("_"));
        }
        for d in self.docs.values() {
            self.config.config_for(&d.path);
        }
        dirs.extend(self.config.import_roots());
        dirs.sort();
        dirs.dedup();
        let mut kept: Vec<PathBuf> = Vec::new();
        for d in dirs {
            if !kept.iter().any(|k| d.starts_with(k)) {
                kept.push(d);
            }
        }
        let mut library = ShaderLibrary::from_paths(&kept);
        library.set_unresolved_hint(hint);
        for d in self.docs.values() {
            if d.source.language == Language::Wgsl {
                library.replace(&d.path, &d.source.text);
            }
        }
        let n = library.len();
        self.library = Arc::new(library);
        self.stale_shaders.clear();
        self.log(
            lsp::MessageType::INFO,
            format!(
                "{n} shader modules under {} folders for #import",
                kept.len()
            ),
        );
    }

    fn register_watchers(&mut self) {
        if !self.watch_files {
            return;
        }
        let params = json!({
            "registrations": [{
                "id": "halfpixel-shaders",
                "method": "workspace/didChangeWatchedFiles",
                "registerOptions": { "watchers": [
                    { "globPattern": "**/*.wgsl" },
                    { "globPattern": "**/*.wesl" },
                    { "globPattern": "**/*.rs" },
                    { "globPattern": "**/halfpixel.toml" },
                    { "globPattern": "**/.halfpixel.toml" },
                    { "globPattern": "**/Cargo.toml" },
                ]},
            }],
        });
        self.send(Message::Request(Request::new(
            RequestId::from("halfpixel-register-watchers".to_string()),
            "client/registerCapability".into(),
            params,
        )));
    }

    // ---------------------------------------------------------- documents

    fn open(&mut self, item: lsp::TextDocumentItem) {
        let path = document_path(&item.uri);
        let language = Language::from_path(&path).or(match item.language_id.as_str() {
            "rust" => Some(Language::Rust),
            "wgsl" | "wesl" => Some(Language::Wgsl),
            _ => None,
        });
        let Some(language) = language else {
            return;
        };
        let edition = match language {
            Language::Rust => crate::manifest::Editions::new(None).for_file(&path),
            Language::Wgsl => None,
        };
        let source = Arc::new(SourceFile::new(&path, language, item.text).with_edition(edition));
        let uri = item.uri;
        self.docs.insert(
            uri.clone(),
            Document {
                version: item.version,
                path,
                source,
                linted: None,
                changed: None,
            },
        );
        self.pending.insert(uri.clone(), Instant::now());
        self.shader_changed(&uri);
    }

    fn change(&mut self, p: lsp::DidChangeTextDocumentParams) {
        let enc = self.encoding;
        let uri = p.text_document.uri;
        let Some(doc) = self.docs.get_mut(&uri) else {
            return;
        };
        let mut source = (*doc.source).clone();
        for c in p.content_changes {
            let text = match c.range {
                None => c.text,
                Some(r) => {
                    let span = span_of(&source, r, enc);
                    let mut text = std::mem::take(&mut source.text);
                    text.replace_range(span.start..span.end, &c.text);
                    text
                }
            };
            source = source.with_text(text);
        }
        doc.source = Arc::new(source);
        doc.version = p.text_document.version;
        // The first change after a quiet spell is linted at once; changes
        // that follow it within the debounce delay wait for quiet.
        let now = Instant::now();
        let quiet = doc
            .changed
            .is_none_or(|last| now.duration_since(last) >= self.debounce);
        doc.changed = Some(now);
        let due = if quiet { now } else { now + self.debounce };
        self.pending.insert(uri.clone(), due);
        // A shader's own lint reads only the modules it imports, never its
        // own entry of the library (an include skips the importing file;
        // importing oneself is a cycle): it starts before the library is
        // updated for its importers, on the other core.
        self.dispatch();
        self.shader_changed(&uri);
    }

    fn close(&mut self, uri: &lsp::Uri) {
        self.pending.remove(uri);
        let Some(doc) = self.docs.remove(uri) else {
            return;
        };
        let _ = self.jobs.send(Work::Forget(uri.clone()));
        self.notify(
            "textDocument/publishDiagnostics",
            lsp::PublishDiagnosticsParams::new(uri.clone(), Vec::new(), None),
        );
        if doc.source.language == Language::Wgsl {
            // Back to what is on disk (or out, for a file outside the
            // workspace or never saved).
            self.stale_shaders.remove(&doc.path);
            let lib = Arc::make_mut(&mut self.library);
            lib.remove(&doc.path);
            if self.roots.iter().any(|r| doc.path.starts_with(r)) {
                if let Ok(text) = std::fs::read_to_string(&doc.path) {
                    lib.add(&doc.path, &text);
                }
            }
            self.relint_importers(None);
        }
    }

    fn files_changed(&mut self, p: lsp::DidChangeWatchedFilesParams) {
        let mut any = false;
        let is_config = |p: &std::path::Path| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| config::FILE_NAMES.contains(&n) || n == "Cargo.toml")
        };
        if p.changes
            .iter()
            .any(|e| uri_to_path(&e.uri).is_some_and(|p| is_config(&p)))
        {
            // Settings, import roots or dependencies may have changed:
            // read everything again and lint every open document.
            self.config = Arc::new(new_resolver());
            self.config_errors.clear();
            self.build_library();
            let now = Instant::now();
            for uri in self.docs.keys() {
                self.pending.insert(uri.clone(), now);
            }
            return;
        }
        let mut rust = false;
        for e in p.changes {
            let Some(path) = uri_to_path(&e.uri) else {
                continue;
            };
            if matches!(Language::from_path(&path), Some(Language::Rust)) {
                self.rust_changed(path);
                rust = true;
                continue;
            }
            if !matches!(Language::from_path(&path), Some(Language::Wgsl)) {
                continue;
            }
            let path = path.canonicalize().unwrap_or(path);
            // An open document's text wins over the disk.
            if self.docs.values().any(|d| d.path == path) {
                continue;
            }
            let lib = Arc::make_mut(&mut self.library);
            lib.remove(&path);
            if e.typ != lsp::FileChangeType::DELETED {
                if let Ok(text) = std::fs::read_to_string(&path) {
                    lib.add(&path, &text);
                }
            }
            any = true;
        }
        if any {
            self.relint_importers(None);
        }
        if rust {
            self.relint_rust();
        }
    }

    /// A Rust file changed on disk (or was saved): its crate's summary is
    /// made again before the next lint.
    fn rust_changed(&mut self, path: PathBuf) {
        let path = path.canonicalize().unwrap_or(path);
        let _ = self.jobs.send(Work::Changed(path));
    }

    /// Every open Rust document is linted again (its crate changed).
    fn relint_rust(&mut self) {
        let now = Instant::now();
        let rust: Vec<lsp::Uri> = self
            .docs
            .iter()
            .filter(|(_, d)| d.source.language == Language::Rust)
            .map(|(u, _)| u.clone())
            .collect();
        for uri in rust {
            self.pending.insert(uri, now);
        }
    }

    /// After `uri` opened or changed: when it is a shader, its text replaces
    /// its file's in the library and the documents that import are linted
    /// again.
    fn shader_changed(&mut self, uri: &lsp::Uri) {
        let Some(doc) = self.docs.get(uri) else {
            return;
        };
        if doc.source.language != Language::Wgsl {
            return;
        }
        let (path, source) = (doc.path.clone(), doc.source.clone());
        self.stale_shaders.insert(path, source);
        self.relint_importers(Some(uri));
    }

    /// The library as a lint of the file at `path` reads it: with every
    /// open shader's current text but, when it is stale, that file's own
    /// (a shader's lint never reads its own entry: an include skips the
    /// importing file, and importing oneself is a cycle).
    fn library_for(&mut self, path: &std::path::Path) -> Arc<ShaderLibrary> {
        if self.stale_shaders.keys().any(|p| p != path) {
            let own = self.stale_shaders.remove_entry(path);
            let lib = Arc::make_mut(&mut self.library);
            for (p, source) in self.stale_shaders.drain() {
                lib.replace(p, &source.text);
            }
            self.stale_shaders.extend(own);
        }
        self.library.clone()
    }

    fn relint_importers(&mut self, except: Option<&lsp::Uri>) {
        let due = Instant::now() + self.debounce;
        for (uri, doc) in &self.docs {
            let imports =
                doc.source.language == Language::Wgsl || doc.source.text.contains("#import");
            if imports && Some(uri) != except {
                let at = self.pending.entry(uri.clone()).or_insert(due);
                *at = (*at).max(due);
            }
        }
    }

    /// Starts the next due lint when the worker is free.
    fn dispatch(&mut self) {
        if self.busy {
            return;
        }
        let now = Instant::now();
        let Some(uri) = self
            .pending
            .iter()
            .filter(|(_, due)| **due <= now)
            .min_by_key(|(_, due)| **due)
            .map(|(u, _)| u.clone())
        else {
            return;
        };
        self.pending.remove(&uri);
        let Some(doc) = self.docs.get(&uri) else {
            return;
        };
        let (version, source, path) = (doc.version, doc.source.clone(), doc.path.clone());
        let (filter, excluded) = self.settings(&source.path);
        let library = self.library_for(&path);
        let job = Job {
            uri,
            path,
            version,
            source,
            library,
            filter,
            excluded,
        };
        self.busy = self.jobs.send(Work::Lint(job)).is_ok();
    }

    /// The rules and levels the configuration sets for `path`, and whether
    /// it excludes the file; configuration errors are shown once each (the
    /// folder is then linted as unconfigured).
    fn settings(&mut self, path: &std::path::Path) -> (RuleFilter, bool) {
        let filter = self.config.filter_for(path);
        let excluded = self.config.excluded_by(path, true).is_some();
        for e in self.config.errors() {
            if !self.config_errors.contains(&e) {
                self.notify(
                    "window/showMessage",
                    lsp::ShowMessageParams {
                        typ: lsp::MessageType::ERROR,
                        message: format!("halfpixel: {e}"),
                    },
                );
                self.config_errors.push(e);
            }
        }
        (filter, excluded)
    }

    fn finish(&mut self, d: Done) {
        self.busy = false;
        let Some(doc) = self.docs.get_mut(&d.uri) else {
            return;
        };
        // A result for an older text is never shown.
        if doc.version != d.version || !Arc::ptr_eq(&doc.source, &d.source) {
            return;
        }
        let linted = Linted {
            version: d.version,
            source: d.source,
            report: d.report,
        };
        doc.linted = Some(linted.clone());
        let diagnostics = self.to_lsp_all(&d.uri, &linted);
        self.notify(
            "textDocument/publishDiagnostics",
            lsp::PublishDiagnosticsParams::new(d.uri, diagnostics, Some(d.version)),
        );
    }

    /// The current text's lint result: the last published one when it is
    /// current, else linted now.
    fn current(&mut self, uri: &lsp::Uri) -> Option<Linted> {
        let doc = self.docs.get(uri)?;
        if let Some(l) = &doc.linted {
            if l.version == doc.version && Arc::ptr_eq(&l.source, &doc.source) {
                return Some(l.clone());
            }
        }
        let source = doc.source.clone();
        let version = doc.version;
        let path = doc.path.clone();
        let report = match self.settings(&source.path) {
            (_, true) => FileReport {
                analysed: true,
                ..FileReport::default()
            },
            (filter, false) => lint_document(&source, &filter, &self.library_for(&path)),
        };
        let linted = Linted {
            version,
            source,
            report: Arc::new(report),
        };
        if let Some(doc) = self.docs.get_mut(uri) {
            doc.linted = Some(linted.clone());
        }
        Some(linted)
    }

    // -------------------------------------------------------- diagnostics

    fn to_lsp_all(&self, uri: &lsp::Uri, l: &Linted) -> Vec<lsp::Diagnostic> {
        let mut out: Vec<lsp::Diagnostic> = l
            .report
            .problems
            .iter()
            .map(|p| self.problem_to_lsp(&l.source, p))
            .collect();
        out.extend(
            l.report
                .diagnostics
                .iter()
                .map(|d| self.to_lsp(uri, &l.source, d)),
        );
        out
    }

    fn problem_to_lsp(&self, source: &SourceFile, p: &Problem) -> lsp::Diagnostic {
        let span = p.span.unwrap_or_default();
        lsp::Diagnostic {
            range: range(source, span, self.encoding),
            severity: Some(lsp::DiagnosticSeverity::ERROR),
            code: Some(lsp::NumberOrString::String(crate::emit::PARSE_ERROR.into())),
            source: Some("halfpixel".into()),
            message: p.message.clone(),
            ..Default::default()
        }
    }

    fn to_lsp(&self, uri: &lsp::Uri, source: &SourceFile, d: &Diagnostic) -> lsp::Diagnostic {
        let enc = self.encoding;
        let mut message = d.message.clone();
        for n in &d.notes {
            message.push_str("\nnote: ");
            message.push_str(n);
        }
        let location = |span| lsp::Location::new(uri.clone(), range(source, span, enc));
        let mut related: Vec<lsp::DiagnosticRelatedInformation> = Vec::new();
        if !d.primary.message.is_empty() {
            related.push(lsp::DiagnosticRelatedInformation {
                location: location(d.primary.span),
                message: d.primary.message.clone(),
            });
        }
        related.extend(
            d.secondary
                .iter()
                .map(|l| lsp::DiagnosticRelatedInformation {
                    location: location(l.span),
                    message: l.message.clone(),
                }),
        );
        lsp::Diagnostic {
            range: range(source, d.primary.span, enc),
            severity: Some(match d.level {
                Level::Warning => lsp::DiagnosticSeverity::WARNING,
                Level::Error => lsp::DiagnosticSeverity::ERROR,
            }),
            code: Some(lsp::NumberOrString::String(d.rule.to_string())),
            code_description: parse_uri(&crate::emit::help_uri(d.rule))
                .map(|href| lsp::CodeDescription { href }),
            source: Some("halfpixel".into()),
            message,
            related_information: (!related.is_empty()).then_some(related),
            tags: (d.rule == rules::UNUSED_SUPPRESSION)
                .then(|| vec![lsp::DiagnosticTag::UNNECESSARY]),
            data: None,
        }
    }

    // ------------------------------------------------------- code actions

    fn code_actions(&mut self, p: lsp::CodeActionParams) -> Vec<lsp::CodeActionOrCommand> {
        let uri = p.text_document.uri;
        let Some(l) = self.current(&uri) else {
            return Vec::new();
        };
        let enc = self.encoding;
        let source = &l.source;
        let want = span_of(source, p.range, enc);
        let wanted = |kind: &str| match &p.context.only {
            None => true,
            Some(only) => only.iter().any(|k| {
                let k = k.as_str();
                kind == k || kind.strip_prefix(k).is_some_and(|r| r.starts_with('.'))
            }),
        };
        let mut actions = Vec::new();
        if wanted(lsp::CodeActionKind::QUICKFIX.as_str()) {
            for d in &l.report.diagnostics {
                let s = d.primary.span;
                if s.start > want.end || want.start > s.end {
                    continue;
                }
                let diag = self.to_lsp(&uri, source, d);
                if let Some(f) = &d.fix {
                    actions.push(self.quickfix(&uri, &l, f, diag.clone()));
                }
                if d.rule != rules::UNUSED_SUPPRESSION {
                    actions.push(self.suppress_action(&uri, &l, d, diag));
                }
            }
        }
        let safe = |d: &Diagnostic| {
            d.fix
                .as_ref()
                .is_some_and(|f| f.applicability == Applicability::Safe)
        };
        if wanted(FIX_ALL_KIND) && l.report.diagnostics.iter().any(safe) {
            let mut a = lsp::CodeAction {
                title: "Apply every safe halfpixel fix".into(),
                kind: Some(lsp::CodeActionKind::new(FIX_ALL_KIND)),
                data: Some(json!({ "uri": uri.as_str(), "version": l.version })),
                ..Default::default()
            };
            if !self.resolve_edit {
                a = self.resolve(a);
            }
            actions.push(a);
        }
        actions
            .into_iter()
            .map(lsp::CodeActionOrCommand::CodeAction)
            .collect()
    }

    fn edit(&self, uri: &lsp::Uri, l: &Linted, edits: Vec<(Span, String)>) -> lsp::WorkspaceEdit {
        let ending = LineEnding::detect(&l.source.text);
        let edits: Vec<lsp::TextEdit> = edits
            .into_iter()
            .map(|(span, text)| lsp::TextEdit {
                range: range(&l.source, span, self.encoding),
                new_text: ending.normalize(&text),
            })
            .collect();
        if self.document_changes {
            lsp::WorkspaceEdit {
                document_changes: Some(lsp::DocumentChanges::Edits(vec![lsp::TextDocumentEdit {
                    text_document: lsp::OptionalVersionedTextDocumentIdentifier {
                        uri: uri.clone(),
                        version: Some(l.version),
                    },
                    edits: edits.into_iter().map(lsp::OneOf::Left).collect(),
                }])),
                ..Default::default()
            }
        } else {
            lsp::WorkspaceEdit {
                changes: Some(HashMap::from([(uri.clone(), edits)])),
                ..Default::default()
            }
        }
    }

    fn quickfix(
        &self,
        uri: &lsp::Uri,
        l: &Linted,
        f: &Fix,
        diag: lsp::Diagnostic,
    ) -> lsp::CodeAction {
        let safe = f.applicability == Applicability::Safe;
        let title = if safe {
            f.message.clone()
        } else {
            format!("{} (unsafe)", f.message)
        };
        let disabled = match fix::apply_fix(&l.source.text, f) {
            None => Some("the fix no longer applies to this text".to_string()),
            Some((fixed, _)) => {
                fix::verify_reparse(l.source.language, &l.source.text, &fixed).err()
            }
        };
        lsp::CodeAction {
            title,
            kind: Some(lsp::CodeActionKind::QUICKFIX),
            diagnostics: Some(vec![diag]),
            edit: disabled.is_none().then(|| {
                self.edit(
                    uri,
                    l,
                    f.edits
                        .iter()
                        .map(|e| (e.span, e.replacement.clone()))
                        .collect(),
                )
            }),
            is_preferred: Some(safe),
            disabled: disabled.map(|reason| lsp::CodeActionDisabled { reason }),
            ..Default::default()
        }
    }

    /// `// halfpixel: allow(<id>)` on a line of its own above the line the
    /// finding starts on, indented like it.
    fn suppress_action(
        &self,
        uri: &lsp::Uri,
        l: &Linted,
        d: &Diagnostic,
        diag: lsp::Diagnostic,
    ) -> lsp::CodeAction {
        let source = &l.source;
        let line = source.line_index(floor_boundary(&source.text, d.primary.span.start));
        let start = source.line_start(line);
        let text = source.line_text(line);
        let indent = &text[..text.len() - text.trim_start().len()];
        let comment = format!("{indent}// halfpixel: allow({})\n", d.rule);
        lsp::CodeAction {
            title: format!("Suppress `{}` on this line", d.rule),
            kind: Some(lsp::CodeActionKind::QUICKFIX),
            diagnostics: Some(vec![diag]),
            edit: Some(self.edit(uri, l, vec![(Span::new(start, start), comment)])),
            is_preferred: Some(false),
            ..Default::default()
        }
    }

    /// Fills in the `edit` of a `source.fixAll.halfpixel` action: every safe
    /// fix, applied in passes until they converge, as one edit.
    fn resolve(&mut self, mut a: lsp::CodeAction) -> lsp::CodeAction {
        if a.kind.as_ref().map(|k| k.as_str()) != Some(FIX_ALL_KIND) || a.edit.is_some() {
            return a;
        }
        let Some(uri) = a
            .data
            .as_ref()
            .and_then(|d| d.get("uri"))
            .and_then(Value::as_str)
            .and_then(parse_uri)
        else {
            return a;
        };
        let Some(l) = self.current(&uri) else {
            a.disabled = Some(lsp::CodeActionDisabled {
                reason: "the document is closed".into(),
            });
            return a;
        };
        if !l.report.analysed {
            a.disabled = Some(lsp::CodeActionDisabled {
                reason: "the document could not be analysed".into(),
            });
            return a;
        }
        let source = l.source.clone();
        let (filter, _) = self.settings(&source.path);
        let library = self.library_for(&source.path);
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            fix::fix_source_in(&source, &filter, &FixOptions::default(), &library)
        }));
        if source.language == Language::Rust {
            proc_macro2::extra::invalidate_current_thread_spans();
        }
        match outcome {
            Ok(o) if o.error.is_none() && o.is_changed() => {
                let (span, text) = minimal_edit(&o.original, &o.fixed);
                a.edit = Some(self.edit(&uri, &l, vec![(span, text)]));
            }
            Ok(o) => {
                a.disabled = Some(lsp::CodeActionDisabled {
                    reason: o
                        .error
                        .unwrap_or_else(|| "no safe fix changes the text".into()),
                });
            }
            Err(_) => {
                a.disabled = Some(lsp::CodeActionDisabled {
                    reason: "internal error while fixing".into(),
                });
            }
        }
        a
    }
}

fn new_resolver() -> Resolver {
    Resolver::new(None, config::Overrides::default()).expect("no explicit configuration file")
}

/// The one replacement that turns `old` into `new`: what lies between their
/// common prefix and common suffix.
fn minimal_edit(old: &str, new: &str) -> (Span, String) {
    let (a, b) = (old.as_bytes(), new.as_bytes());
    let mut prefix = a.iter().zip(b).take_while(|(x, y)| x == y).count();
    while !old.is_char_boundary(prefix) {
        prefix -= 1;
    }
    let max = a.len().min(b.len()) - prefix;
    let mut suffix = a
        .iter()
        .rev()
        .zip(b.iter().rev())
        .take(max)
        .take_while(|(x, y)| x == y)
        .count();
    while !old.is_char_boundary(a.len() - suffix) {
        suffix -= 1;
    }
    (
        Span::new(prefix, a.len() - suffix),
        new[prefix..b.len() - suffix].to_string(),
    )
}

/// The path a document's text is linted under: the URI's file (canonical
/// when it exists), or the URI itself for other schemes (`untitled:`).
fn document_path(uri: &lsp::Uri) -> PathBuf {
    match uri_to_path(uri) {
        Some(p) => p.canonicalize().unwrap_or(p),
        None => PathBuf::from(uri.as_str()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_round_trip_and_clamp() {
        let s = SourceFile::new("a.rs", Language::Rust, "aé𝄞b\r\nxy\n");
        // `𝄞` is 4 bytes, 2 UTF-16 units.
        let p = position(&s, 7, Encoding::Utf16);
        assert_eq!((p.line, p.character), (0, 4));
        assert_eq!(offset(&s, p, Encoding::Utf16), 7);
        assert_eq!(position(&s, 7, Encoding::Utf8).character, 7);
        // Past the end of a line: its end, before `\r\n`.
        assert_eq!(offset(&s, lsp::Position::new(0, 99), Encoding::Utf16), 8);
        // Past the last line: the end of the text.
        assert_eq!(
            offset(&s, lsp::Position::new(9, 0), Encoding::Utf16),
            s.text.len()
        );
        // Inside a surrogate pair: after the character.
        assert_eq!(offset(&s, lsp::Position::new(0, 3), Encoding::Utf16), 7);
    }

    #[test]
    fn minimal_edits() {
        assert_eq!(
            minimal_edit("abcdef", "abXdef"),
            (Span::new(2, 3), "X".into())
        );
        assert_eq!(minimal_edit("aaa", "aaaa"), (Span::new(3, 3), "a".into()));
        assert_eq!(minimal_edit("éa", "èa"), (Span::new(0, 2), "è".into()));
    }

    #[test]
    fn file_uris() {
        let p = std::path::Path::new("/tmp/a b/é.rs");
        let u = parse_uri(&path_to_uri_string(p)).unwrap();
        assert_eq!(u.as_str(), "file:///tmp/a%20b/%C3%A9.rs");
        assert_eq!(uri_to_path(&u).unwrap(), p);
        assert!(uri_to_path(&parse_uri("untitled:Untitled-1").unwrap()).is_none());
    }

    #[test]
    fn frames_resync_after_garbage() {
        let input = b"garbage\r\n\r\nContent-Length: 2\r\n\r\n{}Content-Length: x\r\n\r\nContent-Length: 4\r\n\r\nnull";
        let mut r = &input[..];
        assert!(matches!(read_frame(&mut r), Ok(Some(Err(_)))));
        assert_eq!(read_frame(&mut r).unwrap().unwrap().unwrap(), b"{}");
        assert!(matches!(read_frame(&mut r), Ok(Some(Err(_)))));
        assert_eq!(read_frame(&mut r).unwrap().unwrap().unwrap(), b"null");
        assert!(matches!(read_frame(&mut r), Ok(None)));
    }
}
