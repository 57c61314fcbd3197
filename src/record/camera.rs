//! [`CameraTap`]: the back end the skills and the clock use while recording. It forwards every
//! call and records each depth-camera frame a skill takes, at the frame's own time: the
//! recording shows exactly the clouds the skills saw, and takes no extra frames (a frame costs
//! time on the robot and would draw the simulator's noise, changing the run).

use std::sync::{Arc, Mutex, MutexGuard};

use super::rr::Points3D;
use hoist_robot::{
    ArmId, Backend, BackendError, GripperCommand, GripperState, JointState, JointTrajectory,
    MotionState, PointCloud, SharedBackend, Wrench,
};

use super::convert::point;
use super::stream::Stream;

/// Where the clouds go (world frame).
pub const POINT_CLOUD: &str = "world/point_cloud";

pub struct CameraTap {
    inner: SharedBackend,
    name: String,
    stream: Arc<Stream>,
}

impl CameraTap {
    pub fn wrap(inner: SharedBackend, stream: Arc<Stream>) -> SharedBackend {
        let name = inner
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .name()
            .to_owned();
        Arc::new(Mutex::new(CameraTap {
            inner,
            name,
            stream,
        }))
    }

    fn inner(&self) -> MutexGuard<'_, dyn Backend + 'static> {
        self.inner.lock().unwrap_or_else(|e| e.into_inner())
    }
}

impl Backend for CameraTap {
    fn name(&self) -> &str {
        &self.name
    }
    fn now_s(&self) -> f64 {
        self.inner().now_s()
    }
    fn advance(&mut self, dt_s: f64) -> Result<(), BackendError> {
        self.inner().advance(dt_s)
    }
    fn check(&mut self) -> Result<(), BackendError> {
        self.inner().check()
    }
    fn joint_state(&mut self, arm: ArmId) -> Result<JointState, BackendError> {
        self.inner().joint_state(arm)
    }
    fn execute(&mut self, arm: ArmId, trajectory: JointTrajectory) -> Result<(), BackendError> {
        self.inner().execute(arm, trajectory)
    }
    fn motion_state(&mut self, arm: ArmId) -> Result<MotionState, BackendError> {
        self.inner().motion_state(arm)
    }
    fn halt(&mut self, arm: ArmId) -> Result<(), BackendError> {
        self.inner().halt(arm)
    }
    fn gripper(&mut self, arm: ArmId, command: GripperCommand) -> Result<(), BackendError> {
        self.inner().gripper(arm, command)
    }
    fn gripper_state(&mut self, arm: ArmId) -> Result<GripperState, BackendError> {
        self.inner().gripper_state(arm)
    }
    fn wrench(&mut self, arm: ArmId) -> Result<Wrench, BackendError> {
        self.inner().wrench(arm)
    }
    fn point_cloud(&mut self) -> Result<PointCloud, BackendError> {
        let cloud = self.inner().point_cloud()?;
        self.stream.log_at(
            cloud.stamp_s,
            POINT_CLOUD,
            &Points3D::new(cloud.points.iter().map(point)).with_radii([0.003_f32]),
        );
        Ok(cloud)
    }
}
