<?xml version="1.0"?>
<!-- Generic skills only (no crane planner): the left arm grasps the hanging rope 1.6 m above
     the floor, pulls it 200 mm down toward 1.4 m and reads its wrist. With 4 falls the hook
     rises 50 mm and the plate's hooked edge with it. The joint angles are the left arm's IK
     for the grasp centre at the rope (default layout: the guide sheave's x, y), fingers
     closing across it; tests/run_sim.rs checks they still are. -->
<root BTCPP_format="4" main_tree_to_execute="BasicPull">
  <BehaviorTree ID="BasicPull">
    <Sequence name="basic_pull">
      <Gripper name="open" arm="left" action="open"/>
      <MoveJoints name="to_rope" arm="left" goal_deg="154.48;-2.52;79.09;36.74;50.35;55.98"/>
      <Gripper name="grasp" arm="left" action="close" expect_object="true" holding="{holding}"/>
      <MoveJoints name="pull" arm="left" goal_deg="187.96;-34.35;78.01;38.45;45.55;101.19" speed_scale="0.1"/>
      <ReadWrench name="feel" arm="left" force_n="{pull_force_n}"/>
    </Sequence>
  </BehaviorTree>
</root>
