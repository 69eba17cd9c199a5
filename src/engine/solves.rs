//! The anytime sequence's bookkeeping: what a finished solve becomes (dropped, retried,
//! staged for its slot or published), the pace and the lead that size the next leg and where
//! it is anchored, and the plan in force's state, remainder and energy at that anchor.

use nalgebra::Vector2;

use super::{fallback, ActivePlan, Engine, Leg, Level, Output, SolveError};
use crate::error_chain::Chain;
use crate::model::validate::validate_with;
use crate::model::{evaluate, Plan};
use crate::planner::PlanOutcome;

/// A lead is this many times a leg's expected solve time.
const LEAD_MARGIN: f64 = 1.5;
/// Longest lead, slots.
pub(super) const MAX_LEAD_SLOTS: u32 = 1000;
/// Most slots a cold leg's anchor moves later to find a coarse grid.
const MAX_ANCHOR_SHIFT: u32 = 4;

impl Engine {
    /// The first leg of a sequence for `reason` (`cold`: no plan to warm-start from), asked
    /// for with `window_s` left before the next slot boundary.
    pub(super) fn first_leg(&self, reason: String, cold: bool, window_s: f64) -> Leg {
        let s = &self.wanted;
        if self.instant_solves {
            return Leg::first(reason, cold, false, s.replan_max_iterations, u32::MAX);
        }
        // Outer iterations that fit before the next slot boundary, with the lead's margin, at
        // the pace a first leg is timed on (before any solve has reported, the cap alone).
        let pace_s = if cold {
            self.pace_s
        } else {
            self.first_leg_pace()
        };
        let per_iteration_s = LEAD_MARGIN * pace_s;
        let fits = if per_iteration_s > 0.0 {
            (window_s.clamp(0.0, s.slot_s) / per_iteration_s)
                .floor()
                .min(f64::from(u32::MAX)) as u32
        } else {
            u32::MAX
        };
        Leg::first(reason, cold, s.anytime, s.replan_max_iterations, fits)
    }

    /// The state at the end of mission slot `k` under the current plan (k >= first - 1).
    pub(super) fn state_after(&self, k: u32) -> Option<(Vector2<f64>, Vector2<f64>, f64)> {
        let cur = self.current.as_ref()?;
        let i = k.checked_sub(cur.first_slot - 1)? as usize;
        let q = *cur.plan.position_m.get(i)?;
        let v = *cur.plan.velocity_mps.get(i)?;
        let buffer = if i == 0 {
            cur.plan.initial_buffer_bits
        } else {
            cur.evaluation.slots.get(i - 1)?.buffer_bits
        };
        Some((q, v, buffer))
    }

    /// Slots from a request to the slot its plan takes over at, when `left_s` of the current
    /// slot remain: the fewest that leave 1.5 times the leg's expected solve time at its pace
    /// (times the late factor) before the plan's first slot, at least one. The plan starts
    /// at a slot boundary, so a trigger late in a slot may need one slot more than one early
    /// in it.
    pub(super) fn lead_slots(&self, leg: &Leg, left_s: f64) -> u32 {
        // A refitted first leg is timed on its own late solve: no factor on top.
        let late = if self.refits(leg) {
            1
        } else {
            self.late_factor
        };
        let pace_s = if leg.is_first_warm() {
            self.first_leg_pace()
        } else {
            self.pace_s
        };
        let expected_s = pace_s * leg.expected_iterations() * f64::from(late);
        let beyond_s = LEAD_MARGIN * expected_s - left_s.clamp(0.0, self.wanted.slot_s);
        let slots = 1.0 + (beyond_s / self.wanted.slot_s).ceil().max(0.0);
        if slots.is_finite() {
            (slots as u32).clamp(1, MAX_LEAD_SLOTS)
        } else {
            MAX_LEAD_SLOTS
        }
    }

    /// Whether `leg` is a first warm leg of an anytime sequence: its cap is what fits before
    /// the next slot boundary at the measured pace, sized afresh when it is asked for again
    /// after its plan came late, and its lead has no late factor (a single replan keeps its
    /// cap of `replan_max_iterations` and waits for a longer lead).
    pub(super) fn refits(&self, leg: &Leg) -> bool {
        self.wanted.anytime && leg.is_first_warm()
    }

    /// The pace a trigger's first warm leg is timed on: the slower of the last solve's and
    /// the last first leg's.
    fn first_leg_pace(&self) -> f64 {
        self.pace_s.max(self.first_leg_pace_s)
    }

    /// The anchor at or up to [`MAX_ANCHOR_SHIFT`] slots after `k` that leaves a remainder
    /// with the coarsest multilevel grid (the first such), so a cold plan gets its coarse
    /// start: a 3 s grid where a 5 s one is four slots later was measured to end 1 % lower.
    pub(super) fn coarse_anchor(&self, k: u32) -> u32 {
        let factor = |k: u32| {
            let left = self.mission_slots.saturating_sub(k) as usize;
            crate::planner::coarse_factor(&self.wanted, left).unwrap_or(0)
        };
        let last = (k + MAX_ANCHOR_SHIFT).min(self.mission_slots.saturating_sub(2).max(k));
        let best = (k..=last).map(factor).max().unwrap_or(0);
        (k..=last).find(|&j| factor(j) == best).unwrap_or(k)
    }

    /// Source and relay energy, J, of the flown slots and of the current plan's slots up to
    /// mission slot `k`.
    pub(super) fn committed_energy_j(&self, k: u32) -> (f64, f64) {
        let (mut source_j, mut relay_j) = (self.diag.flown.source_j, self.diag.flown.relay_j);
        if let Some(cur) = &self.current {
            let dt = cur.scenario.slot_s;
            for slot in self.last_setpoint_slot + 1..=k {
                let Some(i) = slot.checked_sub(cur.first_slot).map(|i| i as usize) else {
                    continue;
                };
                source_j += cur.plan.source_power_w.get(i).copied().unwrap_or(0.0) * dt;
                relay_j += cur.plan.relay_power_w.get(i).copied().unwrap_or(0.0) * dt;
            }
        }
        (source_j, relay_j)
    }

    /// The current plan's slots after mission slot `k`, as a plan of its own.
    pub(super) fn remainder_after(&self, k: u32) -> Option<Plan> {
        let cur = self.current.as_ref()?;
        let i = k.checked_sub(cur.first_slot - 1)? as usize;
        let p = &cur.plan;
        if i >= p.slots() {
            return None;
        }
        let (_, _, buffer) = self.state_after(k)?;
        Some(p.tail(i, buffer))
    }

    pub(super) fn solve_finished(
        &mut self,
        now_s: f64,
        id: u64,
        result: Result<Box<PlanOutcome>, SolveError>,
        solve_time_s: f64,
        out: &mut Vec<Output>,
    ) {
        let Some(req) = self.in_flight.take_if(|r| r.id == id) else {
            out.push(Output::Log(
                Level::Warn,
                format!("solve {id} finished but is not the one in flight; ignored"),
            ));
            return;
        };
        self.diag.last_solve_time_s = solve_time_s;
        if self.cancelled.take() == Some(id) {
            self.next_leg = None;
            return;
        }
        let fallback_waits = self.staged.as_ref().is_some_and(|st| st.leg.is_none());
        if fallback_waits || self.current.as_ref().map(|c| c.plan_id) != self.in_flight_basis {
            out.push(Output::Log(
                Level::Info,
                format!(
                    "plan for '{}' dropped: the fallback replaced the plan it started from",
                    req.trigger
                ),
            ));
            return;
        }
        // The pace for the next leads: time per outer iteration on the mission's grid (a
        // multilevel plan's work counts in such iterations).
        let iterations = result
            .as_ref()
            .map_or(1.0, |o| o.equivalent_iterations.max(1.0));
        self.pace_s = solve_time_s / iterations;
        if req.leg.is_first_warm() {
            self.first_leg_pace_s = self.pace_s;
        }
        let outcome = match result {
            Ok(o) => o,
            Err(e) => {
                let why = Chain(&e);
                self.diag.solver_status = format!("failed: {why}");
                out.push(Output::Log(
                    Level::Error,
                    format!(
                        "plan for '{}' failed: {why}; keeping the current plan",
                        req.trigger
                    ),
                ));
                self.retry_later();
                return;
            }
        };
        let mut violations =
            validate_with(&req.scenario, &outcome.plan, req.mission.final_velocity_mps);
        // A solve for limits since lowered is not flown either.
        violations.extend(fallback::limit_breaches(&self.wanted, &outcome.plan));
        if !violations.is_empty() {
            self.diag.solver_status = "rejected: plan failed validation".into();
            let list: Vec<String> = violations.iter().take(5).map(|v| v.to_string()).collect();
            out.push(Output::Log(
                Level::Error,
                format!(
                    "plan for '{}' failed validation ({}); keeping the current plan",
                    req.trigger,
                    list.join("; ")
                ),
            ));
            self.retry_later();
            return;
        }
        self.diag.solver_status = "ok".into();
        // The sequence goes on unless this leg gained too little over the plan it started
        // from (`Leg::next`).
        let first = outcome.start_see_bits_per_joule;
        let last = outcome.evaluation.see_bits_per_joule;
        let gain = (last - first) / first.abs().max(1e-300);
        let gain = if gain.is_finite() {
            gain
        } else {
            f64::INFINITY
        };
        self.next_leg = if self.wanted.anytime {
            req.leg.next(
                outcome.converged,
                outcome.equivalent_iterations,
                gain,
                self.wanted.replan_max_iterations,
            )
        } else {
            None
        };
        let active = ActivePlan {
            plan_id: self.next_plan_id,
            first_slot: req.first_slot,
            evaluation: evaluate(&req.scenario, &outcome.plan),
            plan: outcome.plan.clone(),
            scenario: req.scenario.clone(),
            iterations: outcome.iterations,
            solve_time_s,
            trigger: req.trigger.clone(),
            status: "ok".into(),
            leg: Some(req.leg.clone()),
        };
        self.next_plan_id += 1;
        if self.mission_start_s.is_none() {
            // The start-up plan: the mission clock starts now.
            self.mission_start_s = Some(now_s);
            self.final_velocity = outcome.plan.velocity_mps.last().copied();
            self.publish(active, out);
        } else {
            self.staged_in_time = self.slot_at(now_s).is_some_and(|k| k < active.first_slot);
            self.staged = Some(active);
        }
    }

    /// After a failed or refused solve, what has no plan to go on with is tried again
    /// after the minimum interval: the start-up plan (a parameter set may have lowered a
    /// limit under it), and a replan while the fallback flies (its slowing down may have made
    /// the new limits reachable).
    fn retry_later(&mut self) {
        self.next_leg = None;
        if self.complete {
            return;
        }
        let why = if self.mission_start_s.is_none() {
            "startup (retry)"
        } else if self.current.as_ref().is_some_and(|c| c.leg.is_none()) {
            "retry after the fallback"
        } else {
            return;
        };
        self.pending_trigger.get_or_insert_with(|| (why.into(), 0));
    }

    pub(super) fn publish(&mut self, active: ActivePlan, out: &mut Vec<Output>) {
        self.diag.see_bits_per_joule = active.evaluation.see_bits_per_joule;
        self.diag.plans_published += 1;
        out.push(Output::Log(
            Level::Info,
            format!(
                "plan {} ({}): slots {}..{}, SEE {:.3} kbit/J, {} iterations, {:.2} s",
                active.plan_id,
                active.trigger,
                active.first_slot,
                active.first_slot as usize + active.plan.slots() - 1,
                active.evaluation.see_bits_per_joule / 1e3,
                active.iterations,
                active.solve_time_s
            ),
        ));
        out.push(Output::Plan {
            plan: Box::new(active.clone()),
            mission_start_s: self.mission_start_s.unwrap_or(0.0),
            flown: self.diag.flown,
        });
        self.current = Some(active);
        out.push(Output::Diagnostics(self.diagnostics()));
    }
}
