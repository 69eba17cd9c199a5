//! Mission slots on the door's clock: which slot a time falls in, and where the next one
//! begins.

/// Steps of one unit in the last place that [`next_boundary_s`] takes at most: a slot spans
/// at least 2^20 of them wherever [`slot_number`] does not saturate (2^52 / 2^32), and
/// `start + k * slot_s` rounds within a few.
const MAX_ULP_STEPS: u32 = 64;

/// Mission slot (1-based) at `now_s` of a mission whose slot 1 starts at `start_s`: slot 1
/// before the start, and saturating, so a clock far past the start gives the last
/// representable slot.
pub(super) fn slot_number(start_s: f64, now_s: f64, slot_s: f64) -> u32 {
    let slots = ((now_s - start_s) / slot_s)
        .floor()
        .clamp(0.0, f64::from(u32::MAX - 1));
    slots as u32 + 1
}

/// The first time at which [`slot_number`] gives the slot after the one in progress at
/// `now_s`: `start + k * slot_s` rounded to either side of it, moved by units in the last
/// place. `None` where there is no such time: a saturated slot number, a time that is not
/// finite, or (never seen) a boundary further than [`MAX_ULP_STEPS`] from the product.
pub(super) fn next_boundary_s(start_s: f64, now_s: f64, slot_s: f64) -> Option<f64> {
    let k = slot_number(start_s, now_s, slot_s);
    if k == u32::MAX {
        return None;
    }
    let slot = |t: f64| slot_number(start_s, t, slot_s);
    let mut b = start_s + f64::from(k) * slot_s;
    for _ in 0..MAX_ULP_STEPS {
        if !b.is_finite() {
            return None;
        }
        if slot(b) <= k {
            b = b.next_up();
        } else if slot(b.next_down()) > k {
            b = b.next_down();
        } else {
            return Some(b);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn the_boundary_is_the_first_time_of_the_next_slot(
            start_s in -1e6f64..2e9,
            slot_i in 0usize..6,
            k in 0u32..100_000,
            frac in 0.0f64..1.0,
        ) {
            let slot_s = [1.0, 0.5, 0.1, 0.01, 0.25, 3.0][slot_i];
            let now_s = start_s + (f64::from(k) + frac) * slot_s;
            let here = slot_number(start_s, now_s, slot_s);
            let b = next_boundary_s(start_s, now_s, slot_s).expect("a next slot");
            prop_assert!(b > now_s);
            prop_assert_eq!(slot_number(start_s, b, slot_s), here + 1);
            prop_assert_eq!(slot_number(start_s, b.next_down(), slot_s), here);
        }
    }

    #[test]
    fn a_boundary_rounded_late_is_moved_back_to_the_first_time_of_its_slot() {
        // 1561 * 0.01 rounds to 15.610000000000001, while 15.61 is slot 1562 already.
        let b = next_boundary_s(0.0, 15.605, 0.01).expect("a next slot");
        assert_eq!(slot_number(0.0, b, 0.01), 1562);
        assert_eq!(slot_number(0.0, b.next_down(), 0.01), 1561);
        assert!(b <= 15.61);
    }

    #[test]
    fn no_boundary_past_the_last_representable_slot_or_for_a_clock_that_is_not_finite() {
        assert_eq!(next_boundary_s(0.0, 1e300, 0.01), None);
        assert_eq!(next_boundary_s(f64::NAN, 1.0, 1.0), None);
        assert_eq!(next_boundary_s(0.0, f64::INFINITY, 1.0), None);
        assert_eq!(next_boundary_s(f64::INFINITY, 1.0, 1.0), None);
    }
}
