# The reference numbers of the paper's §V, copied by hand from its LaTeX source
# (../shared/paper/000_59fcc75b9d27200f.txt, tables `tabavg`, `tabavg_detail`, `tabtime`):
#
#   R. Hayakawa, W. Wan, K. Koyama, K. Harada, "A Dual-arm Robot that Autonomously Lifts Up and
#   Tumbles Heavy Plates Using Crane Pulley Blocks", §V "Experiments and Analysis",
#   Table II "Comparison of the Real-World Pulling Actions Under Different Weights",
#   Table III "Detailed Pulling Length and Forces of Each Pulling Action Using w=[1,1,1]^T",
#   Table IV "Time Costs for Each Part of A Pulling Action".
#
# The paper's numbers are real-robot runs (two UR3e, Kinect V2, Python planner on an i9-9900K).
# Its "Polywood Board" is the plywood board. Units: mm, N, s. `total_average` rows are the
# paper's own; src/experiment/paper.rs checks them against the per-plate rows.
citation: >-
  R. Hayakawa, W. Wan, K. Koyama, K. Harada, "A Dual-arm Robot that Autonomously Lifts Up and
  Tumbles Heavy Plates Using Crane Pulley Blocks", §V, Tables II–IV.

# Table II: per weight setting ω = [length, load, grasps], per plate: pulling actions per arm,
# average pulled distance per arm (mm), average of each action's largest hand force per arm (N).
table2:
  - weights: [1, 1, 1]
    plates:
      acrylic:   {actions: [2, 3], avg_distance_mm: [367.68, 430.06], avg_force_n: [3.98, 6.42]}
      stainless: {actions: [2, 3], avg_distance_mm: [294.99, 429.37], avg_force_n: [5.70, 6.51]}
      plywood:   {actions: [3, 6], avg_distance_mm: [332.65, 388.62], avg_force_n: [6.07, 8.12]}
    total_average: {actions: 3.17, avg_distance_mm: 373.90, avg_force_n: 6.13}
  - weights: [1, 0, 0]
    plates:
      acrylic:   {actions: [2, 3], avg_distance_mm: [448.50, 456.41], avg_force_n: [6.64, 7.48]}
      stainless: {actions: [2, 3], avg_distance_mm: [350.41, 422.39], avg_force_n: [5.83, 7.17]}
      plywood:   {actions: [3, 6], avg_distance_mm: [411.65, 437.13], avg_force_n: [8.21, 8.12]}
    total_average: {actions: 3.17, avg_distance_mm: 421.08, avg_force_n: 7.24}
  - weights: [0, 1, 0]
    plates:
      acrylic:   {actions: [3, 3], avg_distance_mm: [348.71, 340.69], avg_force_n: [4.93, 3.86]}
      stainless: {actions: [3, 3], avg_distance_mm: [236.63, 350.60], avg_force_n: [5.64, 5.94]}
      plywood:   {actions: [3, 7], avg_distance_mm: [334.52, 327.46], avg_force_n: [5.99, 5.86]}
    total_average: {actions: 3.67, avg_distance_mm: 323.10, avg_force_n: 5.37}
  - weights: [0, 0, 1]
    plates:
      acrylic:   {actions: [4, 5], avg_distance_mm: [283.86, 257.14], avg_force_n: [5.59, 5.96]}
      stainless: {actions: [4, 4], avg_distance_mm: [288.68, 297.82], avg_force_n: [7.17, 5.92]}
      plywood:   {actions: [4, 9], avg_distance_mm: [297.88, 296.20], avg_force_n: [6.62, 7.45]}
    total_average: {actions: 5.00, avg_distance_mm: 286.93, avg_force_n: 6.45}

# Table III: every pulling action with ω = [1, 1, 1], in order: the arm, the rope pulled (mm),
# the largest hand force (N) and the time (s).
table3:
  acrylic:
    - {arm: right, distance_mm: 443.64, force_n: 8.48, time_s: 7.57}
    - {arm: left,  distance_mm: 377.75, force_n: 4.30, time_s: 6.09}
    - {arm: right, distance_mm: 471.32, force_n: 5.58, time_s: 4.02}
    - {arm: left,  distance_mm: 357.61, force_n: 3.65, time_s: 5.94}
    - {arm: right, distance_mm: 375.23, force_n: 5.72, time_s: 4.36}
  stainless:
    - {arm: right, distance_mm: 449.99, force_n: 7.80, time_s: 6.41}
    - {arm: left,  distance_mm: 328.19, force_n: 5.45, time_s: 8.45}
    - {arm: right, distance_mm: 475.72, force_n: 5.71, time_s: 4.08}
    - {arm: left,  distance_mm: 261.78, force_n: 5.95, time_s: 5.87}
    - {arm: right, distance_mm: 362.41, force_n: 6.01, time_s: 3.96}
  plywood:
    - {arm: right, distance_mm: 455.69, force_n: 10.79, time_s: 8.55}
    - {arm: left,  distance_mm: 367.77, force_n: 6.08,  time_s: 5.39}
    - {arm: right, distance_mm: 449.40, force_n: 8.60,  time_s: 4.00}
    - {arm: left,  distance_mm: 343.95, force_n: 5.88,  time_s: 5.99}
    - {arm: right, distance_mm: 425.74, force_n: 5.49,  time_s: 4.47}
    - {arm: left,  distance_mm: 286.24, force_n: 6.26,  time_s: 6.36}
    - {arm: right, distance_mm: 394.68, force_n: 8.21,  time_s: 3.99}
    - {arm: right, distance_mm: 394.94, force_n: 7.22,  time_s: 4.15}
    - {arm: right, distance_mm: 211.28, force_n: 9.41,  time_s: 3.85}

# Table IV: average planning time of each part of a pulling action with ω = [1, 1, 1] (s), per
# plate and arm: [right, left] as the paper's columns read.
table4:
  acrylic:   {initial_grasps_s: {right: 0.16, left: 0.59}, init_goal_s: {right: 3.02, left: 4.31}, motion_s: {right: 1.41, left: 1.76}}
  stainless: {initial_grasps_s: {right: 0.15, left: 0.58}, init_goal_s: {right: 3.13, left: 4.28}, motion_s: {right: 1.43, left: 1.78}}
  plywood:   {initial_grasps_s: {right: 0.18, left: 0.55}, init_goal_s: {right: 3.13, left: 4.38}, motion_s: {right: 1.48, left: 1.69}}
