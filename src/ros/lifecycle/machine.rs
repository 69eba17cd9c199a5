//! rcl_lifecycle's default state machine, pure: the states and transitions with rcl's ids
//! and labels (`default_state_machine.c`), what is valid from each state, and a change as
//! rclcpp_lifecycle runs it (the request's label over its id, the callback's outcome picking
//! the result transition, ERROR through errorprocessing).

/// A state: primary (1-4) or transition (10-15), with rcl's id.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    Unknown = 0,
    Unconfigured = 1,
    Inactive = 2,
    Active = 3,
    Finalized = 4,
    Configuring = 10,
    CleaningUp = 11,
    ShuttingDown = 12,
    Activating = 13,
    Deactivating = 14,
    ErrorProcessing = 15,
}

impl State {
    /// Every state, in rcl's registration order (`~/get_available_states`).
    pub const ALL: [State; 11] = [
        State::Unknown,
        State::Unconfigured,
        State::Inactive,
        State::Active,
        State::Finalized,
        State::Configuring,
        State::CleaningUp,
        State::ShuttingDown,
        State::Activating,
        State::Deactivating,
        State::ErrorProcessing,
    ];

    pub fn id(self) -> u8 {
        self as u8
    }

    /// rcl's label.
    pub fn label(self) -> &'static str {
        match self {
            State::Unknown => "unknown",
            State::Unconfigured => "unconfigured",
            State::Inactive => "inactive",
            State::Active => "active",
            State::Finalized => "finalized",
            State::Configuring => "configuring",
            State::CleaningUp => "cleaningup",
            State::ShuttingDown => "shuttingdown",
            State::Activating => "activating",
            State::Deactivating => "deactivating",
            State::ErrorProcessing => "errorprocessing",
        }
    }
}

/// What a transition's callback returned (`TRANSITION_CALLBACK_*`: 97, 98, 99).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    Success = 97,
    Failure = 98,
    /// No callback of this node returns it; the machine runs it as rcl does.
    #[cfg_attr(not(test), allow(dead_code))]
    Error = 99,
}

impl Outcome {
    /// The label of the result transition it takes.
    fn label(self) -> &'static str {
        match self {
            Outcome::Success => "transition_success",
            Outcome::Failure => "transition_failure",
            Outcome::Error => "transition_error",
        }
    }
}

/// One registered transition.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Transition {
    pub id: u8,
    pub label: &'static str,
    pub start: State,
    pub goal: State,
}

const fn t(id: u8, label: &'static str, start: State, goal: State) -> Transition {
    Transition {
        id,
        label,
        start,
        goal,
    }
}

use State::*;

/// rcl's transitions, in its registration order (`~/get_transition_graph`).
pub const TRANSITIONS: [Transition; 25] = [
    t(1, "configure", Unconfigured, Configuring),
    t(10, "transition_success", Configuring, Inactive),
    t(11, "transition_failure", Configuring, Unconfigured),
    t(12, "transition_error", Configuring, ErrorProcessing),
    t(2, "cleanup", Inactive, CleaningUp),
    t(20, "transition_success", CleaningUp, Unconfigured),
    t(21, "transition_failure", CleaningUp, Inactive),
    t(22, "transition_error", CleaningUp, ErrorProcessing),
    t(3, "activate", Inactive, Activating),
    t(30, "transition_success", Activating, Active),
    t(31, "transition_failure", Activating, Inactive),
    t(32, "transition_error", Activating, ErrorProcessing),
    t(4, "deactivate", Active, Deactivating),
    t(40, "transition_success", Deactivating, Inactive),
    t(41, "transition_failure", Deactivating, Active),
    t(42, "transition_error", Deactivating, ErrorProcessing),
    t(5, "shutdown", Unconfigured, ShuttingDown),
    t(6, "shutdown", Inactive, ShuttingDown),
    t(7, "shutdown", Active, ShuttingDown),
    t(50, "transition_success", ShuttingDown, Finalized),
    t(51, "transition_failure", ShuttingDown, Finalized),
    t(52, "transition_error", ShuttingDown, ErrorProcessing),
    t(60, "transition_success", ErrorProcessing, Unconfigured),
    t(61, "transition_failure", ErrorProcessing, Finalized),
    t(62, "transition_error", ErrorProcessing, Finalized),
];

/// The transitions valid from `state`, in registration order.
pub fn valid_from(state: State) -> impl Iterator<Item = &'static Transition> {
    TRANSITIONS.iter().filter(move |t| t.start == state)
}

/// What a transition state's callback does: configure, cleanup, activate, deactivate,
/// shutdown (from `from`), or error processing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Step {
    Configure,
    Cleanup,
    Activate,
    Deactivate,
    Shutdown { from: State },
    Error,
}

fn step_of(state: State, from: State) -> Option<Step> {
    Some(match state {
        Configuring => Step::Configure,
        CleaningUp => Step::Cleanup,
        Activating => Step::Activate,
        Deactivating => Step::Deactivate,
        ShuttingDown => Step::Shutdown { from },
        ErrorProcessing => Step::Error,
        _ => return None,
    })
}

/// Why a change was refused; nothing changed.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum Refusal {
    #[error("no transition labelled '{label}' from state {}", state.label())]
    Label { label: String, state: State },
    #[error("transition {id} is not valid from state {}", state.label())]
    Id { id: u8, state: State },
}

/// A change that ran: its legs as (start, goal) (one per `~/transition_event`) and whether
/// it succeeded (the callback returned SUCCESS).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Change {
    pub legs: Vec<(State, State)>,
    pub success: bool,
}

/// The node's current state.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Machine {
    current: State,
}

impl Default for Machine {
    fn default() -> Self {
        Machine {
            current: Unconfigured,
        }
    }
}

impl Machine {
    pub fn current(&self) -> State {
        self.current
    }

    /// The transition a request names from the current state: a non-empty label wins over
    /// the id (rclcpp, as `ros2 service call` leaves the id 0).
    pub fn resolve(&self, id: u8, label: &str) -> Result<Transition, Refusal> {
        let mut valid = valid_from(self.current);
        if !label.is_empty() {
            return valid
                .find(|t| t.label == label)
                .copied()
                .ok_or(Refusal::Label {
                    label: label.to_string(),
                    state: self.current,
                });
        }
        valid.find(|t| t.id == id).copied().ok_or(Refusal::Id {
            id,
            state: self.current,
        })
    }

    /// Runs a requested transition: into its transition state, then `callback` there (and
    /// on ERROR, `callback` again in errorprocessing) and on by each outcome's result
    /// transition to a primary state.
    pub fn change(
        &mut self,
        id: u8,
        label: &str,
        mut callback: impl FnMut(Step) -> Outcome,
    ) -> Result<Change, Refusal> {
        let first = self.resolve(id, label)?;
        let from = self.current;
        let mut legs = vec![(first.start, first.goal)];
        self.current = first.goal;
        let mut success = None;
        while let Some(step) = step_of(self.current, from) {
            let outcome = callback(step);
            // The request's own callback decides the answer, not error processing's.
            success.get_or_insert(outcome == Outcome::Success);
            let next = valid_from(self.current)
                .find(|t| t.label == outcome.label())
                .copied()
                .expect("every transition state has the three result transitions");
            legs.push((next.start, next.goal));
            self.current = next.goal;
        }
        Ok(Change {
            legs,
            success: success.unwrap_or(false),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(m: &mut Machine, label: &str, outcome: Outcome) -> Change {
        m.change(0, label, |_| outcome).expect(label)
    }

    #[test]
    fn ids_and_labels_are_rcls() {
        let ids: Vec<u8> = State::ALL.iter().map(|s| s.id()).collect();
        assert_eq!(ids, [0, 1, 2, 3, 4, 10, 11, 12, 13, 14, 15]);
        assert_eq!(State::CleaningUp.label(), "cleaningup");
        let public: Vec<(u8, &str)> = TRANSITIONS
            .iter()
            .filter(|t| t.id < 10)
            .map(|t| (t.id, t.label))
            .collect();
        assert_eq!(
            public,
            [
                (1, "configure"),
                (2, "cleanup"),
                (3, "activate"),
                (4, "deactivate"),
                (5, "shutdown"),
                (6, "shutdown"),
                (7, "shutdown")
            ]
        );
        // Every transition state has success, failure and error, ids x0, x1, x2.
        for s in State::ALL.iter().filter(|s| s.id() >= 10) {
            let r: Vec<&str> = valid_from(*s).map(|t| t.label).collect();
            assert_eq!(
                r,
                [
                    "transition_success",
                    "transition_failure",
                    "transition_error"
                ]
            );
        }
    }

    #[test]
    fn valid_transitions_per_primary_state() {
        let labels = |s| valid_from(s).map(|t| (t.id, t.label)).collect::<Vec<_>>();
        assert_eq!(labels(Unconfigured), [(1, "configure"), (5, "shutdown")]);
        assert_eq!(
            labels(Inactive),
            [(2, "cleanup"), (3, "activate"), (6, "shutdown")]
        );
        assert_eq!(labels(Active), [(4, "deactivate"), (7, "shutdown")]);
        assert!(labels(Finalized).is_empty());
    }

    #[test]
    fn the_whole_cycle_with_two_legs_each() {
        let mut m = Machine::default();
        let c = run(&mut m, "configure", Outcome::Success);
        assert_eq!(
            c.legs,
            [(Unconfigured, Configuring), (Configuring, Inactive)]
        );
        assert!(c.success);
        let c = run(&mut m, "activate", Outcome::Success);
        assert_eq!(c.legs, [(Inactive, Activating), (Activating, Active)]);
        run(&mut m, "deactivate", Outcome::Success);
        assert_eq!(m.current(), Inactive);
        run(&mut m, "cleanup", Outcome::Success);
        assert_eq!(m.current(), Unconfigured);
        let mut steps = Vec::new();
        let c = m
            .change(0, "shutdown", |s| {
                steps.push(s);
                Outcome::Success
            })
            .unwrap();
        assert_eq!(steps, [Step::Shutdown { from: Unconfigured }]);
        assert_eq!(
            c.legs,
            [(Unconfigured, ShuttingDown), (ShuttingDown, Finalized)]
        );
        assert!(m.resolve(0, "configure").is_err());
    }

    #[test]
    fn failures_go_where_rcl_sends_them() {
        let mut m = Machine::default();
        let c = run(&mut m, "configure", Outcome::Failure);
        assert!(!c.success);
        assert_eq!(m.current(), Unconfigured);
        run(&mut m, "configure", Outcome::Success);
        run(&mut m, "activate", Outcome::Failure);
        assert_eq!(m.current(), Inactive);
        run(&mut m, "cleanup", Outcome::Failure);
        assert_eq!(m.current(), Inactive);
        run(&mut m, "activate", Outcome::Success);
        run(&mut m, "deactivate", Outcome::Failure);
        assert_eq!(m.current(), Active);
        let c = run(&mut m, "shutdown", Outcome::Failure);
        assert_eq!(m.current(), Finalized);
        assert!(!c.success);
    }

    #[test]
    fn errors_go_through_errorprocessing() {
        let mut m = Machine::default();
        let mut outcomes = [Outcome::Error, Outcome::Success].into_iter();
        let mut steps = Vec::new();
        let c = m
            .change(1, "", |s| {
                steps.push(s);
                outcomes.next().unwrap()
            })
            .unwrap();
        assert_eq!(steps, [Step::Configure, Step::Error]);
        assert_eq!(
            c.legs,
            [
                (Unconfigured, Configuring),
                (Configuring, ErrorProcessing),
                (ErrorProcessing, Unconfigured)
            ]
        );
        assert!(!c.success, "an error is not a success even when processed");
        // Error processing that fails finalizes the node.
        let mut outcomes = [Outcome::Error, Outcome::Failure].into_iter();
        m.change(1, "", |_| outcomes.next().unwrap()).unwrap();
        assert_eq!(m.current(), Finalized);
    }

    #[test]
    fn the_label_wins_over_the_id_and_invalid_ones_change_nothing() {
        let mut m = Machine::default();
        // id 3 (activate) with label configure: configure.
        let c = m.change(3, "configure", |_| Outcome::Success).unwrap();
        assert_eq!(c.legs[0], (Unconfigured, Configuring));
        // From inactive, "shutdown" is id 6; id 5 is refused.
        assert_eq!(m.resolve(0, "shutdown").unwrap().id, 6);
        assert_eq!(
            m.resolve(5, ""),
            Err(Refusal::Id {
                id: 5,
                state: Inactive
            })
        );
        let refused = m.change(4, "", |_| unreachable!()).unwrap_err();
        assert!(refused.to_string().contains("inactive"), "{refused}");
        assert!(m
            .change(0, "transition_success", |_| unreachable!())
            .is_err());
        assert!(m.change(0, "fly", |_| unreachable!()).is_err());
        assert_eq!(m.current(), Inactive);
    }
}
