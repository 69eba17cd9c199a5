//! Clocks and missed slots: slots that pass without a tick count as flown and are reported,
//! a clock gone back holds the setpoints, and the next slot boundary is exact.

use relay_planner::engine::{Engine, EngineConfig, Input, Output};

use crate::support::{drive, log_lines, replanning, requests, setpoints, short, start};

/// A door held up for longer than a slot ticks the engine a slot or more late. The slots in
/// between were flown under the plan in force: the ledger counts them as a tick per slot
/// would have, so their energy does not return to the next replan's budgets.
#[test]
fn slots_that_pass_without_a_tick_count_as_flown() {
    let s = short();
    let mut every = Engine::new(s.clone(), replanning());
    let mut late = Engine::new(s, replanning());
    start(&mut every);
    start(&mut late);
    for k in 1..=4 {
        drive(&mut every, f64::from(k), Input::Tick);
    }
    drive(&mut late, 1.0, Input::Tick);
    let out = drive(&mut late, 4.5, Input::Tick);
    let sent: Vec<u32> = setpoints(&out).iter().map(|sp| sp.slot).collect();
    assert_eq!(sent, vec![5], "only the slot in progress gets a setpoint");
    let warned = out
        .iter()
        .any(|o| matches!(o, Output::Log(_, m) if m.contains("slots 3..4 passed without a tick")));
    assert!(warned, "{out:?}");
    assert_eq!(late.flown().slots, 5);
    assert_eq!(late.flown(), every.flown());
    // The promise it keeps: the next replan gets the budgets it would have had.
    let budgets = |e: &mut Engine| {
        let out = e.handle(5.5, Input::ReplanRequested);
        let req = *requests(&out).first().expect("a replan is asked for");
        (
            req.scenario.source_power_avg_dbm,
            req.scenario.relay_power_avg_dbm,
        )
    };
    assert_eq!(budgets(&mut late), budgets(&mut every));
}

/// A replan ready before its first slot whose tick never came was no slow solve: it is
/// asked for again as it was, where one that finished after its slot began counts as late.
#[test]
fn a_plan_whose_slot_began_without_a_tick_is_not_a_late_plan() {
    let logs = |finish_at_s: f64| -> Vec<String> {
        let mut e = Engine::new(short(), replanning());
        start(&mut e);
        drive(&mut e, 1.0, Input::Tick);
        let out = e.handle(1.2, Input::ReplanRequested);
        let req = *requests(&out).first().expect("a replan is asked for");
        assert_eq!(req.first_slot, 3);
        let result = relay_planner::engine::solve(req);
        let id = req.id;
        let mut out = e.handle(
            finish_at_s,
            Input::SolveFinished {
                id,
                result,
                solve_time_s: 0.5,
            },
        );
        out.extend(e.handle(3.5, Input::Tick));
        log_lines(&out)
    };
    let in_time = logs(1.4);
    assert!(
        in_time
            .iter()
            .any(|m| m.contains("was ready for slot 3, but no tick came")),
        "{in_time:?}"
    );
    let late = logs(3.2);
    assert!(
        late.iter()
            .any(|m| m.contains("arrived after slot 3 began")),
        "{late:?}"
    );
}

/// A clock that misses slots at every message (a simulated clock faster than the door's
/// ticks) gives one warning a second, with the slots missed since the last.
#[test]
fn slots_missed_within_a_second_are_reported_in_the_next_line() {
    let mut s = short();
    s.slot_s = 0.5;
    let mut e = Engine::new(s, replanning());
    start(&mut e);
    let warnings = |out: &[Output]| -> Vec<String> {
        out.iter()
            .filter_map(|o| match o {
                Output::Log(_, m) if m.contains("without a tick") => Some(m.clone()),
                _ => None,
            })
            .collect()
    };
    // Slots of 0.5 s: 2.6 s is slot 6, 3.55 s slot 8, 4.7 s slot 10.
    assert_eq!(
        warnings(&drive(&mut e, 1.0, Input::Tick)),
        vec![
            "slot 2 passed without a tick (the clock moved 1.000 s since the last input, at \
             0.000 s): counted as flown under plan 1"
                .to_string()
        ]
    );
    assert_eq!(warnings(&drive(&mut e, 2.6, Input::Tick)).len(), 1);
    assert!(warnings(&drive(&mut e, 3.55, Input::Tick)).is_empty());
    let w = warnings(&drive(&mut e, 4.7, Input::Tick));
    assert_eq!(w.len(), 1);
    assert!(
        w[0].starts_with("slot 9 passed") && w[0].ends_with("(1 more since the last report)"),
        "{}",
        w[0]
    );
    assert_eq!(e.flown().slots, 10);
}

/// A clock gone back (a simulation reset, a bag played again) leaves the slots sent flown:
/// the next setpoint goes when its slot begins on the new clock, and the node says so once.
#[test]
fn a_clock_gone_back_holds_the_setpoints_until_the_next_slot_and_says_why() {
    let mut e = Engine::new(short(), replanning());
    start(&mut e);
    for now in [1.0, 2.0, 3.0] {
        drive(&mut e, now, Input::Tick);
    }
    assert_eq!(e.flown().slots, 4);
    let out = drive(&mut e, 1.5, Input::Tick);
    assert_eq!(
        log_lines(&out),
        vec![
            "the clock went back 1.500 s, from 3.000 s to 1.500 s (slot 2), after slot 4's \
             setpoint was sent: slot 5's setpoint goes when it begins, at 4.000 s"
                .to_string()
        ]
    );
    assert!(setpoints(&out).is_empty(), "{out:?}");
    // Forward again before slot 5, and back again within the same hold (a looped bag, two
    // clocks taking turns): nothing more to send or say.
    let quiet = |out: &[Output]| setpoints(out).is_empty() && log_lines(out).is_empty();
    for now in [2.5, 3.5, 1.5, 3.5] {
        let out = drive(&mut e, now, Input::Tick);
        assert!(quiet(&out), "{out:?}");
    }
    let out = drive(&mut e, 4.0, Input::Tick);
    let sent: Vec<u32> = setpoints(&out).iter().map(|sp| sp.slot).collect();
    assert_eq!(sent, vec![5]);
    assert!(log_lines(&out).is_empty(), "{out:?}");
    // Back within the slot in progress costs nothing: its setpoint is out either way.
    for now in [4.6, 4.2] {
        let out = drive(&mut e, now, Input::Tick);
        assert!(quiet(&out), "{out:?}");
    }
    assert_eq!(e.flown().slots, 5);
    // A hold after that one is told again.
    let out = drive(&mut e, 1.5, Input::Tick);
    let lines = log_lines(&out);
    assert_eq!(lines.len(), 1, "{out:?}");
    assert!(lines[0].contains("slot 6's setpoint goes"), "{out:?}");
}

/// The slot boundaries a scripted clock ticks at (`bench --anytime`, the replay) are where
/// the engine counts the next slot, whatever the rounding of the mission's start.
#[test]
fn the_next_boundary_is_the_first_time_of_the_next_slot() {
    for start_s in [0.0, 0.1 + 0.2, 2.157731366, 3.13779241, 1e5 + 1.0 / 3.0] {
        let mut e = Engine::new(short(), EngineConfig::default());
        let out = e.start(start_s);
        let Some(Output::SolveRequested(req)) = out.first() else {
            panic!("no start-up request: {out:?}");
        };
        e.handle(
            start_s,
            Input::SolveFinished {
                id: req.id,
                result: relay_planner::engine::solve(req),
                solve_time_s: 0.5,
            },
        );
        let mut now = start_s;
        for k in 1..=40 {
            assert_eq!(e.slot_at(now), Some(k), "start {start_s}");
            let b = e.next_boundary_s(now).expect("started");
            assert!(b > now);
            assert_eq!(e.slot_at(b), Some(k + 1), "start {start_s}, slot {k}");
            assert_eq!(
                e.slot_at(b.next_down()),
                Some(k),
                "start {start_s}, slot {k}"
            );
            now = b;
        }
    }
}
