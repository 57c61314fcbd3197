# yaml-language-server: $schema=../docs/schemas/tree.schema.json
# Flip a plate with the crane's pulley blocks — the YAML twin of flip_plate.xml (same model,
# `hoist convert` turns one into the other): lift the plate to the threshold tilt (LiftPlate,
# from lift_plate.xml), push it over with one arm while the other holds and loosens the rope
# (TumblePush), then return the rope hand over hand until it lies flat, upside down (ReturnRope).
# Settings come from the scenario through the root blackboard (@v_max_mm_s, @gamma_deg, ...).
BTCPP_format: 4
main_tree_to_execute: FlipPlate
include:
  - lift_plate.xml
trees:
  FlipPlate:
    Sequence:
      name: flip
      children:
        - SubTree: {ID: LiftPlate, name: lift, threshold_deg: "{threshold_deg}", weights: "{weights}", goal_samples: "{goal_samples}", hand_force_max_n: "{hand_force_max_n}", tilt_deg: "{tilt_deg}", holding_arm: "{holding_arm}"}
        - TumblePush: {name: tumble, tilt_deg: "{@tilt_deg}", pushing_arm: left, v_max_mm_s: "{@v_max_mm_s}", gamma_deg: "{@gamma_deg}", push_force_max_n: "{@push_force_max_n}", hand_force_max_n: "{@hand_force_max_n}", tilt_step_deg: "{@tilt_step_deg}", end_tilt_deg: "{end_tilt_deg}"}
        - ReturnRope: {name: return, tilt_deg: "{end_tilt_deg}", hand_force_max_n: "{@hand_force_max_n}", final_tilt_deg: "{@final_tilt_deg}"}
