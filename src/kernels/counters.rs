//! Per-thread entry counters of the slower f64 routes (polar, panels), read by the cost
//! benches to tell which route a value took, like `kernels::mpfr_fallbacks`: read before and
//! after an evaluation. One `Cell` increment per entry, on routes that cost microseconds.

use std::cell::Cell;

/// Two counters (a route's two branches).
pub struct RouteCounter([Cell<u64>; 2]);

impl RouteCounter {
    pub const fn new() -> RouteCounter {
        RouteCounter([Cell::new(0), Cell::new(0)])
    }
    /// Both counts.
    pub fn get(&self) -> (u64, u64) {
        (self.0[0].get(), self.0[1].get())
    }
    /// One more entry into branch `i` (0 or 1).
    pub fn bump(&self, i: usize) {
        self.0[i].set(self.0[i].get() + 1);
    }
}

impl Default for RouteCounter {
    fn default() -> Self {
        Self::new()
    }
}
