//! What the thread a solve runs on needs: the flag a newer trigger stops it with, and the
//! lower priority that keeps setpoints, diagnostics and services on time beside it.

/// A solve's stop flag: the planner checks it before each outer iteration.
#[derive(Debug, Default)]
pub(super) struct StopFlag(pub(super) std::sync::atomic::AtomicBool);

impl crate::planner::Observer for StopFlag {
    fn stop_requested(&self) -> bool {
        self.0.load(std::sync::atomic::Ordering::Relaxed)
    }
}

/// Nice value of the planner's threads: below the node's I/O, above idle work.
const SOLVER_NICE: libc::c_int = 10;

/// Lowers the calling thread's scheduling priority to [`SOLVER_NICE`] (Linux keeps a nice
/// value per thread; elsewhere, or if refused, the thread keeps its priority).
pub(super) fn lower_this_thread_priority() {
    #[cfg(target_os = "linux")]
    // SAFETY: gettid and setpriority take no pointers; failure only leaves the priority.
    unsafe {
        let tid = libc::gettid();
        libc::setpriority(libc::PRIO_PROCESS, tid as libc::id_t, SOLVER_NICE);
    }
}
