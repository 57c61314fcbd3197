//! hoist-example-skills: an example skill plugin for hoist — two small, generally useful
//! skills, built as a shared library that `hoist --plugin` loads.
//!
//! - [`WaitUntil`]: wait until a condition on the blackboard holds, with a timeout.
//! - [`MovingAverage`]: the moving average of a numeric port over the last N ticks.
//!
//! It does not talk to a robot: a plugin that needs the robot back end must be built in the
//! same cargo build as hoist (see hoist-engine's crate docs, "Plugins").

mod moving_average;
mod wait_until;

pub use moving_average::MovingAverage;
pub use wait_until::WaitUntil;

use hoist_engine::{DuplicateNode, Registry};

/// Register the plugin's skills (called by hoist after the plugin's header matched).
pub fn register(registry: &mut Registry) -> Result<(), DuplicateNode> {
    wait_until::register(registry)?;
    moving_average::register(registry)?;
    Ok(())
}

hoist_engine::export_plugin!(register);

#[cfg(test)]
mod tests {
    //! Skills are tested in-process, linked into the test binary, on a virtual clock.

    use std::sync::Arc;
    use std::time::Duration;

    use hoist_engine::{Format, ManualClock, NodeStatus, Registry, TreeBuilder, TreeFiles};

    fn run(xml: &str) -> (NodeStatus, hoist_engine::Tree) {
        let mut registry = Registry::new();
        super::register(&mut registry).expect("no duplicate IDs");
        let files = TreeFiles::from_text(xml, "test.xml".as_ref(), Format::Xml).expect("parses");
        let mut tree = TreeBuilder::new(&registry)
            .clock(Arc::new(ManualClock::new()))
            .build(&files)
            .expect("builds");
        let status = tree.tick_while_running(Duration::from_millis(10));
        (status, tree)
    }

    #[test]
    fn wait_until_times_out_with_a_reason() {
        let (status, tree) = run(r#"<root BTCPP_format="4"><BehaviorTree ID="T">
            <Sequence><Script code="ok := false"/>
              <WaitUntil condition="ok" timeout_msec="250"/></Sequence>
            </BehaviorTree></root>"#);
        assert_eq!(status, NodeStatus::Failure);
        let failure = tree.last_failure().expect("a failure");
        assert_eq!(failure.reason, "timed out after 250 ms waiting for `ok`");
        assert_eq!(tree.clock().now(), Duration::from_millis(250));
    }

    #[test]
    fn moving_average_keeps_the_last_window_values() {
        let (status, tree) = run(r#"<root BTCPP_format="4"><BehaviorTree ID="T">
            <Sequence><Script code="x := 0"/>
              <Repeat num_cycles="4"><Sequence>
                <Script code="x += 2"/>
                <MovingAverage value="{x}" window="2" average="{avg}" samples="{n}"/>
              </Sequence></Repeat></Sequence>
            </BehaviorTree></root>"#);
        assert_eq!(status, NodeStatus::Success);
        assert_eq!(tree.get("avg").and_then(|v| v.as_f64()), Some(7.0)); // (6 + 8) / 2
        assert_eq!(tree.get("n").and_then(|v| v.as_f64()), Some(2.0));
    }
}
