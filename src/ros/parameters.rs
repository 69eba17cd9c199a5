//! The node's parameter services (`rcl_interfaces`), served here rather than by ros2-client
//! so that every parameter carries its descriptor (description, unit, type, range, read-only)
//! and `/parameter_events` has rclcpp's QoS (reliable, volatile, depth 1000).
//!
//! A set is validated against a copy of the whole scenario first: an invalid one is refused
//! with the reason and changes nothing; a valid one is stored, sent to the engine and
//! announced on `/parameter_events`.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};

use futures::StreamExt;
use ros2_client::builtin_interfaces::Time;
use ros2_client::parameters::{raw, ParameterType};
use ros2_client::qos::{Durability, History, Reliability, WhenFull};
use ros2_client::rcl_interfaces::{
    DescribeParametersRequest, DescribeParametersResponse, GetParameterTypesRequest,
    GetParameterTypesResponse, GetParametersRequest, GetParametersResponse, ListParametersRequest,
    ListParametersResponse, ListParametersResult, SetParametersAtomicallyResponse,
    SetParametersRequest, SetParametersResponse,
};
use ros2_client::service::Server;
use ros2_client::{
    MessageTypeName, Name, Node, ParameterValue as RosValue, Publisher, QosProfile, ServiceMapping,
    ServiceTypeName,
};
use thiserror::Error;
use tokio::sync::mpsc::UnboundedSender;

use super::setup::{setup, SetupError};
use crate::engine::{mission_parameter_refusal, MISSION_PARAMETERS};
use crate::error_chain::Chain;
use crate::model::Scenario;
use crate::params::{self, Bounds, ParamValue, ParamsError, MANAGED, STATE_FILE};

/// The one node parameter that is not part of the scenario.
pub const USE_SIM_TIME: &str = "use_sim_time";

/// The start of a mission parameter's `additional_constraints`.
pub const MISSION_FIXED: &str = "fixed while a mission flies; ";

/// The end of every scenario parameter's `additional_constraints`.
pub const WHOLE_SCENARIO: &str = "; every set is validated with the whole scenario";

/// `rcl_interfaces/msg/ParameterType` of "not set".
const NOT_SET: u8 = ParameterType::NotSet as u8;

/// Why a parameter set is refused; its response's reason is the error's [`Chain`].
#[derive(Debug, Error)]
pub enum SetError {
    /// A parameter read at start-up only (`what` it chooses, an `example` value).
    #[error(
        "parameter '{name}' is read only: {what} is chosen at start-up (-p {name}:={example} \
         or a parameter file)"
    )]
    ReadOnly {
        name: &'static str,
        what: &'static str,
        example: &'static str,
    },
    #[error("parameter '{name}' cannot be set because it was not declared")]
    Undeclared { name: String },
    /// An unset or byte-array value, which no parameter takes.
    #[error("parameter '{name}': {kind} values are not supported")]
    UnsupportedKind { name: String, kind: &'static str },
    /// A [`MISSION_PARAMETERS`] member while a mission is planned or flying.
    #[error("{}", mission_parameter_refusal(name))]
    MissionFixed { name: String },
    /// The value breaks a rule of the scenario.
    #[error(transparent)]
    Invalid(#[from] ParamsError),
}

/// The node's parameters: the live scenario (shared with the node), and the start-up
/// ones `use_sim_time` and `state_file`.
#[derive(Clone)]
pub struct Store {
    pub scenario: Arc<Mutex<Scenario>>,
    pub use_sim_time: bool,
    /// The mission state file (empty: none).
    pub state_file: String,
    /// Whether a mission is planned or flying (the node keeps it current): then the
    /// [`MISSION_PARAMETERS`] are refused.
    pub mission_active: Arc<AtomicBool>,
    /// Managed mode: `Some`, raised while unconfigured, when a set is only type-checked and
    /// configure validates the whole scenario.
    pub managed: Option<Arc<AtomicBool>>,
}

impl Store {
    /// The live scenario (a panic elsewhere while it was held leaves it whole: every write
    /// is one assignment).
    fn live(&self) -> MutexGuard<'_, Scenario> {
        self.scenario.lock().unwrap_or_else(PoisonError::into_inner)
    }

    fn snapshot(&self) -> Scenario {
        self.live().clone()
    }

    /// Every declared name, in table order, `state_file`, `managed` and `use_sim_time` last.
    pub fn names(&self) -> Vec<String> {
        let s = self.snapshot();
        params::parameters(&s)
            .into_iter()
            .map(|(n, _)| n.to_string())
            .chain([STATE_FILE, MANAGED, USE_SIM_TIME].map(String::from))
            .collect()
    }

    /// The value of `name`, `None` if no such parameter is declared.
    pub fn value(&self, name: &str) -> Option<ParamValue> {
        if name == USE_SIM_TIME {
            return Some(ParamValue::Bool(self.use_sim_time));
        }
        if name == STATE_FILE {
            return Some(ParamValue::String(self.state_file.clone()));
        }
        if name == MANAGED {
            return Some(ParamValue::Bool(self.managed.is_some()));
        }
        params::get_parameter(&self.snapshot(), name)
    }

    /// Applies `changes` to a copy of the scenario, all or nothing: the new scenario, or the
    /// first refusal.
    pub fn try_set(&self, changes: &[(String, RosValue)]) -> Result<Scenario, SetError> {
        let mut s = self.snapshot();
        let active = self.mission_active.load(Ordering::SeqCst);
        let whole = !self
            .managed
            .as_ref()
            .is_some_and(|unconfigured| unconfigured.load(Ordering::SeqCst));
        for (name, value) in changes {
            if active && MISSION_PARAMETERS.contains(&name.as_str()) {
                return Err(SetError::MissionFixed { name: name.clone() });
            }
            set_checked(&mut s, name, value, whole)?;
        }
        Ok(s)
    }

    fn commit(&self, s: &Scenario) {
        *self.live() = s.clone();
    }
}

/// One parameter of a `set_parameters` request applied to `s`: what every set goes through
/// (read-only and undeclared names, unsupported types, the validator).
pub fn set_one(s: &mut Scenario, name: &str, value: &RosValue) -> Result<(), SetError> {
    set_checked(s, name, value, true)
}

/// As [`set_one`]; `whole: false` only type-checks the value (a managed node while
/// unconfigured: configure validates the scenario).
fn set_checked(
    s: &mut Scenario,
    name: &str,
    value: &RosValue,
    whole: bool,
) -> Result<(), SetError> {
    if name == USE_SIM_TIME {
        return Err(SetError::ReadOnly {
            name: USE_SIM_TIME,
            what: "the clock",
            example: "true",
        });
    }
    if name == MANAGED {
        return Err(SetError::ReadOnly {
            name: MANAGED,
            what: "managed (lifecycle) mode",
            example: "true",
        });
    }
    if name == STATE_FILE {
        return Err(SetError::ReadOnly {
            name: STATE_FILE,
            what: "the mission state file",
            example: "PATH",
        });
    }
    if params::get_parameter(s, name).is_none() {
        return Err(SetError::Undeclared { name: name.into() });
    }
    let v = from_ros(value).ok_or_else(|| SetError::UnsupportedKind {
        name: name.into(),
        kind: if matches!(value, RosValue::NotSet) {
            "unset"
        } else {
            "byte array"
        },
    })?;
    Ok(if whole {
        params::set_parameter(s, name, &v)
    } else {
        params::assign_parameter(s, name, &v)
    }?)
}

/// A scenario value as ros2-client's.
fn to_ros(v: &ParamValue) -> RosValue {
    match v {
        ParamValue::Bool(b) => RosValue::Boolean(*b),
        ParamValue::Integer(i) => RosValue::Integer(*i),
        ParamValue::Double(d) => RosValue::Double(*d),
        ParamValue::String(s) => RosValue::String(s.clone()),
        ParamValue::BoolArray(v) => RosValue::BooleanArray(v.clone()),
        ParamValue::IntegerArray(v) => RosValue::IntegerArray(v.clone()),
        ParamValue::DoubleArray(v) => RosValue::DoubleArray(v.clone()),
        ParamValue::StringArray(v) => RosValue::StringArray(v.clone()),
    }
}

/// ros2-client's value as a scenario value (`None` for unset and byte arrays).
fn from_ros(v: &RosValue) -> Option<ParamValue> {
    Some(match v {
        RosValue::Boolean(b) => ParamValue::Bool(*b),
        RosValue::Integer(i) => ParamValue::Integer(*i),
        RosValue::Double(d) => ParamValue::Double(*d),
        RosValue::String(s) => ParamValue::String(s.clone()),
        RosValue::BooleanArray(v) => ParamValue::BoolArray(v.clone()),
        RosValue::IntegerArray(v) => ParamValue::IntegerArray(v.clone()),
        RosValue::DoubleArray(v) => ParamValue::DoubleArray(v.clone()),
        RosValue::StringArray(v) => ParamValue::StringArray(v.clone()),
        RosValue::NotSet | RosValue::ByteArray(_) => return None,
    })
}

/// The `rcl_interfaces/msg/ParameterType` of a value.
fn type_code(v: &ParamValue) -> u8 {
    to_ros(v).to_parameter_type() as u8
}

/// The descriptor of `name` (type `NOT_SET` and no description if it is not declared).
pub fn descriptor(store: &Store, name: &str) -> raw::ParameterDescriptor {
    let mut d = raw::ParameterDescriptor {
        name: name.to_string(),
        r#type: NOT_SET,
        description: String::new(),
        additional_constraints: String::new(),
        read_only: false,
        dynamic_typing: false,
        integer_range: vec![],
        floating_point_range: vec![],
    };
    let Some(value) = store.value(name) else {
        return d;
    };
    d.r#type = type_code(&value);
    if name == USE_SIM_TIME {
        d.description = "use the /clock topic's time (rosgraph_msgs/msg/Clock)".into();
        d.additional_constraints = "read at start-up".into();
        d.read_only = true;
        return d;
    }
    if name == MANAGED {
        d.description = "a managed (lifecycle) node: starts unconfigured and plans and sends \
                         setpoints only while active (docs/node.md, managed mode)"
            .into();
        d.additional_constraints = "read at start-up".into();
        d.read_only = true;
        return d;
    }
    if name == STATE_FILE {
        d.description = "file the mission state is saved to at every plan and slot, and \
                         resumed from at start-up (empty: none)"
            .into();
        d.additional_constraints = "read at start-up".into();
        d.read_only = true;
        return d;
    }
    if MISSION_PARAMETERS.contains(&name) {
        d.additional_constraints = MISSION_FIXED.into();
    }
    if let Some(info) = params::PARAMETERS.iter().find(|p| p.name == name) {
        d.description = if info.unit.is_empty() {
            info.description.to_string()
        } else {
            format!("{} [{}]", info.description, info.unit)
        };
    }
    let mut constraints = match params::bounds(name) {
        Bounds::Positive => "finite and > 0".to_string(),
        Bounds::AtLeast(min) => {
            d.floating_point_range = float_range(min, f64::MAX);
            format!("finite and >= {min}")
        }
        Bounds::Range { min, max } => {
            d.floating_point_range = float_range(min, max);
            format!("from {min} to {max}")
        }
        Bounds::Integer { min, max } => {
            d.integer_range = vec![raw::IntegerRange {
                from_value: min,
                to_value: max,
                step: 0,
            }];
            format!("integer from {min} to {max}")
        }
        Bounds::FiniteOrInfinity => "finite, or .inf for no cap".to_string(),
        Bounds::NonEmpty => "not empty".to_string(),
        // A bool has no range (the fallback rule is the numbers' one).
        Bounds::Finite if matches!(value, ParamValue::Bool(_)) => "true or false".to_string(),
        Bounds::Finite => "finite".to_string(),
    };
    constraints.push_str(WHOLE_SCENARIO);
    d.additional_constraints.push_str(&constraints);
    d
}

/// A descriptor's `floating_point_range`: from `from` to `to`, inclusive, any step.
fn float_range(from: f64, to: f64) -> Vec<raw::FloatingPointRange> {
    vec![raw::FloatingPointRange {
        from_value: from,
        to_value: to,
        step: 0.0,
    }]
}

/// The names a `list_parameters` request asks for: all, or those equal to a prefix or below
/// it (`prefix.`). Depth is moot: no declared name has a dot.
fn listed(names: Vec<String>, prefixes: &[String]) -> Vec<String> {
    if prefixes.is_empty() {
        return names;
    }
    names
        .into_iter()
        .filter(|n| {
            prefixes
                .iter()
                .any(|p| n == p || n.starts_with(&format!("{p}.")))
        })
        .collect()
}

fn result(r: Result<(), SetError>) -> raw::SetParametersResult {
    match r {
        Ok(()) => raw::SetParametersResult {
            successful: true,
            reason: String::new(),
        },
        Err(e) => raw::SetParametersResult {
            successful: false,
            reason: Chain(&e).to_string(),
        },
    }
}

/// The six services and the events publisher.
pub struct Services {
    get: Server<GetParametersRequest, GetParametersResponse>,
    types: Server<GetParameterTypesRequest, GetParameterTypesResponse>,
    set: Server<SetParametersRequest, SetParametersResponse>,
    atomic: Server<SetParametersRequest, SetParametersAtomicallyResponse>,
    list: Server<ListParametersRequest, ListParametersResponse>,
    describe: Server<DescribeParametersRequest, DescribeParametersResponse>,
    events: Publisher<raw::ParameterEvent>,
    node_name: String,
}

/// rclcpp's `ParameterEventsQoS`.
const EVENTS_QOS: QosProfile = QosProfile {
    reliability: Reliability::Reliable {
        when_full: WhenFull::DEFAULT,
    },
    durability: Durability::Volatile,
    history: History::KeepLast { depth: 1000 },
    ..QosProfile::subscription_default()
};

impl Services {
    /// Creates `~/get_parameters` ... `~/describe_parameters` and the `/parameter_events`
    /// writer on `node`, whose fully qualified name is `node_name`.
    pub fn create(node: &mut Node, node_name: &str, qos: &QosProfile) -> Result<Self, SetupError> {
        fn err<E: std::fmt::Debug>(what: &str) -> impl FnOnce(E) -> SetupError {
            setup(format!("parameter service {what}"))
        }
        let name = |service: &str| Name::new(node_name, service).map_err(err(service));
        let ty = |t: &str| ServiceTypeName::new("rcl_interfaces", t);
        let m = ServiceMapping::Enhanced;
        macro_rules! server {
            ($service:literal, $type:literal) => {
                node.create_server(m, &name($service)?, &ty($type), qos.clone(), qos.clone())
                    .map_err(err($service))?
            };
        }
        let get = server!("get_parameters", "GetParameters");
        let types = server!("get_parameter_types", "GetParameterTypes");
        let set = server!("set_parameters", "SetParameters");
        let atomic = server!("set_parameters_atomically", "SetParametersAtomically");
        let list = server!("list_parameters", "ListParameters");
        let describe = server!("describe_parameters", "DescribeParameters");
        let topic = node
            .create_topic(
                &Name::new("/", "parameter_events").map_err(err("parameter_events"))?,
                MessageTypeName::new("rcl_interfaces", "ParameterEvent"),
                &EVENTS_QOS,
            )
            .map_err(err("parameter_events"))?;
        let events = node
            .create_publisher(&topic, None)
            .map_err(err("parameter_events"))?;
        Ok(Services {
            get,
            types,
            set,
            atomic,
            list,
            describe,
            events,
            node_name: node_name.to_string(),
        })
    }

    /// Answers requests until the node stops; every accepted set goes to `applied` as
    /// (name, whole new scenario).
    pub async fn serve(self, store: Store, applied: UnboundedSender<(String, Scenario)>) {
        let mut get = Box::pin(self.get.receive_request_stream());
        let mut types = Box::pin(self.types.receive_request_stream());
        let mut set = Box::pin(self.set.receive_request_stream());
        let mut atomic = Box::pin(self.atomic.receive_request_stream());
        let mut list = Box::pin(self.list.receive_request_stream());
        let mut describe = Box::pin(self.describe.receive_request_stream());
        loop {
            // A reply that cannot be sent (the client left) is not the node's failure.
            tokio::select! {
                Some(Ok((id, req))) = get.next() => {
                    let values = req.names.iter().map(|n| raw_value(store.value(n))).collect();
                    drop(self.get.async_send_response(id, GetParametersResponse { values }).await);
                }
                Some(Ok((id, req))) = types.next() => {
                    let values = req.names.iter().map(|n| store.value(n).as_ref().map_or(NOT_SET, type_code)).collect();
                    drop(self.types.async_send_response(id, GetParameterTypesResponse { values }).await);
                }
                Some(Ok((id, req))) = list.next() => {
                    let names = listed(store.names(), &req.prefixes);
                    let result = ListParametersResult { names, prefixes: vec![] };
                    drop(self.list.async_send_response(id, ListParametersResponse { result }).await);
                }
                Some(Ok((id, req))) = describe.next() => {
                    let values = req.names.iter().map(|n| descriptor(&store, n)).collect();
                    drop(self.describe.async_send_response(id, DescribeParametersResponse { values }).await);
                }
                Some(Ok((id, req))) = set.next() => {
                    // Each parameter on its own, in order, as rclcpp's set_parameters.
                    let mut results = Vec::with_capacity(req.parameter.len());
                    for p in &req.parameter {
                        let change = vec![(p.name.clone(), RosValue::from(p.value.clone()))];
                        let r = store.try_set(&change).map(|s| self.apply(&store, &applied, &change, &s));
                        results.push(result(r));
                    }
                    drop(self.set.async_send_response(id, SetParametersResponse { results }).await);
                }
                Some(Ok((id, req))) = atomic.next() => {
                    let changes: Vec<(String, RosValue)> = req
                        .parameter
                        .iter()
                        .map(|p| (p.name.clone(), RosValue::from(p.value.clone())))
                        .collect();
                    let r = store.try_set(&changes).map(|s| self.apply(&store, &applied, &changes, &s));
                    drop(self.atomic.async_send_response(id, SetParametersAtomicallyResponse { result: result(r) }).await);
                }
                else => break,
            }
        }
    }

    fn apply(
        &self,
        store: &Store,
        applied: &UnboundedSender<(String, Scenario)>,
        changes: &[(String, RosValue)],
        s: &Scenario,
    ) {
        store.commit(s);
        for (name, _) in changes {
            drop(applied.send((name.clone(), s.clone())));
        }
        let changed_parameters = changes
            .iter()
            .map(|(name, _)| raw::Parameter {
                name: name.clone(),
                value: raw_value(store.value(name)),
            })
            .collect();
        drop(self.events.publish(raw::ParameterEvent {
            stamp: Time::now(),
            node: self.node_name.clone(),
            new_parameters: vec![],
            changed_parameters,
            deleted_parameters: vec![],
        }));
    }
}

fn raw_value(v: Option<ParamValue>) -> raw::ParameterValue {
    raw::ParameterValue::from(v.as_ref().map_or(RosValue::NotSet, to_ros))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn store() -> Store {
        Store {
            scenario: Arc::new(Mutex::new(Scenario::paper())),
            use_sim_time: false,
            state_file: String::new(),
            mission_active: Arc::new(AtomicBool::new(false)),
            managed: None,
        }
    }

    #[test]
    fn every_parameter_is_described_with_its_unit_and_bounds() {
        let st = store();
        for name in st.names() {
            let d = descriptor(&st, &name);
            assert_ne!(d.r#type, NOT_SET, "{name}");
            assert!(!d.description.is_empty(), "{name} has no description");
        }
        let h = descriptor(&st, "horizon_s");
        assert!(h.description.contains("[s]"), "{}", h.description);
        assert!(h.additional_constraints.contains("> 0"));
        let it = descriptor(&st, "max_iterations");
        assert_eq!(it.r#type, ParameterType::Integer as u8);
        assert_eq!(it.integer_range.len(), 1);
        assert_eq!(it.integer_range[0].from_value, 1);
        let th = descriptor(&st, "replan_threshold_m");
        assert_eq!(th.floating_point_range[0].from_value, 0.0);
        assert!(descriptor(&st, USE_SIM_TIME).read_only);
        assert!(descriptor(&st, STATE_FILE).read_only);
        assert_eq!(
            descriptor(&st, STATE_FILE).r#type,
            ParameterType::String as u8
        );
        assert_eq!(descriptor(&st, "no_such").r#type, NOT_SET);
    }

    #[test]
    fn sets_are_all_or_nothing_and_name_what_was_wrong() {
        let st = store();
        let good = ("c2".to_string(), RosValue::Double(2300.0));
        let bad = ("slot_s".to_string(), RosValue::Double(-1.0));
        let err = st.try_set(&[good.clone(), bad]).unwrap_err();
        let range = |e: &SetError| match e {
            SetError::Invalid(ParamsError::OutOfRange { name, .. }) => Some(name.clone()),
            _ => None,
        };
        assert_eq!(range(&err).as_deref(), Some("slot_s"), "{err}");
        let err = Chain(&err).to_string();
        assert!(err.contains("slot_s"), "{err}");
        assert_eq!(
            st.snapshot(),
            Scenario::paper(),
            "a refused set changes nothing"
        );
        let s = st.try_set(&[good]).unwrap();
        assert_eq!(s.c2, 2300.0);
        let unknown = st
            .try_set(&[("nope".into(), RosValue::Double(1.0))])
            .unwrap_err();
        assert!(matches!(&unknown, SetError::Undeclared { name } if name == "nope"));
        let unknown = unknown.to_string();
        assert!(
            unknown.contains("'nope'") && unknown.contains("not declared"),
            "{unknown}"
        );
        let sim = st
            .try_set(&[(USE_SIM_TIME.into(), RosValue::Boolean(true))])
            .unwrap_err()
            .to_string();
        assert!(sim.contains("read only"), "{sim}");
        let state = st
            .try_set(&[(STATE_FILE.into(), RosValue::String("/tmp/x".into()))])
            .unwrap_err()
            .to_string();
        assert!(state.contains("'state_file' is read only"), "{state}");
        let wrong = st
            .try_set(&[("c2".into(), RosValue::String("x".into()))])
            .unwrap_err();
        assert!(matches!(
            &wrong,
            SetError::Invalid(ParamsError::WrongType { .. })
        ));
        let wrong = Chain(&wrong).to_string();
        assert!(wrong.contains("c2"), "{wrong}");
        // While a mission flies, what fixes it is refused; the rest is not.
        st.mission_active.store(true, Ordering::SeqCst);
        let slot = st
            .try_set(&[("slot_s".into(), RosValue::Double(0.5))])
            .unwrap_err();
        assert!(matches!(&slot, SetError::MissionFixed { name } if name == "slot_s"));
        let slot = slot.to_string();
        assert!(
            slot.contains("slot_s") && slot.contains("mission"),
            "{slot}"
        );
        assert!(st
            .try_set(&[("c2".into(), RosValue::Double(2300.0))])
            .is_ok());
    }

    #[test]
    fn list_prefixes_select_names() {
        let names = vec!["a".to_string(), "a.b".into(), "ab".into()];
        assert_eq!(listed(names.clone(), &[]), names);
        assert_eq!(
            listed(names, &["a".into()]),
            vec!["a".to_string(), "a.b".into()]
        );
    }
}
