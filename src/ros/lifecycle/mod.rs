//! Managed mode (`-p managed:=true`): the node as a ROS 2 lifecycle node, serving the
//! protocol as rcl_lifecycle and rclcpp_lifecycle do, and the bond nav2's lifecycle manager
//! watches. The engine knows nothing of it: this door decides what the engine is fed and
//! whether it runs.
//!
//! Files: `machine` (rcl's default state machine, pure), `gate` (what each transition does
//! to the engine), `services` (the five services and `~/transition_event`), `bond`.

mod bond;
mod gate;
mod machine;
mod services;

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, PoisonError};

use ros2_client::{MessageTypeName, Name, Node, Publisher, QosProfile};

use crate::engine::state::MissionState;
use crate::engine::{Engine, Level, Output};
use crate::model::Scenario;
use crate::msgs::diagnostic_msgs::DiagnosticArray;
use crate::msgs::lifecycle_msgs::{self as lm, TransitionEvent};
use crate::msgs::Time;
use crate::ros::setup::{setup, SetupError};
pub use bond::HEARTBEAT_PERIOD;
use gate::Gate;
use machine::{Machine, State, Step};
pub use services::{ChangeRequest, Services};

/// The topic types a managed node publishes, for the endpoints' type hashes.
pub const TOPIC_TYPES: [&str; 2] = ["lifecycle_msgs/msg/TransitionEvent", "bond/msg/Status"];

/// The steady clock as rclcpp's `RCL_STEADY_TIME` reads it (bondcpp stamps with it).
fn steady_now() -> Time {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid timespec for clock_gettime to write.
    unsafe { libc::clock_gettime(libc::CLOCK_MONOTONIC, &mut ts) };
    Time {
        sec: ts.tv_sec as i32,
        nanosec: ts.tv_nsec as u32,
    }
}

/// A managed node's lifecycle: the machine, what the transitions keep, the transition
/// events and the bond.
pub struct Lifecycle {
    machine: Machine,
    current: services::Current,
    /// Raised while unconfigured (the parameter services only type-check then).
    unconfigured: Arc<AtomicBool>,
    gate: Gate,
    events: Publisher<TransitionEvent>,
    bond_publisher: Publisher<crate::msgs::bond::Status>,
    bond: Option<bond::Bond>,
    node_name: String,
    activations: u64,
}

impl Lifecycle {
    /// Creates the services and publishers of the node `node_name` (fully qualified:
    /// `full_name`); `bond_topic` is `bond` resolved in its namespace.
    pub fn create(
        node: &mut Node,
        full_name: &str,
        node_name: &str,
        bond_topic: &Name,
        qos: &QosProfile,
    ) -> Result<(Self, Services), SetupError> {
        let (services, events) = services::create(node, full_name, qos)?;
        let bond_qos = QosProfile {
            history: ros2_client::qos::History::KeepLast { depth: bond::DEPTH },
            ..qos.clone()
        };
        let fail = || setup::<ros2_client::CreateError>("lifecycle bond");
        let topic = node
            .create_topic(
                bond_topic,
                MessageTypeName::new("bond", "Status"),
                &bond_qos,
            )
            .map_err(fail())?;
        let bond_publisher = node.create_publisher(&topic, None).map_err(fail())?;
        let lifecycle = Lifecycle {
            machine: Machine::default(),
            current: Arc::new(Mutex::new(State::Unconfigured)),
            unconfigured: Arc::new(AtomicBool::new(true)),
            gate: Gate::default(),
            events,
            bond_publisher,
            bond: None,
            node_name: node_name.to_string(),
            activations: 0,
        };
        Ok((lifecycle, services))
    }

    /// What the services read.
    pub fn current(&self) -> services::Current {
        Arc::clone(&self.current)
    }

    /// The parameter store's flag (raised while unconfigured).
    pub fn unconfigured_flag(&self) -> Arc<AtomicBool> {
        Arc::clone(&self.unconfigured)
    }

    pub fn is_finalized(&self) -> bool {
        self.machine.current() == State::Finalized
    }

    /// Remembers a published output (the newest setpoint).
    pub fn saw_output(&mut self, o: &Output) {
        self.gate.saw_output(o);
    }

    /// The input to feed a running engine, or `None` when it was kept for the next
    /// activation.
    pub fn input(
        &mut self,
        running: bool,
        input: crate::engine::Input,
    ) -> Option<crate::engine::Input> {
        self.gate.input(running, input)
    }

    /// Runs a `~/change_state` request: its `success`, and the outputs to handle (logs, the
    /// start-up solve). Each leg is published on `~/transition_event`.
    #[allow(clippy::too_many_arguments)]
    pub fn change(
        &mut self,
        request: &lm::Transition,
        engine: &mut Option<Engine>,
        live: &Scenario,
        saved: &mut Option<MissionState>,
        full_name: &str,
        now_s: f64,
    ) -> (bool, Vec<Output>) {
        let mut outputs = Vec::new();
        let gate = &mut self.gate;
        let result = self
            .machine
            .change(request.id, &request.label, |step: Step| {
                let done = gate.step(step, engine, live, saved, full_name, now_s);
                outputs.extend(done.outputs);
                done.outcome
            });
        let change = match result {
            Ok(change) => change,
            Err(refusal) => {
                // As rclcpp: the request fails and nothing changes.
                let msg = format!(
                    "Unable to start transition {} ({}): {refusal}",
                    request.id,
                    if request.label.is_empty() {
                        "no label"
                    } else {
                        &request.label
                    }
                );
                outputs.push(Output::Log(Level::Warn, msg));
                return (false, outputs);
            }
        };
        for (start, goal) in &change.legs {
            drop(self.events.publish(services::event(*start, *goal)));
        }
        let now = self.machine.current();
        *self.current.lock().unwrap_or_else(PoisonError::into_inner) = now;
        self.unconfigured
            .store(now == State::Unconfigured, Ordering::SeqCst);
        self.update_bond(now);
        (change.success, outputs)
    }

    /// Runs shutdown from the state the node is in (SIGINT, SIGTERM); nothing once
    /// finalized.
    pub fn shut_down(
        &mut self,
        engine: &mut Option<Engine>,
        live: &Scenario,
        full_name: &str,
        now_s: f64,
    ) -> Vec<Output> {
        if self.is_finalized() {
            return Vec::new();
        }
        let request = lm::Transition {
            id: 0,
            label: "shutdown".into(),
        };
        self.change(&request, engine, live, &mut None, full_name, now_s)
            .1
    }

    /// A bond from each activation on, one `active: false` on leaving active.
    fn update_bond(&mut self, now: State) {
        match (&self.bond, now == State::Active) {
            (None, true) => {
                self.activations += 1;
                let b = bond::Bond::new(&self.node_name, self.activations);
                b.beat(&self.bond_publisher, true, steady_now());
                self.bond = Some(b);
            }
            (Some(b), false) => {
                b.beat(&self.bond_publisher, false, steady_now());
                self.bond = None;
            }
            _ => {}
        }
    }

    /// The heartbeat, every [`HEARTBEAT_PERIOD`] while active.
    pub fn heartbeat(&self) {
        if let Some(b) = &self.bond {
            b.beat(&self.bond_publisher, true, steady_now());
        }
    }

    /// `/diagnostics` while no engine runs.
    pub fn diagnostics(&self, hardware_id: &str) -> DiagnosticArray {
        self.gate
            .diagnostics(self.machine.current(), hardware_id, wall_now())
    }
}

fn wall_now() -> Time {
    let d = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap_or_default();
    Time {
        sec: d.as_secs() as i32,
        nanosec: d.subsec_nanos(),
    }
}
