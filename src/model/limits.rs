//! The operating envelope: every limit an input is checked against, declared once. The
//! doors (parameter files and sets, topics, bags, the CLI) check their inputs against these
//! before any work starts and refuse with the input, the value and the limit.

/// Most eavesdroppers a scenario may hold (parameter files, sets and the topic alike): each
/// adds constraints to every slot of every subproblem, and the worst one counts.
pub const MAX_EAVESDROPPERS: usize = 64;

/// Most slots in a mission (`horizon_s / slot_s`). An outer iteration costs about 1 ms per
/// slot at N = 900 on two cores and a cold plan takes tens of them: at this many slots a
/// plan is minutes away, and beyond it nothing useful comes back in flight.
pub const MAX_SLOTS: usize = 3600;

/// Largest coordinate, m, of any position (parameters, topics, odometry): anything larger
/// is a unit or frame error.
pub const MAX_COORDINATE_M: f64 = 1.0e6;

/// Odometry faster than this times `v_max_mps` is refused as implausible; between
/// `v_max_mps` and this, a replan starts from the velocity scaled down to `v_max_mps` (a gust
/// or the estimator's noise, which no plan can start from).
pub const ODOMETRY_SPEED_FACTOR: f64 = 1.1;

/// Largest text file read whole, bytes (parameter files, a bag's `metadata.yaml`): both are
/// a few KiB; anything near this is not one (4 MiB).
pub const MAX_TEXT_FILE_BYTES: u64 = 4 << 20;

/// Latest time, s, a mission may end at: `builtin_interfaces/Time` counts seconds in an
/// i32, so a later stamp cannot be written (2038-01-19 on the system clock).
pub const MAX_TIME_S: f64 = i32::MAX as f64;

/// The ranges, inclusive, of the physics parameters, where the model still describes a
/// UAV relay (name, min, max). Outside them the channel or propulsion model breaks down
/// (an infinite energy at a vanishing gravity, a receive SNR the solver cannot represent)
/// long before a plan could mean anything.
pub const PHYSICS_RANGES: &[(&str, f64, f64)] = &[
    ("slot_s", 0.01, 60.0),
    ("altitude_m", 1.0, 10_000.0),
    ("bandwidth_hz", 1.0, 1.0e11),
    ("noise_power_dbm", -200.0, 0.0),
    // A channel gain at 1 m above 0 dB would return more power than was sent.
    ("reference_gain_db", -200.0, 0.0),
    ("ground_path_loss_exponent", 1.0, 10.0),
    ("source_power_avg_dbm", -100.0, 60.0),
    ("relay_power_avg_dbm", -100.0, 60.0),
    // Below the speed of sound, where the propulsion model (eq. energy) ends.
    ("v_max_mps", 1.0, 300.0),
    ("a_max_mps2", 0.1, 100.0),
    ("gravity_mps2", 0.1, 100.0),
];

/// The inclusive range of physics parameter `name`, if it has one.
pub fn physics_range(name: &str) -> Option<(f64, f64)> {
    PHYSICS_RANGES
        .iter()
        .find(|(n, _, _)| *n == name)
        .map(|&(_, lo, hi)| (lo, hi))
}
