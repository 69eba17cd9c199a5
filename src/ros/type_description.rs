//! `~/get_type_description` (`type_description_interfaces/srv/GetTypeDescription`), as rclcpp
//! nodes serve it in Jazzy: the description, hash check and `.msg` sources of any type the
//! node knows, so tools can decode its topics without the package installed.

use futures::StreamExt;
use ros2_client::service::Server;
use ros2_client::{Message, Name, Node, QosProfile, ServiceMapping, ServiceTypeName};
use serde::{Deserialize, Serialize};

use super::setup::{setup, SetupError};
use crate::msgs::type_hash;

/// `type_description_interfaces/msg/FieldType`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct FieldType {
    pub type_id: u8,
    pub capacity: u64,
    pub string_capacity: u64,
    pub nested_type_name: String,
}

/// `type_description_interfaces/msg/Field`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Field {
    pub name: String,
    pub r#type: FieldType,
    pub default_value: String,
}

/// `type_description_interfaces/msg/IndividualTypeDescription`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct IndividualTypeDescription {
    pub type_name: String,
    pub fields: Vec<Field>,
}

/// `type_description_interfaces/msg/TypeDescription`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TypeDescription {
    pub type_description: IndividualTypeDescription,
    pub referenced_type_descriptions: Vec<IndividualTypeDescription>,
}

/// `type_description_interfaces/msg/TypeSource`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TypeSource {
    pub type_name: String,
    pub encoding: String,
    pub raw_file_contents: String,
}

/// `type_description_interfaces/msg/KeyValue`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct KeyValue {
    pub key: String,
    pub value: String,
}

/// `type_description_interfaces/srv/GetTypeDescription` request.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct GetTypeDescriptionRequest {
    pub type_name: String,
    pub type_hash: String,
    pub include_type_sources: bool,
}

/// `type_description_interfaces/srv/GetTypeDescription` response.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct GetTypeDescriptionResponse {
    pub successful: bool,
    pub failure_reason: String,
    pub type_description: TypeDescription,
    pub type_sources: Vec<TypeSource>,
    pub extra_information: Vec<KeyValue>,
}

impl Message for GetTypeDescriptionRequest {}
impl Message for GetTypeDescriptionResponse {}

fn individual(d: &type_hash::IndividualTypeDescription) -> IndividualTypeDescription {
    IndividualTypeDescription {
        type_name: d.type_name.clone(),
        fields: d
            .fields
            .iter()
            .map(|f| Field {
                name: f.name.clone(),
                r#type: FieldType {
                    type_id: f.field_type.type_id,
                    capacity: f.field_type.capacity,
                    string_capacity: f.field_type.string_capacity,
                    nested_type_name: f.field_type.nested_type_name.clone(),
                },
                default_value: f.default_value.clone(),
            })
            .collect(),
    }
}

/// The answer to one request.
pub fn answer(req: &GetTypeDescriptionRequest) -> GetTypeDescriptionResponse {
    let fail = |reason: String| GetTypeDescriptionResponse {
        failure_reason: reason,
        ..Default::default()
    };
    let Some(d) = type_hash::describe(&req.type_name) else {
        return fail(format!(
            "type '{}' is not one this node publishes or subscribes",
            req.type_name
        ));
    };
    let hash = d.rihs01();
    if !req.type_hash.is_empty() && req.type_hash != hash {
        return fail(format!(
            "type '{}' has hash {hash} here, not {}",
            req.type_name, req.type_hash
        ));
    }
    let type_sources = if req.include_type_sources {
        std::iter::once(&d.type_description)
            .chain(&d.referenced_type_descriptions)
            .filter_map(|t| {
                Some(TypeSource {
                    type_name: t.type_name.clone(),
                    encoding: "msg".into(),
                    raw_file_contents: type_hash::text(&t.type_name)?.to_string(),
                })
            })
            .collect()
    } else {
        Vec::new()
    };
    GetTypeDescriptionResponse {
        successful: true,
        failure_reason: String::new(),
        type_description: TypeDescription {
            type_description: individual(&d.type_description),
            referenced_type_descriptions: d
                .referenced_type_descriptions
                .iter()
                .map(individual)
                .collect(),
        },
        type_sources,
        extra_information: Vec::new(),
    }
}

/// The service server.
pub struct Service {
    server: Server<GetTypeDescriptionRequest, GetTypeDescriptionResponse>,
}

impl Service {
    /// Creates `<node_name>/get_type_description` on `node`.
    pub fn create(node: &mut Node, node_name: &str, qos: &QosProfile) -> Result<Self, SetupError> {
        const WHAT: &str = "service get_type_description";
        let name = Name::new(node_name, "get_type_description").map_err(setup(WHAT))?;
        let server = node
            .create_server(
                ServiceMapping::Enhanced,
                &name,
                &ServiceTypeName::new("type_description_interfaces", "GetTypeDescription"),
                qos.clone(),
                qos.clone(),
            )
            .map_err(setup(WHAT))?;
        Ok(Service { server })
    }

    /// Answers requests until the node stops.
    pub async fn serve(self) {
        let mut requests = Box::pin(self.server.receive_request_stream());
        while let Some(r) = requests.next().await {
            if let Ok((id, req)) = r {
                // A reply that cannot be sent (the client left) is not the node's failure.
                drop(self.server.async_send_response(id, answer(&req)).await);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_types_are_described_and_checked() {
        let req = |name: &str, hash: &str| GetTypeDescriptionRequest {
            type_name: name.into(),
            type_hash: hash.into(),
            include_type_sources: true,
        };
        let r = answer(&req("relay_planner/msg/RelayPlan", ""));
        assert!(r.successful, "{}", r.failure_reason);
        assert_eq!(
            r.type_description.type_description.type_name,
            "relay_planner/msg/RelayPlan"
        );
        let referenced: Vec<&str> = r
            .type_description
            .referenced_type_descriptions
            .iter()
            .map(|t| t.type_name.as_str())
            .collect();
        assert!(
            referenced.contains(&"relay_planner/msg/SlotSetpoint"),
            "{referenced:?}"
        );
        assert_eq!(r.type_sources.len(), 1 + referenced.len());
        assert!(r.type_sources[0]
            .raw_file_contents
            .contains("uint32 plan_id"));
        let hash = type_hash::rihs01("relay_planner/msg/RelayPlan").expect("hash");
        assert!(answer(&req("relay_planner/msg/RelayPlan", &hash)).successful);
        let wrong = answer(&req("relay_planner/msg/RelayPlan", "RIHS01_00"));
        assert!(!wrong.successful && wrong.failure_reason.contains("RIHS01_00"));
        let unknown = answer(&req("nope/msg/Nope", ""));
        assert!(!unknown.successful && unknown.failure_reason.contains("nope/msg/Nope"));
    }
}
