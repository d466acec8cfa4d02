//! When the engine reads its inputs: at the points of its own 50 ms integration grid (fast;
//! a change between grid points acts from the next one) or at every communication point (the
//! reference scheme: a sub-step ends at each communication point). See engine.rs, "The
//! integration grid", for what each costs and how far they differ.

use crate::snapshot::{visit_code, Slots, Snapshot};

/// Input sampling of `Engine::step` (FMU `inputSampling`: 0, 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum InputSampling {
    /// Whole sub-steps on the engine's grid, communication points interpolated; inputs held
    /// from grid point to grid point (code 0, default).
    #[default]
    Grid,
    /// An integration step ends at every communication point, inputs read at every call
    /// (`Engine::step_exact`; code 1): up to 25 x the cost at 2 ms steps.
    CommunicationPoint,
}

impl InputSampling {
    pub fn code(self) -> u64 {
        match self {
            InputSampling::Grid => 0,
            InputSampling::CommunicationPoint => 1,
        }
    }

    pub fn from_code(c: u64) -> Option<InputSampling> {
        match c {
            0 => Some(InputSampling::Grid),
            1 => Some(InputSampling::CommunicationPoint),
            _ => None,
        }
    }
}

impl Snapshot for InputSampling {
    fn visit(&mut self, s: &mut dyn Slots) {
        let (code, from) = (InputSampling::code, InputSampling::from_code);
        visit_code(self, s, code, from, "input sampling code");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_round_trip() {
        for m in [InputSampling::Grid, InputSampling::CommunicationPoint] {
            assert_eq!(InputSampling::from_code(m.code()), Some(m));
        }
        assert_eq!(InputSampling::from_code(2), None);
    }
}
