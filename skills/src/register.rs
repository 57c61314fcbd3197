//! The registration table of the crane skills: every skill's ID, node type, ports and
//! documentation, in one place (the host and the plugin entry point both call [`register`]).

use hoist_engine::{DuplicateNode, Registry};

use crate::detect_plate::DetectPlate;
use crate::detect_rope::DetectRope;
use crate::predict_angle::PredictAngle;
use crate::pull::Pull;
use crate::regrip::Regrip;
use crate::score_goals::ScoreGoals;
use crate::switch_arm::SwitchArm;

/// How a skill group registers its node types.
type RegisterSkills = fn(&mut Registry) -> Result<(), DuplicateNode>;

/// Every skill group, in registration order. Adding a group is one line here.
const SKILLS: &[RegisterSkills] = &[crate::basic::register, register_pulling, register_tumbling];

/// Register every skill of this crate.
pub fn register(registry: &mut Registry) -> Result<(), DuplicateNode> {
    for group in SKILLS {
        group(registry)?;
    }
    Ok(())
}

/// The lifting phase's skills (paper §IV): DetectRope, DetectPlate, ScoreGoals, PredictAngle,
/// SwitchArm, Pull, Regrip.
pub fn register_pulling(r: &mut Registry) -> Result<(), DuplicateNode> {
    r.register_sync("DetectRope", DetectRope::ports(), |_| Ok(DetectRope::default()))?
        .doc("Finds the pulling rope in the scene camera's point cloud (RANSAC line pieces from the guide sheave down) and writes it as cylinder elements, top-most first.");
    r.register_sync("DetectPlate", DetectPlate::ports(), |_| Ok(DetectPlate::default()))?
        .doc("Measures the plate's tilt from its largest planar face in the scene camera's point cloud (RANSAC), refined by its box; completes the last action's record.");
    r.register_sync("ScoreGoals", ScoreGoals::ports(), |_| Ok(ScoreGoals::default()))?
        .doc("For an arm: the initial grasp point from the top of the rope, goal samples in its region, f_length, f_load, f_grasps and Q = ω·f; writes the ranked init-goal pairs.");
    r.register_sync("PredictAngle", PredictAngle::ports(), |_| Ok(PredictAngle))?
        .doc("Predicts the tilt after the next pull (paper eq. predictequation; geometric for the first pull) and shortens the pull to stay at the threshold (eq. changepullinglength).");
    r.register_stateful("SwitchArm", SwitchArm::ports(), |_| Ok(SwitchArm::default()))?
        .doc("Hands the rope over to an arm at its initial pulling pose: the holder keeps the load until that arm has closed on the rope, then lets go and retreats.");
    r.register_stateful("Pull", Pull::ports(), |_| Ok(Pull::default()))?
        .doc("Pulls the rope with an arm along a straight line to the best init-goal pair that plans (approach and hand-over first if needed; Yes²: moves the other arm away from the lifted plate); measures distance and hand force.");
    r.register_stateful("Regrip", Regrip::ports(), |_| Ok(Regrip::default()))?
        .doc("When no init-goal pair works: the arm takes hold of the rope at its initial pulling pose without pulling, the other arm keeping it too (never opens the only hand holding the loaded rope).");
    Ok(())
}

/// The tumbling phase's skills (paper §V): TumblePush, ReturnRope.
pub fn register_tumbling(r: &mut Registry) -> Result<(), DuplicateNode> {
    use crate::return_rope::ReturnRope;
    use crate::tumble_push::TumblePush;
    r.register_stateful("TumblePush", TumblePush::ports(), |_| Ok(TumblePush::default()))?
        .doc("Plans the optimal sliding push from the measured tilt (clarabel force problems, dynamic programming under the speed and direction constraints, lazy IK) and pushes the plate over with one arm while the other holds the rope in s_i and loosens it in s_i', taking rope in or paying it out.");
    r.register_stateful("ReturnRope", ReturnRope::ports(), |_| Ok(ReturnRope::default()))?
        .doc("Lowers the tumbled plate: both arms, hand over hand, move the rope along straight lines toward the guide sheave until the camera sees it flat on the table.");
    Ok(())
}
