pub struct Run {
    pub top: f32,
    pub height: f32,
}

pub struct Glyph {
    pub left: f32,
    pub top: f32,
}

pub struct Shifted {
    pub left: f32,
}

pub struct RunIter {
    top: f32,
    left: usize,
}

impl Iterator for RunIter {
    type Item = Run;

    fn next(&mut self) -> Option<Run> {
        if self.left == 0 {
            return None;
        }
        self.left -= 1;
        // Laid out from the top down: never above it.
        let top = self.top;
        self.top += 20.0;
        Some(Run { top, height: 20.0 })
    }
}

pub struct Layout {
    pub lines: usize,
}

impl Layout {
    pub fn runs(&self) -> RunIter {
        RunIter {
            top: 0.0,
            left: self.lines,
        }
    }

    pub fn glyph(&self, pen: f32, bearing: f32) -> Glyph {
        // A glyph's top can be above the line; `Run` has a `top` too.
        Glyph {
            left: pen,
            top: pen - bearing,
        }
    }

    pub fn shifted(&self, x: f32) -> Shifted {
        Shifted { left: x }
    }

    pub fn first(&self) -> Option<Run> {
        self.runs().next()
    }

    pub fn foreign(&self, a: f32, b: f32) -> textlib::Run {
        // Another crate's `Run`: no write of this crate's.
        textlib::Run { top: a - b }
    }
}

pub struct Window {
    pub canvas: skia::Canvas,
}

pub struct Mark {
    pub top: f32,
}

pub fn mark(line: usize) -> Mark {
    Mark {
        top: line as f32 * 20.0,
    }
}

#[cfg(test)]
mod tests {
    use super::Mark;

    #[test]
    fn clips_above_the_top() {
        let m = Mark { top: 0.0 - 30.0 };
        assert!(m.top < 0.0);
    }
}

impl Run {
    pub fn top(&self) -> f32 {
        self.top
    }
}

#[cfg(test)]
impl Shifted {
    fn moved(x: f32, dx: f32) -> Shifted {
        Shifted { left: x - dx }
    }
}

#[cfg(all(test, target_os = "linux"))]
fn nudged(x: f32, dx: f32) -> Shifted {
    Shifted { left: x - dx }
}
