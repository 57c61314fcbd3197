//! Tumbling and lowering (paper §V): the sliding-push optimiser ([`optimiser`]) and carrying its
//! plan out through the back end — the pushing arm's reach check and motions along a
//! [`optimiser::TumblePlan`] ([`push`]), the holding arm's rope profile (hold in s_i, loosen in
//! s_i′, take in or pay out as the hook moves), and hand-over-hand rounds that move the rope along
//! straight lines toward or away from the guide sheave ([`rope_hands`]). Planning here is
//! geometric (IK, collision checks, RRT-Connect); the force optimisation is in [`optimiser`].

pub mod cartesian;
pub mod optimiser;
pub mod push;
pub mod push_plan;
pub mod rope_hands;
pub mod tilt;
