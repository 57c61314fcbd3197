//! PredictAngle — the plate's tilt after the next pull, and how far that pull may go (paper
//! §IV-C, eqs. predictequation and changepullinglength).

use hoist_engine::{NodeStatus, PortDef, PortError, SyncAction, TickCtx, TickResult};

use crate::lifting::{InitGoalPairs, LiftMemory, TiltModel, TiltPrediction};
use crate::support::skill_context;

/// PredictAngle: predicts the tilt after the best pair's pull with the paper's proportional
/// rule α̃_{i+1} = α_i + (α_i − α_{i−1})·d_i/d_{i−1} (α_{i−1} and d_{i−1} from the last pull in
/// `memory`); when that would pass `threshold_deg`, the pull is shortened to
/// d̂_i = d_{i−1}(α_thld − α_i)/(α_i − α_{i−1}). Before the first pull (or after one that did not
/// lift the plate) the prediction is geometric: the rope taut over the falls to the plate turning
/// about its pivot edge, the hooked edge coming d/falls nearer the upper pin — an upper bound,
/// since stretch and slack only lower the real tilt. After a pull the geometry still bounds the
/// paper's rule (the larger tilt, the shorter d̂): the rule extrapolates the previous pull's
/// mean rate, but the tilt grows faster the higher the plate stands, so alone it over-lifts
/// ([`crate::lifting::TiltPrediction`]).
///
/// - SUCCESS: `prediction` (used by SwitchArm and Pull to shorten any pair), `max_pull_mm` (d̂)
///   and `predicted_tilt_deg` (for the best pair after shortening) are written.
/// - FAILURE: never (a missing input is an error with its reason).
/// - Synchronous; halting does nothing.
///
/// Ports: `tilt_deg` (in, α_i); `threshold_deg` (in, α_thld); `pairs` (in, optional: d_i from the
/// best pair); `memory` (in, optional); `prediction` (out, `hoist::TiltPrediction`);
/// `max_pull_mm` (out, optional); `predicted_tilt_deg` (out, optional).
///
/// ```xml
/// <PredictAngle tilt_deg="{tilt_deg}" threshold_deg="50" pairs="{pairs}" memory="{memory}" prediction="{prediction}"/>
/// ```
#[derive(Default)]
pub struct PredictAngle;

impl PredictAngle {
    pub fn ports() -> Vec<PortDef> {
        vec![
            PortDef::input::<f64>("tilt_deg").doc("the plate's tilt now, α_i (deg)"),
            PortDef::input::<f64>("threshold_deg").doc("the tilt to stop at, α_thld (deg)"),
            PortDef::input::<InitGoalPairs>("pairs")
                .optional()
                .doc("ScoreGoals' pairs: the best one's pull is d_i"),
            PortDef::input::<LiftMemory>("memory")
                .optional()
                .doc("the lift's memory: the previous pull (α_{i−1}, d_{i−1})"),
            PortDef::output::<TiltPrediction>("prediction").doc("the model, for shortening pulls"),
            PortDef::output::<f64>("max_pull_mm")
                .doc("d̂: the longest pull below the threshold (mm)"),
            PortDef::output::<f64>("predicted_tilt_deg")
                .doc("the tilt after the best pair's pull, shortened (deg)"),
        ]
    }
}

impl SyncAction for PredictAngle {
    fn tick(&mut self, t: &mut TickCtx<'_>) -> TickResult {
        let ctx = skill_context(t)?;
        let tilt: f64 = t.get_input("tilt_deg")?;
        let threshold: f64 = t.get_input("threshold_deg")?;
        let memory = match t.get_input_opt::<LiftMemory>("memory") {
            Ok(m) => m.unwrap_or_default(),
            Err(PortError::EntryNotSet { .. }) => LiftMemory::default(),
            Err(e) => return Err(e.into()),
        };
        let pairs = match t.get_input_opt::<InitGoalPairs>("pairs") {
            Ok(p) => p,
            Err(PortError::EntryNotSet { .. }) => None,
            Err(e) => return Err(e.into()),
        };
        let layout = ctx.robot.layout();
        let geometry = TiltModel::Geometry {
            pin: layout.pulley_pin,
            falls: layout.falls,
            plate: ctx.plate.clone(),
        };
        let previous = memory
            .last_pull()
            .map(|p| (p.tilt_before_deg, p.distance_m));
        let p = TiltPrediction::new(tilt, threshold, previous, geometry);
        let planned = pairs
            .as_ref()
            .and_then(|p| p.pairs.first())
            .map(|b| b.pull_m);
        let d = planned.map_or(p.max_pull_m, |d| p.limit(d));
        let predicted = p.predict_deg(d);
        tracing::info!(
            tilt_deg = tilt,
            threshold_deg = threshold,
            max_pull_mm = p.max_pull_m * 1e3,
            predicted_deg = predicted,
            model = if matches!(p.model, TiltModel::Previous { .. }) {
                "previous pull"
            } else {
                "geometry"
            },
            "tilt predicted"
        );
        if t.port_entry("max_pull_mm").is_some() {
            t.set_output("max_pull_mm", p.max_pull_m * 1e3)?;
        }
        if t.port_entry("predicted_tilt_deg").is_some() {
            t.set_output("predicted_tilt_deg", predicted)?;
        }
        t.set_output("prediction", p)?;
        Ok(NodeStatus::Success)
    }
}
