//! The plate's tilt after a pull, and how far a pull may go before the threshold (paper §IV-C,
//! eqs. predictequation and changepullinglength), with a geometric estimate for the first pull.

use hoist_engine::CustomPortType;
use nalgebra::Point3;
use serde::{Deserialize, Serialize};

use crate::support::PlateKnowledge;

/// How the next tilt is predicted.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case")]
pub enum TiltModel {
    /// The paper's proportional rule from the previous pull: α_{i−1} and d_{i−1}.
    Previous {
        prev_tilt_deg: f64,
        prev_distance_m: f64,
    },
    /// No usable previous pull: the rope taut from the pin over the falls to the plate turning
    /// rigidly about its pivot edge — the hook rises by the pulled rope over the falls, so the
    /// distance from the upper pin to the hooked edge shrinks by d / falls. Stretch of the
    /// falls and slack only make the real tilt smaller: the estimate is an upper bound.
    Geometry {
        pin: Point3<f64>,
        falls: u32,
        plate: PlateKnowledge,
    },
}

/// What PredictAngle found: the model, the current tilt and the threshold.
///
/// With a previous pull the paper's proportional rule is the model and the rigid geometry is
/// kept as a `bound`: the prediction is the larger of the two tilts and d̂ the shorter of the
/// two pulls. The paper calls its rule an upper bound, but for a hook rising about a pivot edge
/// the tilt grows faster the higher the plate is (sin α grows with the hook's rise, dα/dd ∝
/// 1/cos α), so extrapolating the previous pull's mean rate under-predicts: in the simulator the
/// acrylic board's second pull, shortened to reach 50°, ended at 55.7° by the rule alone.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TiltPrediction {
    /// α_i, the tilt now (deg).
    pub tilt_deg: f64,
    /// α_thld (deg).
    pub threshold_deg: f64,
    pub model: TiltModel,
    /// The rigid geometric model next to the paper's rule (none when it is the model).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bound: Option<TiltModel>,
    /// d̂: the longest pull that stays at or below the threshold (m).
    pub max_pull_m: f64,
}

impl CustomPortType for TiltPrediction {
    const TYPE_NAME: &'static str = "hoist::TiltPrediction";
}

/// The tilt change (deg) below which a previous pull counts as not having lifted the plate.
const MIN_LIFT_DEG: f64 = 0.5;

impl TiltPrediction {
    /// The model for a plate at `tilt_deg` after the pull `previous` = (α_{i−1} in deg, d_{i−1}
    /// in m), or the geometric one when there is none or it did not lift the plate.
    pub fn new(
        tilt_deg: f64,
        threshold_deg: f64,
        previous: Option<(f64, f64)>,
        geometry: TiltModel,
    ) -> TiltPrediction {
        let (model, bound) = match previous {
            Some((a, d)) if tilt_deg - a >= MIN_LIFT_DEG && d > 1e-3 => (
                TiltModel::Previous {
                    prev_tilt_deg: a,
                    prev_distance_m: d,
                },
                Some(geometry),
            ),
            _ => (geometry, None),
        };
        let mut p = TiltPrediction {
            tilt_deg,
            threshold_deg,
            model,
            bound,
            max_pull_m: 0.0,
        };
        p.max_pull_m = p.pull_to(threshold_deg);
        p
    }

    /// α̃_{i+1}: the tilt after pulling `d` m (deg): the model's, or the bound's if larger.
    pub fn predict_deg(&self, d: f64) -> f64 {
        let by_model = self.predict_by(&self.model, d);
        self.bound
            .as_ref()
            .map_or(by_model, |b| by_model.max(self.predict_by(b, d)))
    }

    /// The paper's rule alone (the model's prediction, without the bound) (deg).
    pub fn predict_by_model_deg(&self, d: f64) -> f64 {
        self.predict_by(&self.model, d)
    }

    fn predict_by(&self, model: &TiltModel, d: f64) -> f64 {
        match model {
            TiltModel::Previous {
                prev_tilt_deg,
                prev_distance_m,
            } => {
                // paper eq. (predictequation): α̃_{i+1} = α_i + (α_i − α_{i−1}) · d_i / d_{i−1}
                self.tilt_deg + (self.tilt_deg - prev_tilt_deg) * d / prev_distance_m
            }
            TiltModel::Geometry { pin, falls, plate } => {
                geometric_tilt(plate, pin, *falls, self.tilt_deg.to_radians(), d).to_degrees()
            }
        }
    }

    /// The pull (m) that brings the plate to `target_deg` (0 when it is there already): the
    /// model's, or the bound's if shorter.
    pub fn pull_to(&self, target_deg: f64) -> f64 {
        if target_deg <= self.tilt_deg {
            return 0.0;
        }
        let by_model = self.pull_by(&self.model, target_deg);
        self.bound
            .as_ref()
            .map_or(by_model, |b| by_model.min(self.pull_by(b, target_deg)))
    }

    fn pull_by(&self, model: &TiltModel, target_deg: f64) -> f64 {
        match model {
            TiltModel::Previous {
                prev_tilt_deg,
                prev_distance_m,
            } => {
                // paper eq. (changepullinglength): d̂_i = d_{i−1} (α_thld − α_i) / (α_i − α_{i−1})
                prev_distance_m * (target_deg - self.tilt_deg) / (self.tilt_deg - prev_tilt_deg)
            }
            TiltModel::Geometry { pin, falls, plate } => {
                let d = |a: f64| (pin - plate.hook_edge_at(a)).norm();
                let now = d(self.tilt_deg.to_radians());
                (f64::from(*falls) * (now - d(target_deg.to_radians()))).max(0.0)
            }
        }
    }

    /// The pull to make instead of `planned` (m): shortened to d̂ when `planned` would lift the
    /// plate past the threshold.
    pub fn limit(&self, planned: f64) -> f64 {
        planned.min(self.max_pull_m)
    }
}

/// The tilt (rad) of the rigid model after pulling `d` from tilt `from` (rad): the α at which
/// |pin − M(α)| = |pin − M(from)| − d / falls, M the hooked edge (bisection; capped where the
/// edge comes nearest to the pin).
pub fn geometric_tilt(
    plate: &PlateKnowledge,
    pin: &Point3<f64>,
    falls: u32,
    from: f64,
    d: f64,
) -> f64 {
    let dist = |a: f64| (pin - plate.hook_edge_at(a)).norm();
    let target = dist(from) - d / f64::from(falls.max(1));
    let (mut lo, mut hi) = (from, from.max(89f64.to_radians()));
    if dist(hi) > target {
        return hi;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if dist(mid) > target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::support::PlateModel;
    use nalgebra::Vector3;

    fn geometry() -> TiltModel {
        TiltModel::Geometry {
            pin: Point3::new(0.58, 0.37, 2.5),
            falls: 4,
            plate: PlateKnowledge {
                model: PlateModel::acrylic(),
                pivot_mid: Point3::new(0.58, 0.525, 1.094),
                toward_hook: -Vector3::y(),
            },
        }
    }

    #[test]
    fn the_paper_s_rule_extrapolates_and_shortens() {
        // α_{i−1} = 10°, α_i = 30° after d_{i−1} = 0.4 m: 50°/m.
        let p = TiltPrediction::new(30.0, 50.0, Some((10.0, 0.4)), geometry());
        assert!(matches!(p.model, TiltModel::Previous { .. }));
        assert!((p.predict_by_model_deg(0.2) - 40.0).abs() < 1e-12);
        // d̂ = 0.4 · (50 − 30) / (30 − 10) = 0.4 m, unless the geometry says less.
        let geo = TiltPrediction::new(30.0, 50.0, None, geometry());
        assert!((p.max_pull_m - geo.max_pull_m.min(0.4)).abs() < 1e-12);
        assert!(p.predict_deg(0.2) >= 40.0 && p.predict_deg(0.2) >= geo.predict_deg(0.2) - 1e-12);
        assert_eq!(p.limit(0.6), p.max_pull_m);
        assert_eq!(p.limit(0.01), 0.01);
        assert_eq!(p.pull_to(20.0), 0.0);
    }

    #[test]
    fn a_slow_previous_pull_is_bounded_by_the_geometry() {
        // The previous pull lifted 30° over 2 m (a slack rope): the rule alone would allow
        // 1.33 m more; the rigid plate reaches 50° far sooner.
        let p = TiltPrediction::new(30.0, 50.0, Some((0.0, 2.0)), geometry());
        let rule = 2.0 * (50.0 - 30.0) / 30.0;
        assert!(p.max_pull_m < rule - 0.5, "{} vs {rule}", p.max_pull_m);
        assert!((p.predict_deg(p.max_pull_m) - 50.0).abs() < 0.05);
    }

    #[test]
    fn without_a_usable_history_the_geometry_predicts() {
        let first = TiltPrediction::new(0.0, 50.0, None, geometry());
        let stalled = TiltPrediction::new(12.0, 50.0, Some((11.8, 0.3)), geometry());
        assert!(matches!(first.model, TiltModel::Geometry { .. }));
        assert!(matches!(stalled.model, TiltModel::Geometry { .. }));
        // Monotone in the pull, and d̂ hits the threshold.
        let a = first.predict_deg(0.2);
        let b = first.predict_deg(0.4);
        assert!(a > 0.0 && b > a, "{a} {b}");
        assert!((first.predict_deg(first.max_pull_m) - 50.0).abs() < 0.01);
        // The 300 mm acrylic board needs roughly 4 × the edge's approach to the pin: ~0.9 m.
        assert!(
            first.max_pull_m > 0.7 && first.max_pull_m < 1.1,
            "{}",
            first.max_pull_m
        );
    }
}
