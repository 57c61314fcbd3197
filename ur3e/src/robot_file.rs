//! The robot file: where the two controllers are and how far hoist may drive them.
//!
//! YAML, millimetres and degrees with the unit in the key. [`RobotFileDoc`] is the file as
//! written (its serde types are the one description of its keys, types and defaults);
//! [`RobotFile::load`] reads it with hoist-config — every problem at once, wrong types,
//! unknown keys, non-finite and out-of-range values alike, each `FILE:LINE:COL: key: message` —
//! and converts it to SI. The ranges are in [`ranges`].
//!
//! ```yaml
//! arms:
//!   left:
//!     host: 192.168.1.10
//!     port_offset: 0              # added to every standard port (default 0)
//!     base: {xyz_mm: [0, 258.5, 1610.5], rpy_deg: [-135, 0, 0]}   # world ← arm base
//!     tcp: {xyz_mm: [0, 0, 174], rpy_deg: [0, 0, 0]}              # flange ← TCP
//!     expected_q_deg: [0, -90, 90, -90, -90, 0]   # optional pre-flight check
//!     q_tolerance_deg: 5
//!     joint_speed_limit_deg_s: 90  # client-side limit, at most the UR3e's own
//!     tcp_force_limit_n: 30
//!   right: { ... }
//! camera:
//!   source: {dir: frames/}         # or {tcp: "192.168.1.20:5005"}
//!   unit: m                        # unit of the points in the frames: m or mm
//!   world_from_camera_mm: [[1,0,0,0],[0,1,0,0],[0,0,1,2400],[0,0,0,1]]
//! settings: {watchdog_ms: 100, stream_timeout_ms: 20, connect_timeout_ms: 2000}
//! ```

use std::net::{IpAddr, SocketAddr};
use std::path::{Path, PathBuf};
use std::time::Duration;

use hoist_config::{Checks, Document, Problems};
use nalgebra::{Isometry3, Matrix4, Translation3, UnitQuaternion};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use hoist_robot::{ArmId, Joints};

use crate::error::Ur3eError;
use crate::fake::Ports;
use crate::robotiq::Calibration;
use crate::script::ControlProgramParams;

/// The physical range of every numeric key: (low, high, unit). Out of range is an error naming
/// the key.
pub mod ranges {
    /// An arm base or the camera from the world origin, per axis (mm): the cell is a few metres.
    pub const WORLD_MM: (f64, f64, &str) = (-10_000.0, 10_000.0, "mm");
    /// The TCP from the flange, per axis (mm): a gripper and its fingers.
    pub const TCP_MM: (f64, f64, &str) = (-1_000.0, 1_000.0, "mm");
    /// Roll, pitch, yaw (deg).
    pub const ANGLE_DEG: (f64, f64, &str) = (-360.0, 360.0, "°");
    /// A joint angle (deg): the UR3e's joints turn ±360°.
    pub const JOINT_DEG: (f64, f64, &str) = (-360.0, 360.0, "°");
    /// `q_tolerance_deg`, above 0.
    pub const Q_TOLERANCE_DEG: (f64, f64, &str) = (0.0, 180.0, "°");
    /// `joint_speed_limit_deg_s`, above 0: the UR3e's wrists reach 360°/s, its other joints
    /// 180°/s.
    pub const JOINT_SPEED_DEG_S: (f64, f64, &str) = (0.0, 360.0, "°/s");
    /// `tcp_force_limit_n`, above 0.
    pub const TCP_FORCE_N: (f64, f64, &str) = (0.0, 500.0, "N");
    /// Robotiq position counts.
    pub const GRIPPER_COUNTS: (f64, f64, &str) = (0.0, 255.0, "");
    /// `watchdog_ms` and `stream_timeout_ms`: 2 to 500 RTDE cycles.
    pub const WATCHDOG_MS: (f64, f64, &str) = (4.0, 1000.0, "ms");
    /// `connect_timeout_ms`, `initial_backoff_ms`, `max_backoff_ms`.
    pub const WAIT_MS: (u64, u64) = (1, 600_000);
    /// `reconnect.attempts`.
    pub const ATTEMPTS: (u32, u32) = (0, 1000);
}

/// A pose in a file: position (mm) and roll-pitch-yaw (deg, about fixed x, y, z).
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PoseDoc {
    /// Position (mm).
    pub xyz_mm: [f64; 3],
    /// Roll, pitch, yaw about fixed x, y, z (deg; default 0).
    #[serde(default)]
    #[schemars(inner(range(min = ranges::ANGLE_DEG.0, max = ranges::ANGLE_DEG.1)))]
    pub rpy_deg: [f64; 3],
}

impl PoseDoc {
    pub fn isometry(&self) -> Isometry3<f64> {
        let [x, y, z] = self.xyz_mm.map(|v| v / 1000.0);
        let [r, p, w] = self.rpy_deg.map(f64::to_radians);
        Isometry3::from_parts(
            Translation3::new(x, y, z),
            UnitQuaternion::from_euler_angles(r, p, w),
        )
    }
}

/// The arm's Robotiq 2F-85.
#[derive(Clone, Debug, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GripperDoc {
    /// Position counts at the full opening and closed (default: the 2F-85's usual 3 and 230).
    #[serde(default)]
    pub calibration: Option<Calibration>,
    /// Run the activation sequence at connect if the gripper is not active (default true).
    #[serde(default)]
    pub activate: Option<bool>,
}

/// One arm's controller and how far hoist may drive it.
#[derive(Clone, Debug, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ArmDoc {
    /// The controller's IP address.
    pub host: String,
    /// Added to every standard port (default 0).
    #[serde(default)]
    pub port_offset: u16,
    /// Explicit ports (all five), instead of standard + offset.
    #[serde(default)]
    pub ports: Option<Ports>,
    /// World ← arm base.
    #[schemars(schema_with = "world_pose_schema")]
    pub base: PoseDoc,
    /// Flange ← TCP (default: the fingertip centre of the 2F-85).
    #[serde(default)]
    #[schemars(schema_with = "tcp_pose_schema")]
    pub tcp: Option<PoseDoc>,
    /// Joint angles checked before the first motion (deg).
    #[serde(default)]
    #[schemars(inner(range(min = ranges::JOINT_DEG.0, max = ranges::JOINT_DEG.1)))]
    pub expected_q_deg: Option<[f64; 6]>,
    /// How far the arm may be from `expected_q_deg`, per joint (deg; default 5), above 0.
    #[serde(default)]
    #[schemars(
        range(max = ranges::Q_TOLERANCE_DEG.1),
        extend("exclusiveMinimum" = ranges::Q_TOLERANCE_DEG.0)
    )]
    pub q_tolerance_deg: Option<f64>,
    /// Client-side joint speed limit (deg/s; default: the UR3e's own limits), above 0.
    #[serde(default)]
    #[schemars(
        range(max = ranges::JOINT_SPEED_DEG_S.1),
        extend("exclusiveMinimum" = ranges::JOINT_SPEED_DEG_S.0)
    )]
    pub joint_speed_limit_deg_s: Option<f64>,
    /// TCP force above which a motion stops (N; default 30), above 0.
    #[serde(default)]
    #[schemars(
        range(max = ranges::TCP_FORCE_N.1),
        extend("exclusiveMinimum" = ranges::TCP_FORCE_N.0)
    )]
    pub tcp_force_limit_n: Option<f64>,
    #[serde(default)]
    pub gripper: Option<GripperDoc>,
}

/// The two arms' controllers.
#[derive(Clone, Debug, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ArmsDoc {
    pub left: ArmDoc,
    pub right: ArmDoc,
}

/// Where the point clouds come from.
#[derive(Clone, Debug, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields, rename_all = "lowercase")]
pub enum CloudSourceDoc {
    /// A directory of `.ply`/`.pcd` frames, read in name order.
    Dir(PathBuf),
    /// `host:port` of a TCP point-cloud stream (see `crate::cloud::stream`).
    Tcp(String),
}

/// The unit of the points in the frames.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Unit {
    M,
    Mm,
}

/// The scene camera of the real cell.
#[derive(Clone, Debug, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CameraDoc {
    pub source: CloudSourceDoc,
    /// Default m.
    #[serde(default)]
    pub unit: Option<Unit>,
    /// World ← camera, row-major 4×4 rigid transform, translation column in mm.
    pub world_from_camera_mm: [[f64; 4]; 4],
}

/// Reconnecting after a dropped connection.
#[derive(Clone, Debug, Default, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ReconnectDoc {
    /// Default 5.
    #[schemars(range(min = ranges::ATTEMPTS.0, max = ranges::ATTEMPTS.1))]
    pub attempts: Option<u32>,
    /// Default 100 ms.
    #[schemars(range(min = ranges::WAIT_MS.0, max = ranges::WAIT_MS.1))]
    pub initial_backoff_ms: Option<u64>,
    /// Default 2000 ms; not below `initial_backoff_ms`.
    #[schemars(range(min = ranges::WAIT_MS.0, max = ranges::WAIT_MS.1))]
    pub max_backoff_ms: Option<u64>,
}

/// Timing of the connection to the controllers.
#[derive(Clone, Debug, Default, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SettingsDoc {
    /// The control program stops the arm after this long without the host (ms; default 100).
    #[schemars(range(min = ranges::WATCHDOG_MS.0, max = ranges::WATCHDOG_MS.1))]
    pub watchdog_ms: Option<f64>,
    /// No RTDE package for this long: the connection is lost (ms; default 20).
    #[schemars(range(min = ranges::WATCHDOG_MS.0, max = ranges::WATCHDOG_MS.1))]
    pub stream_timeout_ms: Option<f64>,
    /// Default 2000 ms.
    #[schemars(range(min = ranges::WAIT_MS.0, max = ranges::WAIT_MS.1))]
    pub connect_timeout_ms: Option<u64>,
    /// Power on and release the brakes through the dashboard if the arm is off (default
    /// false: an operator does it at the teach pendant).
    pub power_on: Option<bool>,
    pub reconnect: Option<ReconnectDoc>,
}

/// A hoist robot file (`hoist run --backend ur3e --robot FILE`): where the two UR3e
/// controllers are and how far hoist may drive them. Units as the key names say: mm, deg, ms, N.
#[derive(Clone, Debug, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RobotFileDoc {
    pub arms: ArmsDoc,
    #[serde(default)]
    pub camera: Option<CameraDoc>,
    #[serde(default)]
    pub settings: Option<SettingsDoc>,
}

/// One arm, SI.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmConfig {
    pub id: ArmId,
    pub host: IpAddr,
    pub ports: Ports,
    /// World ← arm base.
    pub base: Isometry3<f64>,
    /// Flange ← TCP.
    pub tcp: Isometry3<f64>,
    pub expected_q: Option<Joints>,
    pub q_tolerance_rad: f64,
    /// Client-side joint speed limits (rad/s), at most the UR3e's.
    pub joint_speed_limit: Joints,
    pub tcp_force_limit_n: f64,
    pub gripper_calibration: Calibration,
    pub gripper_activate: bool,
}

impl ArmConfig {
    pub fn addr(&self, port: u16) -> SocketAddr {
        SocketAddr::new(self.host, port)
    }

    /// An arm on `host` with these ports and the defaults for everything else.
    pub fn new(id: ArmId, host: IpAddr, ports: Ports) -> ArmConfig {
        ArmConfig {
            id,
            host,
            ports,
            base: hoist_robot::Layout::default().arm_base[id.index()],
            tcp: Isometry3::identity(),
            expected_q: None,
            q_tolerance_rad: 5f64.to_radians(),
            joint_speed_limit: hoist_robot::ur3e::MAX_JOINT_SPEED,
            tcp_force_limit_n: 30.0,
            gripper_calibration: Calibration::default(),
            gripper_activate: true,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum CloudSourceConfig {
    Dir(PathBuf),
    Tcp(SocketAddr),
}

#[derive(Clone, Debug, PartialEq)]
pub struct CameraConfig {
    pub source: CloudSourceConfig,
    /// Scale from the frames' unit to metres.
    pub scale_to_m: f64,
    /// World ← camera (m).
    pub world_from_camera: Matrix4<f64>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    pub control: ControlProgramParams,
    /// No RTDE package for this long: the connection is lost.
    pub stream_timeout: Duration,
    pub connect_timeout: Duration,
    pub power_on: bool,
    pub reconnect_attempts: u32,
    pub initial_backoff: Duration,
    pub max_backoff: Duration,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            control: ControlProgramParams::default(),
            // 10 RTDE cycles at 500 Hz.
            stream_timeout: Duration::from_millis(20),
            connect_timeout: Duration::from_secs(2),
            power_on: false,
            reconnect_attempts: 5,
            initial_backoff: Duration::from_millis(100),
            max_backoff: Duration::from_secs(2),
        }
    }
}

/// The checked robot file, SI.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotFile {
    pub arms: [ArmConfig; 2],
    pub camera: Option<CameraConfig>,
    pub settings: Settings,
}

impl RobotFile {
    pub fn arm(&self, id: ArmId) -> &ArmConfig {
        &self.arms[id.index()]
    }

    /// Read and check `path` (a regular file of at most `hoist_config::limits::MAX_FILE_BYTES`).
    pub fn load(path: &Path) -> Result<RobotFile, Ur3eError> {
        let text =
            hoist_config::read_text(path).map_err(|p| Ur3eError::RobotFile(Problems(vec![p])))?;
        RobotFile::parse(&text, path)
    }

    /// Parse and check `text` (`path` names it in errors; relative camera directories are
    /// relative to its folder). Every problem is reported at once.
    pub fn parse(text: &str, path: &Path) -> Result<RobotFile, Ur3eError> {
        let doc =
            Document::parse(text, &path.display().to_string()).map_err(Ur3eError::RobotFile)?;
        let reading = doc.read::<RobotFileDoc>();
        let mut c = Checks::new(&doc, &reading.placeholders);
        let file = reading.value.map(|d| check(&d, path, &mut c));
        let mut problems = reading.problems;
        problems.extend(c.problems);
        match file {
            Some(Some(f)) if problems.is_empty() => Ok(f),
            _ => Err(Ur3eError::RobotFile(doc.sorted(problems))),
        }
    }
}

/// A pose whose position lies within `xyz` (mm) of its frame's origin, per axis.
fn pose_schema(xyz: (f64, f64, &str)) -> schemars::Schema {
    let a = ranges::ANGLE_DEG;
    let axis =
        |lo: f64, hi: f64| serde_json::json!({"type": "number", "minimum": lo, "maximum": hi});
    let triple = |lo: f64, hi: f64| serde_json::json!({"type": "array", "items": axis(lo, hi), "minItems": 3, "maxItems": 3});
    schemars::json_schema!({
        "description": "position (mm) and roll-pitch-yaw about fixed x, y, z (deg)",
        "type": "object",
        "properties": {
            "xyz_mm": triple(xyz.0, xyz.1),
            "rpy_deg": triple(a.0, a.1),
        },
        "required": ["xyz_mm"],
        "additionalProperties": false,
    })
}

fn world_pose_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
    pose_schema(ranges::WORLD_MM)
}

fn tcp_pose_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
    pose_schema(ranges::TCP_MM)
}

fn range(c: &mut Checks, key: &str, v: f64, (lo, hi, unit): (f64, f64, &str)) -> f64 {
    c.range(key, v, lo, hi, unit)
}

fn above(c: &mut Checks, key: &str, v: f64, (lo, hi, unit): (f64, f64, &str)) -> f64 {
    c.above(key, v, lo, hi, unit)
}

fn pose(c: &mut Checks, key: &str, p: &PoseDoc, xyz: (f64, f64, &str)) -> Isometry3<f64> {
    c.each(&format!("{key}.xyz_mm"), p.xyz_mm, xyz.0, xyz.1, xyz.2);
    let a = ranges::ANGLE_DEG;
    c.each(&format!("{key}.rpy_deg"), p.rpy_deg, a.0, a.1, a.2);
    p.isometry()
}

fn wait_ms(c: &mut Checks, key: &str, ms: u64) -> Duration {
    let (lo, hi) = ranges::WAIT_MS;
    if !(lo..=hi).contains(&ms) {
        c.fail(key, format!("must be from {lo} to {hi} ms, got {ms}"));
    }
    Duration::from_millis(ms)
}

/// One arm, checked; `None` if it cannot be built (the problem is in `c`).
fn arm(id: ArmId, d: &ArmDoc, c: &mut Checks) -> Option<ArmConfig> {
    let key = |k: &str| format!("arms.{id}.{k}");
    let host = d.host.trim().parse::<IpAddr>();
    if host.is_err() {
        c.fail(&key("host"), format!("'{}' is not an IP address", d.host));
    }
    let ports = match d.ports {
        Some(p) => {
            let all = [p.rtde, p.secondary, p.realtime, p.dashboard, p.gripper];
            if all.contains(&0) {
                c.fail(&key("ports"), "port 0 is not a port");
            }
            Some(p)
        }
        None => Ports::with_offset(d.port_offset)
            .map_err(|e| c.fail(&key("port_offset"), e))
            .ok(),
    };
    let base = pose(c, &key("base"), &d.base, ranges::WORLD_MM);
    let tcp = d.tcp.map(|t| pose(c, &key("tcp"), &t, ranges::TCP_MM));
    let j = ranges::JOINT_DEG;
    let expected_q = d.expected_q_deg.map(|q| {
        c.each(&key("expected_q_deg"), q, j.0, j.1, j.2)
            .map(f64::to_radians)
    });
    let (host, ports) = (host.ok()?, ports?);
    let mut a = ArmConfig::new(id, host, ports);
    a.base = base;
    if let Some(t) = tcp {
        a.tcp = t;
    }
    a.expected_q = expected_q;
    if let Some(t) = d.q_tolerance_deg {
        a.q_tolerance_rad =
            above(c, &key("q_tolerance_deg"), t, ranges::Q_TOLERANCE_DEG).to_radians();
    }
    if let Some(v) = d.joint_speed_limit_deg_s {
        let lim = above(
            c,
            &key("joint_speed_limit_deg_s"),
            v,
            ranges::JOINT_SPEED_DEG_S,
        )
        .to_radians();
        a.joint_speed_limit = hoist_robot::ur3e::MAX_JOINT_SPEED.map(|m| m.min(lim));
    }
    if let Some(f) = d.tcp_force_limit_n {
        a.tcp_force_limit_n = above(c, &key("tcp_force_limit_n"), f, ranges::TCP_FORCE_N);
    }
    if let Some(g) = &d.gripper {
        if let Some(cal) = g.calibration {
            let k = key("gripper.calibration");
            let open = range(
                c,
                &format!("{k}.open_counts"),
                cal.open_counts,
                ranges::GRIPPER_COUNTS,
            );
            let closed = range(
                c,
                &format!("{k}.closed_counts"),
                cal.closed_counts,
                ranges::GRIPPER_COUNTS,
            );
            if open >= closed {
                c.fail(
                    &k,
                    format!("open_counts ({open}) must be below closed_counts ({closed})"),
                );
            }
            a.gripper_calibration = cal;
        }
        a.gripper_activate = g.activate.unwrap_or(true);
    }
    Some(a)
}

/// The whole file, checked and in SI; `None` if a part cannot be built.
fn check(doc: &RobotFileDoc, path: &Path, c: &mut Checks) -> Option<RobotFile> {
    let left = arm(ArmId::Left, &doc.arms.left, c);
    let right = arm(ArmId::Right, &doc.arms.right, c);
    if let (Some(l), Some(r)) = (&left, &right)
        && l.host == r.host
        && l.ports.rtde == r.ports.rtde
    {
        c.fail(
            "arms.right",
            "same host and ports as arms.left; give each controller its own address or port_offset",
        );
    }
    let camera = doc.camera.as_ref().and_then(|cam| camera(cam, path, c));
    let mut settings = Settings::default();
    if let Some(s) = &doc.settings {
        if let Some(w) = s.watchdog_ms {
            let w = range(c, "settings.watchdog_ms", w, ranges::WATCHDOG_MS);
            settings.control.watchdog_s = w / 1000.0;
            // The controller's RTDE watchdog backs the program's up at twice its time.
            settings.control.watchdog_min_hz = 1.0 / (2.0 * settings.control.watchdog_s);
        }
        if let Some(t) = s.stream_timeout_ms {
            let t = range(c, "settings.stream_timeout_ms", t, ranges::WATCHDOG_MS);
            settings.stream_timeout = Duration::from_secs_f64(t / 1000.0);
        }
        if let Some(ms) = s.connect_timeout_ms {
            settings.connect_timeout = wait_ms(c, "settings.connect_timeout_ms", ms);
        }
        settings.power_on = s.power_on.unwrap_or(false);
        if let Some(r) = &s.reconnect {
            if let Some(n) = r.attempts {
                let (lo, hi) = ranges::ATTEMPTS;
                if !(lo..=hi).contains(&n) {
                    c.fail(
                        "settings.reconnect.attempts",
                        format!("must be from {lo} to {hi}, got {n}"),
                    );
                }
                settings.reconnect_attempts = n;
            }
            if let Some(ms) = r.initial_backoff_ms {
                settings.initial_backoff = wait_ms(c, "settings.reconnect.initial_backoff_ms", ms);
            }
            if let Some(ms) = r.max_backoff_ms {
                settings.max_backoff = wait_ms(c, "settings.reconnect.max_backoff_ms", ms);
            }
            if settings.max_backoff < settings.initial_backoff {
                c.fail(
                    "settings.reconnect.max_backoff_ms",
                    "must not be below initial_backoff_ms",
                );
            }
        }
    }
    Some(RobotFile {
        arms: [left?, right?],
        camera,
        settings,
    })
}

fn camera(c_doc: &CameraDoc, path: &Path, c: &mut Checks) -> Option<CameraConfig> {
    let source = match &c_doc.source {
        CloudSourceDoc::Dir(d) => CloudSourceConfig::Dir(if d.is_relative() {
            path.parent().unwrap_or(Path::new(".")).join(d)
        } else {
            d.clone()
        }),
        CloudSourceDoc::Tcp(a) => match a.trim().parse() {
            Ok(addr) => CloudSourceConfig::Tcp(addr),
            Err(_) => {
                c.fail("camera.source.tcp", format!("'{a}' is not host:port"));
                return None;
            }
        },
    };
    let m = &c_doc.world_from_camera_mm;
    let key = "camera.world_from_camera_mm";
    let w = ranges::WORLD_MM;
    c.each(key, [m[0][3], m[1][3], m[2][3]], w.0, w.1, w.2);
    let mut mat = Matrix4::from_fn(|r, k| m[r][k]);
    for r in 0..3 {
        mat[(r, 3)] /= 1000.0;
    }
    let rot = mat.fixed_view::<3, 3>(0, 0).into_owned();
    let orth = (rot.transpose() * rot - nalgebra::Matrix3::identity()).norm();
    // The values are finite (the reader refuses NaN), so plain comparisons suffice.
    if orth > 1e-3 || m[3] != [0.0, 0.0, 0.0, 1.0] || rot.determinant() <= 0.0 {
        c.fail(
            key,
            "not a rigid transform (rotation block must be orthonormal with determinant 1, last row [0, 0, 0, 1])",
        );
    }
    Some(CameraConfig {
        source,
        scale_to_m: match c_doc.unit.unwrap_or(Unit::M) {
            Unit::M => 1.0,
            Unit::Mm => 0.001,
        },
        world_from_camera: mat,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINIMAL: &str = "arms:\n  left:\n    host: 127.0.0.1\n    base: {xyz_mm: [0, 258.5, 1610.5], rpy_deg: [-135, 0, 0]}\n  right:\n    host: 127.0.0.1\n    port_offset: 100\n    base: {xyz_mm: [0, -258.5, 1610.5], rpy_deg: [135, 0, 0]}\n";

    #[test]
    fn parses_minimal_file_to_si() {
        let f = RobotFile::parse(MINIMAL, Path::new("robot.yaml")).unwrap();
        assert_eq!(f.arms[1].ports.rtde, 30104);
        assert_eq!(f.arms[0].ports.gripper, 63352);
        let l = hoist_robot::Layout::default();
        assert!(
            (f.arms[0].base.translation.vector - l.arm_base[0].translation.vector).norm() < 1e-12
        );
        assert!(f.arms[0].base.rotation.angle_to(&l.arm_base[0].rotation) < 1e-12);
        assert_eq!(f.arms[0].tcp_force_limit_n, 30.0);
    }

    #[test]
    fn the_shipped_example_loads() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("robot.example.yaml");
        let f = RobotFile::load(&path).unwrap();
        assert_ne!(f.arms[0].ports.rtde, f.arms[1].ports.rtde);
        assert!(f.camera.is_some());
    }

    fn errors(text: &str) -> Vec<String> {
        match RobotFile::parse(text, Path::new("r.yaml")).unwrap_err() {
            Ur3eError::RobotFile(p) => p.iter().map(ToString::to_string).collect(),
            other => panic!("{other}"),
        }
    }

    #[test]
    fn non_finite_and_out_of_range_values_are_all_refused() {
        // Issue 16, case 1: NaN and infinite poses were accepted and planned against.
        let text = MINIMAL
            .replace(
                "xyz_mm: [0, 258.5, 1610.5]",
                "xyz_mm: [.nan, 258.5, 1610.5]",
            )
            .replace("rpy_deg: [135, 0, 0]", "rpy_deg: [.inf, 0, 0]")
            + "    tcp: {xyz_mm: [0, .nan, 174]}\n    q_tolerance_deg: 1e9\nsettings: {watchdog_ms: 0, reconnect: {attempts: -1}}\n";
        let e = errors(&text);
        assert_eq!(
            e,
            [
                "r.yaml:4:21: arms.left.base.xyz_mm[0]: is NaN (not a number): a finite number is needed",
                "r.yaml:8:51: arms.right.base.rpy_deg[0]: is infinite: a finite number is needed",
                "r.yaml:9:23: arms.right.tcp.xyz_mm[1]: is NaN (not a number): a finite number is needed",
                "r.yaml:10:22: arms.right.q_tolerance_deg: must be above 0 and at most 180°, got 1e9",
                "r.yaml:11:25: settings.watchdog_ms: must be from 4 to 1000 ms, got 0",
                "r.yaml:11:50: settings.reconnect.attempts: must be a whole number from 0 to 4294967295, got -1",
            ]
        );
        let huge = MINIMAL.replace(
            "xyz_mm: [0, 258.5, 1610.5]",
            "xyz_mm: [1e155, 258.5, 1610.5]",
        );
        assert_eq!(
            errors(&huge),
            [
                "r.yaml:4:20: arms.left.base.xyz_mm: every value must be from -10000 to 10000 mm, got 1e155"
            ]
        );
    }

    #[test]
    fn errors_name_line_and_column() {
        let e = errors(&MINIMAL.replace("port_offset: 100", "port_ofset: 100"));
        assert_eq!(
            e,
            [
                "r.yaml:6:5: arms.right: same host and ports as arms.left; give each controller its own address or port_offset",
                "r.yaml:7:5: arms.right.port_ofset: unknown key; did you mean `port_offset`?",
            ]
        );
        let e = errors(&MINIMAL.replace("host: 127.0.0.1\n    port", "host: robot-b\n    port"));
        assert_eq!(
            e,
            ["r.yaml:6:11: arms.right.host: 'robot-b' is not an IP address"]
        );
        let e = errors(&(MINIMAL.to_owned() + "    tcp_force_limit_n: -3\n"));
        assert_eq!(
            e,
            [
                "r.yaml:9:24: arms.right.tcp_force_limit_n: must be above 0 and at most 500 N, got -3"
            ]
        );
        let e = errors(&MINIMAL.replace("port_offset: 100", "port_offset: 0"));
        assert!(e[0].contains("same host and ports"), "{e:?}");
    }
}
