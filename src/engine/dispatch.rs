//! Inputs to outputs on the slot clock: [`Engine::start`] and [`Engine::handle`], which
//! dispatches each input, then ticks: a setpoint as each slot begins, a staged plan taking
//! over at its slot, slots missed between ticks counted as flown, a clock gone back.

use super::solves::MAX_LEAD_SLOTS;
use super::triggers::{finite, too_many_eavesdroppers};
use super::{ActivePlan, Engine, Input, Level, Output, Setpoint};
use crate::model::limits::{MAX_COORDINATE_M, ODOMETRY_SPEED_FACTOR};
use crate::planner::Mission;

impl Engine {
    /// Requests the start-up plan.
    pub fn start(&mut self, now_s: f64) -> Vec<Output> {
        let mission = Mission::from_scenario(&self.wanted);
        let leg = self.first_leg("startup".into(), true, self.wanted.slot_s);
        let req = self.request(now_s, self.wanted.clone(), mission, None, 1, leg);
        vec![Output::SolveRequested(req)]
    }

    /// Handles one input at mission-clock time `now_s`.
    pub fn handle(&mut self, now_s: f64, input: Input) -> Vec<Output> {
        let mut out = Vec::new();
        match input {
            Input::Source(p) => self.position_input(now_s, "source", vec![p], &mut out),
            Input::Destination(p) => self.position_input(now_s, "destination", vec![p], &mut out),
            Input::Eavesdroppers(ps) => self.position_input(now_s, "eavesdroppers", ps, &mut out),
            Input::EavesdroppersOverLimit(n) => {
                self.reject(now_s, "eavesdroppers", too_many_eavesdroppers(n), &mut out)
            }
            Input::Odometry { position, velocity } => {
                let max_speed = ODOMETRY_SPEED_FACTOR * self.wanted.v_max_mps;
                if !(finite(&position) && finite(&velocity)) {
                    let reason = format!("non-finite ({position:?}, {velocity:?})");
                    self.reject(now_s, "odometry", reason, &mut out);
                } else if position.amax() > MAX_COORDINATE_M {
                    let reason = format!(
                        "position ({}, {}) m beyond the limit of {MAX_COORDINATE_M} m",
                        position.x, position.y
                    );
                    self.reject(now_s, "odometry", reason, &mut out);
                } else if velocity.norm() > max_speed {
                    let reason = format!(
                        "speed {:.3} m/s above the limit of {max_speed:.3} m/s \
                         ({ODOMETRY_SPEED_FACTOR} v_max_mps)",
                        velocity.norm()
                    );
                    self.reject(now_s, "odometry", reason, &mut out);
                } else {
                    self.odometry = Some((position, velocity));
                }
            }
            Input::ParameterSet { name, scenario } => {
                self.parameter_set(now_s, &name, &scenario, &mut out)
            }
            Input::ReplanRequested => {
                if self.complete {
                    self.new_mission(now_s, &mut out);
                } else {
                    self.want_replan("service".into());
                }
            }
            Input::Tick => {}
            Input::SolveFinished {
                id,
                result,
                solve_time_s,
            } => self.solve_finished(now_s, id, result, solve_time_s, &mut out),
        }
        self.tick(now_s, &mut out);
        self.maybe_cancel(now_s, &mut out);
        self.maybe_request(now_s, &mut out);
        out
    }

    fn tick(&mut self, now_s: f64, out: &mut Vec<Output>) {
        let previous_s = self.clock_s.replace(now_s);
        let Some(k) = self.slot_at(now_s) else { return };
        if let Some(prev_s) = previous_s.filter(|&p| now_s < p) {
            self.clock_went_back(prev_s, now_s, k, out);
        }
        if k <= self.last_setpoint_slot || self.complete {
            return;
        }
        self.count_missed_slots(now_s, previous_s, k, out);
        if k > self.mission_slots {
            self.complete = true;
            self.diag.mission_complete = true;
            self.pending_trigger = None;
            out.push(Output::Log(Level::Info, "mission complete".into()));
            out.push(Output::MissionComplete);
            out.push(Output::Diagnostics(self.diagnostics()));
            return;
        }
        if let Some(st) = self.staged.take() {
            if st.leg.is_none() && st.first_slot < k {
                // A fallback the door ticked past: the same, from the slot that begins now.
                if let Some(fb) = self.fallback_at(k, "") {
                    self.next_plan_id += 1;
                    self.publish(
                        ActivePlan {
                            trigger: st.trigger,
                            status: st.status,
                            ..fb
                        },
                        out,
                    );
                }
            } else if st.first_slot == k {
                self.late_factor = 1;
                self.publish(st, out);
            } else if st.first_slot < k && self.staged_in_time {
                // Ready in time, but no tick came while its slot began: the solve was not
                // slow, so the lead stays as it was.
                self.diag.solver_status = "replan missed its slot (no tick)".into();
                out.push(Output::Log(
                    Level::Warn,
                    format!(
                        "plan for '{}' was ready for slot {}, but no tick came while it began; \
                         replanning again",
                        st.trigger, st.first_slot
                    ),
                ));
                self.next_leg = st.leg;
            } else if st.first_slot < k {
                self.diag.solver_status = "replan arrived late".into();
                self.late_factor = (self.late_factor * 2).min(MAX_LEAD_SLOTS);
                out.push(Output::Log(
                    Level::Warn,
                    format!(
                        "plan for '{}' arrived after slot {} began; replanning again",
                        st.trigger, st.first_slot
                    ),
                ));
                // The same leg again, with a longer lead, or a first leg that fits (a new
                // trigger takes precedence).
                self.next_leg = st.leg;
            } else {
                self.staged = Some(st);
            }
        }
        self.last_setpoint_slot = k;
        if let Some(sp) = self.setpoint(k) {
            self.record_flown(&sp);
            out.push(Output::Setpoint(sp));
        }
    }

    /// Slots that began and ended since the last tick (the door was held up for longer than a
    /// slot, or its clock jumped): the UAV flew them under the plan in force, whose setpoints
    /// it still had, so they count as flown, as the slots a resumed node missed do (`state`).
    /// Left out, their energy would return to the budgets of the next replan.
    ///
    /// Logged at most every [`throttle::PERIOD_S`] of the mission clock, with how many
    /// slots were missed meanwhile: a simulated clock faster than the door's ticks misses
    /// slots at every message.
    ///
    /// [`throttle::PERIOD_S`]: super::throttle::PERIOD_S
    fn count_missed_slots(
        &mut self,
        now_s: f64,
        previous_s: Option<f64>,
        k: u32,
        out: &mut Vec<Output>,
    ) {
        let from = self.last_setpoint_slot + 1;
        let to = k.saturating_sub(1).min(self.mission_slots);
        if to < from {
            return;
        }
        for slot in from..=to {
            if let Some(sp) = self.setpoint(slot) {
                self.record_flown(&sp);
            }
        }
        self.last_setpoint_slot = to;
        let Some(quiet) = self.missed_slot_log.report(now_s, to - from + 1) else {
            return;
        };
        let plan = self.current.as_ref().map_or(0, |c| c.plan_id);
        let slots = if from == to {
            format!("slot {from}")
        } else {
            format!("slots {from}..{to}")
        };
        let moved = previous_s.map_or(String::new(), |p| {
            format!(
                " (the clock moved {:.3} s since the last input, at {p:.3} s)",
                now_s - p
            )
        });
        let since = if quiet > 0 {
            format!(" ({quiet} more since the last report)")
        } else {
            String::new()
        };
        out.push(Output::Log(
            Level::Warn,
            format!(
                "{slots} passed without a tick{moved}: counted as flown under plan {plan}{since}"
            ),
        ));
    }

    /// The door's clock went back (a simulation reset, a bag played again): the slots sent
    /// stay flown, and the next setpoint goes when its slot begins on the new clock, so the
    /// node is silent until then and says why, once per hold: a looped bag or two clocks
    /// taking turns go back again and again, at times the throttle of the other warnings
    /// (on the same clock) cannot tell apart.
    fn clock_went_back(&mut self, prev_s: f64, now_s: f64, k: u32, out: &mut Vec<Output>) {
        let sent = self.last_setpoint_slot;
        // Back within the slot in progress costs nothing: its setpoint is out either way.
        if self.complete || k >= sent || self.clock_back_logged == Some(sent) {
            return;
        }
        self.clock_back_logged = Some(sent);
        let resume = match self.mission_start_s {
            Some(start) if sent < self.mission_slots => format!(
                "slot {}'s setpoint goes when it begins, at {:.3} s",
                sent + 1,
                start + f64::from(sent) * self.wanted.slot_s
            ),
            _ => "no setpoint is left to send".to_string(),
        };
        out.push(Output::Log(
            Level::Warn,
            format!(
                "the clock went back {:.3} s, from {prev_s:.3} s to {now_s:.3} s (slot {k}), \
                 after slot {sent}'s setpoint was sent: {resume}",
                prev_s - now_s
            ),
        ));
    }

    /// Adds the slot of a sent setpoint to the ledger, as the model evaluated it for the
    /// plan it came from.
    pub(super) fn record_flown(&mut self, sp: &Setpoint) {
        let Some(cur) = self.current.as_ref() else {
            return;
        };
        let Some(i) = sp.slot.checked_sub(cur.first_slot) else {
            return;
        };
        if let Some(figures) = cur.evaluation.slots.get(i as usize) {
            let dt = cur.scenario.slot_s;
            self.diag
                .flown
                .record(figures, sp.source_power_w, sp.relay_power_w, dt);
        }
    }

    pub(super) fn setpoint(&self, k: u32) -> Option<Setpoint> {
        let cur = self.current.as_ref()?;
        let i = k.checked_sub(cur.first_slot)? as usize; // slot index within the plan
        let p = &cur.plan;
        Some(Setpoint {
            plan_id: cur.plan_id,
            slot: k,
            stamp_s: self.mission_start_s? + (k - 1) as f64 * cur.scenario.slot_s,
            position_m: *p.position_m.get(i + 1)?,
            altitude_m: cur.scenario.altitude_m,
            velocity_mps: *p.velocity_mps.get(i + 1)?,
            acceleration_mps2: *p.acceleration_mps2.get(i)?,
            source_power_w: *p.source_power_w.get(i)?,
            relay_power_w: *p.relay_power_w.get(i)?,
            receive_fraction: *p.receive_fraction.get(i)?,
        })
    }
}
