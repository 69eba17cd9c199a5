//! A zstd-compressed storage file (rosbag2's `compression_mode: file`) decompressed as a
//! stream, within [`MAX_DECOMPRESSED_BYTES`]: read through (MCAP) or written to a temporary
//! file (SQLite3), never held in memory whole.

use std::fs::File;
use std::io::{self, BufReader, Read};
use std::path::Path;

use super::error::{io, BagError};

pub use super::limits::MAX_DECOMPRESSED_BYTES;

/// What `r` gives, read to its end but at most one byte past `limit`, never reserving more
/// than comes out: a stream that claims or expands to gigabytes costs `limit` + 1 bytes, and
/// the caller tells from the length whether it went past.
pub(super) fn read_at_most(r: impl Read, limit: u64) -> io::Result<Vec<u8>> {
    let mut out = Vec::new();
    r.take(limit.saturating_add(1)).read_to_end(&mut out)?;
    Ok(out)
}

/// The decompressed stream of the zstd file `file`, at most one byte past the limit:
/// [`check_expanded`] tells afterwards whether it went past.
pub(super) fn open_zstd(file: &Path) -> Result<Counted<impl Read>, BagError> {
    let f = File::open(file).map_err(io(file))?;
    let decoder =
        zstd::stream::read::Decoder::with_buffer(BufReader::new(f)).map_err(|source| {
            BagError::Decompress {
                path: file.to_path_buf(),
                what: "the file".into(),
                source,
            }
        })?;
    Ok(Counted {
        inner: decoder.take(MAX_DECOMPRESSED_BYTES + 1),
        bytes: 0,
    })
}

/// A reader that counts what it gave.
pub(super) struct Counted<R> {
    inner: R,
    pub bytes: u64,
}

impl<R: Read> Read for Counted<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.bytes += n as u64;
        Ok(n)
    }
}

/// Refuses a stream that gave more than [`MAX_DECOMPRESSED_BYTES`].
pub(super) fn check_expanded(file: &Path, bytes: u64) -> Result<(), BagError> {
    if bytes > MAX_DECOMPRESSED_BYTES {
        return Err(BagError::OverLimit {
            path: file.to_path_buf(),
            what: "the zstd-compressed file expands beyond the decompressed size limit".into(),
            limit: format!("{MAX_DECOMPRESSED_BYTES} bytes"),
        });
    }
    Ok(())
}

/// An I/O error of the decompressed stream, as the decompression failure it is.
pub(super) fn failed(file: &Path) -> impl FnOnce(io::Error) -> BagError + '_ {
    move |source| BagError::Decompress {
        path: file.to_path_buf(),
        what: "the file".into(),
        source,
    }
}
