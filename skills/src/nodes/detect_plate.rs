//! DetectPlate — the plate's tilt from the scene camera (paper §IV-E).

use hoist_engine::{NodeStatus, PortDef, SyncAction, TickCtx, TickResult};

use crate::perception::{PlateBox, PlateFitParams, Region, fit_plate};
use crate::support::{Seeds, camera_frame, skill_context};

/// DetectPlate: takes a frame from the back end's depth camera, finds the plate's largest planar
/// face by RANSAC and reads the tilt about the pivot edge from its normal, refined by fitting the
/// plate's known box to all its points ([`fit_plate`]); writes the tilt to `tilt_deg` and
/// completes the last action's record in the skill log (its tilt after).
///
/// With `threshold_deg` set it also says whether the plate is at the threshold — the tilt at
/// least `threshold_deg − tolerance_deg` — in `reached` (the paper's "satisfying pose for
/// tumbling" check after each pull).
///
/// - SUCCESS: `tilt_deg` holds the measured tilt (deg; 0 flat, rising as the hooked edge lifts,
///   180 flipped).
/// - FAILURE: no frame, no plate face found, or `require_reached` is set and the plate is below
///   the threshold (the reason gives both tilts).
/// - Synchronous; halting does nothing.
///
/// Ports: `tilt_deg` (inout, deg: read as the hint that picks the reading's branch when set,
/// then overwritten); `threshold_deg` (in, optional); `tolerance_deg` (in, default 1);
/// `reached` (out, optional); `require_reached` (in, default false).
///
/// ```xml
/// <DetectPlate tilt_deg="{tilt_deg}" threshold_deg="{threshold_deg}" reached="{reached}"/>
/// ```
#[derive(Default)]
pub struct DetectPlate {
    seeds: Option<Seeds>,
}

impl DetectPlate {
    pub fn ports() -> Vec<PortDef> {
        vec![
            PortDef::inout::<f64>("tilt_deg")
                .optional()
                .doc("measured tilt (deg); a value already there is the hint for the reading"),
            PortDef::input::<f64>("threshold_deg")
                .optional()
                .doc("the tilt the lift aims at (deg)"),
            PortDef::input::<f64>("tolerance_deg")
                .default("1")
                .doc("the threshold counts as reached this far below it (deg)"),
            PortDef::output::<bool>("reached")
                .doc("whether the tilt is at least threshold − tolerance"),
            PortDef::input::<bool>("require_reached")
                .default("false")
                .doc("fail when the threshold is not reached"),
        ]
    }
}

impl SyncAction for DetectPlate {
    fn tick(&mut self, t: &mut TickCtx<'_>) -> TickResult {
        let ctx = skill_context(t)?;
        let seed = Seeds::next_for(&mut self.seeds, &ctx, t.path());
        let hint: Option<f64> = match t.get_input_opt::<f64>("tilt_deg") {
            Ok(h) => h,
            Err(hoist_engine::PortError::EntryNotSet { .. }) => None,
            Err(e) => return Err(e.into()),
        };
        let threshold: Option<f64> = t.get_input_opt("threshold_deg")?;
        let tolerance: f64 = t.get_input("tolerance_deg")?;
        let require: bool = t.get_input("require_reached")?;
        let cloud = match camera_frame(&ctx) {
            Ok(c) => c,
            Err(e) => return t.fail_with(e.to_string()),
        };
        let k = &ctx.plate;
        let m = &k.model;
        let layout = ctx.robot.layout();
        let params = PlateFitParams {
            pivot_axis: k.pivot_axis(),
            region: Some(Region::plate_sweep(&k.pivot_mid, m.l, m.h, m.w, 0.05)),
            tilt_hint: hint.map(f64::to_radians),
            model: Some(PlateBox {
                pivot: k.pivot_mid,
                h: m.h,
                l: m.l,
                w: m.w,
            }),
            ..PlateFitParams::for_layout(layout)
        };
        let fit = match fit_plate(&cloud.points, &params, seed) {
            Ok(f) => f,
            Err(e) => return t.fail_with(format!("no plate found: {e}")),
        };
        let tilt_deg = fit.tilt.to_degrees();
        tracing::debug!(tilt_deg, seen = ?fit.seen, inliers = fit.inliers, "plate detected");
        t.set_output("tilt_deg", tilt_deg)?;
        crate::support::lock_log(&ctx).complete_last(tilt_deg);
        if let Some(thr) = threshold {
            let reached = tilt_deg >= thr - tolerance;
            if t.port_entry("reached").is_some() {
                t.set_output("reached", reached)?;
            }
            if require && !reached {
                return t.fail_with(format!(
                    "the plate is at {tilt_deg:.1}°, below the threshold {thr:.1}° (less \
                     {tolerance:.1}° of tolerance)"
                ));
            }
        } else if require {
            return Err(hoist_engine::NodeError::new(
                "require_reached is set but threshold_deg is not",
            ));
        }
        Ok(NodeStatus::Success)
    }
}
