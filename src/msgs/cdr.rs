//! CDR encoding with the 4-byte encapsulation header, as DDS payloads and rosbag2 store it.
//!
//! The header is `00 00` (CDR big-endian) or `00 01` (CDR little-endian), then two option
//! bytes (`00 00` when written here; ignored when read). Alignment in the body is relative
//! to the end of the header. Decoding never panics: truncated, corrupt or foreign data gives
//! a [`MsgError`] naming the type.

use byteorder::{BigEndian, LittleEndian};
use serde::de::DeserializeOwned;
use serde::Serialize;
use thiserror::Error;

/// Encapsulation identifier of plain CDR, big-endian.
const CDR_BE: [u8; 2] = [0x00, 0x00];
/// Encapsulation identifier of plain CDR, little-endian.
const CDR_LE: [u8; 2] = [0x00, 0x01];
/// Encapsulation header length, bytes.
const HEADER_LEN: usize = 4;
/// Trailing bytes accepted after the body: writers may pad the payload to a multiple of 4.
const MAX_PADDING: usize = 3;

/// Byte order of a CDR body.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Endianness {
    /// `CDR_LE` (`00 01`): what ROS 2 on x86 and ARM writes.
    #[default]
    Little,
    /// `CDR_BE` (`00 00`).
    Big,
}

/// Why a message could not be encoded or decoded. `type_name` is the ROS name when known
/// (via [`super::RosMessage`]), else the Rust type name.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
pub enum MsgError {
    /// Fewer than 4 bytes: no encapsulation header.
    #[error("{type_name}: {len} byte(s) is too short for the 4-byte CDR encapsulation header")]
    MissingHeader { type_name: &'static str, len: usize },
    /// The encapsulation is not plain CDR (e.g. PL_CDR or XCDR2).
    #[error(
        "{type_name}: unsupported encapsulation {id:02x?} (expected 00 00 CDR_BE or 00 01 CDR_LE)"
    )]
    UnsupportedEncapsulation {
        type_name: &'static str,
        id: [u8; 2],
    },
    /// The data ended before the message did (cut short, or a corrupt length field).
    #[error(
        "{type_name}: truncated: the {body_len}-byte body ends before the message does \
         (data cut short or a corrupt length field)"
    )]
    Truncated {
        type_name: &'static str,
        body_len: usize,
    },
    /// The body holds a value the type cannot (a bool other than 0 or 1, invalid UTF-8...).
    #[error("{type_name}: corrupt data: {reason}")]
    Corrupt {
        type_name: &'static str,
        reason: String,
    },
    /// More bytes follow the message than alignment padding explains (wrong type?).
    #[error("{type_name}: {count} unexpected byte(s) after the {used}-byte message (wrong type?)")]
    TrailingBytes {
        type_name: &'static str,
        used: usize,
        count: usize,
    },
    /// The value could not be encoded (not a CDR-representable shape).
    #[error("{type_name}: cannot encode: {reason}")]
    Encode {
        type_name: &'static str,
        reason: String,
    },
}

/// Little-endian CDR with the encapsulation header `00 01 00 00`.
pub fn to_cdr<T: Serialize>(msg: &T) -> Result<Vec<u8>, MsgError> {
    encode(msg, std::any::type_name::<T>(), Endianness::Little)
}

/// CDR in the given byte order with its encapsulation header.
pub fn to_cdr_with<T: Serialize>(msg: &T, endianness: Endianness) -> Result<Vec<u8>, MsgError> {
    encode(msg, std::any::type_name::<T>(), endianness)
}

pub(super) fn encode<T: Serialize>(
    msg: &T,
    type_name: &'static str,
    endianness: Endianness,
) -> Result<Vec<u8>, MsgError> {
    let id = match endianness {
        Endianness::Little => CDR_LE,
        Endianness::Big => CDR_BE,
    };
    let mut out = Vec::with_capacity(HEADER_LEN + 2 * std::mem::size_of_val(msg));
    out.extend_from_slice(&id);
    out.extend_from_slice(&[0x00, 0x00]);
    // The serializer counts alignment from its own first byte, i.e. from the end of the
    // header, as CDR encapsulation requires.
    let written = match endianness {
        Endianness::Little => cdr_encoding::to_writer::<T, LittleEndian, _>(&mut out, msg),
        Endianness::Big => cdr_encoding::to_writer::<T, BigEndian, _>(&mut out, msg),
    };
    written.map_err(|e| MsgError::Encode {
        type_name,
        reason: e.to_string(),
    })?;
    Ok(out)
}

/// Decodes CDR with its encapsulation header (either byte order). Up to 3 trailing bytes
/// (alignment padding) are accepted; more are an error.
pub fn from_cdr<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, MsgError> {
    from_cdr_named(bytes, std::any::type_name::<T>())
}

/// [`from_cdr`] with the type name to put in errors.
pub fn from_cdr_named<T: DeserializeOwned>(
    bytes: &[u8],
    type_name: &'static str,
) -> Result<T, MsgError> {
    if bytes.len() < HEADER_LEN {
        return Err(MsgError::MissingHeader {
            type_name,
            len: bytes.len(),
        });
    }
    let (header, body) = bytes.split_at(HEADER_LEN);
    let id = [header[0], header[1]];
    let decoded = match id {
        CDR_LE => cdr_encoding::from_bytes::<T, LittleEndian>(body),
        CDR_BE => cdr_encoding::from_bytes::<T, BigEndian>(body),
        _ => return Err(MsgError::UnsupportedEncapsulation { type_name, id }),
    };
    let (value, used) = decoded.map_err(|e| match e {
        cdr_encoding::Error::Eof => MsgError::Truncated {
            type_name,
            body_len: body.len(),
        },
        other => MsgError::Corrupt {
            type_name,
            reason: other.to_string(),
        },
    })?;
    let count = body.len().saturating_sub(used);
    if count > MAX_PADDING {
        return Err(MsgError::TrailingBytes {
            type_name,
            used,
            count,
        });
    }
    Ok(value)
}
