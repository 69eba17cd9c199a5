//! The paper's Algorithm 1 and its two benchmarks.
//!
//! - [`Design::Proposed`]: scheduling (P1.1), power (P1.2.2) and trajectory (P1.3.2) in
//!   turn from the double-circular start (and, with `multi_start`, a 2-lap double circle and
//!   straight flight), the best converged plan kept.
//! - [`Design::Dcf`] ("DCF/wo"): the double-circular trajectory (1 lap per circle, made
//!   kinematically feasible) kept fixed; scheduling and powers optimised.
//! - [`Design::Sf`] ("SF/w"): straight flight q0 -> qF at constant speed; scheduling and
//!   powers optimised.
//!
//! The planner is pure and deterministic: no clock, no I/O, one thread.

mod algorithm;
pub mod bench;
mod causality;
mod context;
mod initial;
mod joint;
mod kinematics;
mod mission;
mod power;
mod repair;
mod schedule;
mod trajectory;

use std::fmt;
use std::str::FromStr;

use thiserror::Error;

pub use algorithm::Blocks;
pub use context::{Iterate, Trajectory};
pub use mission::{Mission, Units};

use crate::conic::ConicError;
use crate::model::{evaluate, validate::validate_with, Evaluation, Plan, Scenario};
use context::Context;

/// Which design to plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Design {
    /// Joint scheduling, power and trajectory (Algorithm 1).
    Proposed,
    /// Double-circular flight, fixed ("DCF/wo").
    Dcf,
    /// Straight flight with optimised resources ("SF/w").
    Sf,
}

impl Design {
    /// Name as used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Design::Proposed => "proposed",
            Design::Dcf => "dcf",
            Design::Sf => "sf",
        }
    }
}

impl fmt::Display for Design {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Design {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "proposed" => Ok(Design::Proposed),
            "dcf" => Ok(Design::Dcf),
            "sf" => Ok(Design::Sf),
            other => Err(format!(
                "unknown design '{other}': expected proposed, dcf or sf"
            )),
        }
    }
}

/// Why no plan could be made.
#[derive(Debug, Error)]
pub enum PlanError {
    /// A subproblem solve failed where no fallback exists.
    #[error("{step}: {source}")]
    Solver {
        step: &'static str,
        #[source]
        source: ConicError,
    },
    /// No start produced a plan that passes validation.
    #[error("no valid plan: {0}")]
    NoValidPlan(String),
}

/// A finished plan with its figures.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanOutcome {
    pub design: Design,
    pub plan: Plan,
    pub evaluation: Evaluation,
    /// Outer iterations of the run that produced the plan.
    pub iterations: u32,
    /// SEE (bit/J) after each outer iteration of that run.
    pub history: Vec<f64>,
    /// Which start the plan came from.
    pub start: String,
}

/// Plans the scenario's own mission (P1).
pub fn plan(s: &Scenario, design: Design) -> Result<PlanOutcome, PlanError> {
    plan_mission(s, &Mission::from_scenario(s), design)
}

/// Plans an explicit mission (a replan from the current state).
pub fn plan_mission(
    s: &Scenario,
    mission: &Mission,
    design: Design,
) -> Result<PlanOutcome, PlanError> {
    plan_mission_warm(s, mission, design, None)
}

/// As [`plan_mission`], starting Algorithm 1 from `warm` (e.g. the rest of the plan being
/// flown) when it fits the mission and passes validation; otherwise from the usual starts.
pub fn plan_mission_warm(
    s: &Scenario,
    mission: &Mission,
    design: Design,
    warm: Option<&Plan>,
) -> Result<PlanOutcome, PlanError> {
    let ctx = Context::new(s, mission.clone());
    let warm_start = warm.filter(|p| {
        design == Design::Proposed
            && p.slots() == mission.slots
            && validate_with(s, p, mission.final_velocity_mps).is_empty()
    });
    let starts = match warm_start {
        Some(p) => vec![(
            "warm (current plan)".to_string(),
            Iterate {
                traj: Trajectory {
                    q: p.position_m.clone(),
                    v: p.velocity_mps.clone(),
                    a: p.acceleration_mps2.clone(),
                },
                ps_w: p.source_power_w.clone(),
                pr_w: p.relay_power_w.clone(),
                lambda: p.receive_fraction.clone(),
            },
        )],
        None => starts(&ctx, design)?,
    };
    let blocks = match design {
        Design::Proposed => Blocks {
            schedule: true,
            power: true,
            trajectory: true,
        },
        Design::Dcf | Design::Sf => Blocks {
            schedule: true,
            power: true,
            trajectory: false,
        },
    };
    let mut best: Option<(algorithm::RunResult, String)> = None;
    let mut errors = Vec::new();
    for (name, start) in starts {
        match algorithm::run(&ctx, start, blocks) {
            Ok(r) if r.see_bits_per_joule.is_finite() => {
                if best
                    .as_ref()
                    .is_none_or(|(b, _)| r.see_bits_per_joule > b.see_bits_per_joule)
                {
                    best = Some((r, name));
                }
            }
            Ok(_) => errors.push(format!("{name}: no valid iterate")),
            Err(e) => errors.push(format!("{name}: {e}")),
        }
    }
    let Some((run, start)) = best else {
        return Err(PlanError::NoValidPlan(errors.join("; ")));
    };
    let plan = run.iterate.to_plan(&ctx);
    let violations = validate_with(s, &plan, mission.final_velocity_mps);
    if !violations.is_empty() {
        return Err(PlanError::NoValidPlan(
            violations
                .iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join("; "),
        ));
    }
    let evaluation = evaluate(s, &plan);
    Ok(PlanOutcome {
        design,
        plan,
        evaluation,
        iterations: run.iterations,
        history: run.history,
        start,
    })
}

/// Initial iterates: trajectory plus uniform powers at the budgets, all slots receiving and
/// forwarding (the first schedule LP picks lambda).
fn starts(ctx: &Context, design: Design) -> Result<Vec<(String, Iterate)>, PlanError> {
    let s = ctx.scenario;
    let n = ctx.n();
    let with_powers = |traj: Trajectory| Iterate {
        traj,
        ps_w: vec![s.source_power_avg_w(); n],
        pr_w: vec![s.relay_power_avg_w(); n],
        lambda: vec![0.5; n],
    };
    let straight = || -> Result<Trajectory, PlanError> {
        let t = initial::straight(ctx);
        let free =
            ctx.mission.start_velocity_mps.is_none() && ctx.mission.final_velocity_mps.is_none();
        if free && t.v[0].norm() <= s.v_max_mps && t.v[0].norm() > 0.0 {
            Ok(t)
        } else {
            initial::project(ctx, &t.q)
        }
    };
    let circle = |laps: u32| -> Result<Option<Trajectory>, PlanError> {
        match initial::double_circular_waypoints(ctx, laps) {
            Some(w) => initial::project(ctx, &w).map(Some),
            None => Ok(None),
        }
    };
    let mut out = Vec::new();
    match design {
        Design::Sf => out.push(("straight".to_string(), with_powers(straight()?))),
        Design::Dcf => {
            let t = match circle(1)? {
                Some(t) => t,
                None => straight()?,
            };
            out.push(("double circle, 1 lap".to_string(), with_powers(t)));
        }
        Design::Proposed => {
            if let Some(t) = circle(1)? {
                out.push(("double circle, 1 lap".to_string(), with_powers(t)));
            }
            if s.multi_start || out.is_empty() {
                if s.multi_start {
                    if let Some(t) = circle(2)? {
                        out.push(("double circle, 2 laps".to_string(), with_powers(t)));
                    }
                }
                out.push(("straight".to_string(), with_powers(straight()?)));
            }
        }
    }
    Ok(out)
}
