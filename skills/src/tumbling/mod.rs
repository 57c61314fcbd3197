//! Carrying out the tumble and the return (paper §V, SPEC §4.8–4.9) through the back end: the
//! pushing arm's reach check and motions along a [`crate::tumble::TumblePlan`], the holding
//! arm's rope profile (hold in s_i, loosen in s_i′, take in or pay out as the hook moves), and
//! hand-over-hand rounds that move the rope along straight lines toward or away from the guide
//! sheave. Planning here is geometric (IK, collision checks, RRT-Connect); the force
//! optimisation is in [`crate::tumble`].

pub mod cartesian;
pub mod push;
pub mod rope_hands;
pub mod tilt;
