//! T-RRT's transition test (DESIGN §4): the cost of a configuration is its
//! distance to the goal; downhill moves pass, uphill ones with a probability
//! that an adaptive temperature sets. The search applies it to the unit
//! step toward a sample and to the slope of the push it holds.

use rand::Rng;

/// T-RRT's transition test with adaptive temperature.
#[derive(Debug, Clone)]
pub(super) struct Transition {
    /// Current temperature (cost units, m).
    pub(super) temperature: f64,
    /// Uphill refusals since the temperature last changed.
    pub(super) fails: u32,
}

impl Transition {
    const MAX_FAILS: u32 = 10;
    const RATE: f64 = 2.0;

    /// Whether a move from cost `from_cost` to `to_cost` passes: downhill
    /// always, uphill with probability `exp(−Δc / T)`; an accepted uphill
    /// move cools the temperature, a run of refusals heats it.
    pub(super) fn test<R: Rng>(&mut self, from_cost: f64, to_cost: f64, rng: &mut R) -> bool {
        if to_cost <= from_cost {
            return true;
        }
        if rng.random::<f64>() < (-(to_cost - from_cost) / self.temperature).exp() {
            self.temperature /= Self::RATE;
            self.fails = 0;
            true
        } else {
            self.fails += 1;
            if self.fails > Self::MAX_FAILS {
                self.temperature *= Self::RATE;
                self.fails = 0;
            }
            false
        }
    }
}
