//! The plate at one tilt in the tumbling plane: which edge touches the table, and where its
//! points are.

use std::f64::consts::FRAC_PI_2;

use nalgebra::{Rotation2, Vector2};
use serde::{Deserialize, Serialize};

use crate::support::PlateModel;

/// Tilts this close to 90° (rad) count as standing on the end face, on both edges.
const BOTH_EDGES_TOLERANCE: f64 = 1e-9;

/// The 2-D cross product `a × b = a_x b_y − a_y b_x`: the moment of force `b` at lever `a`.
pub fn cross2(a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Which bottom edge of the plate touches the table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactEdge {
    /// The pivot edge `(0, 0)`: tilts below 90°.
    First,
    /// Both edges, standing on the end face: exactly 90°.
    Both,
    /// The other corner of the thickness, `(0, w)`: tilts past 90°.
    Second,
}

impl ContactEdge {
    /// The contact for a tilt (rad).
    pub fn at(tilt: f64) -> Self {
        if (tilt - FRAC_PI_2).abs() <= BOTH_EDGES_TOLERANCE {
            ContactEdge::Both
        } else if tilt < FRAC_PI_2 {
            ContactEdge::First
        } else {
            ContactEdge::Second
        }
    }

    /// How many edges touch the table.
    pub fn count(self) -> usize {
        match self {
            ContactEdge::Both => 2,
            ContactEdge::First | ContactEdge::Second => 1,
        }
    }
}

/// The plate at tilt α in the tumbling plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlatePose {
    /// Tilt (rad).
    pub tilt: f64,
    pub contact: ContactEdge,
    w: f64,
    rotation: Rotation2<f64>,
}

impl PlatePose {
    pub fn new(plate: &PlateModel, tilt: f64) -> Self {
        PlatePose {
            tilt,
            contact: ContactEdge::at(tilt),
            w: plate.w,
            rotation: Rotation2::new(tilt),
        }
    }

    /// The body point the plate rotates about at this tilt, and where it is in the plane.
    fn pivot(&self) -> (Vector2<f64>, Vector2<f64>) {
        match self.contact {
            ContactEdge::First => (Vector2::zeros(), Vector2::zeros()),
            // Continuous at 90°: the second edge lands on the table at [-w, 0].
            ContactEdge::Both | ContactEdge::Second => {
                (Vector2::new(0.0, self.w), Vector2::new(-self.w, 0.0))
            }
        }
    }

    /// A body-frame point in plane coordinates (m).
    pub fn to_plane(&self, local: &Vector2<f64>) -> Vector2<f64> {
        let (pivot_local, pivot_plane) = self.pivot();
        pivot_plane + self.rotation * (local - pivot_local)
    }

    /// A body-frame direction in plane coordinates.
    pub fn dir_to_plane(&self, local: &Vector2<f64>) -> Vector2<f64> {
        self.rotation * local
    }

    /// The pushing face's tangent, pointing from the pivot end toward the hooked end (plane).
    pub fn face_tangent(&self) -> Vector2<f64> {
        self.dir_to_plane(&Vector2::x())
    }

    /// The pushing face's inward normal: the direction a fingertip presses (plane).
    pub fn face_normal_in(&self) -> Vector2<f64> {
        self.dir_to_plane(&Vector2::y())
    }

    /// Plane position of the first (`0, 0`) bottom edge.
    pub fn first_edge(&self) -> Vector2<f64> {
        self.to_plane(&Vector2::zeros())
    }

    /// Plane position of the second (`0, w`) bottom edge.
    pub fn second_edge(&self) -> Vector2<f64> {
        self.to_plane(&Vector2::new(0.0, self.w))
    }

    /// The contact edge furthest in the tumbling direction (−a): the edge the plate would tip
    /// over, and the reference point of the moment balance.
    pub fn forward_edge(&self) -> Vector2<f64> {
        match self.contact {
            ContactEdge::First => self.first_edge(),
            ContactEdge::Both | ContactEdge::Second => self.second_edge(),
        }
    }

    /// The plane positions of the edges touching the table, first edge first.
    pub fn contact_points(&self) -> Vec<Vector2<f64>> {
        match self.contact {
            ContactEdge::First => vec![self.first_edge()],
            ContactEdge::Both => vec![self.first_edge(), self.second_edge()],
            ContactEdge::Second => vec![self.second_edge()],
        }
    }

    /// How far (m, horizontally) the centre of mass is *behind* the forward contact edge, in the
    /// +a direction: positive means gravity would lower the plate back (a push can hold it),
    /// negative means gravity turns it over (only the rope can hold it).
    pub fn com_setback(&self, plate: &PlateModel) -> f64 {
        (self.to_plane(&plate.com_local()) - self.forward_edge()).x
    }

    /// The plate's outline in the plane, counter-clockwise from the first edge.
    pub fn outline(&self, plate: &PlateModel) -> [Vector2<f64>; 4] {
        plate.corners_local().map(|c| self.to_plane(&c))
    }
}
