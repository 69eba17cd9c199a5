//! `/clock` with `use_sim_time`: which times a mission can start at.

use thiserror::Error;

/// A `/clock` time refused (the clock stays where it was).
#[derive(Debug, Clone, PartialEq, Error)]
#[error(
    "/clock rejected: {t_s} s is outside 0 to {latest_s} s (a mission of horizon_s = \
     {horizon_s} s must end before builtin_interfaces/Time's last second, {} s)",
    crate::model::limits::MAX_TIME_S
)]
pub struct ClockError {
    pub t_s: f64,
    /// The latest time a mission of `horizon_s` can start at.
    pub latest_s: f64,
    pub horizon_s: f64,
}

/// A `/clock` time, s, if a mission started at it can still stamp its last slot
/// (`limits::MAX_TIME_S`).
pub(super) fn clock_in_range(t_s: f64, horizon_s: f64) -> Result<f64, ClockError> {
    let latest_s = crate::model::limits::MAX_TIME_S - horizon_s;
    if (0.0..=latest_s).contains(&t_s) {
        Ok(t_s)
    } else {
        Err(ClockError {
            t_s,
            latest_s,
            horizon_s,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::clock_in_range;

    #[test]
    fn a_clock_the_mission_could_not_stamp_is_refused_with_the_range() {
        assert_eq!(clock_in_range(1.7e9, 300.0), Ok(1.7e9));
        let e = clock_in_range(f64::from(i32::MAX), 300.0).expect_err("too late");
        assert_eq!(e.latest_s, 2147483347.0);
        let text = e.to_string();
        assert!(
            text.contains("2147483347") && text.contains("horizon_s = 300"),
            "{e}"
        );
        assert!(clock_in_range(-1.0, 300.0).is_err());
        assert!(clock_in_range(f64::NAN, 300.0).is_err());
    }
}
