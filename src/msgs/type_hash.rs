//! Type descriptions (`type_description_interfaces`, REP 2011) and their `RIHS01_` hashes,
//! built from the `.msg` texts of [`super::definition`].
//!
//! The hash is `RIHS01_` and the lowercase hex SHA-256 of the description as
//! `rosidl_generator_type_description` writes it for hashing: JSON with `", "` and `": "`
//! separators, default values left out, and the referenced types sorted by name. Jazzy's
//! tools show these hashes (`ros2 topic info -v`) and rosbag2 records them per topic.

use sha2::{Digest, Sha256};

use super::{bond, definition, lifecycle_msgs, service_types};

/// `type_description_interfaces/msg/FieldType` ids.
pub mod type_id {
    pub const NESTED_TYPE: u8 = 1;
    pub const INT8: u8 = 2;
    pub const UINT8: u8 = 3;
    pub const INT16: u8 = 4;
    pub const UINT16: u8 = 5;
    pub const INT32: u8 = 6;
    pub const UINT32: u8 = 7;
    pub const INT64: u8 = 8;
    pub const UINT64: u8 = 9;
    pub const FLOAT: u8 = 10;
    pub const DOUBLE: u8 = 11;
    pub const BOOLEAN: u8 = 15;
    pub const BYTE: u8 = 16;
    pub const STRING: u8 = 17;
    pub const WSTRING: u8 = 18;
    pub const BOUNDED_STRING: u8 = 21;
    pub const BOUNDED_WSTRING: u8 = 22;
    /// Added to a base id for a fixed-size array, a bounded and an unbounded sequence.
    pub const ARRAY: u8 = 48;
    pub const BOUNDED_SEQUENCE: u8 = 96;
    pub const UNBOUNDED_SEQUENCE: u8 = 144;
}

/// A field's type.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldType {
    pub type_id: u8,
    /// Array size or sequence bound (0: none).
    pub capacity: u64,
    /// String bound (0: none).
    pub string_capacity: u64,
    /// `pkg/msg/Type` of a nested type, else empty.
    pub nested_type_name: String,
}

/// One field.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Field {
    pub name: String,
    pub field_type: FieldType,
    /// The default value as the `.msg` text writes it (empty: none); not hashed.
    pub default_value: String,
}

/// One type's fields.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct IndividualTypeDescription {
    pub type_name: String,
    pub fields: Vec<Field>,
}

/// A type and every type it refers to, sorted by name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TypeDescription {
    pub type_description: IndividualTypeDescription,
    pub referenced_type_descriptions: Vec<IndividualTypeDescription>,
}

/// The description of a known type: a message (`pkg/msg/Type`), a service part
/// (`pkg/srv/Name_Request`), or a service (`pkg/srv/Name`: its request, response and event
/// messages, as rosidl describes services). `None` if it or a type it nests is unknown or
/// its text does not parse.
pub fn describe(type_name: &str) -> Option<TypeDescription> {
    let main = individual(type_name)?;
    let mut referenced: Vec<IndividualTypeDescription> = Vec::new();
    let mut todo: Vec<String> = nested_names(&main);
    while let Some(name) = todo.pop() {
        if referenced.iter().any(|r| r.type_name == name) || name == main.type_name {
            continue;
        }
        let d = individual(&name)?;
        todo.extend(nested_names(&d));
        referenced.push(d);
    }
    referenced.sort_by(|a, b| a.type_name.cmp(&b.type_name));
    Some(TypeDescription {
        type_description: main,
        referenced_type_descriptions: referenced,
    })
}

/// `RIHS01_<sha256>` of a registered type.
pub fn rihs01(type_name: &str) -> Option<String> {
    describe(type_name).map(|d| d.rihs01())
}

impl TypeDescription {
    /// The JSON that is hashed.
    pub fn hashable_json(&self) -> String {
        let mut out = String::from("{\"type_description\": ");
        write_individual(&self.type_description, &mut out);
        out.push_str(", \"referenced_type_descriptions\": [");
        for (i, r) in self.referenced_type_descriptions.iter().enumerate() {
            if i > 0 {
                out.push_str(", ");
            }
            write_individual(r, &mut out);
        }
        out.push_str("]}");
        out
    }

    /// `RIHS01_` and the hex SHA-256 of [`TypeDescription::hashable_json`].
    pub fn rihs01(&self) -> String {
        let digest = Sha256::digest(self.hashable_json().as_bytes());
        let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
        format!("RIHS01_{hex}")
    }
}

fn write_individual(d: &IndividualTypeDescription, out: &mut String) {
    out.push_str("{\"type_name\": ");
    write_string(&d.type_name, out);
    out.push_str(", \"fields\": [");
    for (i, f) in d.fields.iter().enumerate() {
        if i > 0 {
            out.push_str(", ");
        }
        out.push_str("{\"name\": ");
        write_string(&f.name, out);
        let t = &f.field_type;
        out.push_str(&format!(
            ", \"type\": {{\"type_id\": {}, \"capacity\": {}, \"string_capacity\": {}, \
             \"nested_type_name\": ",
            t.type_id, t.capacity, t.string_capacity
        ));
        write_string(&t.nested_type_name, out);
        out.push_str("}}");
    }
    out.push_str("]}");
}

/// A JSON string as Python's `json.dumps` writes it (ASCII only).
fn write_string(s: &str, out: &mut String) {
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c if (c as u32) < 0x20 || !c.is_ascii() => {
                let mut buf = [0u16; 2];
                for unit in c.encode_utf16(&mut buf) {
                    out.push_str(&format!("\\u{unit:04x}"));
                }
            }
            c => out.push(c),
        }
    }
    out.push('"');
}

fn nested_names(d: &IndividualTypeDescription) -> Vec<String> {
    d.fields
        .iter()
        .map(|f| f.field_type.nested_type_name.clone())
        .filter(|n| !n.is_empty())
        .collect()
}

/// The `.msg` text of a known type.
pub fn text(type_name: &str) -> Option<&'static str> {
    definition::definition(type_name).or_else(|| {
        service_types::TEXTS
            .iter()
            .chain(lifecycle_msgs::TEXTS)
            .chain(bond::TEXTS)
            .find(|(name, _)| *name == type_name)
            .map(|(_, text)| *text)
    })
}

fn nested(name: &str, type_name: String) -> Field {
    Field {
        name: name.to_string(),
        field_type: FieldType {
            type_id: type_id::NESTED_TYPE,
            capacity: 0,
            string_capacity: 0,
            nested_type_name: type_name,
        },
        default_value: String::new(),
    }
}

/// A service (`pkg/srv/Name`) or its event message (`pkg/srv/Name_Event`), as rosidl
/// generates them; `None` for anything else.
fn service_part(type_name: &str) -> Option<IndividualTypeDescription> {
    let mut parts = type_name.splitn(3, '/');
    let (_, "srv", name) = (parts.next()?, parts.next()?, parts.next()?) else {
        return None;
    };
    if name.ends_with("_Request") || name.ends_with("_Response") {
        return None;
    }
    let fields = match type_name.strip_suffix("_Event") {
        Some(service) => {
            let one = |field: &str, part: &str| {
                let mut f = nested(field, format!("{service}_{part}"));
                f.field_type.type_id += type_id::BOUNDED_SEQUENCE;
                f.field_type.capacity = 1;
                f
            };
            text(&format!("{service}_Request"))?;
            vec![
                nested("info", "service_msgs/msg/ServiceEventInfo".into()),
                one("request", "Request"),
                one("response", "Response"),
            ]
        }
        None => {
            text(&format!("{type_name}_Request"))?;
            vec![
                nested("request_message", format!("{type_name}_Request")),
                nested("response_message", format!("{type_name}_Response")),
                nested("event_message", format!("{type_name}_Event")),
            ]
        }
    };
    Some(IndividualTypeDescription {
        type_name: type_name.to_string(),
        fields,
    })
}

/// The fields of one known type; an empty message gets rosidl's placeholder field.
fn individual(type_name: &str) -> Option<IndividualTypeDescription> {
    if let Some(d) = service_part(type_name) {
        return Some(d);
    }
    let text = text(type_name)?;
    let package = type_name.split('/').next()?;
    let mut fields = Vec::new();
    for (ty, name, default) in definition::fields(text) {
        if name.is_empty() {
            return None;
        }
        fields.push(Field {
            name: name.to_string(),
            field_type: field_type(ty, package)?,
            default_value: default.to_string(),
        });
    }
    if fields.is_empty() {
        fields.push(Field {
            name: "structure_needs_at_least_one_member".into(),
            field_type: FieldType {
                type_id: type_id::UINT8,
                capacity: 0,
                string_capacity: 0,
                nested_type_name: String::new(),
            },
            default_value: String::new(),
        });
    }
    Some(IndividualTypeDescription {
        type_name: type_name.to_string(),
        fields,
    })
}

/// `float64`, `string<=8`, `int32[3]`, `pkg/Type[]`, `Type[<=4]`, ...
fn field_type(token: &str, package: &str) -> Option<FieldType> {
    let (base, array) = match token.find('[') {
        Some(i) => (&token[..i], Some(token[i + 1..].strip_suffix(']')?)),
        None => (token, None),
    };
    let (base, string_capacity) = match base.split_once("<=") {
        Some((b, n)) => (b, n.parse::<u64>().ok()?),
        None => (base, 0),
    };
    let mut nested_type_name = String::new();
    let id = match base {
        "bool" => type_id::BOOLEAN,
        "byte" => type_id::BYTE,
        "char" | "uint8" => type_id::UINT8,
        "int8" => type_id::INT8,
        "int16" => type_id::INT16,
        "uint16" => type_id::UINT16,
        "int32" => type_id::INT32,
        "uint32" => type_id::UINT32,
        "int64" => type_id::INT64,
        "uint64" => type_id::UINT64,
        "float32" => type_id::FLOAT,
        "float64" => type_id::DOUBLE,
        "string" if string_capacity > 0 => type_id::BOUNDED_STRING,
        "string" => type_id::STRING,
        "wstring" if string_capacity > 0 => type_id::BOUNDED_WSTRING,
        "wstring" => type_id::WSTRING,
        _ => {
            nested_type_name = definition::nested_type(base, package)?;
            type_id::NESTED_TYPE
        }
    };
    let (offset, capacity) = match array {
        None => (0, 0),
        Some("") => (type_id::UNBOUNDED_SEQUENCE, 0),
        Some(n) => match n.strip_prefix("<=") {
            Some(bound) => (type_id::BOUNDED_SEQUENCE, bound.parse().ok()?),
            None => (type_id::ARRAY, n.parse().ok()?),
        },
    };
    Some(FieldType {
        type_id: id + offset,
        capacity,
        string_capacity,
        nested_type_name,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The hashes Jazzy's `rosidl_generator_type_description` wrote for these types (the
    /// `type_hashes` of `share/<pkg>/msg/<Type>.json` in the ros-jazzy wheels, and of this
    /// package's own build).
    const JAZZY: &[(&str, &str)] = &[
        (
            "relay_planner/msg/SlotSetpoint",
            "RIHS01_defe8d43769461d3e857fc090dd735843313f798dc6ceab468ef6a8938cb0762",
        ),
        (
            "relay_planner/msg/RelayPlan",
            "RIHS01_cee490e349984b45236405c7de4f4ea28c6a5cf1e0b92053bb34bef7f582f77a",
        ),
        (
            "builtin_interfaces/msg/Time",
            "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197",
        ),
        (
            "builtin_interfaces/msg/Duration",
            "RIHS01_e8d009f659816f758b75334ee1a9ca5b5c0b859843261f14c7f937349599d93b",
        ),
        (
            "std_msgs/msg/Header",
            "RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01",
        ),
        (
            "std_msgs/msg/ColorRGBA",
            "RIHS01_77a7a5b9ae477306097665106e0413ba74440245b1f3d0c6d6405fe5c7813fe8",
        ),
        (
            "geometry_msgs/msg/Point",
            "RIHS01_6963084842a9b04494d6b2941d11444708d892da2f4b09843b9c43f42a7f6881",
        ),
        (
            "geometry_msgs/msg/Vector3",
            "RIHS01_cc12fe83e4c02719f1ce8070bfd14aecd40f75a96696a67a2a1f37f7dbb0765d",
        ),
        (
            "geometry_msgs/msg/Quaternion",
            "RIHS01_8a765f66778c8ff7c8ab94afcc590a2ed5325a1d9a076ffff38fbce36f458684",
        ),
        (
            "geometry_msgs/msg/Pose",
            "RIHS01_d501954e9476cea2996984e812054b68026ae0bfae789d9a10b23daf35cc90fa",
        ),
        (
            "geometry_msgs/msg/PoseStamped",
            "RIHS01_10f3786d7d40fd2b54367835614bff85d4ad3b5dab62bf8bca0cc232d73b4cd8",
        ),
        (
            "geometry_msgs/msg/PoseArray",
            "RIHS01_af0cc36d190e104d546d168d6b39df04fa4b4ccecf59cb4c9ed328d3d5004aa0",
        ),
        (
            "geometry_msgs/msg/PointStamped",
            "RIHS01_4c0296af86e01e562e9e0405d138a01537247580076c58ea38d7923ac1045897",
        ),
        (
            "geometry_msgs/msg/Twist",
            "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a",
        ),
        (
            "geometry_msgs/msg/TwistWithCovariance",
            "RIHS01_49f574f033f095d8b6cd1beaca5ca7925e296e84af1716d16c89d38b059c8c18",
        ),
        (
            "geometry_msgs/msg/PoseWithCovariance",
            "RIHS01_9a7c0fd234b7f45c6098745ecccd773ca1085670e64107135397aee31c02e1bb",
        ),
        (
            "nav_msgs/msg/Odometry",
            "RIHS01_3cc97dc7fb7502f8714462c526d369e35b603cfc34d946e3f2eda2766dfec6e0",
        ),
        (
            "nav_msgs/msg/Path",
            "RIHS01_1957a5bb3cee5da65c4e52e52b65a93df227efce4c20f8458b36e73066ca334b",
        ),
        (
            "sensor_msgs/msg/CompressedImage",
            "RIHS01_15640771531571185e2efc8a100baf923961a4d15d5569652e6cb6691e8e371a",
        ),
        (
            "visualization_msgs/msg/Marker",
            "RIHS01_45b13ccf791f225962bf74e746f9644518855d783a6f42ba0cc14fde2b4f3ce0",
        ),
        (
            "visualization_msgs/msg/MarkerArray",
            "RIHS01_86cb8800b6fb05b5eff1abd7a56f62a5641d3ae9a1c29e78e67e704f1d067dcf",
        ),
        (
            "visualization_msgs/msg/UVCoordinate",
            "RIHS01_f27f7ed21fe360c6066944f856b801a0c0d1e94e815b6886444b42d90b196a26",
        ),
        (
            "visualization_msgs/msg/MeshFile",
            "RIHS01_7710ece15a148fb7c9b546364cfb215bb06098087bd6394fe5b73a493508f8c4",
        ),
        (
            "diagnostic_msgs/msg/DiagnosticArray",
            "RIHS01_5a8a36efb05fb25070fa0fb3810290c0e6cd4862b54a8fb975a1ee8dc55a333e",
        ),
        (
            "diagnostic_msgs/msg/DiagnosticStatus",
            "RIHS01_b0e3e692ea2d54a8af2f4ef1930e81556a2db55216b771f8a7d2724ed47bf0e4",
        ),
        (
            "diagnostic_msgs/msg/KeyValue",
            "RIHS01_d68081eaa540288c5440753baecef0c4e16e81a5f78ad68902ded5100413bb42",
        ),
        (
            "rosgraph_msgs/msg/Clock",
            "RIHS01_692f7a66e93a3c83e71765d033b60349ba68023a8c689a79e48078bcb5c58564",
        ),
        (
            "rcl_interfaces/msg/Log",
            "RIHS01_e28ce254ca8abc06abf92773b74602cdbf116ed34fbaf294fb9f81da9f318eac",
        ),
    ];

    /// As [`JAZZY`], for the services the node serves.
    const JAZZY_SERVICES: &[(&str, &str)] = &[
        (
            "rcl_interfaces/srv/GetParameters",
            "RIHS01_bf9803d5c74cf989a5de3e0c2e99444599a627c7ff75f97b8c05b01003675cbc",
        ),
        (
            "rcl_interfaces/srv/GetParameterTypes",
            "RIHS01_da199c878688b3e530bdfe3ca8f74cb9fa0c303101e980a9e8f260e25e1c80ca",
        ),
        (
            "rcl_interfaces/srv/SetParameters",
            "RIHS01_56eed9a67e169f9cb6c1f987bc88f868c14a8fc9f743a263bc734c154015d7e0",
        ),
        (
            "rcl_interfaces/srv/SetParametersAtomically",
            "RIHS01_0e192ef259c07fc3c07a13191d27002222e65e00ccec653ca05e856f79285fcd",
        ),
        (
            "rcl_interfaces/srv/ListParameters",
            "RIHS01_3e6062bfbb27bfb8730d4cef2558221f51a11646d78e7bb30a1e83afac3aad9d",
        ),
        (
            "rcl_interfaces/srv/DescribeParameters",
            "RIHS01_845b484d71eb0673dae682f2e3ba3c4851a65a3dcfb97bddd82c5b57e91e4cff",
        ),
        (
            "type_description_interfaces/srv/GetTypeDescription",
            "RIHS01_69b9c19c1021405984cc60dbbb1edceb147a6538b411d812ba6afabeed962cd5",
        ),
        (
            "std_srvs/srv/Trigger",
            "RIHS01_eeff2cd6fa5ad9d27cdf4dec64818317839b62f212a91e6b5304b634b2062c5f",
        ),
    ];

    /// The `type_hashes` of `share/lifecycle_msgs/*/*.json` in the ros-jazzy wheels.
    const JAZZY_LIFECYCLE: &[(&str, &str)] = &[
        (
            "lifecycle_msgs/msg/State",
            "RIHS01_dd2d02b82f3ebc858e53c431b1e6e91f3ffc71436fc81d0715214ac6ee2107a0",
        ),
        (
            "lifecycle_msgs/msg/Transition",
            "RIHS01_c65d7b31ea134cba4f54fc867b817979be799f7452035cd35fac9b7421fb3424",
        ),
        (
            "lifecycle_msgs/msg/TransitionDescription",
            "RIHS01_c5f1cd4bb1ad2ba0e3329d4ac7015c52a674a72c1faf7974c37a33f4f6048b28",
        ),
        (
            "lifecycle_msgs/msg/TransitionEvent",
            "RIHS01_d5f8873a2f0146498f812d7885c7327ce27e463d36811d8792f35ee38c0d6c38",
        ),
        (
            "lifecycle_msgs/srv/ChangeState",
            "RIHS01_356fe34f0475a43acf54542013af4167b0e729f77ea22ffb045c6ad8e20668e5",
        ),
        (
            "lifecycle_msgs/srv/GetAvailableStates",
            "RIHS01_00a07d79d2207d71e81a8cbc1880e5d924cc16d4688ea8e8e06e443dc8f8aa1d",
        ),
        (
            "lifecycle_msgs/srv/GetAvailableTransitions",
            "RIHS01_59b7ecefce0982a8a844b9f2c4f14764c1c4543cc55e72924e2aa4adad83e9bc",
        ),
        (
            "lifecycle_msgs/srv/GetState",
            "RIHS01_800a0a5aae599782b02932de0caf563f6dc4e7e94b794eadde075ba2cbef9795",
        ),
    ];

    /// rosidl's hash of bond_core's `bond/msg/Status.msg` (rosidl_adapter's IDL of the file,
    /// `rosidl_generator_type_description.calculate_type_hash`, with Jazzy's `std_msgs/Header`
    /// and `builtin_interfaces/Time`).
    const BOND_CORE: &str =
        "RIHS01_87eaccffa254ffffadc0b61600452e8251740f06c25659a2dbda4927fdb1f70a";

    #[test]
    fn lifecycle_and_bond_hashes_are_jazzys_and_bond_cores() {
        for (name, hash) in JAZZY_LIFECYCLE {
            assert_eq!(rihs01(name).as_deref(), Some(*hash), "{name}");
        }
        assert_eq!(rihs01("bond/msg/Status").as_deref(), Some(BOND_CORE));
    }

    #[test]
    fn hashes_are_jazzys() {
        let mut wrong = Vec::new();
        for (name, hash) in JAZZY.iter().chain(JAZZY_SERVICES) {
            let ours = rihs01(name);
            if ours.as_deref() != Some(*hash) {
                wrong.push(format!("{name}: {ours:?}"));
            }
        }
        assert!(wrong.is_empty(), "{wrong:#?}");
        for name in service_types::SERVICES {
            assert!(
                JAZZY_SERVICES.iter().any(|(n, _)| n == name),
                "{name} not checked"
            );
        }
    }

    #[test]
    fn field_types_follow_type_description_interfaces() {
        let t = |s: &str| field_type(s, "pkg").expect(s);
        assert_eq!(t("float64").type_id, type_id::DOUBLE);
        assert_eq!(
            (t("float64[36]").type_id, t("float64[36]").capacity),
            (59, 36)
        );
        assert_eq!(
            t("int8[]").type_id,
            type_id::INT8 + type_id::UNBOUNDED_SEQUENCE
        );
        assert_eq!(
            (t("uint8[<=4]").type_id, t("uint8[<=4]").capacity),
            (type_id::UINT8 + type_id::BOUNDED_SEQUENCE, 4)
        );
        let s = t("string<=8");
        assert_eq!((s.type_id, s.string_capacity), (type_id::BOUNDED_STRING, 8));
        let n = t("Point[]");
        assert_eq!(
            (n.type_id, n.nested_type_name.as_str()),
            (145, "pkg/msg/Point")
        );
        assert_eq!(
            t("geometry_msgs/Pose").nested_type_name,
            "geometry_msgs/msg/Pose"
        );
        assert!(field_type("float64[x]", "pkg").is_none());
    }
}
