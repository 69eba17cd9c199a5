//! Information causality in banded relay-buffer form (docs/planner.md), shared by every subproblem:
//! with b[n] the secure bits received and not yet forwarded,
//! forwarded[n] <= b[n-1] and b[n] = b[n-1] + received[n] - forwarded[n],
//! which is eq. casual_constraint with O(N) nonzeros instead of a dense lower triangle.
//!
//! The buffer grows to hundreds of rate units over a long mission (1077 at T = 300 s) while
//! the schedule and powers are of order one, so b is held in units of `buffer0 + N` rate
//! units. Unscaled, the solver's tolerances left each receive share off by 1e-5 to 1e-4,
//! which the sub-slot rounding then turned into whole sub-slots.

use super::context::Context;
use crate::conic::{Affine, Model};

/// The relay buffer of one subproblem, slot by slot.
#[derive(Debug)]
pub struct Buffer {
    /// b[n-1] in rate units (bit/s/Hz slots).
    prev: Affine,
    /// Rate units per buffer variable unit.
    scale: f64,
}

impl Buffer {
    /// The buffer before slot 1, holding the mission's initial bits.
    pub fn start(ctx: &Context) -> Self {
        Buffer {
            prev: Affine::constant(ctx.buffer0),
            scale: ctx.buffer0 + ctx.n() as f64,
        }
    }

    /// Adds the next slot's rows; `received` and `forwarded` in rate units. Both rows are
    /// written in buffer units, so that their coefficients are of order one.
    pub fn add_slot(&mut self, m: &mut Model, received: Affine, forwarded: Affine) {
        let per_unit = 1.0 / self.scale;
        m.le(forwarded.clone() * per_unit, self.prev.clone() * per_unit);
        let b = Affine::term(m.var(), self.scale);
        m.eq((b.clone() - (self.prev.clone() + received - forwarded)) * per_unit);
        self.prev = b;
    }
}
