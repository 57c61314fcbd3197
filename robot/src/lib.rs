//! hoist-robot: the dual-arm UR3e model that the crane skills plan with, and the [`Backend`]
//! trait through which they act on and sense the world.
//!
//! It holds the robot description (a URDF parsed with urdf-rs and checked at start-up), the
//! world layout, kinematics (DH forward kinematics, closed-form IK with all 8 solutions, the
//! Jacobian), collision checking and clearance with parry3d, motion planning (RRT-Connect,
//! straight-line QP motions with clarabel, time parameterisation) and rope grasps.
//!
//! It does not simulate anything (that is `hoist-sim`) and does not talk to hardware (that is
//! `hoist-ur3e`); both implement [`Backend`]. It makes no decisions about the task: choosing
//! grasps, goals and which arm pulls is the skills' job.
//!
//! Units are SI (m, rad, s) throughout; poses are `nalgebra::Isometry3<f64>`. parry3d's glam
//! types appear only inside [`collision`].

#![warn(missing_docs)]

pub mod arm;
pub mod backend;
pub mod collision;
pub mod error;
pub mod fk;
pub mod free_ik;
pub mod grasp;
pub mod gripper;
pub mod ik;
pub mod jacobian;
pub mod layout;
pub mod model;
pub mod robot;
pub mod rope;
pub mod rrt_connect;
pub mod straight_line;
pub mod time_param;
pub mod ur3e;
pub mod urdf;

pub use arm::{ArmId, Joints};
pub use backend::{
    Backend, GripperCommand, GripperState, JointState, JointTrajectory, MotionState, PointCloud,
    SharedBackend, TrajectoryPoint, Wrench,
};
pub use collision::{Body, BodyKind, Clearance, Collision, PlanningScene, SceneBox};
pub use error::{BackendError, GraspFileError, PlanError, UrdfError};
pub use free_ik::nearest_free_ik;
pub use grasp::{
    Grasp, GraspCandidate, GraspId, GraspSet, InitGrasps, SharedGrasp, SharedGrasps, init_grasps,
    shared_grasps, shared_grasps_for_goals,
};
pub use ik::{IkBranch, IkSolution, IkSolutions};
pub use layout::Layout;
pub use model::{ArmModel, CollisionShape, LinkPoses, Primitive, RobotModel};
pub use robot::Robot;
pub use rope::{RopeElement, RopeModel, element_frame};
pub use rrt_connect::{RrtConfig, rrt_connect, rrt_connect_to_set};
pub use straight_line::{LineConfig, LinePlan, straight_line};
pub use time_param::time_parameterize;
