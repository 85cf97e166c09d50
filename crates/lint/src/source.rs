//! Source files, languages, byte spans and line/column lookup.

use std::path::{Path, PathBuf};

/// A half-open byte range `[start, end)` into a source text.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Span {
    pub start: usize,
    pub end: usize,
}

impl Span {
    pub fn new(start: usize, end: usize) -> Self {
        Span { start, end }
    }

    pub fn len(&self) -> usize {
        self.end - self.start
    }

    pub fn is_empty(&self) -> bool {
        self.start == self.end
    }

    pub fn contains(&self, other: Span) -> bool {
        self.start <= other.start && other.end <= self.end
    }

    pub fn shifted(self, by: usize) -> Span {
        Span::new(self.start + by, self.end + by)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Language {
    Rust,
    Wgsl,
}

impl Language {
    pub fn from_path(path: &Path) -> Option<Language> {
        match path.extension()?.to_str()? {
            "rs" => Some(Language::Rust),
            "wgsl" | "wesl" => Some(Language::Wgsl),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Language::Rust => "rust",
            Language::Wgsl => "wgsl",
        }
    }
}

/// A Rust edition: what is valid Rust depends on it (`async` is an
/// identifier in 2015, `Box<Fn()>` a trait object until 2021).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Edition {
    E2015,
    E2018,
    E2021,
    E2024,
}

impl Edition {
    /// `"2015"`, `"2018"`, `"2021"`, `"2024"`.
    pub fn parse(s: &str) -> Option<Edition> {
        match s.trim() {
            "2015" => Some(Edition::E2015),
            "2018" => Some(Edition::E2018),
            "2021" => Some(Edition::E2021),
            "2024" => Some(Edition::E2024),
            _ => None,
        }
    }

    pub fn year(self) -> &'static str {
        match self {
            Edition::E2015 => "2015",
            Edition::E2018 => "2018",
            Edition::E2021 => "2021",
            Edition::E2024 => "2024",
        }
    }
}

/// 1-based line and column; the column counts characters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct LineCol {
    pub line: usize,
    pub column: usize,
}

/// A source text with its path, language and a line index.
#[derive(Clone, Debug)]
pub struct SourceFile {
    pub path: PathBuf,
    pub language: Language,
    pub text: String,
    /// The Rust edition of the file's crate, when known (`None`: the
    /// newest grammar, which is what syn parses).
    pub edition: Option<Edition>,
    /// The file's crate is (or may be, by a `cfg_attr`) `#![no_std]`:
    /// `f32::floor` and its kin are not there.
    pub no_std: bool,
    line_starts: Vec<usize>,
}

/// A crate root's text declares `#![no_std]`, or `no_std` under a
/// `cfg_attr` (`#![cfg_attr(not(feature = "std"), no_std)]`).
pub fn text_is_no_std(text: &str) -> bool {
    text.match_indices("no_std").any(|(i, _)| {
        let line_start = text[..i].rfind('\n').map_or(0, |n| n + 1);
        text[line_start..i].trim_start().starts_with("#![")
    })
}

impl SourceFile {
    pub fn new(path: impl Into<PathBuf>, language: Language, text: impl Into<String>) -> Self {
        let text = text.into();
        let no_std = text_is_no_std(&text);
        let line_starts = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        SourceFile {
            path: path.into(),
            language,
            text,
            edition: None,
            no_std,
            line_starts,
        }
    }

    /// The same file, of a crate that is `#![no_std]` when `no_std` (a
    /// file that says so itself stays so).
    pub fn with_no_std(mut self, no_std: bool) -> Self {
        self.no_std |= no_std;
        self
    }

    /// The same file of the given Rust edition.
    pub fn with_edition(mut self, edition: Option<Edition>) -> Self {
        self.edition = edition;
        self
    }

    /// Another text of the same file (path, language, edition).
    pub fn with_text(&self, text: impl Into<String>) -> SourceFile {
        SourceFile::new(self.path.clone(), self.language, text)
            .with_edition(self.edition)
            .with_no_std(self.no_std)
    }

    /// 0-based line index of a byte offset.
    pub fn line_index(&self, offset: usize) -> usize {
        match self.line_starts.binary_search(&offset) {
            Ok(i) => i,
            Err(i) => i - 1,
        }
    }

    pub fn line_start(&self, line_index: usize) -> usize {
        self.line_starts[line_index]
    }

    pub fn line_count(&self) -> usize {
        self.line_starts.len()
    }

    /// The text of a 0-based line, without its line ending.
    pub fn line_text(&self, line_index: usize) -> &str {
        let start = self.line_starts[line_index];
        let end = self
            .line_starts
            .get(line_index + 1)
            .copied()
            .unwrap_or(self.text.len());
        self.text[start..end].trim_end_matches(['\n', '\r'])
    }

    pub fn line_col(&self, offset: usize) -> LineCol {
        let line = self.line_index(offset);
        let start = self.line_starts[line];
        let column = self.text[start..offset.min(self.text.len())]
            .chars()
            .count()
            + 1;
        LineCol {
            line: line + 1,
            column,
        }
    }

    /// Byte offset of a 1-based line and a 0-based character column.
    pub fn offset_of(&self, line: usize, char_column: usize) -> usize {
        let Some(&start) = self.line_starts.get(line.saturating_sub(1)) else {
            return self.text.len();
        };
        let rest = &self.text[start..];
        rest.char_indices()
            .nth(char_column)
            .map(|(i, _)| start + i)
            .unwrap_or(self.text.len())
    }

    pub fn slice(&self, span: Span) -> &str {
        &self.text[span.start..span.end]
    }
}
