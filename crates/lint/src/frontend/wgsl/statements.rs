//! The extents of WGSL statements and declarations, found by a light scan of
//! the text (naga keeps no span for a whole `let` or `if` statement): a
//! statement runs from its first token to its `;` outside parentheses, or to
//! the `}` that closes its block unless `else` or `;` follows. Comments and
//! naga_oil directive lines (`#…` at the start of a line) are skipped.
//! Used only by suppression comments, so a good guess is enough.

use crate::source::Span;

pub(crate) fn scan(text: &str) -> Vec<Span> {
    let b = text.as_bytes();
    let n = b.len();
    let mut out = Vec::new();
    // Per open `{`: where the current statement started, and its `(`/`[`
    // depth.
    let mut frames: Vec<(Option<usize>, usize)> = vec![(None, 0)];
    // A `}` that ends a statement unless the next token continues it.
    let mut pending: Option<Span> = None;
    let mut at_line_start = true;
    let mut last_end = 0;
    let mut i = 0;
    let skip_line = |mut i: usize| {
        while i < n && b[i] != b'\n' {
            i += 1;
        }
        i
    };
    while i < n {
        let c = b[i];
        if c == b'\n' {
            at_line_start = true;
            i += 1;
            continue;
        }
        if c.is_ascii_whitespace() || text[i..].starts_with('\u{feff}') {
            i += if c.is_ascii() { 1 } else { 3 };
            continue;
        }
        if (c == b'#' && at_line_start) || text[i..].starts_with("//") {
            i = skip_line(i);
            continue;
        }
        if text[i..].starts_with("/*") {
            let mut level = 0;
            while i < n {
                if text[i..].starts_with("/*") {
                    level += 1;
                    i += 2;
                } else if text[i..].starts_with("*/") {
                    level -= 1;
                    i += 2;
                    if level == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
            continue;
        }
        at_line_start = false;
        let word_end = if c.is_ascii_alphanumeric() || c == b'_' {
            let mut j = i;
            while j < n && (b[j].is_ascii_alphanumeric() || b[j] == b'_') {
                j += 1;
            }
            j
        } else {
            i + text[i..].chars().next().map_or(1, char::len_utf8)
        };
        if let Some(close) = pending.take() {
            if c == b';' || &text[i..word_end] == "else" {
                if let Some(frame) = frames.last_mut() {
                    frame.0 = Some(close.start);
                }
            } else {
                out.push(close);
            }
        }
        let depth = frames.len();
        let frame = frames.last_mut().expect("the outermost frame stays");
        match c {
            b'{' => {
                frame.0.get_or_insert(i);
                frames.push((None, 0));
            }
            b'}' if depth > 1 => {
                if let Some((Some(start), _)) = frames.pop() {
                    out.push(Span::new(start, last_end));
                }
                if let Some(start) = frames.last_mut().and_then(|f| f.0.take()) {
                    pending = Some(Span::new(start, i + 1));
                }
            }
            b';' if frame.1 == 0 => {
                if let Some(start) = frame.0.take() {
                    out.push(Span::new(start, i + 1));
                }
            }
            b'(' | b'[' => {
                frame.0.get_or_insert(i);
                frame.1 += 1;
            }
            b')' | b']' => frame.1 = frame.1.saturating_sub(1),
            _ => {
                frame.0.get_or_insert(i);
            }
        }
        last_end = word_end;
        i = word_end;
    }
    out.extend(pending);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn texts(src: &str) -> Vec<&str> {
        let mut spans = scan(src);
        spans.sort();
        spans.iter().map(|s| &src[s.start..s.end]).collect()
    }

    #[test]
    fn statements_and_blocks() {
        let src = "#import a::b\n@compute @workgroup_size(8)\nfn main(@builtin(global_invocation_id) g: vec3<u32>) {\n    let a = f(1,\n        2); // c\n    for (var i = 0; i < 3; i++) { x += 1; }\n    if a { b(); } else { c(); }\n}\nstruct S { a: f32, };\n";
        assert_eq!(
            texts(src),
            vec![
                "@compute @workgroup_size(8)\nfn main(@builtin(global_invocation_id) g: vec3<u32>) {\n    let a = f(1,\n        2); // c\n    for (var i = 0; i < 3; i++) { x += 1; }\n    if a { b(); } else { c(); }\n}",
                "let a = f(1,\n        2);",
                "for (var i = 0; i < 3; i++) { x += 1; }",
                "x += 1;",
                "if a { b(); } else { c(); }",
                "b();",
                "c();",
                "struct S { a: f32, };",
                "a: f32,",
            ]
        );
    }
}
