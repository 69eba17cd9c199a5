//! `nav_msgs/Path` and RViz markers for a plan: S, D, eavesdroppers, and the path coloured
//! by the schedule (blue receiving from S, red forwarding to D, as in the SVG figure).

use crate::engine::ActivePlan;
use crate::msgs::geometry_msgs::{Point, Pose, PoseStamped, Quaternion, Vector3};
use crate::msgs::nav_msgs::Path;
use crate::msgs::std_msgs::{ColorRGBA, Header};
use crate::msgs::visualization_msgs::{Marker, MarkerArray};

const RECEIVE: ColorRGBA = ColorRGBA {
    r: 0.1,
    g: 0.2,
    b: 0.9,
    a: 1.0,
};
const FORWARD: ColorRGBA = ColorRGBA {
    r: 0.9,
    g: 0.1,
    b: 0.1,
    a: 1.0,
};
const GROUND: ColorRGBA = ColorRGBA {
    r: 0.1,
    g: 0.6,
    b: 0.1,
    a: 1.0,
};
const EAVESDROPPER: ColorRGBA = ColorRGBA {
    r: 0.0,
    g: 0.0,
    b: 0.0,
    a: 1.0,
};

fn identity() -> Quaternion {
    Quaternion {
        x: 0.0,
        y: 0.0,
        z: 0.0,
        w: 1.0,
    }
}

fn pose(x: f64, y: f64, z: f64) -> Pose {
    Pose {
        position: Point { x, y, z },
        orientation: identity(),
    }
}

/// The planned waypoints q[0..=N] at flight altitude, stamped at the end of each slot.
pub fn path(plan: &ActivePlan, header: &Header) -> Path {
    let z = plan.scenario.altitude_m;
    Path {
        header: header.clone(),
        poses: plan
            .plan
            .position_m
            .iter()
            .map(|q| PoseStamped {
                header: header.clone(),
                pose: pose(q.x, q.y, z),
            })
            .collect(),
    }
}

fn sphere(
    header: &Header,
    ns: &str,
    id: i32,
    x: f64,
    y: f64,
    color: ColorRGBA,
    label: &str,
) -> [Marker; 2] {
    let base = Marker {
        header: header.clone(),
        ns: ns.to_string(),
        id,
        action: Marker::ADD,
        ..Marker::default()
    };
    [
        Marker {
            marker_type: Marker::SPHERE,
            pose: pose(x, y, 0.0),
            scale: Vector3 {
                x: 30.0,
                y: 30.0,
                z: 30.0,
            },
            color,
            ..base.clone()
        },
        Marker {
            id: id + 1000,
            marker_type: Marker::TEXT_VIEW_FACING,
            pose: pose(x, y, 40.0),
            scale: Vector3 {
                x: 0.0,
                y: 0.0,
                z: 40.0,
            },
            color,
            text: label.to_string(),
            ..base
        },
    ]
}

/// S, D, every eavesdropper, and the path as a line list coloured slot by slot.
pub fn markers(plan: &ActivePlan, header: &Header) -> MarkerArray {
    let s = &plan.scenario;
    let mut markers = Vec::new();
    markers.extend(sphere(
        header,
        "ground",
        0,
        s.source_xy_m.x,
        s.source_xy_m.y,
        GROUND,
        "S",
    ));
    markers.extend(sphere(
        header,
        "ground",
        1,
        s.destination_xy_m.x,
        s.destination_xy_m.y,
        GROUND,
        "D",
    ));
    for (k, e) in s.eavesdroppers_xy_m.iter().enumerate() {
        let id = 10 + 2 * k as i32;
        markers.extend(sphere(
            header,
            "eavesdroppers",
            id,
            e.x,
            e.y,
            EAVESDROPPER,
            &format!("E{}", k + 1),
        ));
    }
    let z = s.altitude_m;
    let q = &plan.plan.position_m;
    let mut points = Vec::with_capacity(2 * plan.plan.slots());
    let mut colors = Vec::with_capacity(2 * plan.plan.slots());
    for (i, lambda) in plan.plan.receive_fraction.iter().enumerate() {
        let (Some(a), Some(b)) = (q.get(i), q.get(i + 1)) else {
            break;
        };
        let c = if *lambda >= 0.5 { RECEIVE } else { FORWARD };
        points.push(Point { x: a.x, y: a.y, z });
        points.push(Point { x: b.x, y: b.y, z });
        colors.push(c);
        colors.push(c);
    }
    markers.push(Marker {
        header: header.clone(),
        ns: "path".into(),
        id: 0,
        marker_type: Marker::LINE_LIST,
        action: Marker::ADD,
        pose: pose(0.0, 0.0, 0.0),
        scale: Vector3 {
            x: 5.0,
            y: 0.0,
            z: 0.0,
        },
        color: RECEIVE,
        points,
        colors,
        ..Marker::default()
    });
    MarkerArray { markers }
}
