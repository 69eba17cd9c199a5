//! ROS 2 parameter files and parameter get/set (`relay_planner::params`).

use std::io::Write;
use std::path::{Path, PathBuf};

use nalgebra::Vector2;
use relay_planner::error_chain::text;
use relay_planner::model::Scenario;
use relay_planner::params::*;

fn paper_yaml() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("config/paper.yaml")
}

/// A parameter file for the `relay_planner` node holding `body` (YAML lines, unindented).
fn node_file(body: &str) -> String {
    let mut out = String::from("relay_planner:\n  ros__parameters:\n");
    for line in body.lines() {
        out.push_str("    ");
        out.push_str(line);
        out.push('\n');
    }
    out
}

fn write_temp(text: &str) -> tempfile::NamedTempFile {
    let mut file = tempfile::Builder::new()
        .suffix(".yaml")
        .tempfile()
        .expect("create temp file");
    file.write_all(text.as_bytes()).expect("write temp file");
    file
}

/// The error message of parsing `body` as the node's parameters; panics if it parses.
fn error_of(body: &str) -> String {
    match parse_scenario(&node_file(body), "test.yaml") {
        Ok(s) => panic!("{body:?} was accepted: {s:?}"),
        Err(e) => text(&e),
    }
}

fn assert_mentions(message: &str, parts: &[&str]) {
    for part in parts {
        assert!(
            message.contains(part),
            "{message:?} does not mention {part:?}"
        );
    }
}

fn two_eavesdroppers_with_caps() -> Scenario {
    let mut s = Scenario::paper();
    s.eavesdroppers_xy_m = vec![Vector2::new(300.0, -300.0), Vector2::new(-120.5, 250.25)];
    s.source_power_peak_dbm = Some(16.0);
    s.relay_power_peak_dbm = Some(-3.5);
    s.tolerance = 1.0e-7;
    s.c1 = 9.26e-4;
    s.bandwidth_hz = 1.5e10;
    s.max_iterations = 7;
    s.multi_start = false;
    s
}

#[test]
fn paper_yaml_is_the_paper_scenario() {
    let loaded = load_scenario(&paper_yaml()).expect("config/paper.yaml loads");
    assert_eq!(loaded, Scenario::paper());
}

#[test]
fn paper_yaml_lists_every_parameter() {
    let text = std::fs::read_to_string(paper_yaml()).expect("read config/paper.yaml");
    for p in PARAMETERS {
        assert!(
            text.contains(&format!("\n    {}: ", p.name)),
            "config/paper.yaml lacks {}",
            p.name
        );
    }
}

#[test]
fn paper_scenario_is_valid() {
    validate_scenario(&Scenario::paper()).expect("paper scenario is valid");
}

#[test]
fn table_matches_scenario_fields() {
    let names: Vec<&str> = PARAMETERS.iter().map(|p| p.name).collect();
    let listed: Vec<&str> = parameters(&Scenario::paper())
        .into_iter()
        .map(|(name, _)| name)
        .collect();
    assert_eq!(names, listed);
    // The serialized field names, in declaration order, are the parameter names.
    let json = serde_json::to_value(Scenario::paper()).expect("serialize");
    let fields = json.as_object().expect("an object");
    assert_eq!(fields.len(), PARAMETERS.len());
    for name in names {
        assert!(fields.contains_key(name), "{name} is no Scenario field");
    }
}

#[test]
fn parameter_kinds() {
    let s = Scenario::paper();
    assert_eq!(
        get_parameter(&s, "horizon_s"),
        Some(ParamValue::Double(300.0))
    );
    assert_eq!(
        get_parameter(&s, "start_xy_m"),
        Some(ParamValue::DoubleArray(vec![-900.0, -200.0]))
    );
    assert_eq!(
        get_parameter(&s, "eavesdroppers_xy_m"),
        Some(ParamValue::DoubleArray(vec![300.0, -300.0]))
    );
    assert_eq!(
        get_parameter(&s, "max_iterations"),
        Some(ParamValue::Integer(200))
    );
    assert_eq!(
        get_parameter(&s, "subslots"),
        Some(ParamValue::Integer(100))
    );
    assert_eq!(
        get_parameter(&s, "multi_start"),
        Some(ParamValue::Bool(false))
    );
    assert_eq!(
        get_parameter(&s, "joint_step"),
        Some(ParamValue::Bool(true))
    );
    // No cap is +inf.
    assert_eq!(
        get_parameter(&s, "source_power_peak_dbm"),
        Some(ParamValue::Double(f64::INFINITY))
    );
    assert_eq!(get_parameter(&s, "use_sim_time"), None);
    assert_eq!(get_parameter(&s, "nope"), None);
}

#[test]
fn to_yaml_round_trips_the_paper_scenario() {
    let paper = Scenario::paper();
    for node in ["relay_planner", "/**", "/ns/relay_planner"] {
        let text = to_yaml(&paper, node);
        let back = parse_scenario(&text, "dump.yaml").expect("dump parses");
        assert_eq!(back, paper, "node {node}:\n{text}");
    }
}

#[test]
fn to_yaml_round_trips_a_modified_scenario() {
    let s = two_eavesdroppers_with_caps();
    validate_scenario(&s).expect("valid");
    let text = to_yaml(&s, "relay_planner");
    let back = parse_scenario(&text, "dump.yaml").expect("dump parses");
    assert_eq!(back, s, "\n{text}");
}

#[test]
fn to_yaml_writes_doubles_as_doubles() {
    let text = to_yaml(&two_eavesdroppers_with_caps(), "relay_planner");
    assert_mentions(
        &text,
        &[
            "relay_planner:\n  ros__parameters:\n",
            "horizon_s: 300.0 ",
            "tolerance: 1.0e-7 ",
            "c1: 0.000926 ",
            "bandwidth_hz: 15000000000.0 ",
            "eavesdroppers_xy_m: [300.0, -300.0, -120.5, 250.25] ",
            "max_iterations: 7 ",
            "multi_start: false ",
            "# s: mission duration T",
        ],
    );
    let paper = to_yaml(&Scenario::paper(), "/**");
    assert_mentions(&paper, &["/**:\n", "source_power_peak_dbm: .inf "]);
}

#[test]
fn non_finite_values_are_rejected() {
    let message = error_of("slot_s: .nan");
    assert_mentions(&message, &["test.yaml", "slot_s", ".nan", "finite"]);
    let message = error_of("altitude_m: .inf");
    assert_mentions(&message, &["altitude_m", ".inf", "finite"]);
    let message = error_of("start_xy_m: [-.inf, 0.0]");
    assert_mentions(&message, &["start_xy_m", "-.inf", "finite"]);
    let message = error_of("source_power_peak_dbm: .nan");
    assert_mentions(&message, &["source_power_peak_dbm", ".nan"]);
    let message = error_of("relay_power_peak_dbm: -.inf");
    assert_mentions(&message, &["relay_power_peak_dbm", "-.inf"]);
}

#[test]
fn negative_slot_is_rejected() {
    let message = error_of("slot_s: -1");
    assert_mentions(
        &message,
        &["test.yaml", "parameter 'slot_s'", "-1", "from 0.01 to 60"],
    );
}

#[test]
fn odd_eavesdropper_list_is_rejected() {
    let message = error_of("eavesdroppers_xy_m: [1.0, 2.0, 3.0]");
    assert_mentions(
        &message,
        &["eavesdroppers_xy_m", "[1.0, 2.0, 3.0]", "3 values", "even"],
    );
    let message = error_of("eavesdroppers_xy_m: []");
    assert_mentions(&message, &["eavesdroppers_xy_m", "[]", "at least one"]);
}

#[test]
fn point_needs_two_coordinates() {
    let message = error_of("source_xy_m: [1.0, 2.0, 3.0]");
    assert_mentions(&message, &["source_xy_m", "[1.0, 2.0, 3.0]", "exactly 2"]);
}

#[test]
fn unreachable_final_point_is_rejected() {
    let message = error_of("horizon_s: 10.0");
    assert_mentions(
        &message,
        &[
            "final_xy_m",
            "[900.0, -200.0]",
            "1800.0 m",
            "start_xy_m",
            "400.0 m",
        ],
    );
}

#[test]
fn horizon_must_be_whole_slots() {
    let message = error_of("horizon_s: 100.5");
    assert_mentions(
        &message,
        &[
            "horizon_s",
            "100.5",
            "whole number of slots",
            "slot_s = 1.0",
        ],
    );
    let message = error_of("horizon_s: 1.0\nfinal_xy_m: [-900.0, -200.0]");
    assert_mentions(&message, &["horizon_s", "1.0", "at least 2"]);
    // 0.1 does not divide 0.3 exactly in binary; the relative tolerance accepts it.
    let s = parse_scenario(
        &node_file("slot_s: 0.1\nhorizon_s: 300.3\nv_max_mps: 40.0"),
        "t.yaml",
    )
    .expect("300.3 / 0.1 is a whole number of slots");
    assert_eq!(s.slots(), 3003);
}

#[test]
fn unknown_key_is_rejected_with_a_suggestion() {
    let message = error_of("horizon: 300.0");
    assert_mentions(
        &message,
        &["test.yaml", "unknown parameter 'horizon'", "horizon_s"],
    );
    let message = error_of("planner:\n  depth: 3");
    assert_mentions(&message, &["unknown parameter 'planner.depth'"]);
}

#[test]
fn wrong_type_is_rejected() {
    let message = error_of("slot_s: fast");
    assert_mentions(&message, &["slot_s", "\"fast\"", "double", "string"]);
    let message = error_of("multi_start: \"maybe\"");
    assert_mentions(
        &message,
        &["multi_start", "\"maybe\"", "bool", "got a string"],
    );
    let message = error_of("multi_start: 1");
    assert_mentions(&message, &["multi_start", "1", "bool", "got an integer"]);
    let message = error_of("max_iterations: 2.5");
    assert_mentions(&message, &["max_iterations", "2.5", "integer"]);
    let message = error_of("subslots: -4");
    assert_mentions(&message, &["subslots", "-4", "at least 1"]);
    let message = error_of("final_xy_m: 3.0");
    assert_mentions(&message, &["final_xy_m", "3.0", "[x, y]"]);
    let message = error_of("final_xy_m: [1.0, true]");
    assert_mentions(&message, &["final_xy_m", "mixes"]);
    let message = error_of("slot_s:");
    assert_mentions(&message, &["slot_s", "no value"]);
}

#[test]
fn yaml_syntax_error_names_the_file() {
    let file = write_temp("relay_planner:\n  ros__parameters:\n    slot_s: [1.0, 2.0\n");
    let message = text(&load_scenario(file.path()).expect_err("syntax error"));
    assert_mentions(
        &message,
        &[&file.path().display().to_string(), "YAML", "line"],
    );
}

#[test]
fn missing_file_names_the_path() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("absent.yaml");
    let error = load_scenario(&path).expect_err("missing file");
    assert!(matches!(error, ParamsError::Io { .. }));
    assert_mentions(&text(&error), &[&path.display().to_string()]);
}

#[test]
fn errors_from_a_file_name_the_file() {
    let file = write_temp(&node_file("slot_s: -1.0"));
    let message = text(&load_scenario(file.path()).expect_err("bad slot"));
    assert_mentions(
        &message,
        &[&file.path().display().to_string(), "slot_s", "-1.0"],
    );
}

#[test]
fn file_without_a_section_for_the_node_is_rejected() {
    let message = text(
        &parse_scenario("other_node:\n  ros__parameters:\n    x: 1\n", "o.yaml")
            .expect_err("no section"),
    );
    assert_mentions(&message, &["o.yaml", "relay_planner", "other_node"]);
    let message = text(&parse_scenario("", "empty.yaml").expect_err("empty"));
    assert_mentions(&message, &["empty.yaml", "relay_planner"]);
    let message = text(
        &parse_scenario("relay_planner:\n  ros__parameters: 3\n", "b.yaml")
            .expect_err("not a mapping"),
    );
    assert_mentions(&message, &["b.yaml", "ros__parameters"]);
}

#[test]
fn use_sim_time_is_accepted() {
    let s = parse_scenario(&node_file("use_sim_time: true"), "t.yaml").expect("accepted");
    assert_eq!(s, Scenario::paper());
    let mut s = Scenario::paper();
    set_parameter(&mut s, "use_sim_time", &ParamValue::Bool(false)).expect("accepted");
    assert_eq!(s, Scenario::paper());
    let message = error_of("use_sim_time: 3.0");
    assert_mentions(&message, &["use_sim_time", "bool"]);
}

#[test]
fn node_section_overrides_wildcard_section() {
    // The node section comes first in the file, yet wins, as in ROS 2.
    let text = "\
relay_planner:
  ros__parameters:
    altitude_m: 150.0
/**:
  ros__parameters:
    altitude_m: 120.0
    v_max_mps: 30.0
other_node:
  ros__parameters:
    altitude_m: 1.0
";
    let s = parse_scenario(text, "t.yaml").expect("parses");
    assert_eq!(s.altitude_m, 150.0);
    assert_eq!(s.v_max_mps, 30.0);
}

#[test]
fn namespaced_node_sections_are_read() {
    for text in [
        "/relay_planner:\n  ros__parameters:\n    altitude_m: 150.0\n",
        "/ns/relay_planner:\n  ros__parameters:\n    altitude_m: 150.0\n",
        "ns:\n  relay_planner:\n    ros__parameters:\n      altitude_m: 150.0\n",
    ] {
        let s = parse_scenario(text, "t.yaml").expect("parses");
        assert_eq!(s.altitude_m, 150.0, "{text}");
    }
    // A node whose name merely ends in the same letters is another node.
    let text = "not_relay_planner:\n  ros__parameters:\n    altitude_m: 150.0\n";
    assert!(parse_scenario(text, "t.yaml").is_err());
}

#[test]
fn ros_bool_spellings_are_bools() {
    let s = parse_scenario(&node_file("multi_start: off"), "t.yaml").expect("parses");
    assert!(!s.multi_start);
}

#[test]
fn integers_are_accepted_for_doubles() {
    let body = "horizon_s: 200\nslot_s: 2\nstart_xy_m: [-900, -200]\neavesdroppers_xy_m: [1, 2, 3.5, 4]\nmax_iterations: 50.0";
    let s = parse_scenario(&node_file(body), "t.yaml").expect("parses");
    assert_eq!(s.horizon_s, 200.0);
    assert_eq!(s.slot_s, 2.0);
    assert_eq!(s.slots(), 100);
    assert_eq!(s.start_xy_m, Vector2::new(-900.0, -200.0));
    assert_eq!(
        s.eavesdroppers_xy_m,
        vec![Vector2::new(1.0, 2.0), Vector2::new(3.5, 4.0)]
    );
    assert_eq!(s.max_iterations, 50);
}

#[test]
fn keys_may_come_in_any_order() {
    // horizon_s = 150.5 breaks the rules with the default slot_s = 1.0; it parses only
    // because the file is validated as a whole after slot_s (a later key) is applied.
    let body = "horizon_s: 150.5\nslot_s: 0.5\nfinal_xy_m: [0.0, 0.0]";
    let s = parse_scenario(&node_file(body), "t.yaml").expect("parses");
    assert_eq!(s.slots(), 301);
}

#[test]
fn peak_powers_load_and_clear() {
    let s = parse_scenario(
        &node_file("source_power_peak_dbm: 16\nrelay_power_peak_dbm: 13.5"),
        "t.yaml",
    )
    .expect("parses");
    assert_eq!(s.source_power_peak_dbm, Some(16.0));
    assert_eq!(s.relay_power_peak_dbm, Some(13.5));
    let cleared = apply_overrides(
        &s,
        &[(
            "source_power_peak_dbm".to_owned(),
            ParamValue::Double(f64::INFINITY),
        )],
    )
    .expect("clears");
    assert_eq!(cleared.source_power_peak_dbm, None);
    assert_eq!(cleared.relay_power_peak_dbm, Some(13.5));
}

#[test]
fn invalid_set_leaves_scenario_unchanged() {
    let mut s = Scenario::paper();
    let cases = [
        ("slot_s", ParamValue::Double(-1.0)),
        ("slot_s", ParamValue::String("1.0".into())),
        ("horizon_s", ParamValue::Double(100.5)),
        ("horizon_s", ParamValue::Double(10.0)),
        ("eavesdroppers_xy_m", ParamValue::DoubleArray(vec![1.0])),
        ("eavesdroppers_xy_m", ParamValue::DoubleArray(vec![])),
        ("subslots", ParamValue::Integer(0)),
        ("max_iterations", ParamValue::Integer(i64::MAX)),
        ("tolerance", ParamValue::Double(f64::NAN)),
        ("horizon", ParamValue::Double(300.0)),
    ];
    for (name, value) in cases {
        let error = set_parameter(&mut s, name, &value).expect_err(name);
        assert!(error.to_string().contains(name), "{error}");
        assert_eq!(
            s,
            Scenario::paper(),
            "{name} = {value} changed the scenario"
        );
    }
    let error = set_parameter(&mut s, "horizon", &ParamValue::Double(1.0)).expect_err("unknown");
    assert!(matches!(
        error,
        ParamsError::Unknown {
            suggestion: Some("horizon_s"),
            ..
        }
    ));
}

#[test]
fn valid_set_changes_scenario() {
    let mut s = Scenario::paper();
    set_parameter(&mut s, "altitude_m", &ParamValue::Integer(120)).expect("valid");
    assert_eq!(s.altitude_m, 120.0);
    set_parameter(
        &mut s,
        "eavesdroppers_xy_m",
        &ParamValue::DoubleArray(vec![1.0, 2.0, 3.0, 4.0]),
    )
    .expect("valid");
    assert_eq!(s.eavesdroppers_xy_m.len(), 2);
    set_parameter(&mut s, "relay_power_peak_dbm", &ParamValue::Double(20.0)).expect("valid");
    assert_eq!(s.relay_power_peak_dbm, Some(20.0));
    set_parameter(&mut s, "multi_start", &ParamValue::Bool(false)).expect("valid");
    assert!(!s.multi_start);
    for (name, value) in parameters(&s) {
        assert_eq!(get_parameter(&s, name), Some(value));
    }
}

#[test]
fn overrides_are_validated_together() {
    let overrides = [
        ("horizon_s".to_owned(), parse_param_value("100.5")),
        ("slot_s".to_owned(), parse_param_value("0.5")),
    ];
    // horizon_s = 100.5 alone is not a whole number of slots of slot_s = 1.0.
    let s = apply_overrides(&Scenario::paper(), &overrides).expect("valid together");
    assert_eq!(s.slots(), 201);
    let bad = [("slot_s".to_owned(), parse_param_value("-2"))];
    let message = text(&apply_overrides(&Scenario::paper(), &bad).expect_err("negative"));
    assert_mentions(&message, &["slot_s", "-2.0", "from 0.01 to 60"]);
}

#[test]
fn parse_param_value_cases() {
    use ParamValue::*;
    assert_eq!(parse_param_value("300"), Integer(300));
    assert_eq!(parse_param_value("-7"), Integer(-7));
    assert_eq!(parse_param_value("300.0"), Double(300.0));
    assert_eq!(parse_param_value("1e-5"), Double(1e-5));
    assert_eq!(parse_param_value(".inf"), Double(f64::INFINITY));
    assert!(matches!(parse_param_value(".nan"), Double(x) if x.is_nan()));
    assert_eq!(parse_param_value("true"), Bool(true));
    assert_eq!(parse_param_value("False"), Bool(false));
    assert_eq!(parse_param_value("yes"), Bool(true));
    assert_eq!(parse_param_value("off"), Bool(false));
    assert_eq!(parse_param_value("[1.0, 2]"), DoubleArray(vec![1.0, 2.0]));
    assert_eq!(parse_param_value("[1, 2]"), IntegerArray(vec![1, 2]));
    assert_eq!(
        parse_param_value("[true, false]"),
        BoolArray(vec![true, false])
    );
    assert_eq!(
        parse_param_value("[a, b]"),
        StringArray(vec!["a".into(), "b".into()])
    );
    assert_eq!(parse_param_value("fast"), String("fast".into()));
    assert_eq!(parse_param_value("'300'"), String("300".into()));
    assert_eq!(parse_param_value("\"yes\""), String("yes".into()));
    assert_eq!(parse_param_value("a: b"), String("a: b".into()));
    assert_eq!(parse_param_value(""), String("".into()));
}

#[test]
fn param_value_display_is_yaml() {
    use ParamValue::*;
    assert_eq!(Double(300.0).to_string(), "300.0");
    assert_eq!(Double(1e-5).to_string(), "1.0e-5");
    assert_eq!(Double(f64::NEG_INFINITY).to_string(), "-.inf");
    assert_eq!(Integer(3).to_string(), "3");
    assert_eq!(DoubleArray(vec![1.0, -2.5]).to_string(), "[1.0, -2.5]");
    assert_eq!(String("a \"b\"".into()).to_string(), r#""a \"b\"""#);
    assert_eq!(BoolArray(vec![true]).to_string(), "[true]");
    for value in [
        Double(0.000926),
        DoubleArray(vec![1.5e20, -3.0]),
        Integer(-4),
    ] {
        assert_eq!(parse_param_value(&value.to_string()), value);
    }
}

/// The operating envelope (`model::limits`): physics outside the model's ranges, positions
/// beyond the coordinate limit and missions of too many slots are refused before any work,
/// naming the parameter, the value and the limit.
#[test]
fn the_envelope_refuses_what_the_model_cannot_describe() {
    for (body, parts) in [
        (
            "slot_s: 1.0e-300",
            &["'slot_s'", "1.0e-300", "from 0.01 to 60"][..],
        ),
        (
            "gravity_mps2: 1.0e-300",
            &["'gravity_mps2'", "from 0.1 to 100"],
        ),
        ("v_max_mps: 1.0e+12", &["'v_max_mps'", "from 1.0 to 300"]),
        (
            "reference_gain_db: 300.0",
            &["'reference_gain_db'", "300", "to 0.0"],
        ),
        (
            "horizon_s: 1.0e+9",
            &["'horizon_s'", "1000000000 slots", "limit of 3600 slots"],
        ),
        (
            "source_xy_m: [1.0e+7, 0.0]",
            &["'source_xy_m'", "10000000.0", "within 1000000.0 m"],
        ),
        (
            "eavesdroppers_xy_m: [0.0, 0.0, 0.0, -2.0e+6]",
            &["'eavesdroppers_xy_m'", "within 1000000.0 m"],
        ),
    ] {
        assert_mentions(&error_of(body), parts);
    }
    // The edges themselves are inside.
    assert!(parse_scenario(&node_file("horizon_s: 3600.0"), "t.yaml").is_ok());
    assert!(parse_scenario(&node_file("gravity_mps2: 0.1"), "t.yaml").is_ok());
}

/// A parameter file larger than any parameter file is refused unread, with its size and
/// the limit (a 35 MB list of numbers took seconds to parse before it was refused).
#[test]
fn an_oversized_parameter_file_is_refused_unread() {
    let mut file = tempfile::NamedTempFile::new().unwrap();
    let mut text = node_file("eavesdroppers_xy_m: [1.0, 2.0]");
    text.push_str(&"# padding\n".repeat(500_000));
    file.write_all(text.as_bytes()).unwrap();
    let e = relay_planner::params::load_scenario(file.path())
        .expect_err("too large")
        .to_string();
    assert_mentions(&e, &["5000", "bytes", "limit of 4194304 bytes"]);
}
