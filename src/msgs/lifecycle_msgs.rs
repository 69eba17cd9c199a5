//! `lifecycle_msgs` (Jazzy, rcl_interfaces 2.0): the messages and service parts a managed
//! node serves (`~/change_state`, `~/get_state`, `~/get_available_states`,
//! `~/get_available_transitions`, `~/get_transition_graph`, `~/transition_event`). The texts
//! are Jazzy's, copied verbatim; [`TEXTS`] gives them to the type hashes and descriptions.

use serde::{Deserialize, Serialize};

/// Jazzy's `lifecycle_msgs/msg/State.msg`.
pub const STATE_DEFINITION: &str = r#"# Primary state definitions as depicted in:
# http://design.ros2.org/articles/node_lifecycle.html

# These are the primary states. State changes can only be requested when the
# node is in one of these states.

# Indicates state has not yet been set.
uint8 PRIMARY_STATE_UNKNOWN = 0

# This is the life cycle state the node is in immediately after being
# instantiated.
uint8 PRIMARY_STATE_UNCONFIGURED = 1

# This state represents a node that is not currently performing any processing.
uint8 PRIMARY_STATE_INACTIVE = 2

# This is the main state of the node's life cycle. While in this state, the node
# performs any processing, responds to service requests, reads and processes
# data, produces output, etc.
uint8 PRIMARY_STATE_ACTIVE = 3

# The finalized state is the state in which the node ends immediately before
# being destroyed.
uint8 PRIMARY_STATE_FINALIZED = 4

# Temporary intermediate states. When a transition is requested, the node
# changes its state into one of these states.

# In this transition state the node's onConfigure callback will be called to
# allow the node to load its configuration and conduct any required setup.
uint8 TRANSITION_STATE_CONFIGURING = 10

# In this transition state the node's callback onCleanup will be called to clear
# all state and return the node to a functionally equivalent state as when
# first created.
uint8 TRANSITION_STATE_CLEANINGUP = 11

# In this transition state the callback onShutdown will be executed to do any
# cleanup necessary before destruction.
uint8 TRANSITION_STATE_SHUTTINGDOWN = 12

# In this transition state the callback onActivate will be executed to do any
# final preparations to start executing.
uint8 TRANSITION_STATE_ACTIVATING = 13

# In this transition state the callback onDeactivate will be executed to do any
# cleanup to start executing, and reverse the onActivate changes.
uint8 TRANSITION_STATE_DEACTIVATING = 14

# This transition state is where any error may be cleaned up.
uint8 TRANSITION_STATE_ERRORPROCESSING = 15

# The state id value from the above definitions.
uint8 id

# A text label of the state.
string label
"#;
/// Jazzy's `lifecycle_msgs/msg/Transition.msg`.
pub const TRANSITION_DEFINITION: &str = r#"# Default values for transitions as described in:
# http://design.ros2.org/articles/node_lifecycle.html

# Reserved [0-9], publicly available transitions.
# When a node is in one of these primary states, these transitions can be
# invoked.

# This transition will instantiate the node, but will not run any code beyond
# the constructor.
uint8 TRANSITION_CREATE = 0

# The node's onConfigure callback will be called to allow the node to load its
# configuration and conduct any required setup.
uint8 TRANSITION_CONFIGURE = 1

# The node's callback onCleanup will be called in this transition to allow the
# node to load its configuration and conduct any required setup.
uint8 TRANSITION_CLEANUP = 2

# The node's callback onActivate will be executed to do any final preparations
# to start executing.
uint8 TRANSITION_ACTIVATE = 3

# The node's callback onDeactivate will be executed to do any cleanup to start
# executing, and reverse the onActivate changes.
uint8 TRANSITION_DEACTIVATE = 4

# This signals shutdown during an unconfigured state, the node's callback
# onShutdown will be executed to do any cleanup necessary before destruction.
uint8 TRANSITION_UNCONFIGURED_SHUTDOWN  = 5

# This signals shutdown during an inactive state, the node's callback onShutdown
# will be executed to do any cleanup necessary before destruction.
uint8 TRANSITION_INACTIVE_SHUTDOWN = 6

# This signals shutdown during an active state, the node's callback onShutdown
# will be executed to do any cleanup necessary before destruction.
uint8 TRANSITION_ACTIVE_SHUTDOWN = 7

# This transition will simply cause the deallocation of the node.
uint8 TRANSITION_DESTROY = 8

# Reserved [10-69], private transitions
# These transitions are not publicly available and cannot be invoked by a user.
# The following transitions are implicitly invoked based on the callback
# feedback of the intermediate transition states.
uint8 TRANSITION_ON_CONFIGURE_SUCCESS = 10
uint8 TRANSITION_ON_CONFIGURE_FAILURE = 11
uint8 TRANSITION_ON_CONFIGURE_ERROR = 12

uint8 TRANSITION_ON_CLEANUP_SUCCESS = 20
uint8 TRANSITION_ON_CLEANUP_FAILURE = 21
uint8 TRANSITION_ON_CLEANUP_ERROR = 22

uint8 TRANSITION_ON_ACTIVATE_SUCCESS = 30
uint8 TRANSITION_ON_ACTIVATE_FAILURE = 31
uint8 TRANSITION_ON_ACTIVATE_ERROR = 32

uint8 TRANSITION_ON_DEACTIVATE_SUCCESS = 40
uint8 TRANSITION_ON_DEACTIVATE_FAILURE = 41
uint8 TRANSITION_ON_DEACTIVATE_ERROR = 42

uint8 TRANSITION_ON_SHUTDOWN_SUCCESS = 50
uint8 TRANSITION_ON_SHUTDOWN_FAILURE = 51
uint8 TRANSITION_ON_SHUTDOWN_ERROR = 52

uint8 TRANSITION_ON_ERROR_SUCCESS = 60
uint8 TRANSITION_ON_ERROR_FAILURE = 61
uint8 TRANSITION_ON_ERROR_ERROR = 62

# Reserved [90-99]. Transition callback success values.
# These return values ought to be set as a return value for each callback.
# Depending on which return value, the transition will be executed correctly or
# fallback/error callbacks will be triggered.

# The transition callback successfully performed its required functionality.
uint8 TRANSITION_CALLBACK_SUCCESS = 97

# The transition callback failed to perform its required functionality.
uint8 TRANSITION_CALLBACK_FAILURE = 98

# The transition callback encountered an error that requires special cleanup, if
# possible.
uint8 TRANSITION_CALLBACK_ERROR = 99

##
## Fields
##

# The transition id from above definitions.
uint8 id

# A text label of the transition.
string label
"#;
/// Jazzy's `lifecycle_msgs/msg/TransitionDescription.msg`.
pub const TRANSITION_DESCRIPTION_DEFINITION: &str = r#"# The transition id and label of this description.
Transition transition

# The current state from which this transition transitions.
State start_state

# The desired target state of this transition.
State goal_state
"#;
/// Jazzy's `lifecycle_msgs/msg/TransitionEvent.msg`.
pub const TRANSITION_EVENT_DEFINITION: &str = r#"# The time point at which this event occurred.
uint64 timestamp

# The id and label of this transition event.
Transition transition

# The starting state from which this event transitioned.
State start_state

# The end state of this transition event.
State goal_state
"#;
/// The request part of Jazzy's `lifecycle_msgs/srv/ChangeState.srv`.
const CHANGE_STATE_REQUEST: &str = r#"# The requested transition.
#
# This change state service will fail if the transition is not possible.
Transition transition
"#;
/// The response part of Jazzy's `lifecycle_msgs/srv/ChangeState.srv`.
const CHANGE_STATE_RESPONSE: &str = r#"
# Indicates whether the service was able to initiate the state transition
bool success
"#;
/// The request part of Jazzy's `lifecycle_msgs/srv/GetState.srv`.
const GET_STATE_REQUEST: &str = r#""#;
/// The response part of Jazzy's `lifecycle_msgs/srv/GetState.srv`.
const GET_STATE_RESPONSE: &str = r#"# The current state-machine state of the node.
State current_state
"#;
/// The request part of Jazzy's `lifecycle_msgs/srv/GetAvailableStates.srv`.
const GET_AVAILABLE_STATES_REQUEST: &str = r#""#;
/// The response part of Jazzy's `lifecycle_msgs/srv/GetAvailableStates.srv`.
const GET_AVAILABLE_STATES_RESPONSE: &str = r#"# Array of possible states that can be transitioned to.
State[] available_states
"#;
/// The request part of Jazzy's `lifecycle_msgs/srv/GetAvailableTransitions.srv`.
const GET_AVAILABLE_TRANSITIONS_REQUEST: &str = r#""#;
/// The response part of Jazzy's `lifecycle_msgs/srv/GetAvailableTransitions.srv`.
const GET_AVAILABLE_TRANSITIONS_RESPONSE: &str = r#"# An array of the possible start_state-goal_state transitions
TransitionDescription[] available_transitions
"#;

/// `(pkg/kind/Type, .msg text)` of every type here (service parts as `Name_Request` and
/// `Name_Response`), for [`super::type_hash`].
pub const TEXTS: &[(&str, &str)] = &[
    ("lifecycle_msgs/msg/State", STATE_DEFINITION),
    ("lifecycle_msgs/msg/Transition", TRANSITION_DEFINITION),
    (
        "lifecycle_msgs/msg/TransitionDescription",
        TRANSITION_DESCRIPTION_DEFINITION,
    ),
    (
        "lifecycle_msgs/msg/TransitionEvent",
        TRANSITION_EVENT_DEFINITION,
    ),
    (
        "lifecycle_msgs/srv/ChangeState_Request",
        CHANGE_STATE_REQUEST,
    ),
    (
        "lifecycle_msgs/srv/ChangeState_Response",
        CHANGE_STATE_RESPONSE,
    ),
    ("lifecycle_msgs/srv/GetState_Request", GET_STATE_REQUEST),
    ("lifecycle_msgs/srv/GetState_Response", GET_STATE_RESPONSE),
    (
        "lifecycle_msgs/srv/GetAvailableStates_Request",
        GET_AVAILABLE_STATES_REQUEST,
    ),
    (
        "lifecycle_msgs/srv/GetAvailableStates_Response",
        GET_AVAILABLE_STATES_RESPONSE,
    ),
    (
        "lifecycle_msgs/srv/GetAvailableTransitions_Request",
        GET_AVAILABLE_TRANSITIONS_REQUEST,
    ),
    (
        "lifecycle_msgs/srv/GetAvailableTransitions_Response",
        GET_AVAILABLE_TRANSITIONS_RESPONSE,
    ),
];

/// The services a managed node serves (`~/get_transition_graph` has the
/// `GetAvailableTransitions` type).
pub const SERVICES: &[&str] = &[
    "lifecycle_msgs/srv/ChangeState",
    "lifecycle_msgs/srv/GetState",
    "lifecycle_msgs/srv/GetAvailableStates",
    "lifecycle_msgs/srv/GetAvailableTransitions",
];

/// `lifecycle_msgs/msg/State`: a state's id (`PRIMARY_STATE_*`, `TRANSITION_STATE_*`) and
/// rcl's label for it.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Eq, Default)]
pub struct State {
    pub id: u8,
    pub label: String,
}

/// `lifecycle_msgs/msg/Transition`: a transition's id (`TRANSITION_*`) and label.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Eq, Default)]
pub struct Transition {
    pub id: u8,
    pub label: String,
}

/// `lifecycle_msgs/msg/TransitionDescription`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Eq, Default)]
pub struct TransitionDescription {
    pub transition: Transition,
    pub start_state: State,
    pub goal_state: State,
}

/// `lifecycle_msgs/msg/TransitionEvent`: one leg of a transition (rcl fills only the states).
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Eq, Default)]
pub struct TransitionEvent {
    pub timestamp: u64,
    pub transition: Transition,
    pub start_state: State,
    pub goal_state: State,
}

/// `lifecycle_msgs/srv/ChangeState_Request`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Eq, Default)]
pub struct ChangeStateRequest {
    pub transition: Transition,
}

/// `lifecycle_msgs/srv/ChangeState_Response`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Eq, Default)]
pub struct ChangeStateResponse {
    pub success: bool,
}

/// The request of `GetState`, `GetAvailableStates` and `GetAvailableTransitions`: no
/// fields, so one `uint8` on the wire (as [`super::std_srvs::TriggerRequest`]).
#[derive(Serialize, Deserialize, Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct EmptyRequest {
    pub structure_needs_at_least_one_member: u8,
}

/// `lifecycle_msgs/srv/GetState_Response`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Eq, Default)]
pub struct GetStateResponse {
    pub current_state: State,
}

/// `lifecycle_msgs/srv/GetAvailableStates_Response`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Eq, Default)]
pub struct GetAvailableStatesResponse {
    pub available_states: Vec<State>,
}

/// `lifecycle_msgs/srv/GetAvailableTransitions_Response` (also `~/get_transition_graph`'s).
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Eq, Default)]
pub struct GetAvailableTransitionsResponse {
    pub available_transitions: Vec<TransitionDescription>,
}

impl ros2_client::Message for TransitionEvent {}
impl ros2_client::Message for ChangeStateRequest {}
impl ros2_client::Message for ChangeStateResponse {}
impl ros2_client::Message for EmptyRequest {}
impl ros2_client::Message for GetStateResponse {}
impl ros2_client::Message for GetAvailableStatesResponse {}
impl ros2_client::Message for GetAvailableTransitionsResponse {}
