//! The flown mission's account: what the setpoints actually sent used and delivered, across
//! plans, and the power budgets that leave the remaining slots.
//!
//! Each sent setpoint adds its slot as the model evaluated it for the plan it came from
//! (secrecy bits, propulsion energy) and its transmit energies. A replan of the remaining
//! slots gets the average budgets that keep the whole mission within `N * P_bar` (P1's
//! average-power constraints over the mission, not over each plan).

use crate::model::evaluate::SlotFigures;

/// Share of the nominal average budget a replan keeps when the mission's budget is already
/// spent (a parameter set lowered it): the planner needs a positive budget, and this one
/// cannot move the flown average by more than a part in a billion.
pub const SPENT_BUDGET_SHARE: f64 = 1e-9;

/// Totals over the flown slots.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Ledger {
    /// Slots flown (setpoints sent).
    pub slots: u32,
    /// Time flown, s.
    pub flown_s: f64,
    /// Secrecy bits delivered, bit.
    pub secrecy_bits: f64,
    /// Propulsion energy, J.
    pub propulsion_j: f64,
    /// Source transmit energy, J.
    pub source_j: f64,
    /// Relay transmit energy, J.
    pub relay_j: f64,
}

impl Ledger {
    /// Adds one flown slot of `slot_s` seconds.
    pub fn record(&mut self, slot: &SlotFigures, source_w: f64, relay_w: f64, slot_s: f64) {
        self.slots += 1;
        self.flown_s += slot_s;
        self.secrecy_bits += slot.secrecy_bits;
        self.propulsion_j += slot.propulsion_w * slot_s;
        self.source_j += source_w * slot_s;
        self.relay_j += relay_w * slot_s;
    }

    /// Secrecy energy efficiency of the flown slots, bit/J (0 before the first).
    pub fn see_bits_per_joule(&self) -> f64 {
        if self.propulsion_j > 0.0 {
            self.secrecy_bits / self.propulsion_j
        } else {
            0.0
        }
    }

    /// Mean source power over the flown slots, W.
    pub fn mean_source_power_w(&self) -> f64 {
        mean(self.source_j, self.flown_s)
    }

    /// Mean relay power over the flown slots, W.
    pub fn mean_relay_power_w(&self) -> f64 {
        mean(self.relay_j, self.flown_s)
    }
}

fn mean(energy_j: f64, time_s: f64) -> f64 {
    if time_s > 0.0 {
        energy_j / time_s
    } else {
        0.0
    }
}

/// The average power, W, that `remaining_slots` slots of `slot_s` may use so that the
/// mission's `mission_slots` slots average at most `budget_w`, after `committed_j` has been
/// (or will be) spent; at least `SPENT_BUDGET_SHARE` of `budget_w`.
pub fn remaining_average_w(
    budget_w: f64,
    mission_slots: u32,
    committed_j: f64,
    remaining_slots: u32,
    slot_s: f64,
) -> f64 {
    let total_j = budget_w * f64::from(mission_slots) * slot_s;
    let left_w = (total_j - committed_j) / (f64::from(remaining_slots.max(1)) * slot_s);
    left_w.max(budget_w * SPENT_BUDGET_SHARE)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn slot(secrecy_bits: f64, propulsion_w: f64) -> SlotFigures {
        SlotFigures {
            rate_sr: 0.0,
            rate_se: 0.0,
            rate_rd: 0.0,
            rate_re: 0.0,
            received_bits: 0.0,
            forwarded_bits: 0.0,
            secrecy_bits,
            buffer_bits: 0.0,
            propulsion_w,
        }
    }

    #[test]
    fn totals_and_means() {
        let mut l = Ledger::default();
        assert_eq!(l.see_bits_per_joule(), 0.0);
        l.record(&slot(100.0, 50.0), 0.02, 0.0, 1.0);
        l.record(&slot(300.0, 150.0), 0.0, 0.01, 1.0);
        assert_eq!(l.slots, 2);
        assert!((l.see_bits_per_joule() - 2.0).abs() < 1e-12);
        assert!((l.mean_source_power_w() - 0.01).abs() < 1e-12);
        assert!((l.mean_relay_power_w() - 0.005).abs() < 1e-12);
    }

    #[test]
    fn what_is_left_keeps_the_mission_average() {
        // 10 slots at 10 mW: 0.1 J. 4 slots spent 0.06 J: 6 slots may average 6.67 mW.
        let w = remaining_average_w(0.01, 10, 0.06, 6, 1.0);
        assert!((w - 0.04 / 6.0).abs() < 1e-15);
        assert!(((0.06 + 6.0 * w) / 10.0 - 0.01).abs() < 1e-15);
        // Overspent (a lowered budget): a token share, never zero or negative.
        assert_eq!(
            remaining_average_w(0.01, 10, 0.5, 6, 1.0),
            0.01 * SPENT_BUDGET_SHARE
        );
    }
}
