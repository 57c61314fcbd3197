//! [`FakeController`]: one fake UR3e controller with its Robotiq gripper on loopback, and the
//! control methods that inject faults.

use std::collections::HashMap;
use std::net::{IpAddr, SocketAddr, TcpListener};
use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use nalgebra::Isometry3;

use hoist_robot::Joints;

use crate::fake::state::{DT, GripperSim, Motion, Shared, State, UR3E_SPEED_LIMITS};
use crate::fake::{dashboard_server, gripper_server, rtde_server, script_server};
use crate::rtde::{ControllerVersion, RobotMode, RuntimeState, SafetyMode};

/// The standard ports of a UR controller and the Robotiq URCap.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(deny_unknown_fields)]
pub struct Ports {
    pub rtde: u16,
    pub secondary: u16,
    pub realtime: u16,
    pub dashboard: u16,
    pub gripper: u16,
}

impl Ports {
    /// 30004, 30002, 30003, 29999, 63352.
    pub const STANDARD: Ports = Ports {
        rtde: 30004,
        secondary: 30002,
        realtime: 30003,
        dashboard: 29999,
        gripper: 63352,
    };

    /// The standard ports plus `offset`.
    pub fn with_offset(offset: u16) -> Result<Ports, String> {
        let add = |p: u16| {
            p.checked_add(offset)
                .ok_or_else(|| format!("port {p} + offset {offset} exceeds 65535"))
        };
        Ok(Ports {
            rtde: add(30004)?,
            secondary: add(30002)?,
            realtime: add(30003)?,
            dashboard: add(29999)?,
            gripper: add(63352)?,
        })
    }
}

/// How a fake controller starts.
#[derive(Clone, Debug)]
pub struct FakeSettings {
    pub host: IpAddr,
    /// `None`: every port ephemeral (tests); `Some(n)`: the standard ports + `n`.
    pub port_offset: Option<u16>,
    pub version: ControllerVersion,
    pub initial_q: Joints,
    /// Start powered on with brakes released (`RUNNING`), as if an operator had done it.
    pub start_running: bool,
    /// Seconds after a protective stop before `unlock protective stop` is accepted (5 on a
    /// real controller).
    pub unlock_delay_s: f64,
    /// Duration of the gripper's activation sequence (s).
    pub gripper_activation_s: f64,
    /// Flange ← TCP.
    pub tcp: Isometry3<f64>,
}

impl Default for FakeSettings {
    fn default() -> Self {
        FakeSettings {
            host: IpAddr::from([127, 0, 0, 1]),
            port_offset: None,
            // 5.15.2: new enough that ur_rtde asks for every optional field.
            version: ControllerVersion {
                major: 5,
                minor: 15,
                bugfix: 2,
                build: 0,
            },
            initial_q: {
                use std::f64::consts::FRAC_PI_2 as H;
                [0.0, -H, H, -H, -H, 0.0]
            },
            start_running: true,
            unlock_delay_s: 5.0,
            gripper_activation_s: 1.5,
            tcp: Isometry3::identity(),
        }
    }
}

/// A running fake controller. Dropping it shuts it down.
pub struct FakeController {
    shared: Arc<Shared>,
    ports: Ports,
    host: IpAddr,
    version: ControllerVersion,
    threads: Vec<JoinHandle<()>>,
}

impl std::fmt::Debug for FakeController {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FakeController")
            .field("host", &self.host)
            .field("ports", &self.ports)
            .finish()
    }
}

fn bind(host: IpAddr, port: u16) -> std::io::Result<TcpListener> {
    TcpListener::bind(SocketAddr::new(host, port))
}

impl FakeController {
    /// Bind every port and start the control loop.
    pub fn start(settings: FakeSettings) -> std::io::Result<FakeController> {
        let want = match settings.port_offset {
            Some(o) => Ports::with_offset(o)
                .map_err(|e| std::io::Error::new(std::io::ErrorKind::InvalidInput, e))?,
            None => Ports {
                rtde: 0,
                secondary: 0,
                realtime: 0,
                dashboard: 0,
                gripper: 0,
            },
        };
        let h = settings.host;
        let listeners = [
            bind(h, want.rtde)?,
            bind(h, want.secondary)?,
            bind(h, want.realtime)?,
            bind(h, want.dashboard)?,
            bind(h, want.gripper)?,
        ];
        let port = |l: &TcpListener| l.local_addr().map(|a| a.port());
        let ports = Ports {
            rtde: port(&listeners[0])?,
            secondary: port(&listeners[1])?,
            realtime: port(&listeners[2])?,
            dashboard: port(&listeners[3])?,
            gripper: port(&listeners[4])?,
        };
        let state = State {
            tick: 0,
            time_s: 0.0,
            q: settings.initial_q,
            qd: [0.0; 6],
            target_q: settings.initial_q,
            motion: Motion::Idle,
            speed_limits: UR3E_SPEED_LIMITS,
            tcp: settings.tcp,
            robot_mode: if settings.start_running {
                RobotMode::Running
            } else {
                RobotMode::PowerOff
            },
            safety_mode: SafetyMode::Normal,
            protective_stop_at_s: None,
            unlock_delay_s: settings.unlock_delay_s,
            runtime: RuntimeState::Stopped,
            program_gen: 0,
            program_name: String::new(),
            loaded_program: None,
            input_int: [0; 48],
            input_double: [0.0; 48],
            input_bits: [false; 128],
            output_int: [0; 48],
            output_double: [0.0; 48],
            output_bits: [false; 128],
            input_owner: HashMap::new(),
            input_written_s: HashMap::new(),
            rtde_watchdog: None,
            wrench: [0.0; 6],
            messages: Vec::new(),
            next_message: 0,
            log: Vec::new(),
            gripper: GripperSim::new(settings.gripper_activation_s),
            drop_gen: 0,
            refuse_until_s: 0.0,
            rtde_frozen: false,
            shutdown: false,
        };
        let shared = Arc::new(Shared {
            state: Mutex::new(state),
            tick: Condvar::new(),
        });
        let mut threads = Vec::new();
        let [rtde, secondary, realtime, dashboard, gripper] = listeners;
        let v = settings.version;
        let spawn = |name: &str, f: Box<dyn FnOnce() + Send>| {
            std::thread::Builder::new().name(name.into()).spawn(f)
        };
        let s = Arc::clone(&shared);
        threads.push(spawn("fake-ur-control", Box::new(move || control_loop(s)))?);
        let s = Arc::clone(&shared);
        threads.push(spawn(
            "fake-ur-rtde-accept",
            Box::new(move || rtde_server::serve(rtde, s, v)),
        )?);
        let s = Arc::clone(&shared);
        threads.push(spawn(
            "fake-ur-30002",
            Box::new(move || script_server::serve(secondary, s)),
        )?);
        let s = Arc::clone(&shared);
        threads.push(spawn(
            "fake-ur-30003",
            Box::new(move || script_server::serve(realtime, s)),
        )?);
        let s = Arc::clone(&shared);
        threads.push(spawn(
            "fake-ur-dashboard-accept",
            Box::new(move || dashboard_server::serve(dashboard, s, v)),
        )?);
        let s = Arc::clone(&shared);
        threads.push(spawn(
            "fake-robotiq-accept",
            Box::new(move || gripper_server::serve(gripper, s)),
        )?);
        Ok(FakeController {
            shared,
            ports,
            host: settings.host,
            version: settings.version,
            threads,
        })
    }

    pub fn ports(&self) -> Ports {
        self.ports
    }

    pub fn host(&self) -> IpAddr {
        self.host
    }

    fn with<T>(&self, f: impl FnOnce(&mut State) -> T) -> T {
        f(&mut self.shared.lock())
    }

    // --- Readings -------------------------------------------------------------------------

    pub fn joint_positions(&self) -> Joints {
        self.with(|s| s.q)
    }

    /// The TCP in the base frame, `[x, y, z, rx, ry, rz]` as `actual_TCP_pose`.
    pub fn tcp_pose(&self) -> [f64; 6] {
        self.with(|s| s.tcp_pose())
    }

    pub fn robot_mode(&self) -> RobotMode {
        self.with(|s| s.robot_mode)
    }

    pub fn safety_mode(&self) -> SafetyMode {
        self.with(|s| s.safety_mode)
    }

    pub fn runtime_state(&self) -> RuntimeState {
        self.with(|s| s.runtime)
    }

    /// The gripper's opening (m) and whether it stopped on an object (`OBJ` 1 or 2).
    pub fn gripper(&self) -> (f64, bool) {
        self.with(|s| (s.gripper.width_m(), matches!(s.gripper.obj, 1 | 2)))
    }

    /// The fake's log: program output, compile errors, safety events.
    pub fn log(&self) -> Vec<String> {
        self.with(|s| {
            s.log
                .iter()
                .map(|l| format!("{:.3} {}", l.time_s, l.text))
                .collect()
        })
    }

    /// Time on the controller's clock (s).
    pub fn time_s(&self) -> f64 {
        self.with(|s| s.time_s)
    }

    // --- Scene ----------------------------------------------------------------------------

    /// Put an object of `width_m` between the fingers (the rope), or take it away.
    pub fn set_object_between_fingers(&self, width_m: Option<f64>) {
        self.with(|s| s.gripper.object_width_m = width_m);
    }

    /// The wrench the environment exerts on the TCP (base frame, N and N·m), reported as
    /// `actual_TCP_force`.
    pub fn set_tcp_wrench(&self, wrench: [f64; 6]) {
        self.with(|s| s.wrench = wrench);
    }

    // --- Faults ---------------------------------------------------------------------------

    /// Trigger a protective stop, as the safety system does on a collision.
    pub fn protective_stop(&self, why: &str) {
        self.with(|s| s.protective_stop(why));
    }

    /// Press the emergency stop.
    pub fn emergency_stop(&self) {
        self.with(|s| s.emergency_stop());
    }

    /// Release the emergency stop button (the arm then needs power on and brake release).
    pub fn release_emergency_stop(&self) {
        self.with(|s| {
            if s.safety_mode.is_emergency_stop() {
                s.safety_mode = SafetyMode::Normal;
                s.robot_mode = RobotMode::PowerOff;
                s.gripper.unreadable = false;
            }
        });
    }

    /// Close every open connection (a pulled cable); new connections are refused for
    /// `refuse_for` (zero: accepted at once). The running program keeps running, so its
    /// watchdog is what stops the arm.
    pub fn drop_connections(&self, refuse_for: Duration) {
        self.with(|s| {
            s.drop_gen += 1;
            s.refuse_until_s = s.time_s + refuse_for.as_secs_f64();
            s.log(format!(
                "fault: connections dropped, refusing for {refuse_for:?}"
            ));
        });
    }

    /// Stop (`true`) or resume RTDE data packages while keeping the connections open.
    pub fn freeze_rtde(&self, frozen: bool) {
        self.with(|s| s.rtde_frozen = frozen);
    }

    /// Run a dashboard command directly (the fake's side channel), returning its reply.
    pub fn dashboard(&self, command: &str) -> String {
        dashboard_server::execute(&self.shared, command, self.version)
    }

    /// Run a command of the side channel (`hoist ur3e fake-controller` reads them from stdin):
    /// `pstop`, `estop`, `release-estop`, `drop [SECONDS]`, `freeze`, `unfreeze`,
    /// `object WIDTH_MM`, `no-object`, `force FX FY FZ`, `state`, or a dashboard command.
    pub fn side_channel(&self, line: &str) -> String {
        let words: Vec<&str> = line.split_whitespace().collect();
        match words.as_slice() {
            ["pstop"] => {
                self.protective_stop("injected from the side channel");
                "ok".into()
            }
            ["estop"] => {
                self.emergency_stop();
                "ok".into()
            }
            ["release-estop"] => {
                self.release_emergency_stop();
                "ok".into()
            }
            ["drop"] => {
                self.drop_connections(Duration::ZERO);
                "ok".into()
            }
            ["drop", secs] => match secs.parse::<f64>() {
                Ok(s) if s >= 0.0 => {
                    self.drop_connections(Duration::from_secs_f64(s));
                    "ok".into()
                }
                _ => format!("error: '{secs}' is not a number of seconds"),
            },
            ["freeze"] => {
                self.freeze_rtde(true);
                "ok".into()
            }
            ["unfreeze"] => {
                self.freeze_rtde(false);
                "ok".into()
            }
            ["object", mm] => match mm.parse::<f64>() {
                Ok(w) if (0.0..=85.0).contains(&w) => {
                    self.set_object_between_fingers(Some(w / 1000.0));
                    "ok".into()
                }
                _ => format!("error: '{mm}' is not a width in mm within 0..85"),
            },
            ["no-object"] => {
                self.set_object_between_fingers(None);
                "ok".into()
            }
            ["force", fx, fy, fz] => {
                match (fx.parse::<f64>(), fy.parse::<f64>(), fz.parse::<f64>()) {
                    (Ok(x), Ok(y), Ok(z)) => {
                        self.set_tcp_wrench([x, y, z, 0.0, 0.0, 0.0]);
                        "ok".into()
                    }
                    _ => "error: force needs three numbers (N)".into(),
                }
            }
            ["state"] => self.with(|s| {
                format!(
                    "t={:.3} robot={} safety={} program={:?} q={:?} gripper={:.4}m obj={}",
                    s.time_s,
                    s.robot_mode.dashboard_name(),
                    s.safety_mode.dashboard_name(),
                    s.runtime,
                    s.q,
                    s.gripper.width_m(),
                    s.gripper.obj
                )
            }),
            [] => String::new(),
            _ => self.dashboard(line.trim()),
        }
    }

    /// Block until `pred` holds on the controller state or `timeout` passes.
    pub fn wait_until(&self, timeout: Duration, pred: impl Fn(&FakeView) -> bool) -> bool {
        let deadline = Instant::now() + timeout;
        loop {
            let view = self.with(|s| FakeView {
                q: s.q,
                runtime: s.runtime,
                safety: s.safety_mode,
                gripper_width_m: s.gripper.width_m(),
                gripper_obj: s.gripper.obj,
                gripper_sta: s.gripper.sta,
            });
            if pred(&view) {
                return true;
            }
            if Instant::now() > deadline {
                return false;
            }
            std::thread::sleep(Duration::from_millis(2));
        }
    }

    /// Stop the control loop and every connection.
    pub fn shutdown(&mut self) {
        self.with(|s| {
            s.shutdown = true;
            s.stop_program("shutdown");
        });
        self.shared.tick.notify_all();
        // Wake the accept loops with a connection each.
        let p = self.ports;
        for port in [p.rtde, p.secondary, p.realtime, p.dashboard, p.gripper] {
            let _ = std::net::TcpStream::connect_timeout(
                &SocketAddr::new(self.host, port),
                Duration::from_millis(100),
            );
        }
        for t in self.threads.drain(..) {
            let _ = t.join();
        }
    }
}

/// A snapshot for [`FakeController::wait_until`].
#[derive(Clone, Debug)]
pub struct FakeView {
    pub q: Joints,
    pub runtime: RuntimeState,
    pub safety: SafetyMode,
    pub gripper_width_m: f64,
    pub gripper_obj: i64,
    pub gripper_sta: i64,
}

impl Drop for FakeController {
    fn drop(&mut self) {
        self.shutdown();
    }
}

/// The 500 Hz control loop, on wall-clock time.
fn control_loop(shared: Arc<Shared>) {
    let period = Duration::from_secs_f64(DT);
    let mut next = Instant::now();
    loop {
        {
            let mut s = shared.lock();
            if s.shutdown {
                shared.tick.notify_all();
                return;
            }
            s.step();
        }
        shared.tick.notify_all();
        // Real time: sleep to the next cycle; when late, run cycles back to back to catch up,
        // and only give up on time lost beyond 20 cycles (a stalled machine).
        next += period;
        let now = Instant::now();
        if next > now {
            std::thread::sleep(next - now);
        } else if now - next > period * 20 {
            next = now;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn side_channel_commands() {
        let f = FakeController::start(FakeSettings::default()).unwrap();
        assert_eq!(f.side_channel("object 12"), "ok");
        assert_eq!(f.with(|s| s.gripper.object_width_m), Some(0.012));
        assert_eq!(f.side_channel("no-object"), "ok");
        assert_eq!(f.with(|s| s.gripper.object_width_m), None);
        assert!(f.side_channel("object 120").starts_with("error"));
        assert_eq!(f.side_channel("force 1 2 -3"), "ok");
        assert_eq!(f.with(|s| s.wrench), [1.0, 2.0, -3.0, 0.0, 0.0, 0.0]);
        assert!(f.side_channel("drop soon").starts_with("error"));
        assert_eq!(f.side_channel("robotmode"), "Robotmode: RUNNING");
        assert_eq!(f.side_channel("pstop"), "ok");
        assert_eq!(f.safety_mode(), SafetyMode::ProtectiveStop);
        assert!(f.side_channel("state").contains("safety=PROTECTIVE_STOP"));
        assert_eq!(f.side_channel("estop"), "ok");
        assert_eq!(f.safety_mode(), SafetyMode::RobotEmergencyStop);
        assert_eq!(f.side_channel("release-estop"), "ok");
        assert_eq!(f.robot_mode(), RobotMode::PowerOff);
    }
}
