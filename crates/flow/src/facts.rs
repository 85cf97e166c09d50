//! The lattice of pixel facts one value can have.

use crate::ir::{Span, ValueId};

/// The identity of a value as an extent: the same for `width`,
/// `width as f32`, `self.width` read twice and `img.width()` called twice
/// on the same image (hash-consed over the value graph, through casts).
pub type Key = u32;

/// One step of the evidence a finding prints.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Evidence {
    pub span: Span,
    pub message: String,
}

/// What is added to an integer pixel index before it is used.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Offset {
    Exact(f64),
    /// A uniform random sample in `[lo, hi)`.
    Random {
        lo: f64,
        hi: f64,
    },
}

impl Offset {
    pub fn mean(self) -> f64 {
        match self {
            Offset::Exact(v) => v,
            Offset::Random { lo, hi } => (lo + hi) / 2.0,
        }
    }
    /// The offset of both added, when it is still exact or uniform.
    pub fn combined(self, other: Offset) -> Option<Offset> {
        match (self, other) {
            (Offset::Exact(a), Offset::Exact(b)) => Some(Offset::Exact(a + b)),
            (Offset::Exact(a), Offset::Random { lo, hi })
            | (Offset::Random { lo, hi }, Offset::Exact(a)) => Some(Offset::Random {
                lo: lo + a,
                hi: hi + a,
            }),
            _ => None,
        }
    }
}

/// Why a value is a *pixel* index and not any counter: what ties it to an
/// image.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Pixelness {
    /// Nothing yet ties it to an image: a counter.
    Counter,
    /// It addresses pixels: a loop over an image's dimension, a shader
    /// invocation id, `enumerate_pixels`, `from_fn`, a pixel read or write
    /// at it, a flat buffer index `y * w + x`.
    Proven,
}

/// An integer pixel index (or a vector of them), perhaps converted to float
/// and offset.
#[derive(Clone, Debug, PartialEq)]
pub struct Index {
    /// The extent it runs over, when known.
    pub extent: Option<Key>,
    pub offset: Offset,
    /// The value the index came from (its label's target).
    pub root: ValueId,
    /// Converted to float.
    pub float: bool,
    pub width: u8,
    pub pixel: Pixelness,
    pub evidence: Vec<Evidence>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Fact {
    Unknown,
    Index(Index),
    /// `(index + offset) / extent`, or the index times a scale whose
    /// denominator is its extent.
    Normalized {
        index: Index,
        /// The operand that is the index (where the half is added).
        numerator: ValueId,
        /// The divisor's span (for its label).
        divisor: Span,
        /// Divided by a scale `other / extent` rather than the extent.
        scaled: bool,
    },
    /// `k / E`: a reciprocal of extent E (`1.0 / w`), or a scale factor
    /// `src_w / dst_w` whose denominator is E.
    PerExtent {
        extent: Key,
        span: Span,
    },
    /// `E / 2`: the center of an extent, in the edge convention.
    Center {
        extent: Key,
        span: Span,
        /// The extents of its components when E is a vector
        /// (`vec2(w, h) / 2.0`, `size.as_vec2() * 0.5`).
        parts: Vec<Key>,
        /// The halved operand, when it is a float (where a fix moves the
        /// center to `(E - 1) / 2`).
        halved: Option<Span>,
    },
    /// A uniform random sample in `[lo, hi)`.
    Random {
        lo: f64,
        hi: f64,
    },
    /// An iterable whose elements have this fact; `len`: how many there
    /// are, when a value says so (`0..n`, a chunk of `n`).
    Iterable {
        elem: Box<Fact>,
        len: Option<Key>,
    },
    /// A tuple or vector whose fields have these facts.
    Tuple(Vec<Fact>),
}
