//! How far a bag's compressed storage may expand in memory, and a zstd-compressed file
//! decompressed within that bound; apart from the reader so that the MCAP reader, which
//! bounds its chunks by the same limit, need not depend on it.

use std::path::Path;

use super::error::BagError;

/// Largest storage file a zstd-compressed bag may expand to, bytes (4 GiB): the replay holds
/// a file in memory, and a small file can claim to expand to far more than the machine has.
pub const MAX_DECOMPRESSED_BYTES: u64 = 4 << 30;

/// `bytes` (a zstd frame) decompressed, refused once past [`MAX_DECOMPRESSED_BYTES`].
pub(super) fn decompress_bounded(file: &Path, bytes: &[u8]) -> Result<Vec<u8>, BagError> {
    use std::io::Read;
    let failed = |source| BagError::Decompress {
        path: file.to_path_buf(),
        what: "the file".into(),
        source,
    };
    let decoder = zstd::stream::read::Decoder::new(bytes).map_err(failed)?;
    let mut out = Vec::new();
    decoder
        .take(MAX_DECOMPRESSED_BYTES + 1)
        .read_to_end(&mut out)
        .map_err(failed)?;
    if out.len() as u64 > MAX_DECOMPRESSED_BYTES {
        return Err(BagError::OverLimit {
            path: file.to_path_buf(),
            what: "the zstd-compressed file expands beyond the decompressed size limit".into(),
            limit: format!("{MAX_DECOMPRESSED_BYTES} bytes"),
        });
    }
    Ok(out)
}
