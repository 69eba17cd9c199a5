//! The plan report (JSON, CSV, summary), the output directory and the SVG figures.

use std::collections::BTreeSet;
use std::fs;

use nalgebra::Vector2;
use relay_planner::model::{evaluate, validate, Evaluation, Plan, Scenario};
use relay_planner::output::{human_summary, plan_report, write_csv, write_outputs, PlanReport};
use relay_planner::plot::{causality_svg, power_sweep_svg, trajectory_svg, SweepRow};
use serde_json::Value;

/// Slots of the hand-made plan.
const N: usize = 4;

/// `Scenario::paper()` cut to T = 4 s, with the final point where the plan below ends.
fn scenario(final_xy_m: Vector2<f64>) -> Scenario {
    Scenario {
        horizon_s: N as f64,
        final_xy_m,
        ..Scenario::paper()
    }
}

/// A plan with consistent kinematics from the paper's start point: v[0] = (30, 0) m/s and
/// accelerations that differ per slot (so a[n-1] and v[n] are told apart in the report) and
/// return v[N] to v[0]. Powers at the 10 dBm budgets, schedule lambda = 1, 1, 0, 0.
fn plan() -> (Scenario, Plan) {
    let dt = Scenario::paper().slot_s;
    let accel = vec![
        Vector2::new(2.0, 0.0),
        Vector2::new(-2.0, 0.0),
        Vector2::new(0.0, 1.0),
        Vector2::new(0.0, -1.0),
    ];
    let mut q = vec![Scenario::paper().start_xy_m];
    let mut v = vec![Vector2::new(30.0, 0.0)];
    for a in &accel {
        let (qn, vn) = (q[q.len() - 1], v[v.len() - 1]);
        q.push(qn + vn * dt + a * (dt * dt / 2.0));
        v.push(vn + a * dt);
    }
    let s = scenario(q[N]);
    let plan = Plan {
        position_m: q,
        velocity_mps: v,
        acceleration_mps2: accel,
        source_power_w: vec![0.01, 0.01, 0.0, 0.0],
        relay_power_w: vec![0.0, 0.0, 0.01, 0.01],
        receive_fraction: vec![1.0, 1.0, 0.0, 0.0],
        initial_buffer_bits: 0.0,
    };
    (s, plan)
}

fn report_of(s: &Scenario, plan: &Plan) -> (Evaluation, PlanReport) {
    let eval = evaluate(s, plan);
    let violations: Vec<String> = validate(s, plan).iter().map(ToString::to_string).collect();
    let report = plan_report("proposed", s, plan, &eval, 7, 0.25, &violations);
    (eval, report)
}

fn keys(v: &Value) -> BTreeSet<String> {
    v.as_object()
        .expect("a JSON object")
        .keys()
        .cloned()
        .collect()
}

fn set(names: &[&str]) -> BTreeSet<String> {
    names.iter().map(|s| s.to_string()).collect()
}

#[test]
fn report_json_has_exactly_the_required_keys() {
    let (s, plan) = plan();
    let (_, report) = report_of(&s, &plan);
    let json: Value = serde_json::to_value(&report).unwrap();
    assert_eq!(
        keys(&json),
        set(&[
            "design",
            "horizon_s",
            "slot_s",
            "see_bits_per_joule",
            "see_kbits_per_joule",
            "secrecy_bits",
            "energy_j",
            "received_bits",
            "forwarded_bits",
            "initial_buffer_bits",
            "iterations",
            "solve_time_s",
            "violations",
            "start",
            "slots",
            "convergence",
        ])
    );
    assert_eq!(
        keys(&json["start"]),
        set(&["x_m", "y_m", "vx_mps", "vy_mps"])
    );
    let slots = json["slots"].as_array().unwrap();
    assert_eq!(slots.len(), N);
    for row in slots {
        assert_eq!(
            keys(row),
            set(&[
                "slot",
                "t_s",
                "x_m",
                "y_m",
                "vx_mps",
                "vy_mps",
                "ax_mps2",
                "ay_mps2",
                "source_power_w",
                "relay_power_w",
                "receive_fraction",
                "secrecy_bits",
                "received_bits",
                "forwarded_bits",
                "buffer_bits",
                "propulsion_w",
            ])
        );
    }
    assert_eq!(json["design"], "proposed");
    assert_eq!(json["iterations"], 7);
}

#[test]
fn report_rows_follow_the_index_convention() {
    let (s, plan) = plan();
    let (eval, report) = report_of(&s, &plan);
    assert_eq!(report.slots.len(), N);
    assert_eq!(report.horizon_s, 4.0);
    assert_eq!(report.see_bits_per_joule, eval.see_bits_per_joule);
    assert_eq!(report.see_kbits_per_joule, eval.see_bits_per_joule / 1e3);
    assert_eq!(report.energy_j, eval.energy_j);
    assert_eq!(report.secrecy_bits, eval.secrecy_bits);
    assert_eq!(
        (
            report.start.x_m,
            report.start.y_m,
            report.start.vx_mps,
            report.start.vy_mps
        ),
        (
            plan.position_m[0].x,
            plan.position_m[0].y,
            plan.velocity_mps[0].x,
            plan.velocity_mps[0].y
        )
    );
    for (i, row) in report.slots.iter().enumerate() {
        let n = i + 1;
        assert_eq!(row.slot as usize, n);
        assert_eq!(row.t_s, n as f64 * s.slot_s);
        assert_eq!(
            (row.x_m, row.y_m),
            (plan.position_m[n].x, plan.position_m[n].y)
        );
        assert_eq!(
            (row.vx_mps, row.vy_mps),
            (plan.velocity_mps[n].x, plan.velocity_mps[n].y)
        );
        assert_eq!(
            (row.ax_mps2, row.ay_mps2),
            (
                plan.acceleration_mps2[n - 1].x,
                plan.acceleration_mps2[n - 1].y
            )
        );
        assert_eq!(row.source_power_w, plan.source_power_w[n - 1]);
        assert_eq!(row.relay_power_w, plan.relay_power_w[n - 1]);
        assert_eq!(row.receive_fraction, plan.receive_fraction[n - 1]);
        let f = &eval.slots[n - 1];
        assert_eq!(row.secrecy_bits, f.secrecy_bits);
        assert_eq!(row.received_bits, f.received_bits);
        assert_eq!(row.forwarded_bits, f.forwarded_bits);
        assert_eq!(row.buffer_bits, f.buffer_bits);
        assert_eq!(row.propulsion_w, f.propulsion_w);
    }
}

#[test]
fn report_json_round_trips() {
    let (s, plan) = plan();
    let (_, report) = report_of(&s, &plan);
    let text = serde_json::to_string_pretty(&report).unwrap();
    let back: PlanReport = serde_json::from_str(&text).unwrap();
    assert_eq!(back, report);
}

#[test]
fn non_finite_figures_are_written_as_null_and_read_back() {
    // A stalled UAV (zero speed) has infinite propulsion power: JSON null, read back as NaN.
    let (s, mut plan) = plan();
    plan.velocity_mps[0] = Vector2::zeros();
    let (_, report) = report_of(&s, &plan);
    assert!(report.energy_j.is_infinite());
    let json: Value = serde_json::to_value(&report).unwrap();
    assert!(json["energy_j"].is_null());
    let back: PlanReport = serde_json::from_value(json).unwrap();
    assert!(back.energy_j.is_nan());
    assert!(!back.violations.is_empty());
}

#[test]
fn malformed_plan_reports_only_the_complete_slots() {
    let (s, mut plan) = plan();
    plan.relay_power_w.pop();
    let (_, report) = report_of(&s, &plan);
    assert_eq!(report.slots.len(), N - 1);
    assert!(!report.violations.is_empty());
}

#[test]
fn csv_has_a_header_and_one_line_per_slot() {
    let (s, plan) = plan();
    let (_, report) = report_of(&s, &plan);
    let mut buf = Vec::new();
    write_csv(&report, &mut buf).unwrap();
    let text = String::from_utf8(buf).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), N + 1);
    assert_eq!(
        lines[0],
        "slot,t_s,x_m,y_m,vx_mps,vy_mps,ax_mps2,ay_mps2,source_power_w,relay_power_w,\
         receive_fraction,secrecy_bits,received_bits,forwarded_bits,buffer_bits,propulsion_w"
    );
    for (line, row) in lines[1..].iter().zip(&report.slots) {
        let cells: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
        assert_eq!(cells.len(), 16);
        // Full precision: every value reads back exactly.
        assert_eq!(cells[0], f64::from(row.slot));
        assert_eq!(cells[2], row.x_m);
        assert_eq!(cells[6], row.ax_mps2);
        assert_eq!(cells[11], row.secrecy_bits);
        assert_eq!(cells[15], row.propulsion_w);
    }
}

#[test]
fn summary_states_the_headline_figures_and_validity() {
    let (s, plan) = plan();
    let (_, mut report) = report_of(&s, &plan);
    report.violations.clear();
    let text = human_summary(&report);
    assert!(text.contains("proposed"));
    assert!(text.contains(&format!("{:.3} kbit/J", report.see_kbits_per_joule)));
    assert!(text.contains("Mbit") && text.contains("kJ"));
    assert!(text.contains("valid: all (P1) constraints hold"));

    report.violations = vec!["speed: too fast".into(), "budget: too loud".into()];
    let text = human_summary(&report);
    assert!(!text.contains("valid: all"));
    assert!(text.contains("speed: too fast") && text.contains("budget: too loud"));

    // A long list is cut after ten entries and the rest counted.
    report.violations = (1..=25).map(|n| format!("violation {n}")).collect();
    let text = human_summary(&report);
    assert!(text.contains("violation 10\n") && !text.contains("violation 11\n"));
    assert!(text.contains("and 15 more"));
}

fn assert_svg(svg: &str) {
    let head = svg.trim_start();
    assert!(
        head.starts_with("<svg") || head.starts_with("<?xml"),
        "not SVG: {}",
        &svg[..80.min(svg.len())]
    );
    assert!(svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains("<polyline") || svg.contains("<path"));
    assert!(svg.contains("<text"));
}

/// The text of every `<text>` element.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..t.find("</text>")?];
            Some(body.trim().to_owned())
        })
        .collect()
}

#[test]
fn write_outputs_creates_the_five_files_and_no_temporaries() {
    let (s, plan) = plan();
    let (eval, report) = report_of(&s, &plan);
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("out").join("run1");
    write_outputs(&dir, &report, &s, &plan, &eval).unwrap();

    let mut names: Vec<String> = fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "causality.svg",
            "convergence.svg",
            "plan.csv",
            "plan.json",
            "trajectory.svg"
        ]
    );

    let back: PlanReport =
        serde_json::from_str(&fs::read_to_string(dir.join("plan.json")).unwrap()).unwrap();
    assert_eq!(back, report);
    assert_eq!(
        fs::read_to_string(dir.join("plan.csv"))
            .unwrap()
            .lines()
            .count(),
        N + 1
    );

    let trajectory = fs::read_to_string(dir.join("trajectory.svg")).unwrap();
    assert_svg(&trajectory);
    let labels = texts(&trajectory);
    for label in [
        "S",
        "D",
        "E1",
        "start",
        "final",
        "S→R (receive)",
        "R→D (forward)",
    ] {
        assert!(
            labels.iter().any(|t| t == label),
            "missing label {label:?} in {labels:?}"
        );
    }
    assert!(labels
        .iter()
        .any(|t| t.starts_with("UAV trajectory, T = 4 s")));

    let causality = fs::read_to_string(dir.join("causality.svg")).unwrap();
    assert_svg(&causality);

    // A second run over the same directory replaces the files in place.
    write_outputs(&dir, &report, &s, &plan, &eval).unwrap();
    assert_eq!(fs::read_dir(&dir).unwrap().count(), 5);
}

#[test]
fn write_outputs_error_names_the_path() {
    let (s, plan) = plan();
    let (eval, report) = report_of(&s, &plan);
    let tmp = tempfile::tempdir().unwrap();
    // A regular file where the directory should be.
    let blocker = tmp.path().join("taken");
    fs::write(&blocker, b"x").unwrap();
    let err = write_outputs(&blocker, &report, &s, &plan, &eval).unwrap_err();
    assert!(
        err.to_string().contains(&blocker.display().to_string()),
        "{err}"
    );
}

#[test]
fn figures_survive_empty_and_non_finite_plans() {
    let (s, mut plan) = plan();
    plan.position_m[2] = Vector2::new(f64::NAN, 0.0);
    let eval = evaluate(&s, &plan);
    assert_svg(&trajectory_svg(&s, &plan, &eval).unwrap());
    assert_svg(&causality_svg(&s, &plan, &eval).unwrap());

    let empty = Plan {
        position_m: vec![],
        velocity_mps: vec![],
        acceleration_mps2: vec![],
        source_power_w: vec![],
        relay_power_w: vec![],
        receive_fraction: vec![],
        initial_buffer_bits: 0.0,
    };
    let eval = evaluate(&s, &empty);
    assert!(trajectory_svg(&s, &empty, &eval).unwrap().contains("<text"));
    assert!(causality_svg(&s, &empty, &eval).unwrap().contains("<text"));
}

#[test]
fn power_sweep_names_every_series() {
    let rows: Vec<SweepRow> = [0.0, 5.0, 10.0, 15.0]
        .into_iter()
        .map(|p| SweepRow {
            source_power_avg_dbm: p,
            series: vec![
                ("proposed".into(), 10.0 + p),
                ("DCF/wo".into(), 8.0 + p / 2.0),
                ("SF/w".into(), 5.0 + p / 3.0),
            ],
        })
        .collect();
    let svg = power_sweep_svg(&rows, "SEE versus source power").unwrap();
    assert_svg(&svg);
    let labels = texts(&svg);
    for name in ["proposed", "DCF/wo", "SF/w", "SEE versus source power"] {
        assert!(
            labels.iter().any(|t| t == name),
            "missing {name:?} in {labels:?}"
        );
    }
    assert!(power_sweep_svg(&[], "empty").unwrap().contains("<text"));
}

#[test]
fn convergence_figure_names_every_run_and_both_axes() {
    use relay_planner::output::ConvergencePoint;
    use relay_planner::plot::convergence_svg;
    let mut points = Vec::new();
    for (run, n) in [("double circle (5 s slots)", 60), ("fine", 300)] {
        for i in 0..5u32 {
            points.push(ConvergencePoint {
                run: run.to_string(),
                slots: n,
                iteration: i,
                see_bits_per_joule: 1e4 + 1e3 * f64::from(i),
                elapsed_s: 0.1 * f64::from(i),
            });
        }
    }
    // An initial point far below zero and a non-finite one must not break the figure.
    points[0].see_bits_per_joule = -5e3;
    points[1].see_bits_per_joule = f64::NAN;
    let svg = convergence_svg(&points, "Convergence").unwrap();
    assert_svg(&svg);
    let labels = texts(&svg);
    for name in [
        "double circle (5 s slots)",
        "fine",
        "outer iteration",
        "elapsed (s)",
        "Convergence",
    ] {
        assert!(
            labels.iter().any(|t| t == name),
            "missing {name:?} in {labels:?}"
        );
    }
    assert!(convergence_svg(&[], "empty").unwrap().contains("<text"));
}

#[test]
fn output_folders_are_checked_before_the_work() {
    let dir = tempfile::tempdir().unwrap();
    let fresh = dir.path().join("a").join("b");
    relay_planner::output::check_writable_dir(&fresh).expect("created and writable");
    assert!(fresh.is_dir());
    assert_eq!(
        std::fs::read_dir(&fresh).unwrap().count(),
        0,
        "the probe is removed"
    );
    // A folder under a file cannot be made.
    let file = dir.path().join("file");
    std::fs::write(&file, b"x").unwrap();
    assert!(relay_planner::output::check_writable_dir(&file.join("sub")).is_err());
    // A file needs its folder, and is not a folder itself.
    assert!(relay_planner::output::check_writable_file(&dir.path().join("x.json")).is_ok());
    assert!(relay_planner::output::check_writable_file(&dir.path().join("no/x.json")).is_err());
    assert!(relay_planner::output::check_writable_file(dir.path()).is_err());
}

/// A set of output files is written as one: if one cannot be written, none of the set is
/// replaced and no temporary file is left; otherwise all are.
#[test]
fn an_output_set_is_replaced_whole_or_not_at_all() {
    use relay_planner::output::write_set;
    let dir = tempfile::tempdir().unwrap();
    let (a, b, c) = (
        dir.path().join("a.json"),
        dir.path().join("b.csv"),
        dir.path().join("c.svg"),
    );
    for p in [&a, &b, &c] {
        fs::write(p, "old").unwrap();
    }
    // The third file's temporary name is taken by a folder: its write fails.
    fs::create_dir(dir.path().join("c.svg.tmp")).unwrap();
    let set = [
        (a.clone(), b"new".as_slice()),
        (b.clone(), b"new".as_slice()),
        (c.clone(), b"new".as_slice()),
    ];
    let (failed, _) = write_set(&set).expect_err("the third cannot be written");
    assert_eq!(failed, c);
    for p in [&a, &b, &c] {
        assert_eq!(fs::read_to_string(p).unwrap(), "old", "{}", p.display());
    }
    assert!(!dir.path().join("a.json.tmp").exists() && !dir.path().join("b.csv.tmp").exists());
    fs::remove_dir(dir.path().join("c.svg.tmp")).unwrap();
    write_set(&set).unwrap();
    for p in [&a, &b, &c] {
        assert_eq!(fs::read_to_string(p).unwrap(), "new");
    }
    let left: Vec<_> = fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(left.len(), 3, "no temporary file left");
}
