<?xml version="1.0" encoding="UTF-8"?>
<!--
  The second phase of flip_plate.xml alone, for a plate already standing at the threshold tilt
  with the rope held (paper §V): measure the tilt, push the plate over (TumblePush), return the
  rope hand over hand until it lies flat (ReturnRope). Settings from the root blackboard as in
  flip_plate.xml.
-->
<root BTCPP_format="4" main_tree_to_execute="TumbleReturn">
  <BehaviorTree ID="TumbleReturn">
    <Sequence name="tumble_and_return">
      <DetectPlate name="measure" tilt_deg="{@tilt_deg}"/>
      <TumblePush name="tumble" tilt_deg="{@tilt_deg}" pushing_arm="left" v_max_mm_s="{@v_max_mm_s}" gamma_deg="{@gamma_deg}" push_force_max_n="{@push_force_max_n}" hand_force_max_n="{@hand_force_max_n}" tilt_step_deg="{@tilt_step_deg}" end_tilt_deg="{end_tilt_deg}"/>
      <ReturnRope name="return" tilt_deg="{end_tilt_deg}" hand_force_max_n="{@hand_force_max_n}" final_tilt_deg="{@final_tilt_deg}"/>
    </Sequence>
  </BehaviorTree>
</root>
