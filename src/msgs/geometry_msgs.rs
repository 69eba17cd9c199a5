//! `geometry_msgs`: points, vectors, poses, twists and their stamped / covariance forms.
//!
//! `float64[36]` covariances are [`Covariance`]: 36 consecutive f64 on the wire (a fixed
//! array has no length prefix in CDR).

use std::fmt;

use serde::de::{self, SeqAccess, Visitor};
use serde::ser::SerializeTuple;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::std_msgs::Header;

/// Jazzy's `geometry_msgs/msg/Point.msg`.
pub const POINT_DEFINITION: &str = r#"# This contains the position of a point in free space
float64 x
float64 y
float64 z
"#;

/// Jazzy's `geometry_msgs/msg/Vector3.msg`.
pub const VECTOR3_DEFINITION: &str = r#"# This represents a vector in free space.

# This is semantically different than a point.
# A vector is always anchored at the origin.
# When a transform is applied to a vector, only the rotational component is applied.

float64 x
float64 y
float64 z
"#;

/// Jazzy's `geometry_msgs/msg/Quaternion.msg`.
pub const QUATERNION_DEFINITION: &str = r#"# This represents an orientation in free space in quaternion form.

float64 x 0
float64 y 0
float64 z 0
float64 w 1
"#;

/// Jazzy's `geometry_msgs/msg/Pose.msg`.
pub const POSE_DEFINITION: &str = r#"# A representation of pose in free space, composed of position and orientation.

Point position
Quaternion orientation
"#;

/// Jazzy's `geometry_msgs/msg/PoseStamped.msg`.
pub const POSE_STAMPED_DEFINITION: &str = r#"# A Pose with reference coordinate frame and timestamp

std_msgs/Header header
Pose pose
"#;

/// Jazzy's `geometry_msgs/msg/PoseArray.msg`.
pub const POSE_ARRAY_DEFINITION: &str = r#"# An array of poses with a header for global reference.

std_msgs/Header header

Pose[] poses
"#;

/// Jazzy's `geometry_msgs/msg/PointStamped.msg`.
pub const POINT_STAMPED_DEFINITION: &str = r#"# This represents a Point with reference coordinate frame and timestamp

std_msgs/Header header
Point point
"#;

/// Jazzy's `geometry_msgs/msg/Twist.msg`.
pub const TWIST_DEFINITION: &str = r#"# This expresses velocity in free space broken into its linear and angular parts.

Vector3  linear
Vector3  angular
"#;

/// Jazzy's `geometry_msgs/msg/TwistWithCovariance.msg`.
pub const TWIST_WITH_COVARIANCE_DEFINITION: &str = r#"# This expresses velocity in free space with uncertainty.

Twist twist

# Row-major representation of the 6x6 covariance matrix
# The orientation parameters use a fixed-axis representation.
# In order, the parameters are:
# (x, y, z, rotation about X axis, rotation about Y axis, rotation about Z axis)
float64[36] covariance
"#;

/// Jazzy's `geometry_msgs/msg/PoseWithCovariance.msg`.
pub const POSE_WITH_COVARIANCE_DEFINITION: &str = r#"# This represents a pose in free space with uncertainty.

Pose pose

# Row-major representation of the 6x6 covariance matrix
# The orientation parameters use a fixed-axis representation.
# In order, the parameters are:
# (x, y, z, rotation about X axis, rotation about Y axis, rotation about Z axis)
float64[36] covariance
"#;

/// `geometry_msgs/msg/Point`: a position, m.
#[derive(Serialize, Deserialize, Debug, Clone, Copy, PartialEq, Default)]
pub struct Point {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

/// `geometry_msgs/msg/Vector3`: a free vector (velocity, acceleration, scale...).
#[derive(Serialize, Deserialize, Debug, Clone, Copy, PartialEq, Default)]
pub struct Vector3 {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

/// `geometry_msgs/msg/Quaternion`. [`Default`] is the identity `(0, 0, 0, 1)`, the `.msg`
/// default values.
#[derive(Serialize, Deserialize, Debug, Clone, Copy, PartialEq)]
pub struct Quaternion {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub w: f64,
}

impl Default for Quaternion {
    fn default() -> Self {
        Quaternion::IDENTITY
    }
}

impl Quaternion {
    /// No rotation.
    pub const IDENTITY: Quaternion = Quaternion {
        x: 0.0,
        y: 0.0,
        z: 0.0,
        w: 1.0,
    };

    /// A rotation by `yaw_rad` about +z.
    pub fn from_yaw(yaw_rad: f64) -> Self {
        let half = 0.5 * yaw_rad;
        Quaternion {
            x: 0.0,
            y: 0.0,
            z: half.sin(),
            w: half.cos(),
        }
    }
}

/// `geometry_msgs/msg/Pose`.
#[derive(Serialize, Deserialize, Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose {
    pub position: Point,
    pub orientation: Quaternion,
}

/// `geometry_msgs/msg/PoseStamped`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Default)]
pub struct PoseStamped {
    pub header: Header,
    pub pose: Pose,
}

/// `geometry_msgs/msg/PoseArray`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Default)]
pub struct PoseArray {
    pub header: Header,
    pub poses: Vec<Pose>,
}

/// `geometry_msgs/msg/PointStamped`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Default)]
pub struct PointStamped {
    pub header: Header,
    pub point: Point,
}

/// `geometry_msgs/msg/Twist`: linear (m/s) and angular (rad/s) velocity.
#[derive(Serialize, Deserialize, Debug, Clone, Copy, PartialEq, Default)]
pub struct Twist {
    pub linear: Vector3,
    pub angular: Vector3,
}

/// `geometry_msgs/msg/TwistWithCovariance`.
#[derive(Serialize, Deserialize, Debug, Clone, Copy, PartialEq, Default)]
pub struct TwistWithCovariance {
    pub twist: Twist,
    pub covariance: Covariance,
}

/// `geometry_msgs/msg/PoseWithCovariance`.
#[derive(Serialize, Deserialize, Debug, Clone, Copy, PartialEq, Default)]
pub struct PoseWithCovariance {
    pub pose: Pose,
    pub covariance: Covariance,
}

/// A `float64[36]` field: the row-major 6x6 covariance of (x, y, z, rotation about X, Y, Z).
///
/// Serialized as a fixed-length tuple (36 consecutive f64, no length prefix), which serde
/// cannot derive for arrays longer than 32. [`Default`] is all zeros.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Covariance(pub [f64; 36]);

impl Covariance {
    /// Number of entries.
    pub const LEN: usize = 36;

    /// A diagonal covariance with the given variances.
    pub fn diagonal(variances: [f64; 6]) -> Self {
        let mut c = [0.0; 36];
        for (i, v) in variances.into_iter().enumerate() {
            c[i * 7] = v;
        }
        Covariance(c)
    }
}

impl Default for Covariance {
    fn default() -> Self {
        Covariance([0.0; 36])
    }
}

impl From<[f64; 36]> for Covariance {
    fn from(c: [f64; 36]) -> Self {
        Covariance(c)
    }
}

impl Serialize for Covariance {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut t = serializer.serialize_tuple(Self::LEN)?;
        for v in &self.0 {
            t.serialize_element(v)?;
        }
        t.end()
    }
}

impl<'de> Deserialize<'de> for Covariance {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct CovarianceVisitor;

        impl<'de> Visitor<'de> for CovarianceVisitor {
            type Value = Covariance;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("36 f64 (float64[36])")
            }

            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Covariance, A::Error> {
                let mut c = [0.0; 36];
                for (i, slot) in c.iter_mut().enumerate() {
                    *slot = seq
                        .next_element()?
                        .ok_or_else(|| de::Error::invalid_length(i, &self))?;
                }
                if seq.next_element::<de::IgnoredAny>()?.is_some() {
                    return Err(de::Error::invalid_length(Covariance::LEN + 1, &self));
                }
                Ok(Covariance(c))
            }
        }

        deserializer.deserialize_tuple(Self::LEN, CovarianceVisitor)
    }
}

ros_message!(Point, "geometry_msgs/msg/Point", POINT_DEFINITION);
ros_message!(Vector3, "geometry_msgs/msg/Vector3", VECTOR3_DEFINITION);
ros_message!(
    Quaternion,
    "geometry_msgs/msg/Quaternion",
    QUATERNION_DEFINITION
);
ros_message!(Pose, "geometry_msgs/msg/Pose", POSE_DEFINITION);
ros_message!(
    PoseStamped,
    "geometry_msgs/msg/PoseStamped",
    POSE_STAMPED_DEFINITION
);
ros_message!(
    PoseArray,
    "geometry_msgs/msg/PoseArray",
    POSE_ARRAY_DEFINITION
);
ros_message!(
    PointStamped,
    "geometry_msgs/msg/PointStamped",
    POINT_STAMPED_DEFINITION
);
ros_message!(Twist, "geometry_msgs/msg/Twist", TWIST_DEFINITION);
ros_message!(
    TwistWithCovariance,
    "geometry_msgs/msg/TwistWithCovariance",
    TWIST_WITH_COVARIANCE_DEFINITION
);
ros_message!(
    PoseWithCovariance,
    "geometry_msgs/msg/PoseWithCovariance",
    POSE_WITH_COVARIANCE_DEFINITION
);
