<?xml version="1.0" encoding="UTF-8"?>
<!--
  Lift a plate with the crane's pulley blocks until it stands at the threshold tilt, still on its
  pivot edge on the table: the paper's rope-pulling workflow (Hayakawa et al., Fig. 3, §IV).

  Each turn is one arm's action: detect the rope, score init-goal pairs for the active arm,
  predict the tilt, then either take the rope over (SwitchArm: the arm holding it keeps it until
  the active arm has closed on it) and pull, or — when no pair works — regrip at the initial
  pulling pose while the other arm keeps holding; re-detect the plate; switch the active arm.
  The loop ends when the tilt reaches the threshold (less `tolerance_deg`), or when two turns in
  a row pulled nothing (neither arm can go on: the rope stays held), or after `max_turns`.

  Settings come from the scenario through the root blackboard (threshold_deg, weights,
  goal_samples, hand_force_max_n): the calling tree remaps them to LiftPlate's ports, as it
  remaps the outputs tilt_deg (the measured tilt) and holding_arm (the arm that pulled last and
  holds the rope); flip_plate.xml includes this file and runs LiftPlate as a SubTree. The
  remapping is written where LiftPlate is used, from the root tree with {key}: a model default
  "{@key}" would work in hoist but make BehaviorTree.CPP 4 create a key named "@key"
  (docs/btcpp.md).
-->
<root BTCPP_format="4" main_tree_to_execute="LiftPlateMain">
  <BehaviorTree ID="LiftPlateMain">
    <SubTree ID="LiftPlate" threshold_deg="{threshold_deg}" weights="{weights}" goal_samples="{goal_samples}" hand_force_max_n="{hand_force_max_n}" tilt_deg="{tilt_deg}" holding_arm="{holding_arm}"/>
  </BehaviorTree>

  <BehaviorTree ID="LiftPlate">
    <Sequence name="lift">
      <Script name="start" code="arm := first_arm; idle := 0; holding_arm := ''"/>
      <DetectPlate name="measure_start" tilt_deg="{tilt_deg}" threshold_deg="{threshold_deg}" tolerance_deg="{tolerance_deg}" reached="{reached}"/>
      <RetryUntilSuccessful name="turns" num_attempts="{max_turns}">
        <Sequence name="turn_then_check">
          <SubTree ID="LiftTurn" _autoremap="true"/>
          <ScriptCondition name="done" code="reached || idle &gt;= 2"/>
        </Sequence>
      </RetryUntilSuccessful>
      <DetectPlate name="verify" tilt_deg="{tilt_deg}" threshold_deg="{threshold_deg}" tolerance_deg="{tolerance_deg}" require_reached="true"/>
    </Sequence>
  </BehaviorTree>

  <!-- One action of the active arm `arm` (Fig. 3, one pass through the loop). A failed plan
       invalidates its initial grasp point, so each retry starts lower on the rope. -->
  <BehaviorTree ID="LiftTurn">
    <Sequence name="turn">
      <UnsetBlackboard key="pairs"/>
      <Fallback name="act">
        <Sequence name="plan_and_act">
          <DetectRope name="detect_rope" rope="{rope}"/>
          <Fallback name="pull_or_regrip">
            <RetryUntilSuccessful name="next_grasp_point" num_attempts="{grasp_point_attempts}">
              <Sequence name="take_over_and_pull">
                <ScoreGoals name="score" arm="{arm}" rope="{rope}" tilt_deg="{tilt_deg}" weights="{weights}" goal_samples="{goal_samples}" memory="{memory}" pairs="{pairs}"/>
                <PredictAngle name="predict" tilt_deg="{tilt_deg}" threshold_deg="{threshold_deg}" pairs="{pairs}" memory="{memory}" prediction="{prediction}"/>
                <SwitchArm name="take_over" to="{arm}" pairs="{pairs}" prediction="{prediction}" memory="{memory}" hand_force_max_n="{hand_force_max_n}"/>
                <Pull name="pull" arm="{arm}" pairs="{pairs}" prediction="{prediction}" memory="{memory}" hand_force_max_n="{hand_force_max_n}" _onSuccess="idle := 0; holding_arm := arm"/>
              </Sequence>
            </RetryUntilSuccessful>
            <Sequence name="regrip_instead">
              <Regrip name="regrip" arm="{arm}" pairs="{pairs}" memory="{memory}" hand_force_max_n="{hand_force_max_n}"/>
              <Script code="idle += 1"/>
            </Sequence>
          </Fallback>
        </Sequence>
        <Script name="nothing_done" code="idle += 1"/>
      </Fallback>
      <DetectPlate name="re_detect" tilt_deg="{tilt_deg}" threshold_deg="{threshold_deg}" tolerance_deg="{tolerance_deg}" reached="{reached}"/>
      <Script name="switch_arm" code="arm := (arm == 'right') ? 'left' : 'right'"/>
    </Sequence>
  </BehaviorTree>

  <TreeNodesModel>
    <SubTree ID="LiftPlate">
      <input_port name="threshold_deg">stop lifting at this tilt (deg)</input_port>
      <input_port name="weights">ω of Q = ω·f: length;load;grasps</input_port>
      <input_port name="goal_samples">goals sampled per action</input_port>
      <input_port name="hand_force_max_n">hand force limit (N)</input_port>
      <input_port name="first_arm" default="right">the arm that pulls first</input_port>
      <input_port name="tolerance_deg" default="2">stop this far below the threshold (deg)</input_port>
      <input_port name="max_turns" default="20">most actions before giving up</input_port>
      <input_port name="grasp_point_attempts" default="3">initial grasp points an arm tries per turn</input_port>
      <output_port name="tilt_deg">the measured tilt (deg)</output_port>
      <output_port name="holding_arm">the arm that pulled last (it holds the rope)</output_port>
    </SubTree>
  </TreeNodesModel>
</root>
