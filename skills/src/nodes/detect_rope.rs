//! DetectRope — the pulling rope from the scene camera (paper §IV-A).

use hoist_engine::{
    CustomPortType, NodeError, NodeStatus, PortDef, SyncAction, TickCtx, TickResult,
};

use crate::perception::{DetectedRope, RopeFitParams, fit_rope};
use crate::support::{Seeds, camera_frame, skill_context};

impl CustomPortType for DetectedRope {
    const TYPE_NAME: &'static str = "hoist::DetectedRope";
}

/// DetectRope: takes a frame from the back end's depth camera, fits the rope by RANSAC in the
/// corridor below the guide sheave ([`fit_rope`]: straight pieces from the sheave down, bent
/// where hands hold it) and writes it to `rope` as a chain of equal cylinder elements, top-most
/// first.
///
/// - SUCCESS: `rope` holds the detected rope.
/// - FAILURE: the camera gave no frame, or no rope line passes near the guide sheave (the
///   reason says what was found instead).
/// - Synchronous; halting does nothing.
///
/// Ports: `rope` (out, `hoist::DetectedRope`); `element_mm` (in, default 10: element length);
/// `noise_mm` (in, default 2: the camera's depth noise, sets the inlier tube).
///
/// ```xml
/// <DetectRope rope="{rope}"/>
/// ```
#[derive(Default)]
pub struct DetectRope {
    seeds: Option<Seeds>,
}

impl DetectRope {
    pub fn ports() -> Vec<PortDef> {
        vec![
            PortDef::output::<DetectedRope>("rope")
                .doc("the detected rope, elements top-most first"),
            PortDef::input::<f64>("element_mm")
                .default("10")
                .doc("length of one cylinder element (mm)"),
            PortDef::input::<f64>("noise_mm")
                .default("2")
                .doc("standard deviation of the camera's depth noise (mm)"),
        ]
    }
}

impl SyncAction for DetectRope {
    fn tick(&mut self, t: &mut TickCtx<'_>) -> TickResult {
        let ctx = skill_context(t)?;
        let seed = Seeds::next_for(&mut self.seeds, &ctx, t.path());
        let element: f64 = t.get_input("element_mm")?;
        let noise: f64 = t.get_input("noise_mm")?;
        let cloud = camera_frame(&ctx).map_err(|e| NodeError::new(e.to_string()))?;
        let mut params = RopeFitParams::for_layout(ctx.robot.layout());
        params.element_length = element * 1e-3;
        params.noise_sigma = noise * 1e-3;
        match fit_rope(&cloud.points, &params, seed) {
            Ok(rope) => {
                tracing::debug!(
                    elements = rope.rope.len(),
                    segments = rope.segments.len(),
                    "rope detected"
                );
                t.set_output("rope", rope)?;
                Ok(NodeStatus::Success)
            }
            Err(e) => t.fail_with(format!("no rope found: {e}")),
        }
    }
}
