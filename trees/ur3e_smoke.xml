<?xml version="1.0"?>
<!-- Bring-up check of the dual UR3e (or the fake controllers), generic skills only: both
     grippers open; the left arm goes to the rope's grasp pose and closes on it; both wrists
     are read; the right arm turns its wrist, closes and reopens its gripper; the left arm pulls
     the rope 200 mm down while holding it; the right arm goes home. Start with both arms at
     home (the layout's). tests/run_ur3e.rs runs it against two fake controllers. -->
<root BTCPP_format="4" main_tree_to_execute="Ur3eSmoke">
  <BehaviorTree ID="Ur3eSmoke">
    <Sequence name="ur3e_smoke">
      <Gripper name="open_left" arm="left" action="open"/>
      <Gripper name="open_right" arm="right" action="open"/>
      <MoveJoints name="left_to_rope" arm="left" goal_deg="154.48;-2.52;79.09;36.74;50.35;55.98"/>
      <Gripper name="grasp" arm="left" action="close" expect_object="true" holding="{left_holds}"/>
      <ReadWrench name="feel_left" arm="left" force_n="{left_force_n}"/>
      <MoveJoints name="right_wrist" arm="right" goal_deg="25.52;-141.09;-99.92;174.31;50.35;85.98"/>
      <Gripper name="close_right" arm="right" action="close" holding="{right_holds}"/>
      <Gripper name="reopen_right" arm="right" action="open"/>
      <ReadWrench name="feel_right" arm="right" force_n="{right_force_n}"/>
      <MoveJoints name="pull" arm="left" goal_deg="187.96;-34.35;78.01;38.45;45.55;101.19" speed_scale="0.1"/>
      <MoveHome name="right_home" arm="right"/>
    </Sequence>
  </BehaviorTree>
</root>
