//! SQLite3 storage (`.db3`): the `topics` and `messages` tables of every rosbag2 schema.

use std::path::Path;

use rusqlite::{Connection, OpenFlags};

use super::error::BagError;
use super::{RawMessage, TopicInfo};

/// The topics and messages of a `.db3` file, messages in timestamp order.
pub fn read(path: &Path) -> Result<(Vec<TopicInfo>, Vec<RawMessage>), BagError> {
    let err = |source| BagError::Sqlite {
        path: path.to_path_buf(),
        source,
    };
    let db = Connection::open_with_flags(
        path,
        OpenFlags::SQLITE_OPEN_READ_ONLY | OpenFlags::SQLITE_OPEN_NO_MUTEX,
    )
    .map_err(err)?;
    let mut stmt = db
        .prepare("SELECT id, name, type, serialization_format FROM topics ORDER BY id")
        .map_err(err)?;
    let rows = stmt
        .query_map([], |r| {
            Ok((
                r.get::<_, i64>(0)?,
                TopicInfo {
                    name: r.get(1)?,
                    type_name: r.get(2)?,
                    serialization_format: r.get(3)?,
                },
            ))
        })
        .map_err(err)?;
    let mut ids = std::collections::HashMap::new();
    let mut topics = Vec::new();
    for row in rows {
        let (id, t) = row.map_err(err)?;
        ids.insert(id, t.name.clone());
        topics.push(t);
    }
    let mut stmt = db
        .prepare("SELECT topic_id, timestamp, data FROM messages ORDER BY timestamp, id")
        .map_err(err)?;
    let rows = stmt
        .query_map([], |r| {
            Ok((
                r.get::<_, i64>(0)?,
                r.get::<_, i64>(1)?,
                r.get::<_, Vec<u8>>(2)?,
            ))
        })
        .map_err(err)?;
    let mut messages = Vec::new();
    for row in rows {
        let (topic_id, timestamp, data) = row.map_err(err)?;
        let topic = ids
            .get(&topic_id)
            .cloned()
            .ok_or_else(|| BagError::Unsupported {
                path: path.to_path_buf(),
                what: format!("message of unknown topic id {topic_id}"),
            })?;
        messages.push(RawMessage {
            topic,
            log_time_ns: u64::try_from(timestamp).unwrap_or(0),
            data,
        });
    }
    Ok((topics, messages))
}
