//! `validate`: every violated constraint of (P1), checked on the plan alone.

use std::fmt;

use super::evaluate::evaluate;
use super::tolerance::TOL_REL;
pub(crate) use super::tolerance::{velocity_given, within_limit};
use super::{Plan, Scenario};

/// Absolute tolerance on positions, m, and velocities, m/s, for equality constraints.
const TOL_STATE: f64 = 1e-3;
/// Tolerance on information causality, bit (well below one bit over a whole mission).
const TOL_BITS: f64 = 1e-3;

/// One violated constraint of (P1).
#[derive(Debug, Clone, PartialEq)]
pub enum Violation {
    /// Vectors of the plan have inconsistent lengths or the wrong slot count.
    Shape(String),
    /// A value is NaN or infinite.
    NonFinite(String),
    /// q\[0\] != q0 (eq. initial_location_constraint).
    Start { error_m: f64 },
    /// q\[N\] != qF (eq. Final_location_constraint).
    Final { error_m: f64 },
    /// q[n+1] != q\[n\] + v\[n\] dt + a\[n\] dt^2 / 2 (eq. location_va_relationship).
    Position { n: usize, error_m: f64 },
    /// v[n+1] != v\[n\] + a\[n\] dt (eq. l_velocity_a_relationship).
    Velocity { n: usize, error_mps: f64 },
    /// v\[0\] != v\[N\] (eq. va_constraints).
    Periodic { error_mps: f64 },
    /// |v\[n\]| > V_max.
    Speed { n: usize, speed_mps: f64 },
    /// |a\[n\]| > a_max.
    Acceleration { n: usize, accel_mps2: f64 },
    /// A negative or above-peak power in slot n.
    Power {
        n: usize,
        what: &'static str,
        power_w: f64,
    },
    /// Average source or relay power over budget (eqs. s_power, r_power).
    Budget {
        what: &'static str,
        average_w: f64,
        budget_w: f64,
    },
    /// lambda\[n\] outside [0, 1].
    Schedule { n: usize, lambda: f64 },
    /// Forwarded more than received securely up to slot n (eq. casual_constraint).
    Causality { n: usize, deficit_bits: f64 },
    /// Zero speed: the propulsion model (fixed wing) is undefined.
    Stall { n: usize },
    /// The model's energy, secrecy or SEE of the plan is not a finite number (a positive one,
    /// for the energy): the plan is outside what the model describes.
    Evaluation { energy_j: f64, secrecy_bits: f64 },
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Violation::Shape(m) => write!(f, "shape: {m}"),
            Violation::NonFinite(m) => write!(f, "non-finite value: {m}"),
            Violation::Start { error_m } => write!(f, "q[0] is {error_m:.3} m from the start point"),
            Violation::Final { error_m } => write!(f, "q[N] is {error_m:.3} m from the final point"),
            Violation::Position { n, error_m } => {
                write!(f, "kinematics: q[{}] off by {error_m:.3} m", n + 1)
            }
            Violation::Velocity { n, error_mps } => {
                write!(f, "kinematics: v[{}] off by {error_mps:.3} m/s", n + 1)
            }
            Violation::Periodic { error_mps } => write!(f, "v[0] != v[N] by {error_mps:.3} m/s"),
            Violation::Speed { n, speed_mps } => write!(f, "|v[{n}]| = {speed_mps:.3} m/s over v_max_mps"),
            Violation::Acceleration { n, accel_mps2 } => {
                write!(f, "|a[{n}]| = {accel_mps2:.3} m/s^2 over a_max_mps2")
            }
            Violation::Power { n, what, power_w } => {
                write!(f, "{what} power {power_w:.6} W in slot {} out of range", n + 1)
            }
            Violation::Budget { what, average_w, budget_w } => {
                write!(f, "average {what} power {average_w:.6} W over budget {budget_w:.6} W")
            }
            Violation::Schedule { n, lambda } => {
                write!(f, "receive fraction {lambda} in slot {} outside [0, 1]", n + 1)
            }
            Violation::Causality { n, deficit_bits } => write!(
                f,
                "information causality: by slot {} forwarded {deficit_bits:.3} bit more than received",
                n + 1
            ),
            Violation::Stall { n } => write!(f, "zero speed at v[{n}]"),
            Violation::Evaluation {
                energy_j,
                secrecy_bits,
            } => write!(
                f,
                "the model gives energy {energy_j} J and secrecy {secrecy_bits} bit: \
                 not a finite, positive energy and a finite secrecy"
            ),
        }
    }
}

/// `velocity_final` is the velocity the mission must end with: `None` for (P1)'s v\[0\] = v\[N\].
pub fn validate(s: &Scenario, plan: &Plan) -> Vec<Violation> {
    validate_with(s, plan, None)
}

/// As [`validate`], with an explicit final velocity (replans end as the mission would). A
/// replan's boundary velocities v\[0\] and v\[N\] are given states, so the speed limit is not
/// checked on them (a v_max lowered in flight binds on the planned slots).
pub fn validate_with(
    s: &Scenario,
    plan: &Plan,
    velocity_final: Option<nalgebra::Vector2<f64>>,
) -> Vec<Violation> {
    let mut out = Vec::new();
    let n = plan.slots();
    let shape_ok = plan.position_m.len() == n + 1
        && plan.velocity_mps.len() == n + 1
        && plan.acceleration_mps2.len() == n
        && plan.source_power_w.len() == n
        && plan.relay_power_w.len() == n;
    if !shape_ok || n == 0 {
        out.push(Violation::Shape(format!(
            "{} slots: {} positions, {} velocities, {} accelerations, {} source powers, {} relay powers",
            n,
            plan.position_m.len(),
            plan.velocity_mps.len(),
            plan.acceleration_mps2.len(),
            plan.source_power_w.len(),
            plan.relay_power_w.len()
        )));
        return out;
    }
    let finite = plan
        .position_m
        .iter()
        .chain(&plan.velocity_mps)
        .chain(&plan.acceleration_mps2)
        .all(|v| v.x.is_finite() && v.y.is_finite())
        && plan
            .source_power_w
            .iter()
            .chain(&plan.relay_power_w)
            .chain(&plan.receive_fraction)
            .all(|x| x.is_finite())
        && plan.initial_buffer_bits.is_finite();
    if !finite {
        out.push(Violation::NonFinite(
            "plan holds NaN or infinite values".into(),
        ));
        return out;
    }
    let dt = s.slot_s;
    let e0 = (plan.position_m[0] - s.start_xy_m).norm();
    if e0 > TOL_STATE {
        out.push(Violation::Start { error_m: e0 });
    }
    let ef = (plan.position_m[n] - s.final_xy_m).norm();
    if ef > TOL_STATE {
        out.push(Violation::Final { error_m: ef });
    }
    for i in 0..n {
        let (q, v, a) = (
            plan.position_m[i],
            plan.velocity_mps[i],
            plan.acceleration_mps2[i],
        );
        let eq = (q + v * dt + a * (0.5 * dt * dt) - plan.position_m[i + 1]).norm();
        if eq > TOL_STATE {
            out.push(Violation::Position { n: i, error_m: eq });
        }
        let ev = (v + a * dt - plan.velocity_mps[i + 1]).norm();
        if ev > TOL_STATE {
            out.push(Violation::Velocity {
                n: i,
                error_mps: ev,
            });
        }
        if !within_limit(a.norm(), s.a_max_mps2) {
            out.push(Violation::Acceleration {
                n: i,
                accel_mps2: a.norm(),
            });
        }
    }
    let v_end = velocity_final.unwrap_or(plan.velocity_mps[0]);
    let ep = (plan.velocity_mps[n] - v_end).norm();
    if ep > TOL_STATE {
        out.push(Violation::Periodic { error_mps: ep });
    }
    for (i, v) in plan.velocity_mps.iter().enumerate() {
        if !velocity_given(velocity_final, i, n) && !within_limit(v.norm(), s.v_max_mps) {
            out.push(Violation::Speed {
                n: i,
                speed_mps: v.norm(),
            });
        }
        if v.norm() == 0.0 && i < n {
            out.push(Violation::Stall { n: i });
        }
    }
    let (peak_s, peak_r) = (s.source_power_peak_w(), s.relay_power_peak_w());
    for i in 0..n {
        let (ps, pr) = (plan.source_power_w[i], plan.relay_power_w[i]);
        if ps < 0.0 || ps > peak_s * (1.0 + TOL_REL) {
            out.push(Violation::Power {
                n: i,
                what: "source",
                power_w: ps,
            });
        }
        if pr < 0.0 || pr > peak_r * (1.0 + TOL_REL) {
            out.push(Violation::Power {
                n: i,
                what: "relay",
                power_w: pr,
            });
        }
        let l = plan.receive_fraction[i];
        if !(0.0..=1.0).contains(&l) {
            out.push(Violation::Schedule { n: i, lambda: l });
        }
    }
    let budget = |what: &'static str, p: &[f64], budget_w: f64, out: &mut Vec<Violation>| {
        let average_w = p.iter().sum::<f64>() / n as f64;
        if average_w > budget_w * (1.0 + TOL_REL) {
            out.push(Violation::Budget {
                what,
                average_w,
                budget_w,
            });
        }
    };
    budget(
        "source",
        &plan.source_power_w,
        s.source_power_avg_w(),
        &mut out,
    );
    budget(
        "relay",
        &plan.relay_power_w,
        s.relay_power_avg_w(),
        &mut out,
    );
    // Causality (eq. casual_constraint): forwarded in slot n <= buffer after slot n-1.
    let eval = evaluate(s, plan);
    let mut buffer = plan.initial_buffer_bits;
    for (i, f) in eval.slots.iter().enumerate() {
        if f.forwarded_bits > buffer + TOL_BITS {
            out.push(Violation::Causality {
                n: i,
                deficit_bits: f.forwarded_bits - buffer,
            });
        }
        buffer = f.buffer_bits;
    }
    let (energy_j, secrecy_bits) = (eval.energy_j, eval.secrecy_bits);
    if !(energy_j.is_finite() && energy_j > 0.0 && secrecy_bits.is_finite()) {
        out.push(Violation::Evaluation {
            energy_j,
            secrecy_bits,
        });
    }
    out
}
