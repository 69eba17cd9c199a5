//! rosbag2's `metadata.yaml` (version 9, as Jazzy writes it; older versions are read too).

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::error::BagError;
use super::qos::Qos;

/// The file: one `rosbag2_bagfile_information` mapping.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct MetadataFile {
    pub rosbag2_bagfile_information: BagInfo,
}

/// The bag's description.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct BagInfo {
    pub version: u32,
    pub storage_identifier: String,
    #[serde(default)]
    pub relative_file_paths: Vec<String>,
    #[serde(default)]
    pub duration: Duration,
    #[serde(default)]
    pub starting_time: StartingTime,
    #[serde(default)]
    pub message_count: u64,
    #[serde(default)]
    pub topics_with_message_count: Vec<TopicWithCount>,
    #[serde(default)]
    pub compression_format: String,
    #[serde(default)]
    pub compression_mode: String,
    #[serde(default)]
    pub files: Vec<FileInfo>,
    #[serde(default)]
    pub custom_data: Option<BTreeMap<String, String>>,
    #[serde(default)]
    pub ros_distro: String,
}

#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
pub struct Duration {
    pub nanoseconds: u64,
}

#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
pub struct StartingTime {
    pub nanoseconds_since_epoch: u64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TopicWithCount {
    pub topic_metadata: TopicMetadata,
    pub message_count: u64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TopicMetadata {
    pub name: String,
    #[serde(rename = "type")]
    pub type_name: String,
    pub serialization_format: String,
    /// A list in version 9; a YAML string before.
    #[serde(default)]
    pub offered_qos_profiles: serde_yaml_ng::Value,
    #[serde(default)]
    pub type_description_hash: String,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct FileInfo {
    pub path: String,
    pub starting_time: StartingTime,
    pub duration: Duration,
    pub message_count: u64,
}

/// Reads `dir/metadata.yaml`.
pub fn read(dir: &Path) -> Result<BagInfo, BagError> {
    let path = dir.join("metadata.yaml");
    let limit = crate::model::limits::MAX_TEXT_FILE_BYTES;
    let text = crate::text_file::read_text(&path, limit).map_err(|e| match e {
        crate::text_file::ReadError::Io(e) => super::error::io(&path)(e),
        crate::text_file::ReadError::TooLarge { bytes } => BagError::OverLimit {
            path: path.clone(),
            what: format!("metadata.yaml of {bytes} bytes"),
            limit: format!("{limit} bytes"),
        },
    })?;
    let file: MetadataFile = serde_yaml_ng::from_str(&text).map_err(|e| BagError::Metadata {
        path: path.clone(),
        reason: e.to_string(),
    })?;
    Ok(file.rosbag2_bagfile_information)
}

/// The QoS list of a topic as metadata version 9 stores it.
pub fn qos_value(qos: &Qos) -> serde_yaml_ng::Value {
    serde_yaml_ng::from_str(&qos.yaml()).unwrap_or(serde_yaml_ng::Value::Null)
}

/// The text of a metadata file.
pub fn to_yaml(info: &BagInfo) -> Result<String, BagError> {
    serde_yaml_ng::to_string(&MetadataFile {
        rosbag2_bagfile_information: info.clone(),
    })
    .map_err(|e| BagError::Serialize {
        what: "metadata.yaml".into(),
        source: e.into(),
    })
}
