//! The emitters, on hand-built diagnostics (no rule needed).

use halfpixel::diagnostic::{Applicability, Diagnostic, Edit, Fix, Level};
use halfpixel::emit::{
    emit, emit_with_errors, ColorChoice, FileOutput, Format, InputError, InputErrorKind, Summary,
};
use halfpixel::source::{Language, SourceFile, Span};
use halfpixel::{FileReport, Problem};
use serde_json::Value;

const UV: &str =
    "fn uv(w: u32) {\n    for x in 0..w {\n        let u = x as f32 / w as f32;\n    }\n}\n";

fn span_of(text: &str, needle: &str) -> Span {
    let start = text.find(needle).expect(needle);
    Span::new(start, start + needle.len())
}

fn uv_file() -> (SourceFile, FileReport) {
    let source = SourceFile::new("src/uv.rs", Language::Rust, UV);
    let expr = span_of(UV, "x as f32 / w as f32");
    let x_cast = span_of(UV, "x as f32");
    let diag = Diagnostic::new(
        "missing-half-offset",
        Level::Warning,
        "pixel index normalized without the half-pixel offset",
        expr,
    )
    .with_primary_label("maps pixel corners, not centers")
    .with_label(span_of(UV, "0..w"), "`x` iterates over `0..w` here")
    .with_note("for `w = 1000`: pixel 0 maps to 0.000 and pixel 999 to 0.999")
    .with_fix(Fix {
        message: "add the half-pixel offset".into(),
        applicability: Applicability::Safe,
        edits: vec![
            Edit {
                span: Span::new(x_cast.start, x_cast.start),
                replacement: "(".into(),
            },
            Edit {
                span: Span::new(x_cast.end, x_cast.end),
                replacement: " + 0.5)".into(),
            },
        ],
    });
    let report = FileReport {
        diagnostics: vec![diag],
        problems: vec![],
        analysed: true,
    };
    (source, report)
}

/// A source with multi-byte characters before the finding, on its line and
/// across lines.
const UNICODE: &str =
    "// é😀 comment\nfn f(w: u32) { let s = \"ü😀\"; let v = y as f32 / h as f32; }\n";

fn unicode_file() -> (SourceFile, FileReport) {
    let source = SourceFile::new("src/ünï.rs", Language::Rust, UNICODE);
    let expr = span_of(UNICODE, "y as f32 / h as f32");
    let multi = Span::new(span_of(UNICODE, "é").start, span_of(UNICODE, "fn f").end);
    let diag = Diagnostic::new("corner-aligned-extent", Level::Error, "odd thing", expr)
        .with_label(multi, "spans two lines")
        .with_fix(Fix {
            message: "rewrite it".into(),
            applicability: Applicability::Unsafe,
            edits: vec![Edit {
                span: expr,
                replacement: "(y as f32 + 0.5) / h as f32".into(),
            }],
        });
    let report = FileReport {
        diagnostics: vec![diag],
        problems: vec![],
        analysed: true,
    };
    (source, report)
}

fn broken_file() -> (SourceFile, FileReport) {
    let text = "fn main() {\n    let x = ;\n}\n";
    let source = SourceFile::new("src/broken.rs", Language::Rust, text);
    let report = FileReport {
        diagnostics: vec![],
        problems: vec![Problem {
            message: "expected an expression".into(),
            span: Some(span_of(text, ";")),
        }],
        analysed: false,
    };
    (source, report)
}

fn render(format: Format, files: &[FileOutput], errors: &[InputError]) -> String {
    let mut out = Vec::new();
    emit_with_errors(format, files, errors, ColorChoice::Never, &mut out).unwrap();
    String::from_utf8(out).unwrap()
}

fn not_utf8() -> InputError {
    InputError::new(
        "src/latin1.rs",
        InputErrorKind::NotUtf8,
        "stream did not contain valid UTF-8",
    )
}

#[test]
fn concise_one_line_per_finding() {
    let (s1, r1) = uv_file();
    let (s2, r2) = unicode_file();
    let (s3, r3) = broken_file();
    let files = [
        FileOutput {
            source: &s1,
            report: &r1,
        },
        FileOutput {
            source: &s2,
            report: &r2,
        },
        FileOutput {
            source: &s3,
            report: &r3,
        },
    ];
    let out = render(Format::Concise, &files, &[not_utf8()]);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(
        lines,
        [
            "src/latin1.rs:1:1: error[invalid-utf8] stream did not contain valid UTF-8",
            "src/uv.rs:3:17: warning[missing-half-offset] pixel index normalized without the half-pixel offset",
            // `let v` is preceded by 33 characters (not bytes) on line 2.
            "src/ünï.rs:2:38: error[corner-aligned-extent] odd thing",
            "src/broken.rs:2:13: error[parse-error] expected an expression",
        ],
        "{out}"
    );
}

fn pos(v: &Value) -> (u64, u64) {
    (v["line"].as_u64().unwrap(), v["column"].as_u64().unwrap())
}

#[test]
fn json_has_the_documented_fields() {
    let (s1, r1) = uv_file();
    let (s2, r2) = unicode_file();
    let (s3, r3) = broken_file();
    let files = [
        FileOutput {
            source: &s1,
            report: &r1,
        },
        FileOutput {
            source: &s2,
            report: &r2,
        },
        FileOutput {
            source: &s3,
            report: &r3,
        },
    ];
    let out = render(Format::Json, &files, &[not_utf8()]);
    let doc: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(doc["version"], 1);
    assert_eq!(doc["tool"]["name"], "halfpixel");
    assert_eq!(doc["files"].as_array().unwrap().len(), 3);
    assert_eq!(doc["files"][2]["analysed"], false);
    assert_eq!(doc["files"][0]["language"], "rust");

    let diags = doc["diagnostics"].as_array().unwrap();
    assert_eq!(diags.len(), 2);

    // Multi-line ASCII source.
    let d = &diags[0];
    assert_eq!(d["rule"], "missing-half-offset");
    assert_eq!(d["level"], "warning");
    assert_eq!(d["path"], "src/uv.rs");
    assert_eq!(
        d["message"],
        "pixel index normalized without the half-pixel offset"
    );
    let expr = span_of(UV, "x as f32 / w as f32");
    let p = &d["primary"];
    assert_eq!(p["message"], "maps pixel corners, not centers");
    assert_eq!(p["range"]["byte_start"], expr.start);
    assert_eq!(p["range"]["byte_end"], expr.end);
    assert_eq!(pos(&p["range"]["start"]), (3, 17));
    assert_eq!(pos(&p["range"]["end"]), (3, 36));
    let l = &d["labels"][0];
    assert_eq!(l["message"], "`x` iterates over `0..w` here");
    assert_eq!(pos(&l["range"]["start"]), (2, 14));
    assert_eq!(pos(&l["range"]["end"]), (2, 18));
    assert_eq!(
        d["notes"][0],
        "for `w = 1000`: pixel 0 maps to 0.000 and pixel 999 to 0.999"
    );
    let fix = &d["fix"];
    assert_eq!(fix["message"], "add the half-pixel offset");
    assert_eq!(fix["applicability"], "safe");
    let e = &fix["edits"][1];
    assert_eq!(e["replacement"], " + 0.5)");
    assert_eq!(e["range"]["byte_start"], e["range"]["byte_end"]);
    assert_eq!(pos(&e["range"]["start"]), (3, 25));
    assert_eq!(pos(&e["range"]["end"]), (3, 25));

    // Non-ASCII source: columns count characters, byte ranges count bytes.
    let d = &diags[1];
    assert_eq!(d["path"], "src/ünï.rs");
    assert_eq!(d["level"], "error");
    let expr = span_of(UNICODE, "y as f32 / h as f32");
    let r = &d["primary"]["range"];
    assert_eq!(r["byte_start"], expr.start);
    assert_eq!(pos(&r["start"]), (2, 38));
    assert_eq!(pos(&r["end"]), (2, 57));
    let r = &d["labels"][0]["range"];
    assert_eq!(pos(&r["start"]), (1, 4));
    assert_eq!(pos(&r["end"]), (2, 5));
    assert_eq!(d["notes"].as_array().unwrap().len(), 0);
    assert_eq!(d["fix"]["applicability"], "unsafe");

    // Problems: the input error, then the parse error with its position.
    let problems = doc["problems"].as_array().unwrap();
    assert_eq!(problems.len(), 2);
    assert_eq!(problems[0]["kind"], "invalid-utf8");
    assert_eq!(problems[0]["path"], "src/latin1.rs");
    assert!(problems[0]["range"].is_null());
    assert_eq!(problems[1]["kind"], "parse-error");
    assert_eq!(problems[1]["message"], "expected an expression");
    assert_eq!(pos(&problems[1]["range"]["start"]), (2, 13));

    assert_eq!(doc["summary"]["diagnostics"], 2);
    assert_eq!(doc["summary"]["fixable"], 1);
    assert_eq!(doc["summary"]["unsafe_fixable"], 1);
    assert_eq!(doc["summary"]["problems"], 2);
}

#[test]
fn json_of_nothing_is_a_valid_document() {
    let mut out = Vec::new();
    emit(Format::Json, &[], ColorChoice::Never, &mut out).unwrap();
    let doc: Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(doc["version"], 1);
    assert_eq!(doc["diagnostics"].as_array().unwrap().len(), 0);
}

#[test]
fn human_is_rustc_style() {
    let (s1, r1) = uv_file();
    let (s3, r3) = broken_file();
    let files = [
        FileOutput {
            source: &s1,
            report: &r1,
        },
        FileOutput {
            source: &s3,
            report: &r3,
        },
    ];
    let out = render(Format::Human, &files, &[not_utf8()]);
    for needle in [
        "warning[missing-half-offset]: pixel index normalized without the half-pixel offset",
        "--> src/uv.rs:3:17",
        "maps pixel corners, not centers",
        "`x` iterates over `0..w` here",
        "= note: for `w = 1000`: pixel 0 maps to 0.000 and pixel 999 to 0.999",
        "help: add the half-pixel offset: `(x as f32 + 0.5) / w as f32`",
        "let u = (x as f32 + 0.5) / w as f32;",
        "error[parse-error]: expected an expression",
        "--> src/broken.rs:2:13",
        "error[invalid-utf8]: src/latin1.rs: stream did not contain valid UTF-8",
        "found 1 problem (1 fixable with --fix); 2 errors kept code from being checked",
    ] {
        assert!(out.contains(needle), "missing {needle:?} in:\n{out}");
    }
    assert!(
        !out.contains('\x1b'),
        "colour codes with --color never:\n{out}"
    );
}

#[test]
fn human_colour_always_and_unsafe_fix_note() {
    let (s, r) = unicode_file();
    let files = [FileOutput {
        source: &s,
        report: &r,
    }];
    let mut out = Vec::new();
    emit(Format::Human, &files, ColorChoice::Always, &mut out).unwrap();
    let out = String::from_utf8(out).unwrap();
    assert!(out.contains('\x1b'), "no colour codes with --color always");
    assert!(out.contains("corner-aligned-extent"), "{out}");
    assert!(out.contains("--unsafe-fixes"), "{out}");
    assert!(out.contains("(y as f32 + 0.5) / h as f32"), "{out}");
}

#[test]
fn summary_line() {
    assert_eq!(Summary::default().to_string(), "no problems found");
    let s = Summary {
        findings: 3,
        fixable: 2,
        unsafe_fixable: 1,
        errors: 0,
    };
    assert_eq!(
        s.to_string(),
        "found 3 problems (2 fixable with --fix, 1 more with --unsafe-fixes)"
    );
}

#[test]
fn bad_spans_do_not_panic() {
    let text = "é\n";
    let source = SourceFile::new("a.rs", Language::Rust, text);
    let report = FileReport {
        diagnostics: vec![Diagnostic::new("x", Level::Warning, "m", Span::new(1, 99))],
        problems: vec![],
        analysed: true,
    };
    let files = [FileOutput {
        source: &source,
        report: &report,
    }];
    for format in [Format::Human, Format::Concise, Format::Json, Format::Sarif] {
        render(format, &files, &[]);
    }
}

/// The example in docs/json-schema.md is real output: the docs cannot drift
/// from the emitter.
#[test]
fn json_schema_doc_example_is_current() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/json-schema.md"))
        .unwrap();
    let example = doc.split("## Example").nth(1).expect("an Example section");
    let json = example
        .split("```json")
        .nth(1)
        .and_then(|s| s.split("```").next())
        .expect("a json block");
    let mut expected: Value = serde_json::from_str(json).expect("the example is JSON");
    expected["tool"]["version"] = env!("CARGO_PKG_VERSION").into();

    let (source, report) = uv_file();
    let files = [FileOutput {
        source: &source,
        report: &report,
    }];
    let actual: Value = serde_json::from_str(&render(Format::Json, &files, &[])).unwrap();
    assert_eq!(
        actual,
        expected,
        "docs/json-schema.md's example differs from the output:\n{}",
        serde_json::to_string_pretty(&actual).unwrap()
    );
}
