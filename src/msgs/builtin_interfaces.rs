//! `builtin_interfaces`: [`Time`] and [`Duration`], with conversions to and from seconds.
//!
//! Both are `{int32 sec, uint32 nanosec}` with `nanosec` in `[0, 1e9)`: -1.7 s is
//! `{sec: -2, nanosec: 300_000_000}`. The helpers never panic: out-of-range values saturate
//! at the representable extremes (`{i32::MIN, 0}` and `{i32::MAX, 999_999_999}`) and NaN
//! maps to zero.

use serde::{Deserialize, Serialize};

/// Nanoseconds per second.
const NANOS_PER_SEC: i64 = 1_000_000_000;

/// Jazzy's `builtin_interfaces/msg/Time.msg`.
pub const TIME_DEFINITION: &str = r#"# This message communicates ROS Time defined here:
# https://design.ros2.org/articles/clock_and_time.html

# The seconds component, valid over all int32 values.
int32 sec

# The nanoseconds component, valid in the range [0, 1e9), to be added to the seconds component. 
# e.g.
# The time -1.7 seconds is represented as {sec: -2, nanosec: 3e8}
# The time 1.7 seconds is represented as {sec: 1, nanosec: 7e8}
uint32 nanosec
"#;

/// Jazzy's `builtin_interfaces/msg/Duration.msg`.
pub const DURATION_DEFINITION: &str = r#"# Duration defines a period between two time points.
# Messages of this datatype are of ROS Time following this design:
# https://design.ros2.org/articles/clock_and_time.html

# The seconds component, valid over all int32 values.
int32 sec

# The nanoseconds component, valid in the range [0, 1e9), to be added to the seconds component. 
# e.g.
# The duration -1.7 seconds is represented as {sec: -2, nanosec: 3e8}
# The duration 1.7 seconds is represented as {sec: 1, nanosec: 7e8}
uint32 nanosec
"#;

/// `builtin_interfaces/msg/Time`: a point in ROS time (seconds since the clock's epoch).
#[derive(
    Serialize, Deserialize, Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default,
)]
pub struct Time {
    pub sec: i32,
    pub nanosec: u32,
}

/// `builtin_interfaces/msg/Duration`: a signed span of ROS time.
#[derive(
    Serialize, Deserialize, Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default,
)]
pub struct Duration {
    pub sec: i32,
    pub nanosec: u32,
}

/// Largest |seconds| converted exactly; beyond it every result saturates anyway (the whole
/// range of `Time` spans less than 2^32 s), and 5e18 ns still fits an i64.
const MAX_CONVERTED_SECS: f64 = 5.0e9;

/// Seconds to whole nanoseconds, rounded; NaN gives 0, huge values and infinities clamp to
/// +-5e9 s. Whole seconds and the fraction are converted apart, so that an epoch time
/// (~1.7e9 s) keeps nanosecond precision (`secs * 1e9` alone would round to 256 ns).
fn secs_to_nanos(secs: f64) -> i64 {
    if secs.is_nan() {
        return 0;
    }
    let secs = secs.clamp(-MAX_CONVERTED_SECS, MAX_CONVERTED_SECS);
    let whole = secs.floor();
    let frac_nanos = ((secs - whole) * 1e9).round() as i64; // 0..=1e9
    whole as i64 * NANOS_PER_SEC + frac_nanos
}

/// Splits nanoseconds into `(sec, nanosec)`, saturating outside the i32-seconds range.
fn split_nanos(nanos: i64) -> (i32, u32) {
    let sec = nanos.div_euclid(NANOS_PER_SEC);
    let nanosec = nanos.rem_euclid(NANOS_PER_SEC);
    if sec > i64::from(i32::MAX) {
        (i32::MAX, (NANOS_PER_SEC - 1) as u32)
    } else if sec < i64::from(i32::MIN) {
        (i32::MIN, 0)
    } else {
        (sec as i32, nanosec as u32)
    }
}

macro_rules! time_helpers {
    ($ty:ident, $what:literal) => {
        impl $ty {
            /// Zero (the epoch for a time, no span for a duration).
            pub const ZERO: $ty = $ty { sec: 0, nanosec: 0 };
            /// The largest value: `{i32::MAX, 999_999_999}`.
            pub const MAX: $ty = $ty {
                sec: i32::MAX,
                nanosec: 999_999_999,
            };
            /// The smallest value: `{i32::MIN, 0}`.
            pub const MIN: $ty = $ty {
                sec: i32::MIN,
                nanosec: 0,
            };

            #[doc = concat!("A normalised ", $what, " from seconds and nanoseconds of any sign")]
            /// (whole seconds in `nanosec` move to `sec`), saturating at [`Self::MIN`] /
            /// [`Self::MAX`].
            pub fn new(sec: i64, nanosec: i64) -> Self {
                Self::from_nanos(sec.saturating_mul(NANOS_PER_SEC).saturating_add(nanosec))
            }

            #[doc = concat!("A ", $what, " from seconds, rounded to the nearest nanosecond.")]
            ///
            /// Never panics: NaN gives [`Self::ZERO`]; values beyond the i32-seconds range
            /// (including infinities) saturate at [`Self::MIN`] / [`Self::MAX`]. Whole
            /// seconds and the fraction are converted apart, so an epoch time keeps the
            /// precision of its f64 (about 0.2 us at 1.7e9 s).
            pub fn from_secs_f64(secs: f64) -> Self {
                Self::from_nanos(secs_to_nanos(secs))
            }

            #[doc = concat!("A ", $what, " from nanoseconds, saturating at [`Self::MIN`] / [`Self::MAX`].")]
            pub fn from_nanos(nanos: i64) -> Self {
                let (sec, nanosec) = split_nanos(nanos);
                $ty { sec, nanosec }
            }

            /// Seconds as f64 (an unnormalised `nanosec` is counted in full).
            pub fn as_secs_f64(&self) -> f64 {
                f64::from(self.sec) + f64::from(self.nanosec) * 1e-9
            }

            /// Nanoseconds (exact: an i32 of seconds plus a u32 of nanoseconds fits an i64).
            pub fn as_nanos(&self) -> i64 {
                i64::from(self.sec) * NANOS_PER_SEC + i64::from(self.nanosec)
            }

            /// The same instant with `nanosec < 1e9` (saturating at [`Self::MAX`]).
            pub fn normalized(self) -> Self {
                Self::from_nanos(self.as_nanos())
            }

            /// Whether `nanosec` is in `[0, 1e9)`.
            pub fn is_normalized(&self) -> bool {
                i64::from(self.nanosec) < NANOS_PER_SEC
            }

            /// This value moved by `secs` seconds (rounded to the nanosecond, saturating;
            /// NaN moves nothing).
            pub fn add_secs_f64(self, secs: f64) -> Self {
                Self::from_nanos(self.as_nanos().saturating_add(secs_to_nanos(secs)))
            }
        }
    };
}

time_helpers!(Time, "time");
time_helpers!(Duration, "duration");

impl Time {
    /// The span from `earlier` to `self` (negative if `earlier` is later), saturating.
    pub fn since(&self, earlier: &Time) -> Duration {
        Duration::from_nanos(self.as_nanos() - earlier.as_nanos())
    }
}

ros_message!(Time, "builtin_interfaces/msg/Time", TIME_DEFINITION);
ros_message!(
    Duration,
    "builtin_interfaces/msg/Duration",
    DURATION_DEFINITION
);
