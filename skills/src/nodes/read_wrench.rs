//! ReadWrench.

use hoist_engine::{
    DuplicateNode, NodeManifest, NodeStatus, PortDef, Registry, SyncAction, TickCtx, TickResult,
};

use crate::support::{ArmPort, lock_backend, skill_context};

/// Reads one arm's wrist force/torque sensor.
///
/// Returns SUCCESS with the force magnitude (N) in `force_n` and its vertical component
/// (world z, N) in `force_z_n`; FAILURE with the back end's reason (lost connection, stop), or
/// when `max_n` is set and the force exceeds it. Halt: nothing to stop.
///
/// Ports: `arm` (left|right), `max_n` (optional), outputs `force_n`, `force_z_n`.
///
/// ```xml
/// <ReadWrench arm="left" force_n="{pull_n}"/>
/// ```
pub struct ReadWrench {
    outputs: [bool; 2],
}

impl SyncAction for ReadWrench {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let arm = ctx.get_input::<ArmPort>("arm")?.0;
        let max: Option<f64> = ctx.get_input_opt("max_n")?;
        let w = lock_backend(&*skill_context(ctx)?)
            .wrench(arm)
            .map_err(|e| ctx.fail(e.to_string()))?;
        let force = w.force.norm();
        if self.outputs[0] {
            ctx.set_output("force_n", force)?;
        }
        if self.outputs[1] {
            ctx.set_output("force_z_n", w.force.z)?;
        }
        if let Some(max) = max
            && force > max
        {
            return Err(ctx.fail(format!(
                "{arm} arm: wrist force {force:.1} N exceeds {max:.1} N"
            )));
        }
        Ok(NodeStatus::Success)
    }
}

/// ReadWrench's ports.
pub fn ports() -> Vec<PortDef> {
    vec![
        PortDef::input::<ArmPort>("arm").doc("the arm whose wrist sensor to read: left or right"),
        PortDef::input::<f64>("max_n")
            .optional()
            .doc("fail when the force is above this (N)"),
        PortDef::output::<f64>("force_n").doc("magnitude of the wrist force (N)"),
        PortDef::output::<f64>("force_z_n")
            .doc("vertical (world z) component of the wrist force (N)"),
    ]
}

pub(super) fn add<'r>(
    registry: &'r mut Registry,
    id: &str,
    ports: Vec<PortDef>,
) -> Result<&'r mut NodeManifest, DuplicateNode> {
    registry.register_sync(id, ports, |b| {
        Ok(ReadWrench {
            outputs: [b.is_set("force_n"), b.is_set("force_z_n")],
        })
    })
}
