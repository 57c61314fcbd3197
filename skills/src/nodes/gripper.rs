//! Gripper.

use std::sync::Arc;
use std::time::Duration;

use hoist_engine::{
    DuplicateNode, NodeManifest, NodeStatus, PortDef, Registry, StatefulAction, TickCtx, TickResult,
};
use hoist_robot::{ArmId, GripperCommand, GripperState};

use crate::support::{ArmPort, GripperAction, SkillContext};

/// Fingers within this of the target (m) have arrived.
const AT_TARGET_M: f64 = 0.003;

/// Opens or closes one arm's Robotiq 2F-85.
///
/// Returns RUNNING until the fingers have stopped — at the target opening, or on an object
/// (closing on the rope stops at its diameter) — then SUCCESS, with `holding` set to whether
/// the fingers stopped on an object. FAILURE when `expect_object` is true and a close ends on
/// nothing, when the fingers have not stopped after `timeout_s`, or with the back end's reason.
/// Halt: the fingers are left as commanded — a gripper is never opened by a halt, so a held
/// rope stays held.
///
/// Ports: `arm` (left|right), `action` (open|close), `width_mm` (default 85 open, 0 close),
/// `speed_mm_s` (default 150), `force_n` (default 100), `expect_object` (default false),
/// `timeout_s` (default 5), output `holding`.
///
/// ```xml
/// <Gripper arm="left" action="close" expect_object="true" holding="{left_holds}"/>
/// ```
pub struct Gripper {
    context: Option<Arc<SkillContext>>,
    has_holding: bool,
    arm: ArmId,
    closing: bool,
    target_m: f64,
    expect_object: bool,
    seen_moving: bool,
    deadline: Duration,
}

impl Gripper {
    fn state(&self, ctx: &TickCtx<'_>) -> Result<GripperState, hoist_engine::NodeError> {
        let c = match &self.context {
            Some(c) => c.clone(),
            None => crate::support::skill_context(ctx)?,
        };
        crate::support::lock_backend(&c)
            .gripper_state(self.arm)
            .map_err(|e| ctx.fail(e.to_string()))
    }

    /// Whether the fingers have stopped after this command.
    fn settled(&self, g: &GripperState) -> bool {
        if g.moving {
            return false;
        }
        // Before a command takes effect the fingers still rest where the last one left them:
        // only the target, an object met while closing, or a movement seen ends the wait.
        (g.width_m - self.target_m).abs() < AT_TARGET_M
            || self.seen_moving
            || (self.closing && g.object_detected)
    }
}

impl StatefulAction for Gripper {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        self.arm = ctx.get_input::<ArmPort>("arm")?.0;
        let action: GripperAction = ctx.get_input("action")?;
        self.closing = action == GripperAction::Close;
        let width_mm: Option<f64> = ctx.get_input_opt("width_mm")?;
        let width_mm = width_mm.unwrap_or(if self.closing { 0.0 } else { 85.0 });
        let speed_mm_s: f64 = ctx.get_input("speed_mm_s")?;
        let force_n: f64 = ctx.get_input("force_n")?;
        let timeout_s: f64 = ctx.get_input("timeout_s")?;
        self.expect_object = ctx.get_input("expect_object")?;
        if !(0.0..=85.0).contains(&width_mm) {
            return Err(ctx.fail(format!("width_mm must be in [0, 85], got {width_mm}")));
        }
        if !(timeout_s > 0.0 && timeout_s.is_finite()) {
            return Err(ctx.fail(format!("timeout_s must be positive, got {timeout_s}")));
        }
        self.target_m = width_mm / 1000.0;
        self.seen_moving = false;
        self.deadline = ctx.now() + Duration::from_secs_f64(timeout_s);
        let command = GripperCommand {
            width_m: self.target_m,
            speed_m_s: speed_mm_s / 1000.0,
            force_n,
        };
        let c = crate::support::skill_context(ctx)?;
        self.context = Some(c.clone());
        crate::support::lock_backend(&c)
            .gripper(self.arm, command)
            .map_err(|e| ctx.fail(e.to_string()))?;
        Ok(NodeStatus::Running)
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let g = self.state(ctx)?;
        self.seen_moving |= g.moving;
        if !self.settled(&g) {
            if ctx.now() >= self.deadline {
                return Err(ctx.fail(format!(
                    "{} gripper: the fingers did not stop within the timeout (at {:.1} mm, target {:.1} mm)",
                    self.arm,
                    g.width_m * 1000.0,
                    self.target_m * 1000.0
                )));
            }
            return Ok(NodeStatus::Running);
        }
        if self.has_holding {
            ctx.set_output("holding", g.object_detected)?;
        }
        if self.closing && self.expect_object && !g.object_detected {
            return Err(ctx.fail(format!(
                "{} gripper closed on nothing (at {:.1} mm)",
                self.arm,
                g.width_m * 1000.0
            )));
        }
        Ok(NodeStatus::Success)
    }
}

/// Gripper's ports.
pub fn ports() -> Vec<PortDef> {
    vec![
        PortDef::input::<ArmPort>("arm").doc("whose gripper: left or right"),
        PortDef::input::<GripperAction>("action").doc("open or close"),
        PortDef::input::<f64>("width_mm")
            .optional()
            .doc("target opening (mm, 0..85); unset: 85 to open, 0 to close"),
        PortDef::input::<f64>("speed_mm_s")
            .default("150")
            .doc("finger speed (mm/s, 20..150)"),
        PortDef::input::<f64>("force_n")
            .default("100")
            .doc("grip force (N, 20..235)"),
        PortDef::input::<bool>("expect_object")
            .default("false")
            .doc("fail if a close ends on nothing"),
        PortDef::input::<f64>("timeout_s")
            .default("5")
            .doc("fail if the fingers have not stopped by then (s)"),
        PortDef::output::<bool>("holding")
            .doc("the fingers stopped on an object (the rope is held)"),
    ]
}

pub(super) fn add<'r>(
    registry: &'r mut Registry,
    id: &str,
    ports: Vec<PortDef>,
) -> Result<&'r mut NodeManifest, DuplicateNode> {
    registry.register_stateful(id, ports, |b| {
        Ok(Gripper {
            context: None,
            has_holding: b.is_set("holding"),
            arm: ArmId::Left,
            closing: false,
            target_m: 0.0,
            expect_object: false,
            seen_moving: false,
            deadline: Duration::ZERO,
        })
    })
}
