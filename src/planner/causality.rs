//! Information causality in banded relay-buffer form (NOTES.md), shared by every subproblem:
//! with b[n] the secure bits received and not yet forwarded,
//! forwarded[n] <= b[n-1] and b[n] = b[n-1] + received[n] - forwarded[n],
//! which is eq. casual_constraint with O(N) nonzeros instead of a dense lower triangle.

use crate::conic::{Affine, Model};

/// Adds slot n's rows; `prev` is b[n-1] on entry and b[n] on return.
pub fn add_slot(m: &mut Model, prev: &mut Affine, received: Affine, forwarded: Affine) {
    m.le(forwarded.clone(), prev.clone());
    let b = m.var();
    m.eq(Affine::from(b) - (prev.clone() + received - forwarded));
    *prev = b.into();
}
