# yaml-language-server: $schema=../docs/schemas/robot.schema.json
# Example robot file: two fake controllers on loopback (start them with
#   hoist ur3e fake-controller --port-offset 0
#   hoist ur3e fake-controller --port-offset 100
# ). For the real robot, put each controller's IP address in `host` and drop port_offset.
# Units: mm and degrees, as the key names say.
arms:
  left:
    host: 127.0.0.1
    port_offset: 0
    base: {xyz_mm: [0, 258.5, 1610.5], rpy_deg: [-135, 0, 0]}   # world <- arm base (SPEC §3)
    tcp: {xyz_mm: [0, 0, 174], rpy_deg: [0, 0, 0]}              # flange <- fingertip centre
    expected_q_deg: [0, -90, 90, -90, -90, 0]                   # checked before the first motion
    q_tolerance_deg: 5
    joint_speed_limit_deg_s: 90     # client-side; the UR3e allows 180 (base..elbow) / 360 (wrists)
    tcp_force_limit_n: 30           # hand force limit (SPEC §4)
    gripper:
      calibration: {open_counts: 3, closed_counts: 230}   # 2F-85 counts at 85 mm / 0 mm
      activate: true
  right:
    host: 127.0.0.1
    port_offset: 100
    base: {xyz_mm: [0, -258.5, 1610.5], rpy_deg: [135, 0, 0]}
    tcp: {xyz_mm: [0, 0, 174], rpy_deg: [0, 0, 0]}
    expected_q_deg: [0, -90, 90, -90, -90, 0]
    q_tolerance_deg: 5
    joint_speed_limit_deg_s: 90
    tcp_force_limit_n: 30
camera:
  source: {tcp: "127.0.0.1:5005"}   # or {dir: frames/} with .ply / .pcd files
  unit: m
  # world <- camera: camera at (-300, 150, 2400) mm looking along world -z.
  world_from_camera_mm:
    - [1, 0, 0, -300]
    - [0, -1, 0, 150]
    - [0, 0, -1, 2400]
    - [0, 0, 0, 1]
settings:
  watchdog_ms: 100          # the control program stops the arm after this long without the host
  stream_timeout_ms: 20     # no RTDE package for this long: connection lost (10 cycles)
  connect_timeout_ms: 2000
  power_on: false           # true: power on and release brakes through the dashboard
  reconnect: {attempts: 5, initial_backoff_ms: 100, max_backoff_ms: 2000}
