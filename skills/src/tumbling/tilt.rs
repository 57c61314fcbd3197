//! Re-measuring the plate's tilt from the scene camera while tumbling and returning (the
//! paper's monitoring by vision), with the same fit as DetectPlate.

use crate::perception::{PlateBox, PlateFitParams, Region, fit_plate};
use crate::support::{SkillContext, SkillError};

/// The plate's tilt (rad) from one camera frame, `hint` (rad) the expected tilt.
pub fn measure_tilt(ctx: &SkillContext, hint: f64, seed: u64) -> Result<f64, SkillError> {
    let cloud = crate::support::lock_backend(ctx)
        .point_cloud()
        .map_err(SkillError::Camera)?;
    let k = &ctx.plate;
    let m = &k.model;
    let params = PlateFitParams {
        pivot_axis: k.pivot_axis(),
        region: Some(Region::plate_sweep(&k.pivot_mid, m.l, m.h, m.w, 0.05)),
        tilt_hint: Some(hint),
        model: Some(PlateBox {
            pivot: k.pivot_mid,
            h: m.h,
            l: m.l,
            w: m.w,
        }),
        ..PlateFitParams::for_layout(ctx.robot.layout())
    };
    fit_plate(&cloud.points, &params, seed)
        .map(|f| f.tilt)
        .map_err(SkillError::NoPlate)
}
