//! Input messages decoded with a bound on what they may hold, so that a huge one costs its
//! bytes, not a copy of them: `geometry_msgs/msg/PoseArray` as the eavesdroppers' topic reads
//! it keeps at most [`KEPT_POSES`] poses and counts the rest (a million poses are counted
//! in a few milliseconds, with no allocation, and refused with their count).

use std::fmt;

use serde::de::{self, DeserializeSeed, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::geometry_msgs::{Pose, PoseArray};
use super::std_msgs::Header;
use crate::model::limits::MAX_EAVESDROPPERS;

/// Poses kept of an input PoseArray: one more than the limit, so a refusal can tell.
pub const KEPT_POSES: usize = MAX_EAVESDROPPERS + 1;

/// A `geometry_msgs/msg/PoseArray` with at most [`KEPT_POSES`] poses kept and all counted.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PoseArrayInput {
    pub header: Header,
    /// The first poses (at most [`KEPT_POSES`]).
    pub poses: Vec<Pose>,
    /// How many poses the message holds.
    pub count: usize,
}

impl<'de> Deserialize<'de> for PoseArrayInput {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_struct("PoseArray", &["header", "poses"], MessageVisitor)
    }
}

/// As a PoseArray (what it kept), for the Message trait of ros2-client's subscriptions.
impl Serialize for PoseArrayInput {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        PoseArray {
            header: self.header.clone(),
            poses: self.poses.clone(),
        }
        .serialize(s)
    }
}

impl ros2_client::Message for PoseArrayInput {}

impl PoseArrayInput {
    /// What the engine is told: the positions, or how many there were when over the limit.
    pub fn to_input(&self) -> crate::engine::Input {
        if self.count > MAX_EAVESDROPPERS {
            return crate::engine::Input::EavesdroppersOverLimit(self.count);
        }
        let xy = |p: &Pose| nalgebra::Vector2::new(p.position.x, p.position.y);
        crate::engine::Input::Eavesdroppers(self.poses.iter().map(xy).collect())
    }
}

struct MessageVisitor;

impl<'de> Visitor<'de> for MessageVisitor {
    type Value = PoseArrayInput;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a geometry_msgs/msg/PoseArray")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let header: Header = seq
            .next_element()?
            .ok_or_else(|| de::Error::invalid_length(0, &self))?;
        let (poses, count) = seq
            .next_element_seed(BoundedPoses)?
            .ok_or_else(|| de::Error::invalid_length(1, &self))?;
        Ok(PoseArrayInput {
            header,
            poses,
            count,
        })
    }
}

struct BoundedPoses;

impl<'de> DeserializeSeed<'de> for BoundedPoses {
    type Value = (Vec<Pose>, usize);

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
        d.deserialize_seq(self)
    }
}

impl<'de> Visitor<'de> for BoundedPoses {
    type Value = (Vec<Pose>, usize);

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a sequence of poses")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let mut kept = Vec::new();
        let mut count = 0usize;
        // Each pose is read (CDR has no other way past it) and dropped once enough are kept.
        while let Some(pose) = seq.next_element::<Pose>()? {
            if kept.len() < KEPT_POSES {
                kept.push(pose);
            }
            count += 1;
        }
        Ok((kept, count))
    }
}
