//! Seeds for the randomised parts of one node (RANSAC, RRT-Connect, goal sampling): the run's
//! seed, the node's path and how often it ran — so a run is reproducible from its seed.

use super::context::SkillContext;

/// Seeds for the randomised parts of one node: the run's seed, the node's path and how often it
/// ran — reproducible from the run's seed.
pub struct Seeds {
    base: u64,
    calls: u64,
}

impl Seeds {
    pub fn new(ctx: &SkillContext, path: &str) -> Seeds {
        // FNV-1a of the node's path: stable across runs and platforms.
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for b in path.bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
        Seeds {
            base: ctx.seed ^ h,
            calls: 0,
        }
    }

    /// The next seed of the node at `path`, its stream started on first use (`slot` is the
    /// node's own).
    pub fn next_for(slot: &mut Option<Seeds>, ctx: &SkillContext, path: &str) -> u64 {
        slot.get_or_insert_with(|| Seeds::new(ctx, path))
            .next_seed()
    }

    pub fn next_seed(&mut self) -> u64 {
        self.calls += 1;
        self.base
            .wrapping_add(self.calls.wrapping_mul(0x9e37_79b9_7f4a_7c15))
            .rotate_left(17)
    }
}
