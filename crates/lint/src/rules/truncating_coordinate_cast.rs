use super::{Context, FixAvailability, Rule};
use crate::diagnostic::{Applicability, Diagnostic, Edit, Fix, Label, Level};
use crate::model::evidence::{is_pixel_index_name, is_tile_size_name, words, Analysis};
use crate::model::{BinOp, BindingId, ExprId, ExprKind, Origin};
use crate::source::{Language, Span};
use std::collections::BTreeMap;

pub const RULE: Rule = Rule {
    id: "truncating-coordinate-cast",
    level: Level::Warning,
    fix: FixAvailability::Safe,
    docs: include_str!("../../../../rules/truncating-coordinate-cast/README.md"),
    check,
};

fn check(ctx: &Context, out: &mut Vec<Diagnostic>) {
    for f in ctx.functions() {
        let a = ctx.analysis(f);
        let mut splits: BTreeMap<BindingId, Vec<ExprId>> = BTreeMap::new();
        for id in f.ids() {
            let ExprKind::Cast(inner) = a.kind(id) else {
                continue;
            };
            if !f.exprs[id].ty.is_signed_int() || f.exprs[*inner].ty.is_int() {
                continue;
            }
            if clamped_at_zero(&a, id) {
                continue;
            }
            let value = through_trunc(&a, *inner);
            match tile_coordinate(&a, value) {
                Some(found) => out.push(diagnostic(&a, id, *inner, found)),
                None => {
                    if let ExprKind::Var(b) = a.kind(a.unparen(value)) {
                        splits.entry(*b).or_default().push(id);
                    }
                }
            }
        }
        for (b, casts) in splits {
            if let Some(d) = split_coordinate(&a, b, &casts) {
                out.push(d);
            }
        }
    }
    let findings = halfpixel_flow::query::truncating_coordinate_cast(ctx.flow, ctx.facts);
    super::flow::extend_uncovered(out, RULE.id, RULE.level, findings, ctx.source);
}

/// `plot(x, fy as i32, 1.0 - fy.fract())`: a coordinate split into a pixel
/// and a coverage weight, as Wu's lines and bilinear filters do. Both halves
/// truncate toward zero, so a negative coordinate lands on the wrong pixel
/// with weights outside `[0, 1]`. Reported once per coordinate, with a fix
/// that floors every cast and rewrites every `fract()` as `v - v.floor()`.
fn split_coordinate(a: &Analysis, b: BindingId, casts: &[ExprId]) -> Option<Diagnostic> {
    if a.language() != Language::Rust {
        // WGSL's `fract(v)` is `v - floor(v)` already.
        return None;
    }
    let fracts: Vec<ExprId> =
        a.f.uses(b)
            .filter_map(|u| {
                let p = a.f.parent(u)?;
                match a.kind(p) {
                    ExprKind::Method(recv, name, args)
                        if *recv == u && name == "fract" && args.is_empty() =>
                    {
                        Some(p)
                    }
                    _ => None,
                }
            })
            .collect();
    // A sign test guards the split when it comes before the truncated
    // values are used: before the casts, or before every read of the
    // `let`s that hold them (`let t = p as i32; if p < 0.0 { t - 1 } …`).
    let first_use = casts
        .iter()
        .map(|&c| match a.let_bound_to(c) {
            Some(held) => {
                a.f.uses(held)
                    .map(|u| a.span(u).start)
                    .min()
                    .unwrap_or(usize::MAX)
            }
            None => a.span(c).start,
        })
        .min()
        .unwrap_or(0);
    if fracts.is_empty() || a.binding(b).ty.is_int() || a.sign_tested_before(b, first_use) {
        return None;
    }
    let name = a.binding(b).name.clone();
    if !is_coordinate_name(&name) && !casts.iter().any(|&c| beside_pixel_index(a, c)) {
        return None;
    }
    let negative = split_can_be_negative(a, b)?;
    let first = casts[0];
    let mut edits = Vec::new();
    for &c in casts {
        if let ExprKind::Cast(inner) = a.kind(c) {
            edits.extend(floor_edits(a, *inner));
        }
    }
    for &fr in &fracts {
        // Bare only where the weight is a whole argument or initializer.
        let operand = match a.f.parent(fr).map(|p| (p, a.kind(p))) {
            Some((_, ExprKind::Call(_, args))) => !args.contains(&fr),
            Some((_, ExprKind::Method(recv, _, _))) => *recv == fr,
            Some((p, ExprKind::Paren(_))) => !a.text(p).starts_with('('),
            Some((_, ExprKind::Other(_))) | None => false,
            Some(_) => true,
        };
        let weight = format!("{name} - {name}.floor()");
        edits.push(Edit {
            span: a.span(fr),
            replacement: if operand {
                format!("({weight})")
            } else {
                weight
            },
        });
    }
    let mut d = Diagnostic::new(
        RULE.id,
        RULE.level,
        format!(
            "coordinate `{name}` is split into a pixel and a weight by truncation instead of floor"
        ),
        a.span(first),
    )
    .with_primary_label("`as` truncates toward zero: -0.8 becomes 0, not -1");
    for &c in &casts[1..] {
        d = d.with_label(a.span(c), "truncated here too");
    }
    for &fr in &fracts {
        d = d.with_label(
            a.span(fr),
            "`fract()` truncates too: it is the weight of that pixel",
        );
    }
    let d = d.with_label(negative.span, negative.message);
    // `let mut x = 0.0;`: rustc cannot call `floor` on a float whose type
    // is still being inferred.
    let inferred = !a.binding(b).annotated
        && matches!(a.binding(b).origin, Origin::Let { init: Some(i) }
            if matches!(a.kind(a.unparen(i)), ExprKind::Lit { .. })
                && !a.text(i).ends_with("f32")
                && !a.text(i).ends_with("f64"));
    if inferred {
        return Some(d);
    }
    Some(
        d
            .with_note(format!(
                "for `{name} = -0.8` the pixel is 0 with weight 1.8 and its neighbour 1 with weight -0.8; with `floor` it is pixel -1 with weight 0.8 and pixel 0 with 0.2"
            ))
            .with_fix(Fix {
                message: format!("floor `{name}` before the cast and take `{name} - {name}.floor()` as the weight"),
                applicability: Applicability::Safe,
                edits,
            }),
    )
}

/// `v.trunc()` and WGSL `trunc(v)` truncate like the cast itself: `v`.
fn through_trunc(a: &Analysis, operand: ExprId) -> ExprId {
    match a.kind(a.unparen(operand)) {
        ExprKind::Method(recv, name, args) if name == "trunc" && args.is_empty() => *recv,
        ExprKind::Call(name, args)
            if matches!(name.as_str(), "trunc" | "f32::trunc" | "f64::trunc")
                && args.len() == 1 =>
        {
            args[0]
        }
        _ => operand,
    }
}

/// The edits that floor the cast operand: `v` → `v.floor()` (WGSL
/// `floor(v)`), and `v.trunc()` → `v.floor()`.
fn floor_edits(a: &Analysis, operand: ExprId) -> Vec<Edit> {
    let value = through_trunc(a, operand);
    let rust = a.language() == Language::Rust;
    if value != operand {
        let text = a.text(value);
        let call = a.unparen(operand);
        return vec![Edit {
            span: a.span(call),
            replacement: match a.kind(call) {
                // `trunc(v)`, `f32::trunc(v)` → `floor(v)`, `f32::floor(v)`.
                ExprKind::Call(name, _) => format!("{}({text})", name.replace("trunc", "floor")),
                _ => format!("{text}.floor()"),
            },
        }];
    }
    let span = a.span(value);
    if rust {
        return vec![Edit {
            span: Span::new(span.end, span.end),
            replacement: ".floor()".into(),
        }];
    }
    vec![
        Edit {
            span: Span::new(span.start, span.start),
            replacement: "floor(".into(),
        },
        Edit {
            span: Span::new(span.end, span.end),
            replacement: ")".into(),
        },
    ]
}

/// `x - lo` where `x` was clamped to at least `lo` (`let x =
/// x.clamp(lo, hi);`, `.max(lo)`): never negative.
fn floored_at(a: &Analysis, x: ExprId, lo: ExprId) -> bool {
    match a.kind(a.resolve(x)) {
        ExprKind::Method(_, name, args) => match (name.as_str(), args.as_slice()) {
            ("clamp", [min, _]) | ("max", [min]) => a.key(*min) == a.key(lo),
            _ => false,
        },
        _ => false,
    }
}

/// `view.viewport.xy`: where the viewport starts, which every fragment of it
/// lies at or beyond.
fn is_viewport_origin(text: &str) -> bool {
    ["viewport.xy", "viewport.x", "viewport.y"]
        .iter()
        .any(|s| text.ends_with(s))
}

/// `bounds.max.x - bounds.min.x`, `rect.right - rect.left`: the size of a
/// box, not a position (a line's `end - start` is a signed delta).
fn is_span(hi: &str, lo: &str) -> bool {
    const PAIRS: [(&str, &str); 5] = [
        ("max", "min"),
        ("right", "left"),
        ("bottom", "top"),
        ("hi", "lo"),
        ("far", "near"),
    ];
    // The same box on both sides: `bounds.max.x` and `bounds.min.x`.
    PAIRS
        .iter()
        .any(|(h, l)| words(hi).iter().any(|w| w == h) && hi.replace(h, l) == lo)
}

/// `plot(x, fy as i32 + 1, …)`: the cast is an argument next to a pixel
/// index or a loop counter.
fn beside_pixel_index(a: &Analysis, cast: ExprId) -> bool {
    let mut arg = a.through_conversions(cast);
    while let Some(p) = a.f.parent(arg) {
        match a.kind(p) {
            ExprKind::Binary(BinOp::Add | BinOp::Sub, _, r) if a.literal(*r).is_some() => arg = p,
            ExprKind::Call(_, args) | ExprKind::Method(_, _, args) if args.contains(&arg) => {
                return args.iter().any(|&o| {
                    o != arg
                        && (a.index(o).is_some()
                            || matches!(a.kind(a.unparen(o)), ExprKind::Var(b)
                                if matches!(a.binding(*b).origin, Origin::RangeIndex { .. })))
                });
            }
            _ => return false,
        }
    }
    false
}

/// `x`, `py`, `fy`, `sx`, `world_x`, `pos`: a name that says coordinate.
fn is_coordinate_name(name: &str) -> bool {
    let short_axis = name.len() == 2 && name.ends_with(['x', 'y']);
    short_axis || is_pixel_index_name(name) || is_world_name(name)
}

/// Evidence that a split coordinate can be negative: its initial value can,
/// or it is stepped by a value that can (`fy += gradient` with a gradient
/// from a difference).
fn split_can_be_negative(a: &Analysis, b: BindingId) -> Option<Label> {
    let binding = a.binding(b);
    if binding.ty.is_unsigned_int() {
        return None;
    }
    match binding.origin {
        Origin::Let { init: Some(init) } => {
            if let Some(l) = can_be_negative(a, init, 0) {
                return Some(l);
            }
            // Seeded from an unsigned value (`y0 as f32`, `y0: u32`): a
            // line between two such rows stays between them.
            let seed = a.strip(init);
            if a.f.exprs[seed].ty.is_unsigned_int() || a.index(seed).is_some() {
                return None;
            }
        }
        Origin::Param => {
            if let Some(l) = a.f.uses(b).next().and_then(|u| can_be_negative(a, u, 0)) {
                return Some(l);
            }
        }
        _ => {}
    }
    // The assignments to `b`: a use of it, in parentheses, on the left.
    let mut assigns: Vec<ExprId> =
        a.f.uses(b)
            .filter_map(|u| {
                let mut lhs = u;
                while let Some(p) =
                    a.f.parent(lhs)
                        .filter(|&p| matches!(a.kind(p), ExprKind::Paren(_)))
                {
                    lhs = p;
                }
                a.f.parent(lhs)
                    .filter(|&p| matches!(a.kind(p), ExprKind::Assign(_, l, _) if *l == lhs))
            })
            .collect();
    assigns.sort_unstable();
    assigns.dedup();
    assigns.into_iter().find_map(|id| match a.kind(id) {
        ExprKind::Assign(op @ (BinOp::Add | BinOp::Sub), l, r)
            if a.kind(a.unparen(*l)) == &ExprKind::Var(b) =>
        {
            let steps_down = *op == BinOp::Sub || can_be_negative(a, *r, 0).is_some();
            steps_down.then(|| Label {
                span: a.span(id),
                message: format!(
                    "`{}` steps `{}` by a value that can be negative",
                    a.text(id),
                    binding.name
                ),
            })
        }
        _ => None,
    })
}

struct Found {
    tile: ExprId,
    negative: Label,
}

/// `world_x / TILE_SIZE`, `(p.x - origin.x) / cell_size`, `x * inv_cell`
/// (through immutable lets): a float position that can be negative, divided
/// by a tile, cell or chunk size.
fn tile_coordinate(a: &Analysis, value: ExprId) -> Option<Found> {
    let q = a.unparen(value);
    let q = match a.kind(q) {
        ExprKind::Var(b) => a.let_init(*b).map(|i| a.unparen(i))?,
        _ => q,
    };
    if !matches!(a.kind(q), ExprKind::Binary(BinOp::Mul | BinOp::Div, ..)) {
        return None;
    }
    let factors = a.factors(q);
    let num: Vec<ExprId> = factors
        .num
        .iter()
        .copied()
        .filter(|&n| a.literal(n).is_none())
        .collect();
    // A named constant splatted across a vector (`world.xy / TILE_SIZE`)
    // reaches the model as the evaluated literal; its name is in the text.
    let den: Vec<ExprId> = factors
        .den
        .iter()
        .copied()
        .filter(|&n| a.literal(n).is_none() || is_tile_size(a, n))
        .collect();
    let [num] = num.as_slice() else {
        return None;
    };
    let [tile] = den.as_slice() else {
        return None;
    };
    if !is_tile_size(a, *tile) {
        return None;
    }
    if !floatish(a, *num) && !floatish(a, *tile) {
        return None;
    }
    // `if rel < 0.0 { return None; }`: the code handles negative positions.
    if a.tested_binding(a.unparen(*num))
        .is_some_and(|b| a.sign_tested(b))
    {
        return None;
    }
    let negative = can_be_negative(a, *num, 0)?;
    Some(Found {
        tile: *tile,
        negative,
    })
}

fn name_of(a: &Analysis, id: ExprId) -> Option<String> {
    match a.kind(a.strip(id)) {
        ExprKind::Var(b) => Some(a.binding(*b).name.clone()),
        ExprKind::Name(n) => Some(n.clone()),
        ExprKind::Field(base, comp) if matches!(comp.as_str(), "x" | "y" | "z" | "0" | "1") => {
            name_of(a, *base)
        }
        ExprKind::Field(_, n) => Some(n.clone()),
        ExprKind::Method(_, n, args) if args.is_empty() => Some(n.clone()),
        // a splat: `vec2(TILE_SIZE)`, or a bare constant the front end splatted
        ExprKind::Call(ctor, args) if args.len() == 1 && ctor.starts_with("vec") => {
            let text = a.text(id).trim();
            let ident = !text.is_empty()
                && !text.starts_with(|c: char| c.is_ascii_digit())
                && text.chars().all(|c| c.is_alphanumeric() || c == '_');
            if ident {
                Some(text.to_string())
            } else {
                name_of(a, args[0])
            }
        }
        _ => None,
    }
}

fn is_tile_size(a: &Analysis, id: ExprId) -> bool {
    name_of(a, id).is_some_and(|n| is_tile_size_name(&n))
}

/// Some evidence that the arithmetic is in floating point.
fn floatish(a: &Analysis, id: ExprId) -> bool {
    let ty = a.f.exprs[id].ty;
    if ty.is_float() {
        return true;
    }
    if ty.is_int() {
        return false;
    }
    match a.kind(id) {
        ExprKind::Lit { is_float, .. } => *is_float,
        ExprKind::Paren(i) | ExprKind::Neg(i) => floatish(a, *i),
        ExprKind::Binary(_, l, r) => floatish(a, *l) || floatish(a, *r),
        ExprKind::Field(base, _) => {
            // bevy's `Transform::translation` is a `Vec3`
            name_of(a, *base).is_some_and(|n| n == "translation")
        }
        ExprKind::Var(b) => a.let_init(*b).is_some_and(|i| floatish(a, i)),
        _ => false,
    }
}

/// Evidence that a position can be negative: a difference, or a world,
/// camera-relative or object position; `None` when it is plainly
/// non-negative (an unsigned index, `.abs()`, `.max(0.0)`, a screen position).
fn can_be_negative(a: &Analysis, id: ExprId, depth: usize) -> Option<Label> {
    if depth > 6 {
        return None;
    }
    let id = a.unparen(id);
    if a.index(id).is_some() || a.extent(id).is_some() {
        return None;
    }
    if a.frag_position(id).is_some() {
        // a fragment position is a window coordinate, never negative
        return None;
    }
    match a.kind(id) {
        ExprKind::Binary(BinOp::Sub, l, r) => {
            if a.literal(*r).is_some_and(|v| v <= 0.0) {
                return can_be_negative(a, *l, depth + 1);
            }
            // `n - 1` of a count: a last index, not a position.
            if a.literal(*r).is_some() && a.f.exprs[id].ty.is_int() {
                return can_be_negative(a, *l, depth + 1);
            }
            if a.extent(a.split_minus_one(*l).0).is_some()
                || a.literal(*l).is_some()
                || is_span(a.text(*l), a.text(*r))
                || floored_at(a, *l, *r)
                || (a.frag_position(*l).is_some() && is_viewport_origin(a.text(*r)))
            {
                // `width - x`: a distance from an edge, usually non-negative
                return None;
            }
            Some(Label {
                span: a.span(id),
                message: format!("`{}` is a difference, it can be negative", a.text(id)),
            })
        }
        // A square is never negative.
        ExprKind::Binary(BinOp::Mul, l, r) if a.key(*l) == a.key(*r) => None,
        ExprKind::Binary(BinOp::Add | BinOp::Mul | BinOp::Div, l, r) => {
            can_be_negative(a, *l, depth + 1).or_else(|| can_be_negative(a, *r, depth + 1))
        }
        ExprKind::Cast(inner) if !a.f.exprs[*inner].ty.is_unsigned_int() => {
            can_be_negative(a, *inner, depth + 1)
        }
        ExprKind::Neg(_) => Some(Label {
            span: a.span(id),
            message: format!("`{}` is negated, it can be negative", a.text(id)),
        }),
        ExprKind::Method(recv, name, args) => match name.as_str() {
            "abs" | "max" | "clamp" | "length" | "len" | "sqrt" | "floor" | "ceil" | "round"
            | "trunc" => None,
            "min" if args.len() == 1 => can_be_negative(a, *recv, depth + 1),
            _ => None,
        },
        ExprKind::Var(b) => {
            let binding = a.binding(*b);
            if binding.ty.is_unsigned_int() {
                return None;
            }
            if let Origin::Let { init: Some(init) } = binding.origin {
                if !binding.mutated {
                    if let Some(l) = can_be_negative(a, init, depth + 1) {
                        return Some(l);
                    }
                    if a.let_init(*b).is_some() && !is_world_name(&binding.name) {
                        return None;
                    }
                }
            }
            world_label(a, id, &binding.name)
        }
        ExprKind::Index(base, i) if a.literal(*i).is_some() => can_be_negative(a, *base, depth + 1),
        ExprKind::Field(..) | ExprKind::Name(_) => {
            let text = a.text(id).to_string();
            let name = text.rsplit(['.', ':']).find(|s| !s.is_empty())?.to_string();
            let full = text.replace(['.', ':'], "_");
            if is_world_name(&full) {
                world_label(a, id, &full).or_else(|| world_label(a, id, &name))
            } else {
                None
            }
        }
        _ => None,
    }
}

fn world_label(a: &Analysis, id: ExprId, name: &str) -> Option<Label> {
    is_world_name(name).then(|| Label {
        span: a.span(id),
        message: format!("`{}` is a world position, it can be negative", a.text(id)),
    })
}

/// Names of positions in an unbounded space: `world_x`, `pos`, `translation`,
/// `camera.x`, `player.position`; not screen, window, cursor or pixel positions.
fn is_world_name(name: &str) -> bool {
    let ws = words(name);
    let worldish = ws.iter().any(|w| {
        matches!(
            w.as_str(),
            "world"
                | "translation"
                | "pos"
                | "position"
                | "camera"
                | "cam"
                | "player"
                | "entity"
                | "target"
                | "relative"
                | "rel"
                | "local"
        )
    });
    let screenish = ws.iter().any(|w| {
        matches!(
            w.as_str(),
            "screen"
                | "window"
                | "cursor"
                | "mouse"
                | "pixel"
                | "viewport"
                | "ui"
                | "texel"
                | "size"
                | "width"
                | "height"
                | "len"
                | "count"
                | "index"
                | "idx"
        )
    });
    worldish && !screenish
}

/// `(x / tile) as i32` immediately clamped to `>= 0` (`.max(0)`,
/// `.clamp(0, n)`): truncation and floor agree there.
fn clamped_at_zero(a: &Analysis, id: ExprId) -> bool {
    let up = a.through_conversions(id);
    let Some(p) = a.f.parent(up) else {
        return false;
    };
    match a.kind(p) {
        ExprKind::Method(recv, name, args) if *recv == up => match (name.as_str(), args.as_slice())
        {
            ("max", [lo]) | ("clamp", [lo, _]) => a.literal(*lo).is_some_and(|v| v >= 0.0),
            _ => false,
        },
        ExprKind::Call(name, args) => match (name.as_str(), args.as_slice()) {
            ("max", [_, lo]) | ("clamp", [_, lo, _]) => non_negative_literal(a, *lo),
            _ => false,
        },
        _ => false,
    }
}

/// `0`, `0.0`, WGSL `vec2<i32>(0)` or `vec2(0, 0)`: a literal bound `>= 0`.
fn non_negative_literal(a: &Analysis, id: ExprId) -> bool {
    if let Some(v) = a.literal(id) {
        return v >= 0.0;
    }
    match a.kind(a.unparen(id)) {
        ExprKind::Call(ctor, args) if ctor.starts_with("vec") && !args.is_empty() => {
            args.iter().all(|&c| a.literal(c).is_some_and(|v| v >= 0.0))
        }
        _ => false,
    }
}

fn diagnostic(a: &Analysis, id: ExprId, value: ExprId, found: Found) -> Diagnostic {
    let value_text = a.text(value);
    let tile_text = a.text(found.tile);
    let message = format!("coordinate `{value_text}` is truncated toward zero instead of floored");
    let edits = floor_edits(a, value);
    Diagnostic::new(RULE.id, RULE.level, message, a.span(id))
        .with_primary_label("`as` truncates toward zero: -0.5 becomes 0, not -1")
        .with_label(found.negative.span, found.negative.message)
        .with_label(
            a.span(found.tile),
            format!("divided by the tile size `{tile_text}` here"),
        )
        .with_note(format!(
            "tile `i` covers `[i, i + 1)`: a position of -0.25 tiles lies in tile -1, but truncates to tile 0, so tile 0 covers two tiles' worth of space (-1 < x < 1 in units of `{tile_text}`)"
        ))
        .with_fix(Fix {
            message: "floor before the cast".into(),
            applicability: Applicability::Safe,
            edits,
        })
}
