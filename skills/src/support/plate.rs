//! The plate as the planners know it before it is seen: a rectangle `h × w` in its body frame
//! `[u, v]` (see the tumbling optimiser's docs), with its length, mass, centre of mass,
//! hook corner and friction coefficients.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// A plate field that is not physical.
#[derive(Clone, Debug, Error, PartialEq)]
#[error("invalid plate `{field}` = {value}: expected {expected}")]
pub struct InvalidPlate {
    pub field: &'static str,
    pub value: f64,
    pub expected: &'static str,
}

/// Where the centre of mass is (paper Fig. 11, r_g1 and r_g2).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ComPosition {
    /// The geometric centre `(h/2, w/2)` (r_g1).
    Center,
    /// Mid-thickness, a quarter of the height from the pivot edge: `(h/4, w/2)` (r_g2).
    Quarter,
    /// A given point in the body frame (m), strictly inside the plate.
    At { u: f64, v: f64 },
}

/// Which corner of the hooked edge the hook holds (paper Fig. 11, r_h1 and r_h2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HookCorner {
    /// On the upper face when the plate lies flat: `(h, w)` (r_h1).
    TopLeft,
    /// On the lower face when the plate lies flat (the pushing face): `(h, 0)` (r_h2).
    TopRight,
}

/// A plate, in SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlateModel {
    /// Pivot edge to hooked edge (m).
    pub h: f64,
    /// Thickness (m).
    pub w: f64,
    /// Length along the pivot edge (m); the planner only uses it for the plate's 3-D pose.
    pub l: f64,
    /// Mass (kg).
    pub mass: f64,
    pub com: ComPosition,
    pub hook: HookCorner,
    /// Coulomb friction between plate and table (μ0).
    pub mu_table: f64,
    /// Coulomb friction between plate and fingertip (μ1).
    pub mu_finger: f64,
}

impl PlateModel {
    /// A plate with its centre of mass at the geometric centre, hooked at `top_left`.
    pub fn new(h: f64, w: f64, l: f64, mass: f64, mu_table: f64, mu_finger: f64) -> Self {
        PlateModel {
            h,
            w,
            l,
            mass,
            com: ComPosition::Center,
            hook: HookCorner::TopLeft,
            mu_table,
            mu_finger,
        }
    }

    /// The paper's acrylic board (Table I): 300 × 300 × 40 mm, 4.0 kg, μ0 0.5, μ1 0.4.
    pub fn acrylic() -> Self {
        PlateModel::new(0.300, 0.040, 0.300, 4.0, 0.5, 0.4)
    }

    /// The paper's stainless box (Table I): 300 × 400 × 150 mm, 6.0 kg, μ0 0.4, μ1 0.1.
    pub fn stainless() -> Self {
        PlateModel::new(0.300, 0.150, 0.400, 6.0, 0.4, 0.1)
    }

    /// The paper's plywood board (Table I): 500 × 400 × 44 mm, 6.4 kg, μ0 0.6, μ1 0.3.
    pub fn plywood() -> Self {
        PlateModel::new(0.500, 0.044, 0.400, 6.4, 0.6, 0.3)
    }

    /// Checks that every field is physical; names the first one that is not.
    pub fn validate(&self) -> Result<(), InvalidPlate> {
        let bad = |field: &'static str, value: f64, expected: &'static str| {
            Err(InvalidPlate {
                field,
                value,
                expected,
            })
        };
        let positive = [
            ("h", self.h),
            ("w", self.w),
            ("l", self.l),
            ("mass", self.mass),
        ];
        for (field, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return bad(field, value, "a finite positive number");
            }
        }
        for (field, value) in [("mu_table", self.mu_table), ("mu_finger", self.mu_finger)] {
            if !(value.is_finite() && value >= 0.0) {
                return bad(field, value, "a finite friction coefficient ≥ 0");
            }
        }
        if let ComPosition::At { u, v } = self.com {
            if !(u.is_finite() && u > 0.0 && u < self.h) {
                return bad("com.u", u, "strictly between 0 and h");
            }
            if !(v.is_finite() && v > 0.0 && v < self.w) {
                return bad("com.v", v, "strictly between 0 and w");
            }
        }
        Ok(())
    }

    /// Centre of mass in the body frame (m).
    pub fn com_local(&self) -> Vector2<f64> {
        match self.com {
            ComPosition::Center => Vector2::new(self.h / 2.0, self.w / 2.0),
            ComPosition::Quarter => Vector2::new(self.h / 4.0, self.w / 2.0),
            ComPosition::At { u, v } => Vector2::new(u, v),
        }
    }

    /// The hook's attachment point in the body frame (m).
    pub fn hook_local(&self) -> Vector2<f64> {
        match self.hook {
            HookCorner::TopLeft => Vector2::new(self.h, self.w),
            HookCorner::TopRight => Vector2::new(self.h, 0.0),
        }
    }

    /// The point `u` (m from the pivot end) on the pushing face, in the body frame.
    pub fn face_point(&self, u: f64) -> Vector2<f64> {
        Vector2::new(u, 0.0)
    }

    /// The four corners in the body frame, counter-clockwise from the first pivot edge.
    pub fn corners_local(&self) -> [Vector2<f64>; 4] {
        [
            Vector2::new(0.0, 0.0),
            Vector2::new(self.h, 0.0),
            Vector2::new(self.h, self.w),
            Vector2::new(0.0, self.w),
        ]
    }

    /// Weight (N) under gravity `g` (m/s²).
    pub fn weight(&self, g: f64) -> f64 {
        self.mass * g
    }

    /// The tilt (rad) at which the centre of mass passes over the first edge (gravity's moment
    /// about it changes sign): `90° − atan(v_g / u_g)`.
    pub fn balance_tilt_first(&self) -> f64 {
        let c = self.com_local();
        std::f64::consts::FRAC_PI_2 - c.y.atan2(c.x)
    }

    /// The tipping tilt (rad): the centre of mass passes over the second edge, beyond which
    /// gravity turns the plate over: `90° + atan((w − v_g) / u_g)`; for the centre com
    /// `90° + atan(w/h)`.
    pub fn tipping_tilt(&self) -> f64 {
        let c = self.com_local();
        std::f64::consts::FRAC_PI_2 + (self.w - c.y).atan2(c.x)
    }
}
