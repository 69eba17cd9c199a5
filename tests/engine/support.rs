//! What the engine's tests share: the short scenario (and its anytime form), a driver that
//! runs every requested solve inline, and filters over the engine's outputs.

use nalgebra::Vector2;
use relay_planner::engine::{Engine, EngineConfig, Input, Output};
use relay_planner::model::Scenario;

pub(crate) fn short() -> Scenario {
    let mut s = Scenario::paper();
    s.horizon_s = 40.0;
    s.start_xy_m = Vector2::new(-400.0, -200.0);
    s.final_xy_m = Vector2::new(400.0, -200.0);
    s.source_xy_m = Vector2::new(-300.0, 0.0);
    s.destination_xy_m = Vector2::new(300.0, 0.0);
    s.eavesdroppers_xy_m = vec![Vector2::new(100.0, -200.0)];
    s.max_iterations = 30;
    // As the EngineConfig the replanning tests use (a parameter set reloads it from here).
    s.min_replan_interval_s = 0.0;
    // One plan per trigger: these tests follow single replans; the anytime legs have
    // their own tests below (`anytime()`).
    s.anytime = false;
    s
}

/// Feeds `input`, runs any requested solve inline (finishing at the same time), and
/// returns every output.
pub(crate) fn drive(engine: &mut Engine, now: f64, input: Input) -> Vec<Output> {
    let mut out = engine.handle(now, input);
    let mut i = 0;
    while i < out.len() {
        if let Output::SolveRequested(req) = &out[i] {
            let result = relay_planner::engine::solve(req);
            let more = engine.handle(
                now,
                Input::SolveFinished {
                    id: req.id,
                    result,
                    solve_time_s: 0.5,
                },
            );
            out.extend(more);
        }
        i += 1;
    }
    out
}

pub(crate) fn start(engine: &mut Engine) -> Vec<Output> {
    start_anytime(engine)
}

pub(crate) fn plans(out: &[Output]) -> Vec<&relay_planner::engine::ActivePlan> {
    out.iter()
        .filter_map(|o| {
            if let Output::Plan { plan, .. } = o {
                Some(plan.as_ref())
            } else {
                None
            }
        })
        .collect()
}

pub(crate) fn setpoints(out: &[Output]) -> Vec<&relay_planner::engine::Setpoint> {
    out.iter()
        .filter_map(|o| {
            if let Output::Setpoint(s) = o {
                Some(s)
            } else {
                None
            }
        })
        .collect()
}

/// The log lines among `out`, at any level.
pub(crate) fn log_lines(out: &[Output]) -> Vec<String> {
    out.iter()
        .filter_map(|o| match o {
            Output::Log(_, m) => Some(m.clone()),
            _ => None,
        })
        .collect()
}

/// Runs `req`'s solve inline and reports it finished at `now_s`, as if each of its outer
/// iterations on the mission's grid (at least one) took `per_iteration_s`; returns those
/// iterations and the engine's outputs.
pub(crate) fn finish_at_pace(
    e: &mut Engine,
    req: &relay_planner::engine::SolveRequest,
    now_s: f64,
    per_iteration_s: f64,
) -> (f64, Vec<Output>) {
    let result = relay_planner::engine::solve(req);
    let iters = result
        .as_ref()
        .map(|o| o.equivalent_iterations)
        .expect("plans");
    let out = e.handle(
        now_s,
        Input::SolveFinished {
            id: req.id,
            result,
            solve_time_s: per_iteration_s * iters.max(1.0),
        },
    );
    (iters, out)
}

pub(crate) fn requests(out: &[Output]) -> Vec<&relay_planner::engine::SolveRequest> {
    out.iter()
        .filter_map(|o| match o {
            Output::SolveRequested(r) => Some(r.as_ref()),
            _ => None,
        })
        .collect()
}

pub(crate) fn replanning() -> EngineConfig {
    EngineConfig {
        replan_threshold_m: 10.0,
        min_replan_interval_s: 0.0,
    }
}

/// The short scenario planned anytime, over 60 slots (a coarse grid of 20 fits).
pub(crate) fn anytime() -> Scenario {
    let mut s = short();
    s.horizon_s = 60.0;
    s.anytime = true;
    s
}

/// Starts the engine, running every requested solve inline (the legs that follow too).
pub(crate) fn start_anytime(engine: &mut Engine) -> Vec<Output> {
    let mut out = engine.start(0.0);
    let mut i = 0;
    while i < out.len() {
        if let Output::SolveRequested(req) = &out[i] {
            let result = relay_planner::engine::solve(req);
            out.extend(engine.handle(
                0.0,
                Input::SolveFinished {
                    id: req.id,
                    result,
                    solve_time_s: 0.5,
                },
            ));
        }
        i += 1;
    }
    out
}

/// Ticks once per slot from `from` to `to` s (inclusive), solving inline.
pub(crate) fn fly(e: &mut Engine, from: u32, to: u32) -> Vec<Output> {
    (from..=to)
        .flat_map(|t| drive(e, f64::from(t), Input::Tick))
        .collect()
}
