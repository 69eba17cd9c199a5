//! The cores a multilevel plan's climbs share while they are finished side by side.
//!
//! Each climb runs on its own thread and computes only while it holds one of the plan's
//! cores. A climb that has been ranked (module `ranking`) but whose fine run goes on hands
//! its core over to a climb that has yet to begin, and waits for a core again: no fine run
//! goes on past its rank while a climb has yet to begin, and once all have begun a free core
//! takes up the best-ranked paused fine run. Which thread computes when changes nothing but
//! the time: a paused run goes on from where it paused.

use std::panic::{self, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering::SeqCst};
use std::sync::{Condvar, Mutex, MutexGuard};

/// The cores of one plan, and the climbs waiting for one.
pub struct Cores {
    state: Mutex<State>,
    changed: Condvar,
}

struct State {
    free: usize,
    /// The climb to begin next: they begin in the models' order.
    next: usize,
    /// The SEE each paused fine run was ranked at, by climb index.
    paused: Vec<Option<f64>>,
    /// Climbs that will not begin (their thread could not be started).
    skipped: Vec<bool>,
}

impl State {
    /// The next climb to begin is the first not skipped.
    fn skip_skipped(&mut self) {
        while self.next < self.skipped.len() && self.skipped[self.next] {
            self.next += 1;
        }
    }

    /// Whether some climb has yet to begin.
    fn to_begin(&self) -> bool {
        self.next < self.paused.len()
    }

    /// The paused run to go on first: the highest-ranked, ties to the earlier climb.
    fn best_paused(&self) -> Option<usize> {
        let mut best: Option<(usize, f64)> = None;
        for (i, see) in self.paused.iter().enumerate() {
            if let Some(see) = *see {
                if best.is_none_or(|(_, b)| see.total_cmp(&b).is_gt()) {
                    best = Some((i, see));
                }
            }
        }
        best.map(|(i, _)| i)
    }
}

impl Cores {
    /// `cores` cores (at least one) for `climbs` climbs, none begun.
    pub fn new(cores: usize, climbs: usize) -> Self {
        Cores {
            state: Mutex::new(State {
                free: cores.max(1),
                next: 0,
                paused: vec![None; climbs],
                skipped: vec![false; climbs],
            }),
            changed: Condvar::new(),
        }
    }

    fn lock(&self) -> MutexGuard<'_, State> {
        // A panic elsewhere leaves the counts whole (no change spans a call that can panic,
        // and a panicking `give_up` is undone): go on.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn wait<'a>(&self, st: MutexGuard<'a, State>) -> MutexGuard<'a, State> {
        self.changed.wait(st).unwrap_or_else(|e| e.into_inner())
    }

    /// Climb `i` waits for a core to begin, after every earlier climb has begun.
    fn begin(&self, i: usize) {
        let mut st = self.lock();
        while !(st.next == i && st.free > 0) {
            st = self.wait(st);
        }
        st.free -= 1;
        st.next += 1;
        st.skip_skipped();
        self.changed.notify_all();
    }

    /// Climb `i` will not begin: the climbs after it do not wait for it.
    pub fn skip(&self, i: usize) {
        let mut st = self.lock();
        st.skipped[i] = true;
        st.skip_skipped();
        self.changed.notify_all();
    }

    /// Climb `i`, holding a core and ranked at `see`, hands it over if a climb has yet to
    /// begin, and waits for one again until every climb has begun and no paused run ranks
    /// higher, or until `give_up` says it no longer needs one (checked whenever the cores or
    /// the ranks change, see [`Cores::changed`]). True if it holds a core afterwards.
    fn hand_over(&self, i: usize, see: f64, give_up: impl Fn() -> bool) -> bool {
        let mut st = self.lock();
        if !st.to_begin() {
            return true;
        }
        st.free += 1;
        st.paused[i] = Some(see);
        self.changed.notify_all();
        loop {
            // A panicking `give_up` leaves no paused run behind for the others to wait on.
            let give_up = match panic::catch_unwind(AssertUnwindSafe(&give_up)) {
                Ok(give_up) => give_up,
                Err(panic) => {
                    st.paused[i] = None;
                    self.changed.notify_all();
                    drop(st);
                    panic::resume_unwind(panic);
                }
            };
            if give_up {
                st.paused[i] = None;
                self.changed.notify_all();
                return false;
            }
            if st.free > 0 && !st.to_begin() && st.best_paused() == Some(i) {
                st.free -= 1;
                st.paused[i] = None;
                self.changed.notify_all();
                return true;
            }
            st = self.wait(st);
        }
    }

    /// A core is given back.
    fn release(&self) {
        let mut st = self.lock();
        st.free += 1;
        self.changed.notify_all();
    }

    /// Something a paused climb's `give_up` reads has changed.
    fn changed(&self) {
        let _st = self.lock();
        self.changed.notify_all();
    }
}

/// A core held by climb `index`, given back when dropped (a panicking climb's too, so the
/// others never wait for it).
pub struct Held<'a> {
    cores: &'a Cores,
    index: usize,
    held: AtomicBool,
}

impl<'a> Held<'a> {
    /// Climb `index` waits for a core to begin.
    pub fn begin(cores: &'a Cores, index: usize) -> Self {
        cores.begin(index);
        Held {
            cores,
            index,
            held: AtomicBool::new(true),
        }
    }

    /// A rank was recorded: paused climbs look again whether they are outranked.
    pub fn ranks_changed(&self) {
        self.cores.changed();
    }

    /// The climb, ranked at `see`, hands its core over to a climb yet to begin and waits for
    /// one again, or gives up (see [`Cores::hand_over`]); once given up it holds none.
    pub fn hand_over(&self, see: f64, give_up: impl Fn() -> bool) {
        // Not held while handed over: should `give_up` panic, the core is given back already.
        if self.held.swap(false, SeqCst) {
            let held = self.cores.hand_over(self.index, see, give_up);
            self.held.store(held, SeqCst);
        }
    }
}

impl Drop for Held<'_> {
    fn drop(&mut self) {
        if *self.held.get_mut() {
            self.cores.release();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_best_paused_run_goes_on_first_ties_to_the_earlier() {
        let st = |paused: Vec<Option<f64>>| State {
            free: 1,
            next: paused.len(),
            skipped: vec![false; paused.len()],
            paused,
        };
        assert_eq!(
            st(vec![Some(5.0), Some(7.0), None, Some(7.0)]).best_paused(),
            Some(1)
        );
        assert_eq!(st(vec![None, None]).best_paused(), None);
    }

    #[test]
    fn a_ranked_run_hands_its_core_to_the_climb_yet_to_begin_and_goes_on_after_it() {
        // One core: climb 0 holds it and is ranked; climb 1 has yet to begin.
        let cores = Cores::new(1, 2);
        let order = Mutex::new(Vec::new());
        std::thread::scope(|s| {
            let first = Held::begin(&cores, 0);
            s.spawn(|| {
                let _core = Held::begin(&cores, 1);
                order.lock().unwrap().push("climb 1 begins");
            });
            first.hand_over(1.0, || false);
            order.lock().unwrap().push("climb 0 goes on");
            // Every climb has begun: nothing to hand over to.
            first.hand_over(1.0, || panic!("not asked"));
        });
        assert_eq!(
            *order.lock().unwrap(),
            ["climb 1 begins", "climb 0 goes on"]
        );
        assert_eq!(cores.lock().free, 1, "every core given back");
    }

    #[test]
    fn a_paused_run_that_gives_up_holds_no_core() {
        let cores = Cores::new(1, 2);
        let outranked = AtomicBool::new(false);
        std::thread::scope(|s| {
            let first = Held::begin(&cores, 0);
            s.spawn(|| {
                let _core = Held::begin(&cores, 1);
                outranked.store(true, SeqCst);
                cores.changed();
            });
            first.hand_over(1.0, || outranked.load(SeqCst));
            assert!(!first.held.load(SeqCst));
        });
        assert_eq!(cores.lock().free, 1);
    }

    #[test]
    fn climbs_begin_in_order_whichever_thread_asks_first() {
        // One core: each climb records itself while it holds it.
        let cores = Cores::new(1, 4);
        let begun = Mutex::new(Vec::new());
        std::thread::scope(|s| {
            for i in (0..4).rev() {
                let (cores, begun) = (&cores, &begun);
                s.spawn(move || {
                    let _core = Held::begin(cores, i);
                    begun.lock().unwrap().push(i);
                });
            }
        });
        assert_eq!(begun.into_inner().unwrap(), [0, 1, 2, 3]);
        assert_eq!(cores.lock().free, 1);
    }

    #[test]
    fn a_skipped_climb_is_not_waited_for() {
        // Climb 1's thread could not be started: climb 2 begins after climb 0, and climb 0's
        // rank finds no climb yet to begin once climb 2 has.
        let cores = Cores::new(1, 3);
        cores.skip(1);
        let begun = Mutex::new(Vec::new());
        std::thread::scope(|s| {
            let first = Held::begin(&cores, 0);
            s.spawn(|| {
                let _core = Held::begin(&cores, 2);
                begun.lock().unwrap().push(2);
            });
            first.hand_over(1.0, || false);
            begun.lock().unwrap().push(0);
        });
        assert_eq!(begun.into_inner().unwrap(), [2, 0]);
        assert_eq!(cores.lock().free, 1);
    }

    #[test]
    fn a_panicking_give_up_gives_the_core_back_once_and_leaves_no_paused_run() {
        let cores = Cores::new(1, 2);
        std::thread::scope(|s| {
            let first = s.spawn(|| {
                let core = Held::begin(&cores, 0);
                // Climb 1 is yet to begin; the observer asked whether to give up panics.
                core.hand_over(1.0, || panic!("an observer panics"));
            });
            let _second = Held::begin(&cores, 1);
            assert!(
                first.join().is_err(),
                "the panic reaches the climb's thread"
            );
        });
        let st = cores.lock();
        assert_eq!(st.free, 1, "given back once");
        assert_eq!(st.paused, [None, None]);
    }
}
