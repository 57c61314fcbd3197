# yaml-language-server: $schema=../docs/schemas/scenario.schema.json
# Plywood board (the default scenario) — the paper's Table I (Hayakawa et al.), centre of mass at the geometric centre.
# Threshold angle from the authors' code. Units: mm, deg, kg, N, s.
name: plywood
tree: ../trees/flip_plate.xml

plate:
  h_mm: 500          # pivot edge to hooked edge
  l_mm: 400          # along the pivot edge (world x)
  w_mm: 44           # thickness
  mass_kg: 6.4
  com: center
  hook: top_left
  mu_table: 0.6
  mu_finger: 0.3

pulley: {falls: 4, pin_mm: [580, 300, 2500], guide_mm: [250, 0, 2500], efficiency: 0.95, guide_friction: 0.1}

planner:
  weights: [1, 1, 1]
  threshold_deg: 57
  goal_samples: 300
  v_max_mm_s: 30
  gamma_deg: 20
  push_force_max_n: 30
  hand_force_max_n: 30
  seed: 1

camera: {noise_mm: 2.0, dropout: 0.01}

# `hoist test scenarios/`: the whole flip in the simulator (SPEC §7 report fields).
expect:
  status: success
  flipped: true
  summary.rope_drops: 0
  summary.max_hand_force_n: {max: 30}
  tumble.measured_max_push_force_n: {max: 30}
  tumble.measured_max_hand_force_n: {max: 30}
