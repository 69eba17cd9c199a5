//! The five lifecycle services and `~/transition_event`, with rcl's names and QoS
//! (`com_interface.c`: services and publisher on rmw's defaults, reliable, volatile, keep
//! last 10). The queries are answered here from the shared current state; a change is sent
//! to the node's loop, which runs it, and answered when it is done.

use std::sync::{Arc, Mutex, PoisonError};

use futures::StreamExt;
use ros2_client::service::Server;
use ros2_client::{
    MessageTypeName, Name, Node, Publisher, QosProfile, ServiceMapping, ServiceTypeName,
};
use tokio::sync::{mpsc, oneshot};

use super::machine::{valid_from, State, Transition, TRANSITIONS};
use crate::msgs::lifecycle_msgs as lm;
use crate::ros::setup::{setup, SetupError};

/// A change request for the node's loop: the requested transition, and where its answer
/// (`success`) goes.
pub type ChangeRequest = (lm::Transition, oneshot::Sender<bool>);

/// The state the queries read (the loop writes it).
pub type Current = Arc<Mutex<State>>;

pub fn state_msg(s: State) -> lm::State {
    lm::State {
        id: s.id(),
        label: s.label().into(),
    }
}

fn description(t: &Transition) -> lm::TransitionDescription {
    lm::TransitionDescription {
        transition: lm::Transition {
            id: t.id,
            label: t.label.into(),
        },
        start_state: state_msg(t.start),
        goal_state: state_msg(t.goal),
    }
}

/// `~/transition_event`'s message for one leg, as rcl fills it (states only).
pub fn event(start: State, goal: State) -> lm::TransitionEvent {
    lm::TransitionEvent {
        start_state: state_msg(start),
        goal_state: state_msg(goal),
        ..Default::default()
    }
}

type Query<R> = Server<lm::EmptyRequest, R>;

/// The servers, served by [`Services::serve`].
pub struct Services {
    change: Server<lm::ChangeStateRequest, lm::ChangeStateResponse>,
    get: Query<lm::GetStateResponse>,
    states: Query<lm::GetAvailableStatesResponse>,
    transitions: Query<lm::GetAvailableTransitionsResponse>,
    graph: Query<lm::GetAvailableTransitionsResponse>,
}

/// Creates the services of the node whose fully qualified name is `node_name`, and the
/// `~/transition_event` publisher.
pub fn create(
    node: &mut Node,
    node_name: &str,
    qos: &QosProfile,
) -> Result<(Services, Publisher<lm::TransitionEvent>), SetupError> {
    let fail = |what: &str| setup::<ros2_client::CreateError>(format!("lifecycle {what}"));
    let name = |n: &str| Name::new(node_name, n).map_err(setup(format!("lifecycle name {n}")));
    let ty = |t: &str| ServiceTypeName::new("lifecycle_msgs", t);
    let m = ServiceMapping::Enhanced;
    macro_rules! server {
        ($service:literal, $type:literal) => {
            node.create_server(m, &name($service)?, &ty($type), qos.clone(), qos.clone())
                .map_err(fail($service))?
        };
    }
    let services = Services {
        change: server!("change_state", "ChangeState"),
        get: server!("get_state", "GetState"),
        states: server!("get_available_states", "GetAvailableStates"),
        transitions: server!("get_available_transitions", "GetAvailableTransitions"),
        graph: server!("get_transition_graph", "GetAvailableTransitions"),
    };
    let topic = node
        .create_topic(
            &name("transition_event")?,
            MessageTypeName::new("lifecycle_msgs", "TransitionEvent"),
            qos,
        )
        .map_err(fail("transition_event"))?;
    let events = node
        .create_publisher(&topic, None)
        .map_err(fail("transition_event"))?;
    Ok((services, events))
}

impl Services {
    /// Answers until the node stops; changes go to `changes`.
    pub async fn serve(self, current: Current, changes: mpsc::UnboundedSender<ChangeRequest>) {
        let now = || *current.lock().unwrap_or_else(PoisonError::into_inner);
        let mut change = Box::pin(self.change.receive_request_stream());
        let mut get = Box::pin(self.get.receive_request_stream());
        let mut states = Box::pin(self.states.receive_request_stream());
        let mut transitions = Box::pin(self.transitions.receive_request_stream());
        let mut graph = Box::pin(self.graph.receive_request_stream());
        loop {
            // A reply that cannot be sent (the client left) is not the node's failure.
            tokio::select! {
                Some(Ok((id, req))) = change.next() => {
                    let (tx, rx) = oneshot::channel();
                    let success = changes.send((req.transition, tx)).is_ok()
                        && rx.await.unwrap_or(false);
                    drop(self.change.async_send_response(id, lm::ChangeStateResponse { success }).await);
                }
                Some(Ok((id, _))) = get.next() => {
                    let r = lm::GetStateResponse { current_state: state_msg(now()) };
                    drop(self.get.async_send_response(id, r).await);
                }
                Some(Ok((id, _))) = states.next() => {
                    let available_states = State::ALL.iter().map(|s| state_msg(*s)).collect();
                    let r = lm::GetAvailableStatesResponse { available_states };
                    drop(self.states.async_send_response(id, r).await);
                }
                Some(Ok((id, _))) = transitions.next() => {
                    let available_transitions = valid_from(now()).map(description).collect();
                    let r = lm::GetAvailableTransitionsResponse { available_transitions };
                    drop(self.transitions.async_send_response(id, r).await);
                }
                Some(Ok((id, _))) = graph.next() => {
                    let available_transitions = TRANSITIONS.iter().map(description).collect();
                    let r = lm::GetAvailableTransitionsResponse { available_transitions };
                    drop(self.graph.async_send_response(id, r).await);
                }
                else => break,
            }
        }
    }
}
