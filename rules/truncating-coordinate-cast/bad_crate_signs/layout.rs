pub struct Run {
    pub top: f32,
    pub height: f32,
}

pub struct RunIter {
    top: f32,
    scroll: f32,
    left: usize,
}

impl Iterator for RunIter {
    type Item = Run;

    fn next(&mut self) -> Option<Run> {
        if self.left == 0 {
            return None;
        }
        self.left -= 1;
        // Scrolled: the first runs start above the top.
        let top = self.top - self.scroll;
        self.top += 20.0;
        Some(Run { top, height: 20.0 })
    }
}

pub struct Layout {
    pub scroll: f32,
    pub lines: usize,
}

impl Layout {
    pub fn runs(&self) -> RunIter {
        RunIter {
            top: 0.0,
            scroll: self.scroll,
            left: self.lines,
        }
    }
}

impl Layout {
    pub fn all(&self) -> Vec<Run> {
        self.runs().collect()
    }

    pub fn visible(&self) -> impl Iterator<Item = Run> {
        self.runs()
    }

    pub fn first(&self) -> Option<Run> {
        self.runs().next()
    }
}

pub fn run_at(top: f32, scroll: f32) -> Run {
    Run {
        top: top - scroll,
        height: 20.0,
    }
}

impl Run {
    pub fn top(&self) -> f32 {
        self.top
    }
}
