//! The anytime curve: the SEE of the published plan against the time since its trigger, the
//! engine run as the node runs it (one solve at a time, a tick at every slot boundary), on a
//! simulated mission clock that each solve advances by its measured wall time.

use std::time::Instant;

use nalgebra::Vector2;

use crate::engine::{self, Engine, EngineConfig, Input, Output};
use crate::model::Scenario;

/// One published plan.
#[derive(Debug, Clone, PartialEq)]
pub struct CurvePoint {
    /// The trigger it answers: `startup` or the move.
    pub trigger: String,
    /// Time from the trigger to the plan taking over, s (measured solve times).
    pub since_trigger_s: f64,
    pub plan_id: u32,
    /// Its leg in the sequence (1 = the first plan).
    pub leg: u32,
    pub first_slot: u32,
    /// SEE of the plan over its own slots, bit/J.
    pub plan_see_bits_per_joule: f64,
    /// SEE of the whole mission if this plan flies to the end: the flown slots and the
    /// plan's, bit/J.
    pub mission_see_bits_per_joule: f64,
}

/// Runs `s` from start-up, moves the eavesdroppers to `moved` at `move_at_s` of the mission
/// clock, and returns every plan published until the move's sequence of legs has ended
/// (or the mission has).
pub fn anytime_curve(s: &Scenario, move_at_s: f64, moved: Vec<Vector2<f64>>) -> Vec<CurvePoint> {
    let mut e = Engine::new(s.clone(), EngineConfig::from_scenario(s));
    let mut sim = Sim {
        now_s: 0.0,
        solve: None,
        trigger: ("startup".into(), 0.0),
        points: Vec::new(),
    };
    let outs = e.start(0.0);
    sim.carry(outs);
    let mut moved = Some(moved);
    loop {
        // The next slot boundary, as the engine counts slots (one computed a hair before it
        // ticks nothing, and the tick after it skips a slot).
        let tick = e.next_boundary_s(sim.now_s).unwrap_or(f64::INFINITY);
        let solve = sim.solve.as_ref().map_or(f64::INFINITY, |d| d.0);
        let event = match (e.mission_start_s(), &moved) {
            (Some(start), Some(_)) => start + move_at_s,
            _ => f64::INFINITY,
        };
        let t = tick.min(solve).min(event);
        if !t.is_finite() || e.is_complete() {
            break;
        }
        sim.now_s = t;
        let outs = if t == solve {
            let (_, id, result, secs) = sim.solve.take().expect("a solve in flight");
            e.handle(
                t,
                Input::SolveFinished {
                    id,
                    result,
                    solve_time_s: secs,
                },
            )
        } else if t == event {
            let ps = moved.take().unwrap_or_default();
            let what = e.handle(t, Input::Eavesdroppers(ps));
            sim.trigger = ("eavesdropper moved".into(), t);
            what
        } else {
            e.handle(t, Input::Tick)
        };
        sim.carry(outs);
        if moved.is_none() && !e.refining() {
            break;
        }
    }
    sim.points
}

/// A finished solve waiting for its simulated end time: (end, id, result, wall seconds).
type Done = (
    f64,
    u64,
    Result<Box<crate::planner::PlanOutcome>, crate::engine::SolveError>,
    f64,
);

struct Sim {
    now_s: f64,
    solve: Option<Done>,
    /// The trigger being answered and its time.
    trigger: (String, f64),
    points: Vec<CurvePoint>,
}

impl Sim {
    /// Runs a requested solve now (timed) and records published plans.
    fn carry(&mut self, outs: Vec<Output>) {
        for o in outs {
            match o {
                Output::SolveRequested(req) => {
                    let t0 = Instant::now();
                    let result = engine::solve(&req);
                    let secs = t0.elapsed().as_secs_f64();
                    self.solve = Some((self.now_s + secs, req.id, result, secs));
                }
                Output::Plan { plan, flown, .. } => {
                    let ev = &plan.evaluation;
                    let energy_j = flown.propulsion_j + ev.energy_j;
                    self.points.push(CurvePoint {
                        trigger: self.trigger.0.clone(),
                        since_trigger_s: self.now_s - self.trigger.1,
                        plan_id: plan.plan_id,
                        leg: plan.leg.as_ref().map_or(0, |l| l.number),
                        first_slot: plan.first_slot,
                        plan_see_bits_per_joule: ev.see_bits_per_joule,
                        mission_see_bits_per_joule: (flown.secrecy_bits + ev.secrecy_bits)
                            / energy_j.max(1e-300),
                    });
                }
                _ => {}
            }
        }
    }
}
