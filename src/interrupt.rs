//! SIGINT and SIGTERM during the CLI's long writes (`replay`, `make-bag`): the signal is
//! noted, the run stops at its next message, its partial output is removed (the bag
//! writer's guard), and the process exits with 128 + the signal number, as a shell expects.

use std::sync::atomic::{AtomicI32, Ordering};

static CAUGHT: AtomicI32 = AtomicI32::new(0);

extern "C" fn note(signal: libc::c_int) {
    // Only an atomic store: nothing else is safe in a signal handler.
    CAUGHT.store(signal, Ordering::SeqCst);
}

/// Notes SIGINT and SIGTERM from now on instead of dying at once.
pub fn install() {
    let handler = note as extern "C" fn(libc::c_int) as libc::sighandler_t;
    for signal in [libc::SIGINT, libc::SIGTERM] {
        // SAFETY: `note` only stores to an atomic, which is async-signal-safe.
        unsafe {
            libc::signal(signal, handler);
        }
    }
}

/// The signal caught since [`install`], if any: its name and number.
pub fn caught() -> Option<(&'static str, i32)> {
    match CAUGHT.load(Ordering::SeqCst) {
        0 => None,
        s if s == libc::SIGINT => Some(("SIGINT", s)),
        s => Some(("SIGTERM", s)),
    }
}
