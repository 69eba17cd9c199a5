//! `/clock` with `use_sim_time`: which times a mission can start at.

/// A `/clock` time, s, if a mission started at it can still stamp its last slot
/// (`limits::MAX_TIME_S`); otherwise the message that refuses it (the clock stays where it was).
pub(super) fn clock_in_range(t_s: f64, horizon_s: f64) -> Result<f64, String> {
    let latest = crate::model::limits::MAX_TIME_S - horizon_s;
    if (0.0..=latest).contains(&t_s) {
        Ok(t_s)
    } else {
        Err(format!(
            "/clock rejected: {t_s} s is outside 0 to {latest} s (a mission of horizon_s = \
             {horizon_s} s must end before builtin_interfaces/Time's last second, {} s)",
            crate::model::limits::MAX_TIME_S
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::clock_in_range;

    #[test]
    fn a_clock_the_mission_could_not_stamp_is_refused_with_the_range() {
        assert_eq!(clock_in_range(1.7e9, 300.0), Ok(1.7e9));
        let e = clock_in_range(f64::from(i32::MAX), 300.0).expect_err("too late");
        assert!(
            e.contains("2147483347") && e.contains("horizon_s = 300"),
            "{e}"
        );
        assert!(clock_in_range(-1.0, 300.0).is_err());
        assert!(clock_in_range(f64::NAN, 300.0).is_err());
    }
}
