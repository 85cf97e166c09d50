//! `round-to-pixel`: a continuous pixel-space coordinate converted to a
//! pixel index by rounding (`round(p)`, `(p + 0.5) as usize`,
//! `floor(p + 0.5)`) where `floor(p)` is the pixel that contains it.

use super::texels::Coordinate;
use super::{Finding, FixPlan, Q};
use crate::analysis::{strip_use, ModuleFacts};
use crate::api::Effect;
use crate::facts::{Evidence, Fact, Index, Offset};
use crate::ir::*;

/// How the coordinate is rounded.
enum Rounding {
    /// `p.round()`, `round(p)`, `f32::round(p)`.
    Round {
        call: ValueId,
        receiver: Option<ValueId>,
    },
    /// `(p + 0.5) as usize`, `floor(p + 0.5)`: the sum, and whether the
    /// truncation is to a signed integer (not floor below zero).
    PlusHalf { sum: ValueId, signed: bool },
}

/// What the rounded value is.
enum Space {
    /// A continuous coordinate in a grid's pixel space: floor is the
    /// pixel. `proven`: by what the code does, not by a name.
    Pixel {
        evidence: Vec<Evidence>,
        proven: bool,
    },
    /// A pixel index mapped onto another grid without its half offset:
    /// floor alone leaves it half a pixel off; the mapping is the bug.
    UncenteredMapping {
        evidence: Vec<Evidence>,
        index: ValueId,
    },
}

pub fn round_to_pixel(m: &Module, facts: &ModuleFacts) -> Vec<Finding> {
    let mut out = Vec::new();
    for (f, ff) in m.functions.iter().zip(&facts.functions) {
        let q = Q { f, facts: ff };
        for block in &f.blocks {
            for &v in &block.values {
                if let Some(finding) = q.rounded_to_pixel(v) {
                    out.push(finding);
                }
            }
        }
    }
    out
}

impl Q<'_> {
    fn rounded_to_pixel(&self, v: ValueId) -> Option<Finding> {
        let (rounding, coord) = self.rounding(v)?;
        let space = self.pixel_space(coord)?;
        let site = self.index_sites(v).into_iter().next()?;
        let mut labels = match &space {
            Space::Pixel { evidence, .. } | Space::UncenteredMapping { evidence, .. } => {
                evidence.clone()
            }
        };
        labels.push(self.site_label(site.at));
        let coord_span = self.f.values[coord].span;
        let (message, primary_label, note) = match &rounding {
            Rounding::Round { .. } => (
                "pixel coordinate `{coord}` is rounded to a pixel index",
                "`round` picks the neighbouring pixel for the right half of every pixel",
                "pixel `i` covers `[i, i + 1)`: a coordinate of 3.7 lies in pixel 3, but rounds to 4; use `floor()`",
            ),
            Rounding::PlusHalf { .. } => (
                "pixel coordinate `{coord}` is rounded to a pixel index with `+ 0.5`",
                "adding 0.5 before truncating rounds to the nearest pixel edge",
                "pixel `i` covers `[i, i + 1)`: a coordinate of 3.7 lies in pixel 3, but `3.7 + 0.5` truncates to 4; drop the `+ 0.5`",
            ),
        };
        let mut notes = vec![note.to_string()];
        let (fix, fix_is_safe) = match &space {
            Space::UncenteredMapping { index, .. } => {
                labels.push(Evidence {
                    span: self.f.values[*index].span,
                    message: "this index has no half-pixel offset: the mapping is off by half a pixel before it is rounded".to_string(),
                });
                notes = vec!["map the pixel's center, `(x + 0.5) * scale`, then `floor()` it: flooring alone, or dropping the `+ 0.5`, leaves the result half a pixel off".to_string()];
                (None, false)
            }
            Space::Pixel { proven, .. } => (Some(self.round_fix(&rounding, coord)), *proven),
        };
        let text = |s: Span| format!("{{text:{}:{}}}", s.start, s.end);
        Some(Finding {
            rule: "round-to-pixel",
            message: message.replace("{coord}", &text(coord_span)),
            primary: self.f.values[v].span,
            primary_label: primary_label.to_string(),
            labels,
            notes,
            fix,
            fix_is_safe,
        })
    }

    fn round_fix(&self, rounding: &Rounding, coord: ValueId) -> FixPlan {
        match rounding {
            Rounding::Round { call, receiver } => FixPlan::RoundToFloor {
                call: self.f.values[*call].span,
                after: receiver.map(|r| self.f.values[r].span.end),
            },
            Rounding::PlusHalf { sum, signed } => FixPlan::DropHalf {
                sum: self.f.values[*sum].span,
                keep: self.f.values[coord].span,
                signed: *signed,
            },
        }
    }

    /// Is `v` a rounding of a float? The form and the rounded value.
    fn rounding(&self, v: ValueId) -> Option<(Rounding, ValueId)> {
        let plus_half = |x: ValueId| -> Option<(ValueId, ValueId)> {
            let Op::Binary(BinOp::Add, a, b) = *self.op(x) else {
                return None;
            };
            if self.constant(b) == Some(0.5) {
                Some((x, a))
            } else if self.constant(a) == Some(0.5) {
                Some((x, b))
            } else {
                None
            }
        };
        match self.op(v) {
            Op::Call(callee, args) if args.len() == 1 => match self.effect(v)? {
                Effect::Round => Some((
                    Rounding::Round {
                        call: v,
                        receiver: matches!(callee, Callee::Method(_)).then_some(args[0]),
                    },
                    args[0],
                )),
                Effect::Floor => {
                    let (sum, coord) = plus_half(args[0])?;
                    Some((Rounding::PlusHalf { sum, signed: false }, coord))
                }
                _ => None,
            },
            Op::Cast(x) if self.f.values[v].ty.is_int() && self.f.values[*x].ty.is_float() => {
                let (sum, coord) = plus_half(*x)?;
                let signed = self.f.values[v].ty.scalar == Scalar::Int { signed: true };
                Some((Rounding::PlusHalf { sum, signed }, coord))
            }
            _ => None,
        }
    }

    /// Is `coord` a continuous pixel-space coordinate, and how do we know?
    fn pixel_space(&self, coord: ValueId) -> Option<Space> {
        if self.f.values[coord].ty.is_int() {
            return None;
        }
        if let Some(p) = self.frag_position(coord) {
            return Some(Space::Pixel {
                evidence: vec![Evidence {
                    span: self.f.params[p].span,
                    message: format!(
                        "`{}` is the fragment position, a continuous pixel coordinate",
                        self.f.params[p].name
                    ),
                }],
                proven: true,
            });
        }
        let c = strip_use(self.f, coord);
        // A pixel index mapped onto another grid: `(x + 0.5) * src / dst`.
        if let Fact::Normalized {
            index,
            numerator,
            divisor,
            scaled: true,
        } = &self.facts.facts[c]
        {
            let mut evidence = self.labels(index);
            evidence.push(Evidence {
                span: *divisor,
                message: "scaled onto another grid by `{text}` here".to_string(),
            });
            return self.mapped(index, *numerator, evidence, true);
        }
        let Op::Binary(BinOp::Mul, a, b) = *self.op(c) else {
            return None;
        };
        if !self.f.values[c].ty.is_float() {
            return None;
        }
        for (e, u) in [(a, b), (b, a)] {
            // `u * w`, `((ndc + 1.0) * 0.5) * w`: scaled to pixels.
            if let Some(extent) = self.scaled_extent(e) {
                if self.strides_past_extent(Some(extent)) || self.scaled_extent(u).is_some() {
                    return None;
                }
                let what = if self.viewport(u) {
                    Some(Evidence {
                        span: self.f.values[u].span,
                        message: "`{text}` maps [-1, 1] to [0, 1]".to_string(),
                    })
                } else {
                    match self.unit_coordinate(u, 0)? {
                        Coordinate::ReachesOne(e) => Some(self.read_at(e, u)),
                        Coordinate::BelowOne => Some(Evidence {
                            span: self.f.values[u].span,
                            message: "`{text}` is a coordinate in [0, 1]".to_string(),
                        }),
                    }
                }?;
                return Some(Space::Pixel {
                    evidence: vec![
                        what,
                        Evidence {
                            span: self.extent_span(extent, e),
                            message: "scaled to pixels by `{text}` here".to_string(),
                        },
                    ],
                    proven: true,
                });
            }
            // `x as f32 * scale`: a pixel index onto another grid, by a
            // factor named like a scale.
            if let Fact::Index(index) = &self.facts.facts[strip_use(self.f, u)] {
                if index.float && self.named_scale(e) {
                    let evidence = vec![
                        self.labels(index).into_iter().next()?,
                        Evidence {
                            span: self.f.values[e].span,
                            message: "mapped onto another grid by `{text}`".to_string(),
                        },
                    ];
                    return self.mapped(index, u, evidence, false);
                }
            }
        }
        None
    }

    /// A pixel index mapped onto another grid: a pixel coordinate there
    /// when it had its half offset.
    fn mapped(
        &self,
        index: &Index,
        numerator: ValueId,
        evidence: Vec<Evidence>,
        proven: bool,
    ) -> Option<Space> {
        match index.offset {
            Offset::Exact(0.5) => Some(Space::Pixel { evidence, proven }),
            Offset::Exact(0.0) if self.is_pixel(index) => Some(Space::UncenteredMapping {
                evidence,
                index: numerator,
            }),
            _ => None,
        }
    }

    /// The fragment position parameter `coord` reads (through fields and
    /// swizzles).
    fn frag_position(&self, coord: ValueId) -> Option<usize> {
        let mut v = coord;
        for _ in 0..8 {
            v = self.origin(v);
            match self.op(v) {
                Op::Field(b, _) => v = *b,
                Op::Param(n) if self.f.params[*n].builtin == Some(Builtin::FragPosition) => {
                    return Some(*n)
                }
                _ => return None,
            }
        }
        None
    }

    /// `(a + 1.0) * 0.5`, `(a + 1.0) / 2.0`, `a * 0.5 + 0.5` and their
    /// flips `1.0 - a`: a normalized-device coordinate mapped to [0, 1].
    fn viewport(&self, v: ValueId) -> bool {
        let v = strip_use(self.f, v);
        let plus_one = |x: ValueId| match *self.op(strip_use(self.f, x)) {
            Op::Binary(BinOp::Add, a, b) => {
                self.constant(a) == Some(1.0) || self.constant(b) == Some(1.0)
            }
            Op::Binary(BinOp::Sub, one, _) => self.constant(one) == Some(1.0),
            _ => false,
        };
        let half = |x: ValueId| match *self.op(strip_use(self.f, x)) {
            Op::Binary(BinOp::Mul, a, b) => {
                self.constant(a) == Some(0.5) || self.constant(b) == Some(0.5)
            }
            _ => false,
        };
        match *self.op(v) {
            Op::Binary(BinOp::Mul, a, b) => {
                (self.constant(b) == Some(0.5) && plus_one(a))
                    || (self.constant(a) == Some(0.5) && plus_one(b))
            }
            Op::Binary(BinOp::Div, a, b) => self.constant(b) == Some(2.0) && plus_one(a),
            Op::Binary(BinOp::Add | BinOp::Sub, a, b) => {
                (self.constant(b) == Some(0.5) && half(a))
                    || (self.constant(a) == Some(0.5) && half(b))
            }
            _ => false,
        }
    }

    /// A factor named like a scale between two grids (`scale`, `inv_scale`,
    /// `x_ratio`), not a zoom of a size (`dpi_scale`, `scale_factor`).
    fn named_scale(&self, v: ValueId) -> bool {
        if self.const_of(v) {
            return false;
        }
        self.own_name(v)
            .is_some_and(|n| crate::names::is_grid_scale_name(&n))
    }
}
