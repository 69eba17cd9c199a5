//! SQLite3 storage (`.db3`): the `topics` and `messages` tables of every rosbag2 schema,
//! read row by row; only the kept topics' data is fetched.

use std::path::Path;

use rusqlite::types::ValueRef;
use rusqlite::{Connection, OpenFlags};

use super::error::BagError;
use super::limits::MAX_MESSAGE_BYTES;
use super::sink::Sink;
use super::TopicInfo;

/// The topics and messages of a `.db3` file into `sink`, messages in timestamp order.
pub(super) fn read(path: &Path, sink: &mut Sink) -> Result<(), BagError> {
    let err = |source| BagError::Sqlite {
        path: path.to_path_buf(),
        source,
    };
    let unknown = |topic_id| BagError::Unsupported {
        path: path.to_path_buf(),
        what: format!("message of unknown topic id {topic_id}"),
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
    let mut ids_in_order = Vec::new();
    let mut topics = Vec::new();
    for row in rows {
        let (id, t) = row.map_err(err)?;
        ids.insert(id, t.name.clone());
        ids_in_order.push(id);
        topics.push(t);
    }
    // Messages of topics not kept are counted, their data never read.
    let kept: Vec<i64> = topics
        .iter()
        .zip(&ids_in_order)
        .filter(|(t, _)| sink.keeps(&t.name))
        .map(|(_, id)| *id)
        .collect();
    let mut stmt = db
        .prepare("SELECT topic_id, COUNT(*) FROM messages GROUP BY topic_id ORDER BY topic_id")
        .map_err(err)?;
    let counts = stmt
        .query_map([], |r| Ok((r.get::<_, i64>(0)?, r.get::<_, i64>(1)?)))
        .map_err(err)?;
    for row in counts {
        let (topic_id, n) = row.map_err(err)?;
        let topic = ids.get(&topic_id).ok_or_else(|| unknown(topic_id))?;
        if !kept.contains(&topic_id) {
            sink.skip(topic, u64::try_from(n).unwrap_or(0));
        }
    }
    for t in topics {
        sink.add_topic(t);
    }
    let list = kept
        .iter()
        .map(i64::to_string)
        .collect::<Vec<_>>()
        .join(",");
    // A message too large is refused by its length, its data unread.
    let mut stmt = db
        .prepare(&format!(
            "SELECT topic_id, timestamp, length(data), \
             CASE WHEN length(data) <= ?1 THEN data END \
             FROM messages WHERE topic_id IN ({list}) ORDER BY timestamp, id"
        ))
        .map_err(err)?;
    let mut rows = stmt.query([MAX_MESSAGE_BYTES as i64]).map_err(err)?;
    while let Some(row) = rows.next().map_err(err)? {
        let topic_id: i64 = row.get(0).map_err(err)?;
        let timestamp: i64 = row.get(1).map_err(err)?;
        let topic = ids.get(&topic_id).ok_or_else(|| unknown(topic_id))?;
        let log_time_ns = u64::try_from(timestamp).unwrap_or(0);
        match row.get_ref(3).map_err(err)? {
            ValueRef::Blob(data) => sink.push(path, topic, log_time_ns, data)?,
            ValueRef::Null => {
                let len: i64 = row.get(2).map_err(err)?;
                return Err(sink.too_large(path, topic, u64::try_from(len).unwrap_or(0)));
            }
            _ => {
                return Err(BagError::Corrupt {
                    path: path.to_path_buf(),
                    what: format!("a message on {topic} whose data is not a blob"),
                })
            }
        }
    }
    Ok(())
}
