//! What a managed node does in each transition, between the machine and the engine (which
//! knows nothing of lifecycle): configure validates the scenario, activate builds and starts
//! an engine, deactivate drops it and says what the vehicle was left doing, cleanup and
//! shutdown release what configure made. Inputs that come while the engine is not running
//! are kept for the next activation.

use nalgebra::Vector2;

use super::machine::{Outcome, State, Step};
use crate::engine::state::MissionState;
use crate::engine::{Engine, EngineConfig, Input, Level, Output, Setpoint};
use crate::model::Scenario;
use crate::msgs::diagnostic_msgs::{DiagnosticArray, DiagnosticStatus, KeyValue};
use crate::msgs::std_msgs::Header;
use crate::msgs::Time;

/// A managed node's state beside the machine.
#[derive(Default)]
pub struct Gate {
    /// The scenario configure validated (`None`: unconfigured).
    configured: Option<Scenario>,
    /// The newest setpoint sent, and whether an activation has flown.
    last_setpoint: Option<Setpoint>,
    /// The newest odometry position, m.
    odometry: Option<Vector2<f64>>,
    /// Positions that came while no engine ran: source, destination, eavesdroppers.
    source: Option<Vector2<f64>>,
    destination: Option<Vector2<f64>>,
    eavesdroppers: Option<Vec<Vector2<f64>>>,
    /// What the vehicle was left doing at the last deactivation.
    left: Option<String>,
}

/// What a transition's callback gives the door.
pub struct Done {
    pub outcome: Outcome,
    pub outputs: Vec<Output>,
}

fn done(outcome: Outcome, outputs: Vec<Output>) -> Done {
    Done { outcome, outputs }
}

fn log(level: Level, msg: String) -> Output {
    Output::Log(level, msg)
}

fn xy(v: &Vector2<f64>) -> String {
    format!("({:.1}, {:.1})", v.x, v.y)
}

/// Why an activation started no mission.
#[derive(Debug, thiserror::Error)]
pub(super) enum ActivateError {
    /// The state file's mission, kept from start-up, is not this node's to resume.
    #[error("the saved mission cannot be resumed")]
    Resume(#[source] crate::engine::state::StateError),
    /// The scenario with the inputs kept while inactive breaks a rule.
    #[error(transparent)]
    Scenario(#[from] crate::params::ParamsError),
}

impl Gate {
    /// Remembers what the door sends (setpoints) and receives (odometry) for the next
    /// activation; an input that comes while no engine runs is kept instead of fed.
    pub fn saw_output(&mut self, o: &Output) {
        if let Output::Setpoint(sp) = o {
            self.last_setpoint = Some(sp.clone());
        }
    }

    /// `Some(input)` to feed the engine; `None` when it was kept here.
    pub fn input(&mut self, running: bool, input: Input) -> Option<Input> {
        if let Input::Odometry { position, .. } = &input {
            self.odometry = Some(*position);
        }
        if running {
            return Some(input);
        }
        match input {
            Input::Source(p) => self.source = Some(p),
            Input::Destination(p) => self.destination = Some(p),
            Input::Eavesdroppers(ps) => self.eavesdroppers = Some(ps),
            _ => {}
        }
        None
    }

    /// Runs one transition state's callback on `engine`: `live` is the parameters' scenario,
    /// `saved` a mission state file's content (resumed by the first activation).
    pub fn step(
        &mut self,
        step: Step,
        engine: &mut Option<Engine>,
        live: &Scenario,
        saved: &mut Option<MissionState>,
        node: &str,
        now_s: f64,
    ) -> Done {
        match step {
            Step::Configure => match crate::params::validate_scenario(live) {
                Ok(()) => {
                    self.configured = Some(live.clone());
                    let msg = format!(
                        "configured: T = {} s, {} slots; activate to plan and send setpoints",
                        live.horizon_s,
                        live.slots()
                    );
                    done(Outcome::Success, vec![log(Level::Info, msg)])
                }
                Err(e) => {
                    let msg = format!(
                        "configure failed, still unconfigured: {}",
                        crate::error_chain::Chain(&e)
                    );
                    done(Outcome::Failure, vec![log(Level::Error, msg)])
                }
            },
            Step::Activate => match self.start(live, saved, node, now_s) {
                Ok((e, mut out)) => {
                    *engine = Some(e);
                    self.left = None;
                    out.insert(0, log(Level::Info, "activated: planning".into()));
                    done(Outcome::Success, out)
                }
                Err(reason) => {
                    let msg = format!(
                        "activate failed, still inactive: {}",
                        crate::error_chain::Chain(&reason)
                    );
                    done(Outcome::Failure, vec![log(Level::Error, msg)])
                }
            },
            Step::Deactivate => done(Outcome::Success, self.stop(engine, now_s)),
            Step::Cleanup => {
                self.release();
                done(
                    Outcome::Success,
                    vec![log(Level::Info, "cleaned up: unconfigured".into())],
                )
            }
            Step::Shutdown { from } => {
                let mut out = Vec::new();
                if from == State::Active {
                    out = self.stop(engine, now_s);
                }
                self.release();
                out.push(log(Level::Info, "shut down: finalized".into()));
                done(Outcome::Success, out)
            }
            Step::Error => {
                *engine = None;
                self.release();
                done(
                    Outcome::Success,
                    vec![log(Level::Warn, "error processed: unconfigured".into())],
                )
            }
        }
    }

    /// The engine for an activation: a saved mission resumed, or a new mission from the
    /// configured parameters with the inputs kept, starting where the vehicle is once an
    /// activation has flown.
    fn start(
        &mut self,
        live: &Scenario,
        saved: &mut Option<MissionState>,
        node: &str,
        now_s: f64,
    ) -> Result<(Engine, Vec<Output>), ActivateError> {
        if let Some(state) = saved.take() {
            return Engine::resume(live, state, node, now_s).map_err(ActivateError::Resume);
        }
        let mut s = live.clone();
        if let Some(p) = self.source {
            s.source_xy_m = p;
        }
        if let Some(p) = self.destination {
            s.destination_xy_m = p;
        }
        if let Some(ps) = &self.eavesdroppers {
            s.eavesdroppers_xy_m = ps.clone();
        }
        let here = self
            .odometry
            .or_else(|| self.last_setpoint.as_ref().map(|sp| sp.position_m));
        let mut out = Vec::new();
        if let (Some(here), Some(_)) = (here, &self.last_setpoint) {
            s.start_xy_m = here;
            out.push(log(
                Level::Info,
                format!(
                    "replanning from the current state: a new mission from {} m",
                    xy(&here)
                ),
            ));
        }
        crate::params::validate_scenario(&s)?;
        let mut engine = Engine::new(s.clone(), EngineConfig::from_scenario(&s));
        out.extend(engine.start(now_s));
        Ok((engine, out))
    }

    /// Drops the engine: no setpoint from the next slot boundary on; says what the vehicle
    /// was left doing.
    fn stop(&mut self, engine: &mut Option<Engine>, now_s: f64) -> Vec<Output> {
        let next = engine
            .take()
            .and_then(|e| e.next_boundary_s(now_s).map(|t| t - now_s));
        let left = match &self.last_setpoint {
            Some(sp) => format!(
                "the vehicle was left with the setpoint of slot {} (plan {}): at {} m, {:.1} m \
                 up, {} m/s; no setpoint follows (a flight stack holds its position)",
                sp.slot,
                sp.plan_id,
                xy(&sp.position_m),
                sp.altitude_m,
                xy(&sp.velocity_mps)
            ),
            None => "no setpoint had been sent: the vehicle was left as it was".into(),
        };
        let when = next.map_or(String::new(), |dt| format!(" (in {dt:.2} s)"));
        let msg = format!("deactivated: setpoints stop at the next slot boundary{when}; {left}");
        self.left = Some(left);
        vec![log(Level::Warn, msg)]
    }

    fn release(&mut self) {
        *self = Gate::default();
    }

    /// The lifecycle status `/diagnostics` carries while no engine runs.
    pub fn diagnostics(&self, state: State, hardware_id: &str, stamp: Time) -> DiagnosticArray {
        let (level, message) = match (&self.left, state) {
            (Some(left), _) => (
                DiagnosticStatus::WARN,
                format!("{}: no setpoints; {left}", state.label()),
            ),
            (None, _) => (
                DiagnosticStatus::OK,
                format!("{}: no setpoints", state.label()),
            ),
        };
        DiagnosticArray {
            header: Header::new(stamp, ""),
            status: vec![DiagnosticStatus {
                level,
                name: "relay_planner: lifecycle".into(),
                message,
                hardware_id: hardware_id.to_string(),
                values: vec![KeyValue {
                    key: "lifecycle_state".into(),
                    value: state.label().into(),
                }],
            }],
        }
    }
}
