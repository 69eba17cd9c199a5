//! Errors a caller can match on, each cause printed once (`relay_planner::error_chain`): a
//! real solver failure, a parameter error and a state-file error, as the command line, the
//! engine's log and the node's start-up print them.

use std::error::Error;
use std::path::PathBuf;
use std::process::Command;

use relay_planner::cli::CliError;
use relay_planner::conic::ConicError;
use relay_planner::engine::state::{MissionState, NotAState, StateError};
use relay_planner::engine::{self, Engine, EngineConfig, Input, Output, SolveError};
use relay_planner::error_chain::{repeated_causes, text};
use relay_planner::model::Scenario;
use relay_planner::params::{load_scenario, ParamsError};
use relay_planner::planner::{plan, Design, PlanError};
use relay_planner::ros::{NodeError, StateFileError};

/// No layer's own words hold its cause's text, and each layer's words appear once in the
/// printed chain.
fn assert_each_cause_once(e: &dyn Error) {
    let printed = text(e);
    assert!(repeated_causes(e).is_empty(), "{:?}", repeated_causes(e));
    let mut layer = Some(e);
    while let Some(l) = layer {
        let own = l.to_string();
        assert_eq!(printed.matches(&own).count(), 1, "{own:?} in {printed:?}");
        layer = l.source();
    }
}

/// `needle` appears exactly once in `haystack`.
fn once(haystack: &str, needle: &str) {
    assert_eq!(
        haystack.matches(needle).count(),
        1,
        "{needle:?} in {haystack:?}"
    );
}

/// A final point no flight at v_max_mps reaches in time: the planner's own solve fails
/// (nothing validates the scenario first, as a parameter file would be).
fn unreachable() -> Scenario {
    let mut s = Scenario::paper();
    s.horizon_s = 10.0;
    s.final_xy_m.x += 5000.0;
    s
}

const INFEASIBLE: &str = "problem is primal infeasible";

#[test]
fn a_solver_failure_is_printed_once_by_the_command_line_and_the_engine() {
    let s = unreachable();
    let source = plan(&s, Design::Proposed).unwrap_err();
    assert!(
        matches!(
            &source,
            PlanError::Solver {
                step: "initial trajectory",
                source: ConicError::Infeasible(_)
            }
        ),
        "{source:?}"
    );
    // As `relay_planner plan` reports it.
    let cli = CliError::Plan {
        design: Design::Proposed,
        horizon_s: s.horizon_s,
        source,
    };
    assert_each_cause_once(&cli);
    let printed = text(&cli);
    assert!(printed.starts_with("planning proposed for T = 10 s: initial trajectory: "));
    once(&printed, INFEASIBLE);

    // Through the engine: the solve's error, its log line and its status.
    let mut e = Engine::new(s, EngineConfig::default());
    let out = e.start(0.0);
    let Some(Output::SolveRequested(req)) =
        out.iter().find(|o| matches!(o, Output::SolveRequested(_)))
    else {
        panic!("no solve asked for: {out:?}")
    };
    let result = engine::solve(req);
    let Err(err) = &result else {
        panic!("planned the unreachable")
    };
    assert!(matches!(err, SolveError::Plan(_)), "{err:?}");
    assert_each_cause_once(err);
    let out = e.handle(
        0.1,
        Input::SolveFinished {
            id: req.id,
            result,
            solve_time_s: 0.1,
        },
    );
    let logged: Vec<&String> = out
        .iter()
        .filter_map(|o| match o {
            Output::Log(_, m) if m.contains("failed") => Some(m),
            _ => None,
        })
        .collect();
    assert_eq!(logged.len(), 1, "{out:?}");
    once(logged[0], INFEASIBLE);
    once(&e.diagnostics().solver_status, INFEASIBLE);
}

fn write(dir: &tempfile::TempDir, name: &str, text: &str) -> PathBuf {
    let path = dir.path().join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_parameter_error_names_its_file_and_parameter_once() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(
        &dir,
        "bad.yaml",
        "relay_planner:\n  ros__parameters:\n    slot_s: -1.0\n",
    );
    let e = load_scenario(&file).unwrap_err();
    let ParamsError::InFile { error, .. } = &e else {
        panic!("{e:?}")
    };
    let ParamsError::OutOfRange { name, value, .. } = &**error else {
        panic!("{error:?}")
    };
    assert_eq!((name.as_str(), *value), ("slot_s", -1.0));
    assert_each_cause_once(&e);
    let printed = text(&e);
    assert_eq!(
        printed,
        format!(
            "{}: parameter 'slot_s' = -1.0: must be from 0.01 to 60.0",
            file.display()
        )
    );
    // A file that is no YAML: the parser's words follow once.
    let broken = write(&dir, "broken.yaml", "relay_planner: [1.0, 2.0\n");
    let e = load_scenario(&broken).unwrap_err();
    assert!(matches!(e, ParamsError::Yaml { .. }), "{e:?}");
    assert_each_cause_once(&e);

    // The binary prints the same, once, on one line.
    let o = Command::new(env!("CARGO_BIN_EXE_relay_planner"))
        .args(["plan", "--params"])
        .arg(&file)
        .output()
        .unwrap();
    assert!(!o.status.success());
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(stderr.trim_end(), format!("error: {printed}"));
}

#[test]
fn a_state_file_error_names_the_file_and_its_cause_once() {
    let err = MissionState::from_json("not json").unwrap_err();
    assert!(
        matches!(err, StateError::NotAState(NotAState::Json(_))),
        "{err:?}"
    );
    let node = NodeError::StateFile {
        path: "/tmp/state.json".into(),
        source: StateFileError::State(err),
    };
    assert_each_cause_once(&node);
    // A saved mission whose scenario breaks a rule: the parameter's words follow once.
    let corpus = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fuzz/corpus/state/mission.json"
    );
    let mut state = MissionState::from_json(&std::fs::read_to_string(corpus).unwrap()).unwrap();
    let s = state.scenario.clone();
    state.scenario.c2 = -1.0;
    let err = Engine::resume(&s, state, "/relay_planner", 6.0).unwrap_err();
    assert!(
        matches!(&err, StateError::Scenario(ParamsError::Invalid { name, .. }) if name == "c2"),
        "{err:?}"
    );
    assert_each_cause_once(&err);
    once(&text(&err), "parameter 'c2' = -1.0");

    // The node refuses a state file that is no state before it joins the graph.
    let dir = tempfile::tempdir().unwrap();
    let state = write(&dir, "state.json", "not json");
    let o = Command::new(env!("CARGO_BIN_EXE_relay_planner"))
        .args(["--ros-args", "-p"])
        .arg(format!("state_file:={}", state.display()))
        .env("ROS_DOMAIN_ID", "0")
        .output()
        .unwrap();
    assert!(!o.status.success());
    let stderr = String::from_utf8_lossy(&o.stderr);
    let line = stderr.trim_end();
    assert!(
        line.starts_with(&format!(
            "error: state file {}: not a relay_planner mission state: ",
            state.display()
        )),
        "{line}"
    );
    once(line, "not a relay_planner mission state");
    once(line, "expected");
}

/// A bag's errors follow the rule too: an unreadable MCAP file, and a message that does not
/// decode, each with its cause once.
#[test]
fn a_bag_error_names_its_file_and_its_cause_once() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(&dir, "noise.mcap", "not an MCAP file at all");
    let e = relay_planner::bag::open(&file).expect_err("noise is no MCAP file");
    assert!(
        matches!(e, relay_planner::bag::BagError::Mcap { .. }),
        "{e:?}"
    );
    assert_each_cause_once(&e);
    let t = text(&e);
    once(&t, "noise.mcap");
    assert!(t.contains("not a readable MCAP file: "), "{t}");
    // A PointStamped cut short, replayed: BagError::Decode with the message's CDR error.
    let bag = dir.path().join("cut");
    let o = Command::new(env!("CARGO_BIN_EXE_relay_planner"))
        .args([
            "make-bag",
            "--scenario",
            "static",
            "--duration-s",
            "1",
            "--storage",
            "sqlite3",
        ])
        .arg(&bag)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let db = std::fs::read_dir(&bag)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.extension().is_some_and(|x| x == "db3"))
        .unwrap();
    let c = rusqlite::Connection::open(&db).unwrap();
    c.execute(
        "UPDATE messages SET data = substr(data, 1, 10) WHERE id = (SELECT MIN(m.id) FROM \
         messages m JOIN topics t ON m.topic_id = t.id WHERE t.name = '/relay/source')",
        [],
    )
    .unwrap();
    drop(c);
    let opts = relay_planner::bag::ReplayOptions {
        input: bag,
        output: dir.path().join("out"),
        scenario: Scenario::paper(),
        remaps: Vec::new(),
        dump_json: None,
        verbose: false,
    };
    let e = relay_planner::bag::replay(&opts).expect_err("a message cut short");
    assert!(
        matches!(e, relay_planner::bag::BagError::Decode { .. }),
        "{e:?}"
    );
    assert_each_cause_once(&e);
    once(&text(&e), "/relay/source");
}
