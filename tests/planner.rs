//! Algorithm 1 and the benchmarks on the paper's scenario and on harder geometry.

use nalgebra::Vector2;
use relay_planner::model::validate::validate;
use relay_planner::model::{evaluate, Scenario};
use relay_planner::output::ConvergencePoint;
use relay_planner::planner::{plan, Design, Silent};

/// A short mission (60 slots, 1.2 km apart) that plans in a few seconds.
fn short() -> Scenario {
    let mut s = Scenario::paper();
    s.horizon_s = 60.0;
    s.start_xy_m = Vector2::new(-600.0, -200.0);
    s.final_xy_m = Vector2::new(600.0, -200.0);
    s.source_xy_m = Vector2::new(-500.0, 0.0);
    s.destination_xy_m = Vector2::new(500.0, 0.0);
    s.eavesdroppers_xy_m = vec![Vector2::new(200.0, -200.0)];
    s
}

/// A fine run's rank in a plan's history: its SEE after the ranked iteration, or at its end
/// if sooner (an outranked fine run may go on past it for as long as the threads' timing
/// lets it). `None` if `run` has no point on the grid of `slots`.
fn fine_rank(history: &[ConvergencePoint], run: &str, slots: usize) -> Option<f64> {
    let ranked_after = relay_planner::planner::RANKED_AFTER_ITERATIONS;
    history
        .iter()
        .rfind(|p| p.run == run && p.slots == slots && p.iteration <= ranked_after)
        .map(|p| p.see_bits_per_joule)
}

fn assert_valid_and_finite(s: &Scenario, design: Design) -> f64 {
    let out = plan(s, design).unwrap_or_else(|e| panic!("{design}: {e}"));
    let v = validate(s, &out.plan);
    assert!(v.is_empty(), "{design}: {v:?}");
    let e = evaluate(s, &out.plan);
    assert!(
        e.see_bits_per_joule.is_finite() && e.energy_j.is_finite() && e.secrecy_bits.is_finite()
    );
    assert_eq!(e, out.evaluation);
    e.see_bits_per_joule
}

#[test]
fn paper_t100_beats_the_paper_and_keeps_its_ordering() {
    let mut s = Scenario::paper();
    s.horizon_s = 100.0;
    let proposed = assert_valid_and_finite(&s, Design::Proposed);
    let dcf = assert_valid_and_finite(&s, Design::Dcf);
    let sf = assert_valid_and_finite(&s, Design::Sf);
    assert!(
        proposed >= 12.27e3,
        "proposed {proposed} bit/J below the paper's 12.27 kbit/J"
    );
    assert!(
        proposed > dcf && dcf > sf,
        "ordering: {proposed} > {dcf} > {sf}"
    );
}

#[test]
fn see_is_monotone_over_outer_iterations_and_the_schedule_is_on_the_subslot_grid() {
    let s = short();
    let out = plan(&s, Design::Proposed).expect("plans");
    assert!(out.iterations >= 2);
    for w in out.history.windows(2) {
        assert!(w[1] >= w[0], "SEE dropped: {:?}", out.history);
    }
    let eta = s.subslots as f64;
    for &l in &out.plan.receive_fraction {
        assert!(
            ((l * eta).round() - l * eta).abs() < 1e-9,
            "lambda {l} not a multiple of 1/{eta}"
        );
    }
    // The trajectory step must pay off against the fixed double circle.
    let dcf = plan(&s, Design::Dcf).expect("plans");
    assert!(out.evaluation.see_bits_per_joule > dcf.evaluation.see_bits_per_joule);
}

#[test]
fn same_inputs_give_the_same_plan() {
    let s = short();
    let a = plan(&s, Design::Proposed).expect("plans");
    let b = plan(&s, Design::Proposed).expect("plans");
    assert_eq!(a.plan, b.plan);
    assert_eq!(a.history, b.history);
}

#[test]
fn two_eavesdroppers_plan_and_validate() {
    let mut s = short();
    s.eavesdroppers_xy_m.push(Vector2::new(450.0, 150.0));
    assert_valid_and_finite(&s, Design::Proposed);
    // The worst case over both eavesdroppers: the same plan facing only the first one
    // delivers at least as many secret bits.
    let out = plan(&s, Design::Proposed).expect("plans");
    let facing_two = evaluate(&s, &out.plan).secrecy_bits;
    let facing_one = evaluate(&short(), &out.plan).secrecy_bits;
    assert!(
        facing_one > facing_two,
        "{facing_one} <= {facing_two}: E2 never counted"
    );
}

#[test]
fn plain_algorithm_1_also_plans_validly() {
    let mut s = short();
    s.joint_step = false;
    s.max_iterations = 15;
    assert_valid_and_finite(&s, Design::Proposed);
}

#[test]
fn degenerate_geometry_gives_valid_finite_plans() {
    let base = short();
    let mut on_source = base.clone();
    on_source.eavesdroppers_xy_m = vec![base.source_xy_m];
    let mut on_destination = base.clone();
    on_destination.eavesdroppers_xy_m = vec![base.destination_xy_m];
    let mut merged = base.clone();
    merged.destination_xy_m = base.source_xy_m;
    for s in [on_source, on_destination, merged] {
        assert_valid_and_finite(&s, Design::Proposed);
        assert_valid_and_finite(&s, Design::Sf);
    }
}

#[test]
fn default_design_at_t100_reaches_algorithm_1s_floor_and_beats_plain_algorithm_1() {
    let mut s = Scenario::paper();
    s.horizon_s = 100.0;
    let default = assert_valid_and_finite(&s, Design::Proposed);
    let mut plain = s.clone();
    plain.joint_step = false;
    let alg1 = assert_valid_and_finite(&plain, Design::Proposed);
    // 13.22 kbit/J: a careful implementation of the paper's Algorithm 1 at T = 100 s.
    assert!(default >= 13.22e3, "default {default} bit/J");
    assert!(
        default >= alg1 * 0.995,
        "default {default} vs algorithm 1 {alg1}"
    );
}

#[test]
fn the_multilevel_plan_is_deterministic_and_reports_every_run() {
    use relay_planner::planner::{plan_mission_observed, Mission};
    use relay_planner::profile::Profile;
    let s = short();
    let m = Mission::from_scenario(&s);
    let p1 = Profile::new();
    let a = plan_mission_observed(&s, &m, Design::Proposed, None, &p1).expect("plans");
    let b = plan(&s, Design::Proposed).expect("plans");
    assert_eq!(a.plan, b.plan, "same inputs, same plan");
    assert_eq!(a.history, b.history);
    let history = p1.history();
    let runs: Vec<&str> = history.iter().map(|p| p.run.as_str()).collect();
    assert!(
        runs.iter().any(|r| r.contains("3 s slots")),
        "a coarse run: {runs:?}"
    );
    // A plan with secrecy from the double circle never tries the second start.
    assert!(a.evaluation.see_bits_per_joule > 0.0);
    assert!(!runs.iter().any(|r| r.contains("towards")), "{runs:?}");
    // Each run's SEE is monotone; the plan is the final point of the fine run ranked best.
    let mut best_rank = f64::NEG_INFINITY;
    let mut best_fine = f64::NEG_INFINITY;
    let distinct: std::collections::BTreeSet<&str> = runs.iter().copied().collect();
    for run in &distinct {
        let points: Vec<_> = history.iter().filter(|p| p.run == **run).collect();
        for w in points.windows(2) {
            assert!(w[1].see_bits_per_joule >= w[0].see_bits_per_joule, "{run}");
            assert!(w[1].elapsed_s >= w[0].elapsed_s);
            assert_eq!(w[1].iteration, w[0].iteration + 1);
        }
        let last = points.last().unwrap();
        if let Some(rank) = fine_rank(&history, run, s.slots()) {
            if rank > best_rank {
                best_rank = rank;
                best_fine = last.see_bits_per_joule;
            }
        }
    }
    // Equal up to `Plan::with_limits_rounded`, which brings speeds over a limit by rounding
    // only back to it.
    let see = a.evaluation.see_bits_per_joule;
    assert!(
        (best_fine - see).abs() <= 1e-9 * see,
        "best fine run {best_fine}, plan {see}"
    );
    let totals = p1.totals();
    let names: Vec<String> = totals
        .iter()
        .map(|(w, _)| relay_planner::profile::work_name(*w))
        .collect();
    for want in [
        "schedule (P1.1)",
        "power (P1.2.2)",
        "joint power-trajectory",
    ] {
        let (_, t) = totals
            .iter()
            .find(|(w, _)| relay_planner::profile::work_name(*w) == want)
            .unwrap_or_else(|| panic!("no {want} in {names:?}"));
        assert!(t.count > 0 && t.ipm_iterations > 0 && t.solve_s <= t.wall_s);
    }
}

#[test]
fn one_two_or_four_threads_give_the_same_plan() {
    // Two threads even on a one-CPU machine: the climbs and their fine runs then interleave
    // as the scheduler has it, and the ranking must not care.
    let mut s = Scenario::paper();
    s.horizon_s = 100.0;
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a pool")
            .install(|| plan(&s, Design::Proposed))
            .expect("plans")
    };
    let (pooled, single) = (on(2), on(1));
    assert_eq!(pooled.plan, single.plan);
    assert_eq!(pooled.evaluation, single.evaluation);
    assert_eq!(pooled.start, single.start);
    // A core for every climb: none pauses at its rank (module `cores`), the same plan.
    let wide = on(4);
    assert_eq!(wide.plan, single.plan);
    assert_eq!(wide.equivalent_iterations, single.equivalent_iterations);
    // On one thread every climb is ranked before any fine run goes on past its rank (each
    // pauses there while a climb is yet to begin), so the best climb's fine run is never
    // stopped, and the same plan on two says it was not stopped there either. The work
    // does not depend on the threads either (an outranked fine run counts up to its rank).
    assert_eq!(pooled.equivalent_iterations, single.equivalent_iterations);
}

#[test]
fn a_coarse_run_climbs_with_the_papers_step_first_then_the_joint_step() {
    use relay_planner::planner::{plan_mission_observed, Mission};
    use relay_planner::profile::Profile;
    // T = 300 s: those runs' climbs go on past their paper steps (shorter ones can converge
    // within them).
    let s = Scenario::paper();
    let profile = Profile::new();
    plan_mission_observed(
        &s,
        &Mission::from_scenario(&s),
        Design::Proposed,
        None,
        &profile,
    )
    .expect("plans");
    let history = profile.history();
    // Each paper-step-first climb's outer iterations (one per coarse energy).
    let mut paper_first = std::collections::BTreeMap::<&str, u32>::new();
    for p in history.iter().filter(|p| {
        p.run.contains("paper step first")
            && !p.run.starts_with("restart of ")
            && p.slots < s.slots()
    }) {
        let n = paper_first.entry(p.run.as_str()).or_default();
        *n = (*n).max(p.iteration);
    }
    assert_eq!(paper_first.len(), 2, "{paper_first:?}");
    assert!(
        paper_first.keys().any(|r| r.contains("two-point energy")),
        "{paper_first:?}"
    );
    // The default's only trajectory (P1.3.2) solves are those runs' first forty iterations;
    // the rest of their iterations are joint steps.
    let trajectory_solves = profile
        .totals()
        .iter()
        .find(|(w, _)| relay_planner::profile::work_name(*w) == "trajectory (P1.3.2)")
        .map_or(0, |(_, t)| t.count);
    assert_eq!(
        trajectory_solves as u32,
        paper_first.values().map(|&n| n.min(40)).sum::<u32>(),
        "{paper_first:?}"
    );
    assert!(
        paper_first.values().all(|&n| n > 40),
        "the runs went on past their paper steps: {paper_first:?}"
    );
}

#[test]
fn every_climb_is_finished_on_the_mission_grid_and_the_best_ranked_kept() {
    use relay_planner::planner::{plan_mission_capped, plan_mission_observed, Mission};
    use relay_planner::profile::Profile;
    // Each fine run's rank, by name.
    let ranks = |profile: &Profile, slots: usize| -> std::collections::BTreeMap<String, f64> {
        let history = profile.history();
        let fine: std::collections::BTreeSet<&str> = history
            .iter()
            .filter(|p| p.run.starts_with("fine, from "))
            .map(|p| p.run.as_str())
            .collect();
        fine.into_iter()
            .filter_map(|run| Some((run.to_string(), fine_rank(&history, run, slots)?)))
            .collect()
    };
    let best = |ranks: &std::collections::BTreeMap<String, f64>| {
        ranks
            .iter()
            .fold(None::<(&String, f64)>, |b, (r, &v)| match b {
                Some((_, bv)) if bv >= v => b,
                _ => Some((r, v)),
            })
            .map(|(r, _)| r.clone())
    };
    // `multi_start`'s four climbs (the two-point and the fine-energy ones, which score energy
    // nearly and exactly on the coarse grid, among them) are each finished and ranked on the
    // mission's grid.
    let mut s = short();
    s.multi_start = true;
    let m = Mission::from_scenario(&s);
    let profile = Profile::new();
    let out = plan_mission_observed(&s, &m, Design::Proposed, None, &profile).expect("plans");
    let ranked = ranks(&profile, s.slots());
    assert_eq!(ranked.len(), 4, "{ranked:?}");
    assert!(ranked.keys().any(|r| r.contains("fine energy")));
    assert!(ranked.keys().any(|r| r.contains("two-point energy")));
    assert_eq!(best(&ranked), Some(out.start.clone()), "{ranked:?}");
    // The quick plan's finish is only the transfer: the three climbs are carried over and
    // ranked there.
    let s = short();
    let quick = Profile::new();
    let out = plan_mission_capped(&s, &Mission::from_scenario(&s), 3, 0, &quick).expect("plans");
    let ranked = ranks(&quick, s.slots());
    assert_eq!(ranked.len(), 3, "{ranked:?}");
    assert_eq!(best(&ranked), Some(out.start.clone()), "{ranked:?}");
}

#[test]
fn a_converged_coarse_climb_is_restarted_from_its_trajectory_and_the_better_finished() {
    use relay_planner::planner::{plan_mission_capped, plan_mission_observed, Mission};
    use relay_planner::profile::Profile;
    let mut s = Scenario::paper();
    s.horizon_s = 100.0;
    let m = Mission::from_scenario(&s);
    let profile = Profile::new();
    let out = plan_mission_observed(&s, &m, Design::Proposed, None, &profile).expect("plans");
    let history = profile.history();
    let see_at = |run: &str, first: bool| {
        let mut points = history.iter().filter(|p| p.run == run);
        let p = if first {
            points.next()
        } else {
            points.next_back()
        };
        p.unwrap_or_else(|| panic!("no run '{run}'"))
            .see_bits_per_joule
    };
    let restarts: std::collections::BTreeSet<&str> = history
        .iter()
        .filter(|p| p.run.starts_with("restart of "))
        .map(|p| p.run.as_str())
        .collect();
    // One per chain (three without `multi_start`), on the coarse grid, capped at
    // RESTART_ITERATIONS outer iterations.
    let cap = relay_planner::planner::RESTART_ITERATIONS;
    assert_eq!(restarts.len(), 3, "{restarts:?}");
    let mut climbed_past = 0;
    let mut betters = Vec::new();
    for run in &restarts {
        let points: Vec<_> = history.iter().filter(|p| p.run == *run).collect();
        assert!(points.iter().all(|p| p.slots < s.slots()), "{run}");
        assert!(points.iter().all(|p| p.iteration <= cap), "{run}");
        // Every restart still climbs at its cap here (16.41 and 16.20 kbit/J after 8 for the
        // first-velocity climbs): the cap is what ends them.
        assert_eq!(points.iter().map(|p| p.iteration).max(), Some(cap), "{run}");
        let climb = run.trim_start_matches("restart of ");
        // From the climb's trajectory with even powers, not from the climb's start (the
        // double circle) nor from its end.
        let start = see_at(run, true);
        assert!(
            start != see_at(climb, true) && start < see_at(climb, false),
            "{run}"
        );
        // The better of the two is what the chain's climb returns.
        let better = if see_at(run, false) > see_at(climb, false) {
            climbed_past += 1;
            *run
        } else {
            climb
        };
        betters.push(better);
    }
    // Each chain's better climb is finished on the mission's grid, and ranked by its SEE
    // after a few fine iterations; the plan is the fine run of the higher (a stopped fine
    // run may go on a little past its rank).
    let rank = |run: &str| {
        fine_rank(&history, run, s.slots()).unwrap_or_else(|| panic!("no fine run '{run}'"))
    };
    let fine: Vec<String> = betters.iter().map(|b| format!("fine, from {b}")).collect();
    let best = fine
        .iter()
        .max_by(|a, b| rank(a).total_cmp(&rank(b)))
        .expect("three chains");
    assert_eq!(&out.start, best, "{fine:?}");
    // On the paper's scenario a restart climbs past its climb (T = 100 s: 15.54 to 16.41
    // kbit/J on the coarse grid), and the plan is finished from one.
    assert!(climbed_past > 0);
    assert!(out.start.contains("restart of"), "{}", out.start);
    assert!(validate(&s, &out.plan).is_empty());
    // A capped climb (the quick plan's) is carried over as it is, even one that converges
    // under its cap: only the whole climb (the coarse leg's) restarts.
    for cap in [3, s.max_iterations - 1] {
        let quick = Profile::new();
        plan_mission_capped(&s, &m, cap, 0, &quick).expect("plans");
        let history = quick.history();
        assert!(
            history.iter().all(|p| !p.run.contains("restart")),
            "cap {cap}: {history:?}"
        );
    }
    let whole = Profile::new();
    plan_mission_capped(&s, &m, s.max_iterations, 0, &whole).expect("plans");
    assert!(whole
        .history()
        .iter()
        .any(|p| p.run.starts_with("restart of ")));
}

/// Random scenario r01 of `bench/scenarios`: start and final point 1.4-1.9 km south of the
/// ground nodes, three eavesdroppers 0.7-1.0 km south-east of D, nearer the start and final
/// points than D is. No slot of the double circle has a secure rate on either link, and
/// Algorithm 1 from it stays at zero secrecy.
fn far_from_the_ground_nodes() -> Scenario {
    let mut s = Scenario::paper();
    s.horizon_s = 130.0;
    s.source_xy_m = Vector2::new(-361.0, 902.7);
    s.destination_xy_m = Vector2::new(294.4, 905.9);
    s.eavesdroppers_xy_m = vec![
        Vector2::new(789.6, 243.0),
        Vector2::new(566.7, 95.6),
        Vector2::new(553.1, -18.2),
    ];
    s.start_xy_m = Vector2::new(-117.8, -994.9);
    s.final_xy_m = Vector2::new(-838.6, -425.5);
    s.source_power_avg_dbm = 2.9;
    s.relay_power_avg_dbm = 0.3;
    s
}

#[test]
fn a_plan_with_no_secrecy_from_the_double_circle_flies_over_the_ground_nodes() {
    use relay_planner::planner::{plan_mission_capped, plan_mission_observed, Mission};
    use relay_planner::profile::Profile;
    let s = far_from_the_ground_nodes();
    let m = Mission::from_scenario(&s);
    let profile = Profile::new();
    let out = plan_mission_observed(&s, &m, Design::Proposed, None, &profile).expect("plans");
    let history = profile.history();
    let from_circle: Vec<_> = history
        .iter()
        .filter(|p| p.run.contains("double circle"))
        .collect();
    assert!(!from_circle.is_empty(), "the double circle is tried first");
    assert!(
        from_circle.iter().all(|p| p.see_bits_per_joule <= 0.0),
        "the double circle gives no secrecy here"
    );
    assert!(
        out.start.contains("towards source and destination"),
        "{}",
        out.start
    );
    let see = out.evaluation.see_bits_per_joule;
    assert!(see > 5e3, "default design {see} bit/J");
    // Plain Algorithm 1 tries the same second start; DCF/wo keeps its fixed trajectory.
    let mut plain = s.clone();
    plain.joint_step = false;
    let alg1 = plan(&plain, Design::Proposed).expect("plain Algorithm 1 plans");
    assert!(
        alg1.start.contains("towards source and destination"),
        "{}",
        alg1.start
    );
    assert!(alg1.evaluation.see_bits_per_joule > 5e3);
    assert!(see >= 0.995 * alg1.evaluation.see_bits_per_joule);
    let dcf = plan(&s, Design::Dcf).expect("DCF plans");
    assert_eq!(dcf.evaluation.see_bits_per_joule, 0.0);
    // The anytime quick plan (three coarse iterations, carried over) tries it too.
    let quick = plan_mission_capped(&s, &m, 3, 0, &Silent).expect("quick plan");
    assert!(quick.evaluation.see_bits_per_joule > 0.0);
    assert!(quick.start.contains("towards source and destination"));
    // A warm replan keeps to the plan it starts from, even one with no secrecy: the second
    // start is a cold plan's, seconds long, not a replan's.
    let warm = relay_planner::planner::plan_mission_warm(&s, &m, Design::Proposed, Some(&dcf.plan))
        .expect("warm replan");
    assert_eq!(warm.start, "warm (current plan)");
}

#[test]
fn a_warm_replan_also_climbs_on_the_coarse_grid_and_the_better_is_kept() {
    use relay_planner::planner::plan_mission_observed;
    use relay_planner::profile::Profile;
    // `bench`'s replan: T = 300 s, the eavesdropper moved 100 m, the remaining 290 slots (58
    // coarse slots of 5 s) replanned from slot 10 of the plan being flown, capped at 5.
    let s = Scenario::paper();
    let first = plan(&s, Design::Proposed).expect("plans");
    let (mut moved, mission, rest) = relay_planner::bench::replan_after_move(&s, &first, 10, 100.0);
    let cold = plan_mission_observed(&moved, &mission, Design::Proposed, None, &Silent)
        .expect("cold plan");
    moved.max_iterations = s.replan_max_iterations;
    assert_eq!(moved.max_iterations, 5);
    let profile = Profile::new();
    let warm = plan_mission_observed(&moved, &mission, Design::Proposed, Some(&rest), &profile)
        .expect("warm replan");
    let history = profile.history();
    let last_of = |run: &str| {
        history
            .iter()
            .rfind(|p| p.run == run)
            .map(|p| (p.iteration, p.slots, p.see_bits_per_joule))
            .unwrap_or_else(|| panic!("no run '{run}'"))
    };
    let (plain_it, plain_slots, plain) = last_of("warm (current plan)");
    let (coarse_it, coarse_slots, _) = last_of("warm (current plan) (5 s slots)");
    let via_coarse = "fine, from warm (current plan) (5 s slots)";
    let (fine_it, fine_slots, fine) = last_of(via_coarse);
    assert!(
        plain_it <= 5 && plain_slots == 290,
        "{plain_it} on {plain_slots}"
    );
    assert!(
        coarse_it <= 10 && coarse_slots == 58,
        "{coarse_it} on {coarse_slots}"
    );
    // 10 coarse iterations count 10 * 58 / 290 = 2, so 3 are left of the cap.
    assert!(
        fine_it <= 3 && fine_slots == 290,
        "{fine_it} on {fine_slots}"
    );
    assert!(
        warm.equivalent_iterations <= 5.0 + 1e-9,
        "{}",
        warm.equivalent_iterations
    );
    // The better of the two is the plan (up to the rounding of speeds to their limits), here
    // the one through the coarse grid; the warm run stalls near the plan it starts from.
    let see = warm.evaluation.see_bits_per_joule;
    assert!(
        (see - plain.max(fine)).abs() <= 1e-9 * see,
        "{see} against {plain}, {fine}"
    );
    assert_eq!(warm.start, via_coarse);
    assert!(fine > plain, "{fine} against {plain}");
    // Item 3 of the planner's targets: within 0.5 % of a cold plan of the remaining slots.
    let cold_see = cold.evaluation.see_bits_per_joule;
    assert!(see >= 0.995 * cold_see, "warm {see}, cold {cold_see}");
    // What the engine judges a leg's gain against: the plan it started from.
    assert_eq!(
        warm.start_see_bits_per_joule,
        evaluate(&moved, &rest).see_bits_per_joule
    );
    assert!(see >= warm.start_see_bits_per_joule);
    let again = plan_mission_observed(&moved, &mission, Design::Proposed, Some(&rest), &Silent)
        .expect("warm replan");
    assert_eq!(again.plan, warm.plan, "same inputs, same plan");
}
