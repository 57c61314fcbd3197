<?xml version="1.0" encoding="UTF-8"?>
<!--
  Flip a plate with the crane's pulley blocks: the paper's whole task (Hayakawa et al., Fig. 3,
  §IV–V). Lift the plate by pulling the rope until it stands at the threshold tilt (LiftPlate,
  from lift_plate.xml), push it over with one arm while the other holds and loosens the rope
  (TumblePush: the optimal sliding push), then both arms return the rope hand over hand until it
  lies flat on the table, upside down (ReturnRope).

  Settings come from the scenario through the root blackboard (@threshold_deg, @weights,
  @goal_samples, @v_max_mm_s, @gamma_deg, @push_force_max_n, @hand_force_max_n, @tilt_step_deg):
  edit them there, or write a number here instead. The SubTree element remaps LiftPlate's ports
  to the root keys of the same names (this is the root tree, so {key} is the root's key), its
  outputs tilt_deg (the measured tilt) and holding_arm among them; ReturnRope writes
  @final_tilt_deg (measured by the camera).

  `hoist run trees/flip_plate.xml` runs it on the default scenario (the plywood board).
-->
<root BTCPP_format="4" main_tree_to_execute="FlipPlate">
  <include path="lift_plate.xml"/>

  <BehaviorTree ID="FlipPlate">
    <Sequence name="flip">
      <SubTree ID="LiftPlate" name="lift" threshold_deg="{threshold_deg}" weights="{weights}" goal_samples="{goal_samples}" hand_force_max_n="{hand_force_max_n}" tilt_deg="{tilt_deg}" holding_arm="{holding_arm}"/>
      <TumblePush name="tumble" tilt_deg="{@tilt_deg}" pushing_arm="left" v_max_mm_s="{@v_max_mm_s}" gamma_deg="{@gamma_deg}" push_force_max_n="{@push_force_max_n}" hand_force_max_n="{@hand_force_max_n}" tilt_step_deg="{@tilt_step_deg}" end_tilt_deg="{end_tilt_deg}"/>
      <ReturnRope name="return" tilt_deg="{end_tilt_deg}" hand_force_max_n="{@hand_force_max_n}" final_tilt_deg="{@final_tilt_deg}"/>
    </Sequence>
  </BehaviorTree>
</root>
