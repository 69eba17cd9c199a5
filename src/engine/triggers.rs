//! What asks for a replan and what comes of the asking: position inputs that moved,
//! parameter sets (with the fallback where a lowered limit breaks the plan in force), the
//! replan service (a new mission once one is complete), refused inputs; then the request, at
//! most one in flight and one new sequence per `min_replan_interval_s`, a newer trigger
//! stopping a refining leg.

use nalgebra::Vector2;

use super::{
    fallback, mission_parameter_refusal, remaining_average_w, ActivePlan, Engine, EngineConfig,
    Ledger, Leg, LegKind, Level, Output, Rejection, SolveRequest, MISSION_PARAMETERS,
    NODE_PARAMETERS,
};
use crate::model::limits::{MAX_COORDINATE_M, MAX_EAVESDROPPERS};
use crate::model::scenario::w_to_dbm;
use crate::model::{evaluate, Plan, Scenario};
use crate::planner::Mission;

impl Engine {
    /// A new trigger, due now, supersedes a refining leg in flight: it is stopped, so the
    /// new sequence starts within an outer iteration. A sequence's first leg (quick, or one
    /// outer iteration) is never stopped, so a stream of triggers cannot starve the plan.
    pub(super) fn maybe_cancel(&mut self, now_s: f64, out: &mut Vec<Output>) {
        let due = self.pending_trigger.is_some()
            && now_s - self.last_request_s >= self.config.min_replan_interval_s;
        if !due {
            return;
        }
        // A refining leg's plan waiting for its slot was made for the old inputs: dropped.
        let refining = |leg: &Option<Leg>| leg.as_ref().is_some_and(|l| l.number > 1);
        if self.staged.as_ref().is_some_and(|st| refining(&st.leg)) {
            if let Some(st) = self.staged.take() {
                out.push(Output::Log(
                    Level::Info,
                    format!("plan for '{}' dropped: a newer trigger", st.trigger),
                ));
            }
        }
        let Some(req) = &self.in_flight else { return };
        if req.leg.number > 1 && self.cancelled != Some(req.id) {
            self.cancelled = Some(req.id);
            out.push(Output::Log(
                Level::Info,
                format!("stopping the solve for '{}': a newer trigger", req.trigger),
            ));
            out.push(Output::CancelSolve(req.id));
        }
    }

    /// A parameter set: only that parameter changes (positions from the topics stay).
    pub(super) fn parameter_set(
        &mut self,
        now_s: f64,
        name: &str,
        from: &Scenario,
        out: &mut Vec<Output>,
    ) {
        let Some(value) = crate::params::get_parameter(from, name) else {
            return;
        };
        if MISSION_PARAMETERS.contains(&name) && !self.complete {
            self.reject(
                now_s,
                &format!("parameter {name}"),
                mission_parameter_refusal(name),
                out,
            );
            return;
        }
        let mut s = self.wanted.clone();
        let checked = crate::params::set_parameter(&mut s, name, &value);
        if let Err(e) = checked {
            let reason = crate::error_chain::text(&e);
            self.reject(now_s, &format!("parameter {name}"), reason, out);
            return;
        }
        let changed = s != self.wanted;
        self.config = EngineConfig::from_scenario(&s);
        self.wanted = s;
        if changed && !NODE_PARAMETERS.contains(&name) {
            self.want_replan(format!("parameter {name}"));
            self.fall_back_if_over_limits(name, out);
        }
    }

    /// After a set of `name`: if the plan in force breaks the wanted limits in a slot still
    /// to fly, the fallback takes over at the next slot boundary (a plan waiting for its
    /// slot, or a solve in flight, made for the old limits, is dropped).
    fn fall_back_if_over_limits(&mut self, name: &str, out: &mut Vec<Output>) {
        let next = self.last_setpoint_slot + 1;
        let Some(cur) = self.current.as_ref() else {
            return;
        };
        if self.complete || next > self.mission_slots {
            return;
        }
        let from = next.saturating_sub(cur.first_slot) as usize;
        let mut breaches: Vec<String> =
            fallback::limit_breaches_from(&self.wanted, &cur.plan, from)
                .iter()
                .map(|v| v.to_string())
                .collect();
        // The whole mission's transmit energy against the (new) average budgets.
        let (source_j, relay_j) = self.committed_energy_j(self.mission_slots);
        let mission_s = f64::from(self.mission_slots) * self.wanted.slot_s;
        for (what, used_j, budget_w) in [
            ("source", source_j, self.wanted.source_power_avg_w()),
            ("relay", relay_j, self.wanted.relay_power_avg_w()),
        ] {
            if used_j > budget_w * mission_s * (1.0 + 1e-6) {
                breaches.push(format!(
                    "the mission's {what} energy {used_j:.6} J over its budget {:.6} J",
                    budget_w * mission_s
                ));
            }
        }
        if breaches.is_empty() {
            return;
        }
        let Some(fb) = self.fallback_at(next, name) else {
            return;
        };
        let n = breaches.len();
        let first = breaches.into_iter().next().unwrap_or_default();
        out.push(Output::Log(
            Level::Warn,
            format!(
                "parameter {name}: the plan in force breaks the new limits ({first}{}); \
                 flying the fallback from slot {next} until a replan meets them",
                if n > 1 {
                    format!(", and {} more", n - 1)
                } else {
                    String::new()
                }
            ),
        ));
        self.diag.solver_status = fb.status.clone();
        self.next_plan_id += 1;
        self.next_leg = None;
        self.staged = Some(fb);
        out.push(Output::Diagnostics(self.diagnostics()));
    }

    /// The fallback taking over at mission slot `slot`, from the state the plan in force
    /// has there, after a set of `name`.
    pub(super) fn fallback_at(&self, slot: u32, name: &str) -> Option<ActivePlan> {
        let (q, v, buffer) = self.state_after(slot.checked_sub(1)?)?;
        let remaining = self.mission_slots.checked_sub(slot - 1)? as usize;
        let plan = fallback::fallback_plan(&self.wanted, q, v, remaining, buffer);
        Some(ActivePlan {
            plan_id: self.next_plan_id,
            first_slot: slot,
            evaluation: evaluate(&self.wanted, &plan),
            plan,
            scenario: self.wanted.clone(),
            iterations: 0,
            solve_time_s: 0.0,
            trigger: format!("fallback: parameter {name}"),
            status: format!("fallback: parameter {name} lowered a limit the plan broke"),
            leg: None,
        })
    }

    /// Counts a refused input and records it for diagnostics. The first refusal of an input
    /// is logged and reported on diagnostics at once; further ones of the same input are
    /// logged at most every [`throttle::PERIOD_S`], with how many were refused meanwhile.
    ///
    /// [`throttle::PERIOD_S`]: super::throttle::PERIOD_S
    pub(super) fn reject(
        &mut self,
        now_s: f64,
        input: &str,
        reason: String,
        out: &mut Vec<Output>,
    ) {
        self.diag.inputs_rejected += 1;
        let reported = self
            .rejection_logs
            .entry(input.to_string())
            .or_default()
            .report(now_s, 1);
        let due = reported.is_some();
        if let Some(quiet) = reported {
            let since = if quiet > 0 {
                format!(" ({quiet} more refused since the last report)")
            } else {
                String::new()
            };
            out.push(Output::Log(
                Level::Warn,
                format!("{input} rejected: {reason}{since}"),
            ));
        }
        self.diag.last_rejection = Some(Rejection {
            input: input.to_string(),
            reason,
            at_s: now_s,
        });
        if due {
            out.push(Output::Diagnostics(self.diagnostics()));
        }
    }

    pub(super) fn want_replan(&mut self, trigger: String) {
        // The newest reason and a count, so the text stays short however many coalesce.
        let earlier = self.pending_trigger.take().map_or(0, |(_, n)| n + 1);
        self.pending_trigger = Some((trigger, earlier));
    }

    pub(super) fn position_input(
        &mut self,
        now_s: f64,
        what: &str,
        ps: Vec<Vector2<f64>>,
        out: &mut Vec<Output>,
    ) {
        if ps.len() > MAX_EAVESDROPPERS {
            self.reject(now_s, what, too_many_eavesdroppers(ps.len()), out);
            return;
        }
        if ps.is_empty() || ps.iter().any(|p| !finite(p) || p.amax() > MAX_COORDINATE_M) {
            let reason = format!(
                "{} position(s), non-finite, empty or beyond {MAX_COORDINATE_M} m",
                ps.len()
            );
            self.reject(now_s, what, reason, out);
            return;
        }
        // Compare with what the plan in force (or in flight) was made for.
        // The newest plan: in flight, waiting for its slot, or flying.
        let basis = self
            .in_flight
            .as_ref()
            .map(|r| &r.scenario)
            .or(self.staged.as_ref().map(|c| &c.scenario))
            .or(self.current.as_ref().map(|c| &c.scenario))
            .unwrap_or(&self.wanted);
        let old: Vec<Vector2<f64>> = match what {
            "source" => vec![basis.source_xy_m],
            "destination" => vec![basis.destination_xy_m],
            _ => basis.eavesdroppers_xy_m.clone(),
        };
        let moved = if old.len() != ps.len() {
            f64::INFINITY
        } else {
            old.iter()
                .zip(&ps)
                .map(|(a, b)| (a - b).norm())
                .fold(0.0, f64::max)
        };
        match what {
            "source" => self.wanted.source_xy_m = ps[0],
            "destination" => self.wanted.destination_xy_m = ps[0],
            _ => self.wanted.eavesdroppers_xy_m = ps.clone(),
        }
        if moved > self.config.replan_threshold_m {
            let trigger = if moved.is_finite() {
                format!("{what} moved {moved:.1} m")
            } else {
                format!("{what}: {} -> {} positions", old.len(), ps.len())
            };
            self.want_replan(trigger);
        }
    }

    pub(super) fn request(
        &mut self,
        now_s: f64,
        scenario: Scenario,
        mission: Mission,
        warm: Option<Plan>,
        first_slot: u32,
        leg: Leg,
    ) -> Box<SolveRequest> {
        let req = Box::new(SolveRequest {
            id: self.next_id,
            scenario,
            mission,
            warm,
            first_slot,
            trigger: leg.label(),
            leg,
        });
        self.next_id += 1;
        if req.leg.number == 1 {
            self.last_request_s = now_s;
        }
        self.in_flight_basis = self.current.as_ref().map(|c| c.plan_id);
        self.in_flight = Some(req.clone());
        req
    }

    pub(super) fn maybe_request(&mut self, now_s: f64, out: &mut Vec<Output>) {
        // One plan at a time: wait while a solve runs or a finished plan waits for its slot.
        if self.in_flight.is_some() || self.staged.is_some() || self.complete {
            return;
        }
        if self.mission_start_s.is_none() {
            self.retry_startup(now_s, out);
            return;
        }
        let (Some(cur_slot), Some(cur)) = (self.slot_at(now_s), self.current.as_ref()) else {
            return;
        };
        // What is left of the current slot counts: the new plan starts when a slot ends.
        let start_s = self.mission_start_s.unwrap_or(now_s);
        let left_s = start_s + f64::from(cur_slot) * self.wanted.slot_s - now_s;
        // After the fallback there is no plan to warm-start from: the sequence starts cold.
        let cold = cur.leg.is_none();
        // A new trigger starts a new sequence (at most one per `min_replan_interval_s`);
        // otherwise the sequence in progress goes on.
        let leg = if let Some((reason, earlier)) = &self.pending_trigger {
            if now_s - self.last_request_s < self.config.min_replan_interval_s {
                return;
            }
            let reason = match earlier {
                0 => reason.clone(),
                n => format!("{reason} (and {n} earlier)"),
            };
            self.first_leg(reason, cold, left_s)
        } else if let Some(leg) = &self.next_leg {
            if self.refits(leg) {
                // A late first leg: as a first leg again, at the pace its solve just set.
                self.first_leg(leg.reason.clone(), false, left_s)
            } else {
                leg.clone()
            }
        } else {
            return;
        };
        // Replan from the end of slot k = current + lead - 1 over the remaining ones: the new
        // plan starts at slot k + 1, after the solve is expected to end. A lead longer than
        // what remains is shortened (the plan may then arrive late and be retried), rather
        // than no replan at all.
        let lead = self.lead_slots(&leg, left_s);
        let most = self.mission_slots.saturating_sub(cur_slot + 1).max(1);
        let mut k = cur_slot + lead.min(most) - 1;
        if matches!(leg.kind, LegKind::Quick | LegKind::Coarse | LegKind::Cold) {
            k = self.coarse_anchor(k);
        }
        let remaining = self.mission_slots.saturating_sub(k);
        self.pending_trigger = None;
        self.next_leg = None;
        if remaining < 2 {
            out.push(Output::Log(
                Level::Info,
                "replan skipped: fewer than 2 slots remain".into(),
            ));
            return;
        }
        let Some((mut q, mut v, buffer)) = self.state_after(k) else {
            return;
        };
        let mut from_plan = true;
        if let (Some((pos, vel)), Some(start), 1) = (self.odometry, self.mission_start_s, lead) {
            // Odometry extrapolated to the end of the current slot.
            let t_end = start + k as f64 * self.wanted.slot_s;
            q = pos + vel * (t_end - now_s).max(0.0);
            // A measured speed a little over the limit (a gust, the estimator's noise) is
            // no state a plan can start from: start at the limit, same heading.
            v = vel * (self.wanted.v_max_mps / vel.norm().max(1e-300)).min(1.0);
            from_plan = false;
        }
        let mut s = self.wanted.clone();
        s.horizon_s = remaining as f64 * s.slot_s;
        s.start_xy_m = q;
        if let LegKind::Warm { cap } = leg.kind {
            s.max_iterations = s.max_iterations.min(cap);
        }
        // The remaining slots get what the mission's budgets leave after the flown slots and
        // those the current plan still flies before the new one starts.
        let (source_j, relay_j) = self.committed_energy_j(k);
        let dt = s.slot_s;
        let n = self.mission_slots;
        let source_w = remaining_average_w(s.source_power_avg_w(), n, source_j, remaining, dt);
        let relay_w = remaining_average_w(s.relay_power_avg_w(), n, relay_j, remaining, dt);
        s.source_power_avg_dbm = w_to_dbm(source_w);
        s.relay_power_avg_dbm = w_to_dbm(relay_w);
        let mission = Mission {
            slots: remaining as usize,
            start_xy_m: q,
            start_velocity_mps: Some(v),
            final_xy_m: s.final_xy_m,
            // Within a speed limit lowered since the first plan fixed it.
            final_velocity_mps: self.final_velocity.map(|v| {
                let cap = s.v_max_mps / v.norm().max(1e-300);
                v * cap.min(1.0)
            }),
            initial_buffer_bits: buffer,
        };
        let warm = match leg.kind {
            LegKind::Warm { .. } if from_plan => self.remainder_after(k),
            _ => None,
        };
        let req = self.request(now_s, s, mission, warm, k + 1, leg);
        out.push(Output::Log(
            Level::Info,
            format!(
                "replanning slots {}..{} ({})",
                k + 1,
                self.mission_slots,
                req.trigger
            ),
        ));
        out.push(Output::SolveRequested(req));
    }

    /// Before the mission has a plan: a wanted replan (the start-up solve failed or was
    /// refused, or an input came while it ran and it was refused) asks for the start-up plan
    /// again, with the latest parameters and positions, after the minimum interval.
    fn retry_startup(&mut self, now_s: f64, out: &mut Vec<Output>) {
        if now_s - self.last_request_s < self.config.min_replan_interval_s {
            return;
        }
        let Some((reason, _)) = self.pending_trigger.take() else {
            return;
        };
        let mission = Mission::from_scenario(&self.wanted);
        let leg = self.first_leg(reason, true, self.wanted.slot_s);
        let req = self.request(now_s, self.wanted.clone(), mission, None, 1, leg);
        out.push(Output::Log(
            Level::Info,
            format!("planning the start-up mission again ({})", req.trigger),
        ));
        out.push(Output::SolveRequested(req));
    }

    pub(super) fn new_mission(&mut self, now_s: f64, out: &mut Vec<Output>) {
        if self.in_flight.is_some() {
            out.push(Output::Log(
                Level::Warn,
                "new mission refused: a solve is in flight".into(),
            ));
            return;
        }
        let here = self
            .odometry
            .map(|(p, _)| p)
            .or_else(|| {
                self.current
                    .as_ref()
                    .and_then(|c| c.plan.position_m.last().copied())
            })
            .unwrap_or(self.wanted.start_xy_m);
        let mut s = self.wanted.clone();
        s.start_xy_m = here;
        if let Err(e) = crate::params::validate_scenario(&s) {
            out.push(Output::Log(
                Level::Error,
                format!("new mission refused: {}", crate::error_chain::Chain(&e)),
            ));
            return;
        }
        self.wanted = s.clone();
        self.mission_slots = s.slots() as u32;
        self.mission_start_s = None;
        self.current = None;
        self.staged = None;
        self.complete = false;
        self.diag.mission_complete = false;
        self.last_setpoint_slot = 0;
        self.clock_back_logged = None;
        self.final_velocity = None;
        self.diag.flown = Ledger::default();
        self.pending_trigger = None;
        self.next_leg = None;
        let mission = Mission::from_scenario(&s);
        let leg = self.first_leg("service: new mission".into(), true, self.wanted.slot_s);
        let req = self.request(now_s, s, mission, None, 1, leg);
        out.push(Output::SolveRequested(req));
    }
}

pub(super) fn too_many_eavesdroppers(n: usize) -> String {
    format!("{n} positions, more than the limit of {MAX_EAVESDROPPERS} eavesdroppers")
}

pub(super) fn finite(v: &Vector2<f64>) -> bool {
    v.x.is_finite() && v.y.is_finite()
}
