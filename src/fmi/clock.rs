//! The FMU's communication time: start time plus the sum of all step sizes, accumulated with
//! Neumaier compensation so that 150 000 steps of 2 ms land on 300 s to within an ulp, and the
//! tolerance used to accept an importer's (rounded) communication point.

use crate::snapshot::{Slots, Snapshot};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clock {
    sum: f64,
    comp: f64,
}

impl Clock {
    pub fn new(start: f64) -> Clock {
        Clock {
            sum: start,
            comp: 0.0,
        }
    }

    pub fn now(&self) -> f64 {
        self.sum + self.comp
    }

    /// Neumaier's compensated summation step.
    pub fn advance(&mut self, h: f64) {
        let t = self.sum + h;
        if self.sum.abs() >= h.abs() {
            self.comp += (self.sum - t) + h;
        } else {
            self.comp += (h - t) + self.sum;
        }
        self.sum = t;
    }

    /// Does the importer's communication point `t` denote our current time? Relative tolerance
    /// 1e-9 (absolute below 1 s) plus four ulps, wide enough for `t += h` accumulation by the
    /// importer over 10^6 steps, far narrower than any step an importer would take.
    pub fn matches(&self, t: f64) -> bool {
        let now = self.now();
        let ulp = f64::EPSILON * now.abs().max(t.abs());
        (t - now).abs() <= 1e-9 * now.abs().max(1.0) + 4.0 * ulp
    }
}

impl Snapshot for Clock {
    fn visit(&mut self, s: &mut dyn Slots) {
        self.sum.visit(s);
        self.comp.visit(s);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fmpy_style_300_s_at_2_ms_stays_in_step() {
        // fmpy computes communication points as start + n * h; naive masters do t += h.
        let (start, h, n) = (0.0, 2e-3, 150_000);
        let mut c = Clock::new(start);
        let mut naive = start;
        for i in 0..n {
            let fmpy = start + i as f64 * h;
            assert!(c.matches(fmpy), "step {i}: {fmpy} vs {}", c.now());
            assert!(c.matches(naive), "step {i}: {naive} vs {}", c.now());
            c.advance(h);
            naive += h;
        }
        assert!((c.now() - 300.0).abs() <= 300.0 * f64::EPSILON);
    }

    #[test]
    fn nonzero_start_and_mismatch() {
        let mut c = Clock::new(1000.0);
        c.advance(0.1);
        assert!(c.matches(1000.1));
        assert!(!c.matches(1000.1 + 1e-5));
        assert!(!c.matches(1000.0));
        let c0 = Clock::new(0.0);
        assert!(c0.matches(0.0));
        assert!(c0.matches(1e-12));
        assert!(!c0.matches(1e-6));
    }
}
