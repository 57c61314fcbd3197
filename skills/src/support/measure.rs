//! The world as the skills measure it through the back end, and the planning scene built from
//! it: both arms where they are, the plate at its measured tilt, the scenario's obstacles.

use hoist_robot::{ArmId, Backend, BackendError, Joints, PlanningScene};

use crate::support::SkillContext;

/// One reading of both arms and grippers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured {
    pub q: [Joints; 2],
    /// Gripper openings (m).
    pub width: [f64; 2],
    /// Which grippers report the rope between their fingers.
    pub holds: [bool; 2],
    /// Hand force magnitudes from the wrist F/T sensors (N).
    pub force: [f64; 2],
    /// Back-end clock (s).
    pub now_s: f64,
}

impl Measured {
    pub fn read(backend: &mut dyn Backend) -> Result<Measured, BackendError> {
        let mut m = Measured {
            q: [[0.0; 6]; 2],
            width: [0.0; 2],
            holds: [false; 2],
            force: [0.0; 2],
            now_s: backend.now_s(),
        };
        for arm in ArmId::BOTH {
            let i = arm.index();
            m.q[i] = backend.joint_state(arm)?.q;
            let g = backend.gripper_state(arm)?;
            m.width[i] = g.width_m;
            m.holds[i] = g.object_detected;
            m.force[i] = backend.wrench(arm)?.force.norm();
        }
        Ok(m)
    }

    /// `arm` holds the rope and the other arm does not.
    pub fn holds_alone(&self, arm: ArmId) -> bool {
        self.holds[arm.index()] && !self.holds[arm.other().index()]
    }
}

/// Read both arms through the locked back end.
pub fn measure(ctx: &SkillContext) -> Result<Measured, BackendError> {
    Measured::read(&mut *super::lock_backend(ctx))
}

/// The planning scene for the measured state with the plate at `tilt` (rad).
pub fn scene(ctx: &SkillContext, m: &Measured, tilt: f64) -> PlanningScene {
    let mut s = PlanningScene::new(ctx.robot.clone());
    for arm in ArmId::BOTH {
        s.set_joints(arm, m.q[arm.index()]);
        s.set_gripper_width(arm, m.width[arm.index()]);
    }
    s.set_plate(Some(ctx.plate.box_at(tilt)));
    s.set_obstacles(ctx.obstacles.clone());
    s
}
