//! Per-run constants shared by the subproblems, and the iterate they improve.

use nalgebra::Vector2;

use super::mission::{Mission, Units};
use crate::model::{channel, Plan, Scenario};

/// Constants of one planning run.
#[derive(Debug, Clone)]
pub struct Context<'a> {
    pub scenario: &'a Scenario,
    pub mission: Mission,
    pub units: Units,
    /// gamma0 P_s / L^2 (SNR per scaled source power at scaled squared distance 1).
    pub g_source: f64,
    /// gamma0 P_r / L^2.
    pub g_relay: f64,
    /// h_SE,k / sigma^2 times the source power unit, per eavesdropper.
    pub h_se: Vec<f64>,
    /// B dt: bits per (bit/s/Hz) of one slot.
    pub bits_per_rate: f64,
    /// Initial relay buffer in rate units (bit/s/Hz slots).
    pub buffer0: f64,
    /// Where in each slot the trajectory steps and the score charge the propulsion power.
    pub propulsion: Propulsion,
}

/// The instants of a slot at which its propulsion power is charged, at the velocity
/// v[j] + a[j] t the held acceleration gives there, with equal weights. On the mission's grid
/// the slot's first velocity (eq. UAV_propulsion); on a coarse grid (the multilevel start) a
/// turn dips in speed between the slot boundaries, and a rule with later instants charges it.
#[derive(Debug, Clone, PartialEq)]
pub struct Propulsion {
    /// Sample instants as fractions of the slot, in [0, 1).
    offsets: Vec<f64>,
}

impl Propulsion {
    /// The slot's first velocity alone (eq. UAV_propulsion).
    pub fn first_velocity() -> Self {
        Propulsion { offsets: vec![0.0] }
    }

    /// The first velocities of the `f` fine slots of a coarse slot: exactly the energy of the
    /// plan the coarse plan becomes on the mission's grid (*fine energy*).
    pub fn fine_slots(f: usize) -> Self {
        let f = f.max(1);
        Propulsion {
            offsets: (0..f).map(|k| k as f64 / f as f64).collect(),
        }
    }

    /// The two-point Gauss rule over the `f` fine slots of a coarse slot: their energy sum
    /// read as the integral over fine-slot indices in [-1/2, f - 1/2], sampled at
    /// c -/+ f / (2 sqrt 3) with c = (f - 1) / 2 (exact for cubics in the index), at two
    /// samples' cost where [`Propulsion::fine_slots`] takes f. Two fine slots or fewer are
    /// summed exactly, as cheaply.
    pub fn gauss_two_point(f: usize) -> Self {
        if f <= 2 {
            return Propulsion::fine_slots(f);
        }
        let f = f as f64;
        let c = (f - 1.0) / 2.0;
        let h = f / (2.0 * 3f64.sqrt());
        Propulsion {
            offsets: vec![(c - h) / f, (c + h) / f],
        }
    }

    /// The sample instants, fractions of the slot.
    pub fn offsets(&self) -> &[f64] {
        &self.offsets
    }

    /// Whether this is the slot's first velocity alone, as the model charges it.
    pub fn is_first_velocity(&self) -> bool {
        self.offsets == [0.0]
    }
}

impl<'a> Context<'a> {
    pub fn new(scenario: &'a Scenario, mission: Mission) -> Self {
        let units = Units::for_scenario(scenario);
        let h_se = (0..scenario.eavesdroppers_xy_m.len())
            .map(|k| scenario.source_eavesdropper_snr_per_w(k) * units.source_w)
            .collect();
        let bits_per_rate = scenario.bandwidth_hz * scenario.slot_s;
        let buffer0 = mission.initial_buffer_bits / bits_per_rate;
        Context {
            g_source: units.source_snr(scenario),
            g_relay: units.relay_snr(scenario),
            h_se,
            bits_per_rate,
            buffer0,
            units,
            mission,
            scenario,
            propulsion: Propulsion::first_velocity(),
        }
    }

    /// This context with its propulsion charged by `rule`.
    pub fn with_propulsion(mut self, rule: Propulsion) -> Self {
        self.propulsion = rule;
        self
    }

    /// Number of slots N.
    pub fn n(&self) -> usize {
        self.mission.slots
    }

    /// Number of eavesdroppers K.
    pub fn k(&self) -> usize {
        self.scenario.eavesdroppers_xy_m.len()
    }

    /// Scaled squared distance from q to w.
    pub fn sq(&self, q: &Vector2<f64>, w: &Vector2<f64>) -> f64 {
        self.units.sq_dist(self.scenario, q, w)
    }

    /// Ground positions and altitude in length units, as the subproblems use them.
    pub fn scaled(&self) -> Scaled {
        let s = self.scenario;
        let l = self.units.length_m;
        Scaled {
            h2: (s.altitude_m / l).powi(2),
            source: s.source_xy_m / l,
            destination: s.destination_xy_m / l,
            eavesdroppers: s.eavesdroppers_xy_m.iter().map(|w| w / l).collect(),
        }
    }

    /// Worst-case S -> E rate log2(1 + h_SE,k p), bit/s/Hz, at scaled source power `ps`.
    pub fn se_rate(&self, ps: f64) -> f64 {
        self.h_se
            .iter()
            .map(|h| (h * ps).ln_1p() / std::f64::consts::LN_2)
            .fold(0.0, f64::max)
    }

    /// Per-slot peak of the scaled source power (a large finite cap when unset).
    pub fn source_cap(&self) -> f64 {
        (self.scenario.source_power_peak_w() / self.units.source_w).min(self.n() as f64)
    }

    /// Per-slot peak of the scaled relay power.
    pub fn relay_cap(&self) -> f64 {
        (self.scenario.relay_power_peak_w() / self.units.relay_w).min(self.n() as f64)
    }
}

/// Ground geometry in length units: H^2, S, D and the eavesdroppers.
#[derive(Debug, Clone)]
pub struct Scaled {
    pub h2: f64,
    pub source: Vector2<f64>,
    pub destination: Vector2<f64>,
    pub eavesdroppers: Vec<Vector2<f64>>,
}

/// A trajectory in the plan's index convention (q, v on 0..=N, a on 0..N-1), SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    pub q: Vec<Vector2<f64>>,
    pub v: Vec<Vector2<f64>>,
    pub a: Vec<Vector2<f64>>,
}

/// The iterate of Algorithm 1: trajectory, powers (W) and schedule.
#[derive(Debug, Clone, PartialEq)]
pub struct Iterate {
    pub traj: Trajectory,
    pub ps_w: Vec<f64>,
    pub pr_w: Vec<f64>,
    pub lambda: Vec<f64>,
}

impl Iterate {
    /// How every start begins: `traj` with both powers at their averages and every slot's
    /// receive share at 1/2.
    pub fn start(s: &Scenario, traj: Trajectory) -> Self {
        let n = traj.a.len();
        Iterate {
            traj,
            ps_w: vec![s.source_power_avg_w(); n],
            pr_w: vec![s.relay_power_avg_w(); n],
            lambda: vec![0.5; n],
        }
    }

    /// The iterate a plan is (its relay buffer aside).
    pub fn from_plan(p: &Plan) -> Self {
        Iterate {
            traj: Trajectory {
                q: p.position_m.clone(),
                v: p.velocity_mps.clone(),
                a: p.acceleration_mps2.clone(),
            },
            ps_w: p.source_power_w.clone(),
            pr_w: p.relay_power_w.clone(),
            lambda: p.receive_fraction.clone(),
        }
    }

    pub fn to_plan(&self, ctx: &Context) -> Plan {
        Plan {
            position_m: self.traj.q.clone(),
            velocity_mps: self.traj.v.clone(),
            acceleration_mps2: self.traj.a.clone(),
            source_power_w: self.ps_w.clone(),
            relay_power_w: self.pr_w.clone(),
            receive_fraction: self.lambda.clone(),
            initial_buffer_bits: ctx.mission.initial_buffer_bits,
        }
    }
}

/// Full-slot rates at the iterate's trajectory for given powers (W), worst eavesdropper.
#[derive(Debug, Clone)]
pub struct Links {
    pub sr: Vec<f64>,
    pub se: Vec<f64>,
    pub rd: Vec<f64>,
    pub re: Vec<f64>,
}

impl Links {
    pub fn at(ctx: &Context, q: &[Vector2<f64>], ps_w: &[f64], pr_w: &[f64]) -> Self {
        let n = ctx.n();
        let mut l = Links {
            sr: Vec::with_capacity(n),
            se: Vec::with_capacity(n),
            rd: Vec::with_capacity(n),
            re: Vec::with_capacity(n),
        };
        for i in 0..n {
            let r = channel::link_rates(ctx.scenario, &q[i + 1], ps_w[i], pr_w[i]);
            l.sr.push(r.sr);
            l.se.push(r.se);
            l.rd.push(r.rd);
            l.re.push(r.re);
        }
        l
    }
}
