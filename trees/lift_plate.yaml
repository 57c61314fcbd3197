# yaml-language-server: $schema=../docs/schemas/tree.schema.json
# The YAML twin of lift_plate.xml (the same tree: `hoist convert trees/lift_plate.xml --to yaml`;
# tests/tree_files.rs and tests/lift.rs check that the two load and lift alike). See the XML file
# for what the tree does and which settings it reads from the scenario.
BTCPP_format: 4
main_tree_to_execute: LiftPlateMain
trees:
  LiftPlateMain:
    SubTree: {ID: LiftPlate, threshold_deg: "{threshold_deg}", weights: "{weights}", goal_samples: "{goal_samples}", hand_force_max_n: "{hand_force_max_n}", tilt_deg: "{tilt_deg}", holding_arm: "{holding_arm}"}
  LiftPlate:
    Sequence:
      name: lift
      children:
        - Script: {name: start, code: "arm := first_arm; idle := 0; holding_arm := ''"}
        - DetectPlate: {name: measure_start, tilt_deg: "{tilt_deg}", threshold_deg: "{threshold_deg}", tolerance_deg: "{tolerance_deg}", reached: "{reached}"}
        - RetryUntilSuccessful:
            name: turns
            num_attempts: "{max_turns}"
            children:
              - Sequence:
                  name: turn_then_check
                  children:
                    - SubTree: {ID: LiftTurn, _autoremap: true}
                    - ScriptCondition: {name: done, code: "reached || idle >= 2"}
        - DetectPlate: {name: verify, tilt_deg: "{tilt_deg}", threshold_deg: "{threshold_deg}", tolerance_deg: "{tolerance_deg}", require_reached: true}
  LiftTurn:
    Sequence:
      name: turn
      children:
        - UnsetBlackboard: {key: pairs}
        - Fallback:
            name: act
            children:
              - Sequence:
                  name: plan_and_act
                  children:
                    - DetectRope: {name: detect_rope, rope: "{rope}"}
                    - Fallback:
                        name: pull_or_regrip
                        children:
                          - RetryUntilSuccessful:
                              name: next_grasp_point
                              num_attempts: "{grasp_point_attempts}"
                              children:
                                - Sequence:
                                    name: take_over_and_pull
                                    children:
                                      - ScoreGoals: {name: score, arm: "{arm}", rope: "{rope}", tilt_deg: "{tilt_deg}", weights: "{weights}", goal_samples: "{goal_samples}", memory: "{memory}", pairs: "{pairs}"}
                                      - PredictAngle: {name: predict, tilt_deg: "{tilt_deg}", threshold_deg: "{threshold_deg}", pairs: "{pairs}", memory: "{memory}", prediction: "{prediction}"}
                                      - SwitchArm: {name: take_over, to: "{arm}", pairs: "{pairs}", prediction: "{prediction}", memory: "{memory}", hand_force_max_n: "{hand_force_max_n}"}
                                      - Pull: {name: pull, arm: "{arm}", pairs: "{pairs}", prediction: "{prediction}", memory: "{memory}", hand_force_max_n: "{hand_force_max_n}", _onSuccess: "idle := 0; holding_arm := arm"}
                          - Sequence:
                              name: regrip_instead
                              children:
                                - Regrip: {name: regrip, arm: "{arm}", pairs: "{pairs}", memory: "{memory}", hand_force_max_n: "{hand_force_max_n}"}
                                - Script: {code: "idle += 1"}
              - Script: {name: nothing_done, code: "idle += 1"}
        - DetectPlate: {name: re_detect, tilt_deg: "{tilt_deg}", threshold_deg: "{threshold_deg}", tolerance_deg: "{tolerance_deg}", reached: "{reached}"}
        - Script: {name: switch_arm, code: "arm := (arm == 'right') ? 'left' : 'right'"}
models:
  - kind: SubTree
    ID: LiftPlate
    ports:
      - {input_port: threshold_deg, description: "stop lifting at this tilt (deg)"}
      - {input_port: weights, description: "ω of Q = ω·f: length;load;grasps"}
      - {input_port: goal_samples, description: "goals sampled per action"}
      - {input_port: hand_force_max_n, description: "hand force limit (N)"}
      - {input_port: first_arm, default: right, description: "the arm that pulls first"}
      - {input_port: tolerance_deg, default: 2, description: "stop this far below the threshold (deg)"}
      - {input_port: max_turns, default: 20, description: "most actions before giving up"}
      - {input_port: grasp_point_attempts, default: 3, description: "initial grasp points an arm tries per turn"}
      - {output_port: tilt_deg, description: "the measured tilt (deg)"}
      - {output_port: holding_arm, description: "the arm that pulled last (it holds the rope)"}
