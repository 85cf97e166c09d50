//! Rust of an older edition, rewritten so syn (which parses the newest
//! grammar) reads it, without moving a byte.
//!
//! Only the forms that are valid in 2015 or 2018 and that syn rejects:
//!
//! - 2015: `async`, `await`, `dyn` and `try` used as identifiers (`try!(…)`,
//!   `let async = …`) become placeholders of the same length (`a_ync`,
//!   `a_ait`, `d_n`, `t_y`);
//! - 2015 and 2018: bare trait objects with the `Fn` sugar (`Box<Fn(u32) +
//!   Send>`, `&FnMut() -> bool`) become `Fn<u32>`, with the return type
//!   blanked (the IR reads no type from a trait object);
//! - 2015: anonymous parameters of trait methods (`fn f(u32, &str);`) are
//!   blanked inside their parentheses.
//!
//! Offsets are preserved, so syn's spans on the rewritten text are the
//! file's spans.

use proc_macro2::{Delimiter, Spacing, TokenStream, TokenTree};
use std::str::FromStr;

use crate::source::Edition;

/// The rewritten text (same length as `text`), or `None` when nothing
/// needed rewriting or the text does not even lex.
pub fn rewrite(text: &str, edition: Edition) -> Option<String> {
    let stream = TokenStream::from_str(text).ok()?;
    let mut edits: Vec<(std::ops::Range<usize>, String)> = Vec::new();
    walk(stream, edition, &mut edits);
    if edits.is_empty() {
        return None;
    }
    let mut out = text.to_string();
    for (range, replacement) in edits {
        debug_assert_eq!(range.len(), replacement.len());
        if range.end <= out.len() && out.is_char_boundary(range.start) {
            out.replace_range(range, &replacement);
        }
    }
    debug_assert_eq!(out.len(), text.len());
    Some(out)
}

fn walk(stream: TokenStream, edition: Edition, edits: &mut Vec<(std::ops::Range<usize>, String)>) {
    let tokens: Vec<TokenTree> = stream.into_iter().collect();
    // The end of a blanked return type: nothing in it is rewritten again.
    let mut blanked = 0;
    for (i, t) in tokens.iter().enumerate() {
        if t.span().byte_range().start < blanked {
            continue;
        }
        match t {
            TokenTree::Group(g) => {
                let anonymous = edition == Edition::E2015
                    && g.delimiter() == Delimiter::Parenthesis
                    && i >= 2
                    && is_ident(&tokens[i - 2], "fn")
                    && matches!(tokens[i - 1], TokenTree::Ident(_))
                    && has_anonymous_parameter(g.stream());
                if anonymous {
                    let open = g.span_open().byte_range();
                    let close = g.span_close().byte_range();
                    let inner = open.end..close.start;
                    edits.push((inner.clone(), " ".repeat(inner.len())));
                } else {
                    walk(g.stream(), edition, edits);
                }
            }
            TokenTree::Ident(id) => {
                let name = id.to_string();
                let next = tokens.get(i + 1);
                if edition == Edition::E2015 {
                    let placeholder = match name.as_str() {
                        "async" => Some("a_ync"),
                        "await" => Some("a_ait"),
                        "try" => Some("t_y"),
                        "dyn" if !starts_type(next) => Some("d_n"),
                        _ => None,
                    };
                    if let Some(p) = placeholder {
                        edits.push((id.span().byte_range(), p.to_string()));
                        continue;
                    }
                }
                let bare = matches!(name.as_str(), "Fn" | "FnMut" | "FnOnce")
                    && !(i > 0
                        && (is_punct(&tokens[i - 1], ':')
                            || is_ident(&tokens[i - 1], "dyn")
                            || is_ident(&tokens[i - 1], "impl")))
                    && edition <= Edition::E2018;
                let Some(TokenTree::Group(g)) = next.filter(|_| bare) else {
                    continue;
                };
                if g.delimiter() != Delimiter::Parenthesis {
                    continue;
                }
                edits.push((g.span_open().byte_range(), "<".into()));
                edits.push((g.span_close().byte_range(), ">".into()));
                walk(g.stream(), edition, edits);
                if let Some(ret) = return_type(&tokens, i + 2) {
                    blanked = ret.end;
                    edits.push((ret.clone(), " ".repeat(ret.len())));
                }
            }
            _ => {}
        }
    }
}

fn is_ident(t: &TokenTree, name: &str) -> bool {
    matches!(t, TokenTree::Ident(i) if i == name)
}

fn is_punct(t: &TokenTree, c: char) -> bool {
    matches!(t, TokenTree::Punct(p) if p.as_char() == c)
}

/// Whether `dyn` is followed by a trait (`dyn Trait`, `dyn for<'a> Fn`,
/// `dyn ?Sized`, `dyn 'a + T`, `dyn (Trait)`, `dyn ::path`).
fn starts_type(next: Option<&TokenTree>) -> bool {
    match next {
        Some(TokenTree::Ident(_)) => true,
        Some(TokenTree::Punct(p)) => matches!(p.as_char(), '?' | '\'' | ':'),
        Some(TokenTree::Group(g)) => g.delimiter() == Delimiter::Parenthesis,
        _ => false,
    }
}

/// A parameter list with a parameter that has no `name:` (`u32`, `&str`);
/// `self`, `&self`, `&mut self`, `mut self` are not anonymous.
fn has_anonymous_parameter(params: TokenStream) -> bool {
    let tokens: Vec<TokenTree> = params.into_iter().collect();
    tokens
        .split(|t| is_punct(t, ','))
        .filter(|p| !p.is_empty())
        .any(|p| {
            let depth0_colon = p.windows(2).enumerate().any(|(k, w)| {
                is_punct(&w[0], ':')
                    && !is_punct(&w[1], ':')
                    && !(k > 0 && is_punct(&p[k - 1], ':'))
            }) || (p.len() >= 2 && is_punct(&p[p.len() - 1], ':'));
            let is_self = p.iter().any(|t| is_ident(t, "self"));
            !depth0_colon && !is_self
        })
}

/// The byte range of ` -> R` after a bare `Fn(…)` whose group ends before
/// `tokens[at]`: from the `-` to the end of the type (which stops at a `,`,
/// `;`, `=`, `+`, `{`, `where`, an unmatched `>`, or the end of the group).
fn return_type(tokens: &[TokenTree], at: usize) -> Option<std::ops::Range<usize>> {
    let arrow = tokens.get(at)?;
    let TokenTree::Punct(dash) = arrow else {
        return None;
    };
    if dash.as_char() != '-'
        || dash.spacing() != Spacing::Joint
        || !is_punct(tokens.get(at + 1)?, '>')
    {
        return None;
    }
    let start = dash.span().byte_range().start;
    let mut end = tokens[at + 1].span().byte_range().end;
    let mut depth = 0i32;
    let mut k = at + 2;
    while let Some(t) = tokens.get(k) {
        match t {
            TokenTree::Punct(p) => match p.as_char() {
                '-' if p.spacing() == Spacing::Joint
                    && tokens.get(k + 1).is_some_and(|n| is_punct(n, '>')) =>
                {
                    end = tokens[k + 1].span().byte_range().end;
                    k += 2;
                    continue;
                }
                '<' => depth += 1,
                '>' if depth == 0 => break,
                '>' => depth -= 1,
                ',' | ';' | '=' | '+' if depth == 0 => break,
                _ => {}
            },
            TokenTree::Ident(i) if depth == 0 && i == "where" => break,
            TokenTree::Group(g) if depth == 0 && g.delimiter() == Delimiter::Brace => break,
            _ => {}
        }
        end = t.span().byte_range().end;
        k += 1;
    }
    Some(start..end)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parses(text: &str) -> bool {
        syn::parse_file(text).is_ok()
    }

    #[test]
    fn rewrites_what_syn_rejects_without_moving_a_byte() {
        let cases = [
            "fn f(cb: Box<Fn(u32) + Send>) {}\n",
            "fn f(cb: &Fn(u32, &str) -> Vec<u8>) -> u32 { 1 }\n",
            "fn f(cb: &mut FnMut() -> bool, d: Box<FnOnce(u8) -> Box<Fn() -> u32>>) {}\n",
            "fn f() { let async = 1; let x = async + 1; let dyn = 2; }\n",
            "fn f() -> Result<(), ()> { let try = 1; Ok(()) }\n",
            "trait T { fn f(u32, &str) -> u32; fn g(&self, x: u32); }\n",
        ];
        for text in cases {
            assert!(!parses(text), "{text}");
            let out = rewrite(text, Edition::E2015).expect(text);
            assert_eq!(out.len(), text.len());
            assert_eq!(out.lines().count(), text.lines().count());
            assert!(parses(&out), "{text}\n{out}");
        }
        let out = rewrite("fn f(cb: Box<Fn(u32) -> u32 + Send>) {}\n", Edition::E2015).unwrap();
        assert_eq!(out, "fn f(cb: Box<Fn<u32>        + Send>) {}\n");
    }

    #[test]
    fn keeps_what_the_edition_does_not_change() {
        // 2018: `async` is a keyword, bare `Fn` sugar still valid
        let text = "async fn f(cb: Box<Fn(u32)>) { let dyn_ = 1; }\n";
        let out = rewrite(text, Edition::E2018).unwrap();
        assert!(out.starts_with("async fn f(cb: Box<Fn<u32>>)"), "{out}");
        // 2015: `dyn Trait` is a trait object, a fn pointer's parameters
        // are not anonymous parameters of a method
        let text = "fn f(a: &dyn Tr, g: fn(u32) -> u32, d: Box<dyn Fn(u8)>) {}\n";
        assert_eq!(rewrite(text, Edition::E2015), None);
    }
}
