//! Unit tests of the parameter module's private helpers.

use nalgebra::Vector2;

use super::assign::suggest;
use super::value::format_double;
use super::*;
use crate::model::Scenario;

#[test]
fn a_parameter_file_with_very_long_lines_is_written() {
    let mut s = Scenario::paper();
    s.frame_id = "f".repeat(70_000);
    let yaml = to_yaml(&s, NODE_NAME);
    let longest = yaml.lines().map(str::len).max().unwrap_or(0);
    assert!(longest > 65_535, "{longest}");
    let back = parse_scenario(&yaml, "written").expect("reads back");
    assert_eq!(back.frame_id.len(), 70_000);
}

#[test]
fn too_many_eavesdroppers_are_refused_with_the_count_and_the_limit() {
    let mut s = Scenario::paper();
    s.eavesdroppers_xy_m = (0..10_000)
        .map(|k| Vector2::new(f64::from(k), -123.456_789))
        .collect();
    let e = crate::error_chain::text(&parse_scenario(&to_yaml(&s, NODE_NAME), "many").unwrap_err());
    assert!(
        e.contains("eavesdroppers_xy_m") && e.contains("10000") && e.contains("at most 64"),
        "{e}"
    );
    assert!(
        e.len() < 300,
        "the message names the count, not the list: {e}"
    );
}

/// Each declared bound is the validator's: its edge is refused, just inside is taken.
#[test]
fn declared_bounds_are_the_validators() {
    for info in PARAMETERS {
        let base = Scenario::paper();
        let set = |v: ParamValue| set_parameter(&mut base.clone(), info.name, &v);
        match bounds(info.name) {
            Bounds::Positive => {
                assert!(set(ParamValue::Double(0.0)).is_err(), "{}", info.name);
                assert!(set(ParamValue::Double(-1.0)).is_err(), "{}", info.name);
            }
            Bounds::AtLeast(min) => {
                assert!(
                    set(ParamValue::Double(min - 1e-9)).is_err(),
                    "{}",
                    info.name
                );
                assert!(set(ParamValue::Double(min)).is_ok(), "{}", info.name);
            }
            Bounds::Integer { min, .. } => {
                assert!(set(ParamValue::Integer(min - 1)).is_err(), "{}", info.name);
                assert!(set(ParamValue::Integer(min)).is_ok(), "{}", info.name);
            }
            Bounds::Range { min, max } => {
                for bad in [
                    min - 1e-6 * min.abs().max(1.0),
                    max + 1e-6 * max.abs().max(1.0),
                ] {
                    let e = set(ParamValue::Double(bad)).expect_err(info.name);
                    assert!(e.to_string().contains(info.name), "{e}");
                }
                for good in [min, max] {
                    // An edge may still break a rule that ties parameters together
                    // (the final point out of reach at the slowest v_max_mps).
                    if let Err(e) = set(ParamValue::Double(good)) {
                        assert!(
                            !e.to_string().contains("must be from"),
                            "{}: {e}",
                            info.name
                        );
                    }
                }
            }
            Bounds::NonEmpty => assert!(set(ParamValue::String(" ".into())).is_err()),
            Bounds::FiniteOrInfinity => {
                assert!(set(ParamValue::Double(f64::INFINITY)).is_ok());
                assert!(set(ParamValue::Double(f64::NAN)).is_err());
            }
            Bounds::Finite => {}
        }
    }
}

#[test]
fn table_get_and_set_agree() {
    let paper = Scenario::paper();
    for p in PARAMETERS {
        let value = get_parameter(&paper, p.name);
        assert!(value.is_some(), "{} has no getter", p.name);
        let mut s = paper.clone();
        if let Some(value) = value {
            assert!(set_parameter(&mut s, p.name, &value).is_ok(), "{}", p.name);
        }
        assert_eq!(s, paper);
    }
}

#[test]
fn doubles_are_written_as_doubles() {
    assert_eq!(format_double(300.0), "300.0");
    assert_eq!(format_double(1e-5), "1.0e-5");
    assert_eq!(format_double(9.26e-4), "0.000926");
    assert_eq!(format_double(1.5e20), "1.5e+20");
    assert_eq!(format_double(-1.0), "-1.0");
    assert_eq!(format_double(f64::INFINITY), ".inf");
}

#[test]
fn suggestions() {
    assert_eq!(suggest("horizon"), Some("horizon_s"));
    assert_eq!(suggest("slot"), Some("slot_s"));
    assert_eq!(suggest("vmax_mps"), Some("v_max_mps"));
    assert_eq!(suggest("completely_different"), None);
}
