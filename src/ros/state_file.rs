//! The node's mission state file (`state_file`): read at start-up to resume the mission it
//! holds, written (whole, then renamed into place) at every plan change and slot.

use std::io;
use std::path::{Path, PathBuf};

use thiserror::Error;

use crate::engine::state::{MissionState, StateError};
use crate::engine::Engine;
use crate::model::limits::MAX_TEXT_FILE_BYTES;
use crate::text_file::{read_text, ReadError};

/// Why the state file cannot be used: the node does not start (the path is the node's
/// error, [`super::NodeError::StateFile`]).
#[derive(Debug, Error)]
pub enum StateFileError {
    #[error("names a folder (it ends with '/'), not a file")]
    Folder,
    #[error("is a symbolic link to nothing usable")]
    DanglingLink(#[source] io::Error),
    #[error("cannot be locked ({})", lock.display())]
    Lock {
        lock: PathBuf,
        #[source]
        source: io::Error,
    },
    #[error("in use by another running node ({} is locked)", lock.display())]
    InUse { lock: PathBuf },
    /// No file yet, and none can be written there.
    #[error("cannot be written")]
    NotWritable(#[source] io::Error),
    #[error("is not a regular file")]
    NotRegular,
    #[error("cannot be read")]
    Read(#[source] io::Error),
    #[error("{bytes} bytes, more than the limit of {limit} bytes of a state file")]
    TooLarge { bytes: u64, limit: u64 },
    /// The file's text is no state this node can resume.
    #[error(transparent)]
    State(#[from] StateError),
}

/// The file a `state_file` value names: a name ending in `/` is a folder, and a symbolic link
/// is followed (the state is renamed into place beside its target, not over the link).
pub fn resolve(value: &str) -> Result<PathBuf, StateFileError> {
    if value.ends_with('/') {
        return Err(StateFileError::Folder);
    }
    let path = PathBuf::from(value);
    match std::fs::read_link(&path) {
        Ok(_) => std::fs::canonicalize(&path).map_err(StateFileError::DanglingLink),
        Err(_) => Ok(path),
    }
}

/// Holds `PATH.lock` locked while the node runs, so that a second node given the same state
/// file is refused instead of both overwriting it (the lock goes with the process, even on
/// SIGKILL).
pub fn lock(path: &Path) -> Result<std::fs::File, StateFileError> {
    let mut name = path.as_os_str().to_owned();
    name.push(".lock");
    let lock_path = PathBuf::from(name);
    let file = std::fs::OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .open(&lock_path)
        .map_err(|source| StateFileError::Lock {
            lock: lock_path.clone(),
            source,
        })?;
    match file.try_lock() {
        Ok(()) => Ok(file),
        Err(std::fs::TryLockError::WouldBlock) => Err(StateFileError::InUse { lock: lock_path }),
        Err(std::fs::TryLockError::Error(source)) => Err(StateFileError::Lock {
            lock: lock_path,
            source,
        }),
    }
}

/// The saved mission in `path`, `None` if there is no file yet (a new mission). Refused
/// (with the reason): an unreadable file, one over [`MAX_TEXT_FILE_BYTES`], one that is
/// not a mission state of this version, and a folder in which no state can be written.
pub fn load(path: &Path) -> Result<Option<MissionState>, StateFileError> {
    // `path` is resolved ([`resolve`]): no link to nothing reaches here.
    if !path.exists() {
        return crate::output::check_writable_file(path)
            .map(|()| None)
            .map_err(StateFileError::NotWritable);
    }
    // Only a regular file: a FIFO would block the start until someone writes to it.
    if !path.metadata().is_ok_and(|m| m.is_file()) {
        return Err(StateFileError::NotRegular);
    }
    let text = read_text(path, MAX_TEXT_FILE_BYTES).map_err(|e| match e {
        ReadError::Io(e) => StateFileError::Read(e),
        ReadError::TooLarge { bytes } => StateFileError::TooLarge {
            bytes,
            limit: MAX_TEXT_FILE_BYTES,
        },
    })?;
    Ok(Some(MissionState::from_json(&text)?))
}

/// Writes the engine's mission state when it changed (a new plan, a slot, the mission's
/// end). A failed write is reported once until one succeeds again; the mission flies on.
pub struct Saver {
    path: PathBuf,
    node: String,
    saved: Option<(u32, u32, bool)>,
    failing: bool,
}

impl Saver {
    pub fn new(path: PathBuf, node: String) -> Self {
        Saver {
            path,
            node,
            saved: None,
            failing: false,
        }
    }

    /// Saves if due; the error to log, the first time a write fails.
    pub fn save(&mut self, engine: &Engine) -> Option<String> {
        let key = (
            engine.current().map(|c| c.plan_id)?,
            engine.flown().slots,
            engine.is_complete(),
        );
        if self.saved == Some(key) {
            return None;
        }
        let state = engine.mission_state(&self.node)?;
        let json = state.to_json();
        // A failed write is tried again at the next change (slot), not at every event.
        self.saved = Some(key);
        match crate::output::write_set(&[(self.path.clone(), json.as_bytes())]) {
            Ok(()) => {
                self.failing = false;
                None
            }
            Err((path, e)) => {
                let first = !self.failing;
                self.failing = true;
                first.then(|| {
                    format!(
                        "state file {}: not saved ({e}); trying again at every slot",
                        path.display()
                    )
                })
            }
        }
    }
}
