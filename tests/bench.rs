//! The benchmark's random scenarios load, validate and span what they claim.

use std::path::Path;

use relay_planner::bench::{scenario_files, BenchError};
use relay_planner::params::load_scenario;

#[test]
fn the_seventy_random_scenarios_load_and_span_their_ranges() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("bench/scenarios");
    let files = scenario_files(&dir).expect("scenario folder");
    assert_eq!(files.len(), 70);
    let mut horizons = Vec::new();
    for f in &files {
        let s = load_scenario(f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        let k = s.eavesdroppers_xy_m.len();
        assert!((1..=3).contains(&k), "{}: {k} eavesdroppers", f.display());
        assert!((60.0..=400.0).contains(&s.horizon_s));
        for p in [s.source_power_avg_dbm, s.relay_power_avg_dbm] {
            assert!((0.0..=30.0).contains(&p), "{}: {p} dBm", f.display());
        }
        for e in &s.eavesdroppers_xy_m {
            assert!((e - s.source_xy_m).norm() >= 150.0);
            assert!((e - s.destination_xy_m).norm() >= 150.0);
        }
        assert!((s.final_xy_m - s.start_xy_m).norm() <= 20.0 * s.horizon_s);
        horizons.push(s.horizon_s);
    }
    horizons.sort_by(f64::total_cmp);
    let (first, last) = (horizons[0], horizons[horizons.len() - 1]);
    assert!(first <= 70.0 && last >= 390.0, "{horizons:?}");
}

#[test]
fn an_empty_scenario_folder_is_refused_by_name() {
    let tmp = tempfile::tempdir().unwrap();
    match scenario_files(tmp.path()) {
        Err(e @ BenchError::Empty { .. }) => {
            assert!(e.to_string().contains(&tmp.path().display().to_string()))
        }
        other => panic!("{other:?}"),
    }
}
