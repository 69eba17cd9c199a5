//! Reading a whole text file whose size is bounded (parameter files, mission state files):
//! at most one byte past the limit is read, so a FIFO or `/dev/zero`, which have no size to
//! ask first, are refused too.

use std::io::{self, Read};
use std::path::Path;

/// Why a bounded text file was not read.
#[derive(Debug)]
pub enum ReadError {
    Io(io::Error),
    /// Larger than the limit (`bytes`: its size, or limit + 1 when it has none).
    TooLarge {
        bytes: u64,
    },
}

/// The UTF-8 text of `path`, if it holds at most `limit` bytes.
pub fn read_text(path: &Path, limit: u64) -> Result<String, ReadError> {
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .map_err(ReadError::Io)?
        .take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(ReadError::Io)?;
    if bytes.len() as u64 > limit {
        let bytes = std::fs::metadata(path).map_or(limit + 1, |m| m.len().max(limit + 1));
        return Err(ReadError::TooLarge { bytes });
    }
    String::from_utf8(bytes)
        .map_err(|e| ReadError::Io(io::Error::new(io::ErrorKind::InvalidData, e)))
}
