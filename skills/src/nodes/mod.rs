//! The skills as behaviour-tree nodes, one per file, and the one table that registers them
//! ([`SKILLS`]). Each node's doc comment is its contract: ports, what RUNNING, SUCCESS and
//! FAILURE mean, what a halt does, and an XML example; the table's `doc` is its one line for
//! node models (`hoist nodes`, Groot2).
//!
//! The nodes hold no algorithm of their own: they read ports, call the planners
//! ([`crate::lifting`], [`crate::tumbling`], [`crate::perception`]) and carry the plans out
//! through [`crate::support`].

pub mod detect_plate;
pub mod detect_rope;
pub mod gripper;
pub mod move_home;
pub mod move_joints;
pub mod predict_angle;
pub mod pull;
pub mod read_wrench;
pub mod regrip;
pub mod return_rope;
pub mod score_goals;
pub mod switch_arm;
pub mod tumble_push;

pub use detect_plate::DetectPlate;
pub use detect_rope::DetectRope;
pub use gripper::Gripper;
pub use move_home::MoveHome;
pub use move_joints::MoveJoints;
pub use predict_angle::PredictAngle;
pub use pull::Pull;
pub use read_wrench::ReadWrench;
pub use regrip::Regrip;
pub use return_rope::ReturnRope;
pub use score_goals::ScoreGoals;
pub use switch_arm::SwitchArm;
pub use tumble_push::TumblePush;

use hoist_engine::{DuplicateNode, NodeManifest, PortDef, Registry, StatefulAction, SyncAction};

/// Adds a node type to a registry under an ID with its ports.
type Add =
    for<'r> fn(&'r mut Registry, &str, Vec<PortDef>) -> Result<&'r mut NodeManifest, DuplicateNode>;

/// One row of the registration table.
pub struct Skill {
    pub id: &'static str,
    pub ports: fn() -> Vec<PortDef>,
    pub add: Add,
    /// One line for node models; the full contract is the type's doc comment.
    pub doc: &'static str,
}

/// A synchronous node made fresh for each tree node.
fn sync<'r, T: SyncAction + Default>(
    r: &'r mut Registry,
    id: &str,
    ports: Vec<PortDef>,
) -> Result<&'r mut NodeManifest, DuplicateNode> {
    r.register_sync(id, ports, |_| Ok(T::default()))
}

/// A long-running node made fresh for each tree node.
fn stateful<'r, T: StatefulAction + Default>(
    r: &'r mut Registry,
    id: &str,
    ports: Vec<PortDef>,
) -> Result<&'r mut NodeManifest, DuplicateNode> {
    r.register_stateful(id, ports, |_| Ok(T::default()))
}

/// Every skill of this crate, in registration order: the generic ones, the lifting phase's
/// (paper §IV), the tumbling phase's (§V). Adding a skill is one row here.
pub static SKILLS: &[Skill] = &[
    // ----- generic: bring-up, simple trees, tests of the back ends
    Skill {
        id: "MoveJoints",
        ports: move_joints::ports,
        add: stateful::<MoveJoints>,
        doc: "move an arm to joint angles along a collision-free RRT-Connect path; halt stops the arm",
    },
    Skill {
        id: "MoveHome",
        ports: move_home::ports,
        add: stateful::<MoveHome>,
        doc: "move an arm to its home configuration along a collision-free path; halt stops the arm",
    },
    Skill {
        id: "Gripper",
        ports: gripper::ports,
        add: gripper::add,
        doc: "open or close a 2F-85 gripper; RUNNING until the fingers stop; halt never opens it",
    },
    Skill {
        id: "ReadWrench",
        ports: read_wrench::ports,
        add: read_wrench::add,
        doc: "read a wrist force/torque sensor",
    },
    // ----- lifting (paper §IV)
    Skill {
        id: "DetectRope",
        ports: DetectRope::ports,
        add: sync::<DetectRope>,
        doc: "Finds the pulling rope in the scene camera's point cloud (RANSAC line pieces from the guide sheave down) and writes it as cylinder elements, top-most first.",
    },
    Skill {
        id: "DetectPlate",
        ports: DetectPlate::ports,
        add: sync::<DetectPlate>,
        doc: "Measures the plate's tilt from its largest planar face in the scene camera's point cloud (RANSAC), refined by its box; completes the last action's record.",
    },
    Skill {
        id: "ScoreGoals",
        ports: ScoreGoals::ports,
        add: sync::<ScoreGoals>,
        doc: "For an arm: the initial grasp point from the top of the rope, goal samples in its region, f_length, f_load, f_grasps and Q = ω·f; writes the ranked init-goal pairs.",
    },
    Skill {
        id: "PredictAngle",
        ports: PredictAngle::ports,
        add: sync::<PredictAngle>,
        doc: "Predicts the tilt after the next pull (paper eq. predictequation; geometric for the first pull) and shortens the pull to stay at the threshold (eq. changepullinglength).",
    },
    Skill {
        id: "SwitchArm",
        ports: switch_arm::ports,
        add: stateful::<SwitchArm>,
        doc: "Hands the rope over to an arm at its initial pulling pose: the holder keeps the load until that arm has closed on the rope, then lets go and retreats.",
    },
    Skill {
        id: "Pull",
        ports: pull::ports,
        add: stateful::<Pull>,
        doc: "Pulls the rope with an arm along a straight line to the best init-goal pair that plans (approach and hand-over first if needed; Yes²: moves the other arm away from the lifted plate); measures distance and hand force.",
    },
    Skill {
        id: "Regrip",
        ports: regrip::ports,
        add: stateful::<Regrip>,
        doc: "When no init-goal pair works: the arm takes hold of the rope at its initial pulling pose without pulling, the other arm keeping it too (never opens the only hand holding the loaded rope).",
    },
    // ----- tumbling and lowering (paper §V)
    Skill {
        id: "TumblePush",
        ports: tumble_push::ports,
        add: stateful::<TumblePush>,
        doc: "Plans the optimal sliding push from the measured tilt (clarabel force problems, dynamic programming under the speed and direction constraints, lazy IK) and pushes the plate over with one arm while the other holds the rope in s_i and loosens it in s_i', taking rope in or paying it out.",
    },
    Skill {
        id: "ReturnRope",
        ports: return_rope::ports,
        add: stateful::<ReturnRope>,
        doc: "Lowers the tumbled plate: both arms, hand over hand, move the rope along straight lines toward the guide sheave until the camera sees it flat on the table.",
    },
];

/// Register every row of [`SKILLS`]. The host and the plugin entry point both call this.
pub fn register(registry: &mut Registry) -> Result<(), DuplicateNode> {
    for s in SKILLS {
        (s.add)(registry, s.id, (s.ports)())?.doc(s.doc);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_row_registers_a_documented_node_with_documented_ports() {
        let mut r = Registry::empty();
        register(&mut r).expect("unique IDs");
        let ids: Vec<&str> = r.manifests().map(|m| m.id.as_str()).collect();
        assert_eq!(ids.len(), SKILLS.len(), "{ids:?}");
        for s in SKILLS {
            let m = r
                .manifests()
                .find(|m| m.id == s.id)
                .unwrap_or_else(|| panic!("{} is not registered", s.id));
            assert_eq!(m.description, s.doc);
            assert!(!s.doc.is_empty(), "{} has no doc", s.id);
            assert!(!m.ports.is_empty(), "{} has no ports", s.id);
            for p in &m.ports {
                assert!(!p.description.is_empty(), "{}.{} has no doc", s.id, p.name);
            }
        }
        // Registering twice is refused, not doubled.
        assert!(register(&mut r).is_err());
    }
}
