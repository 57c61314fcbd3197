//! The fake controller's state: a kinematic UR3e stepped at the 500 Hz control rate, the RTDE
//! registers, the safety state, and a simulated Robotiq 2F-85.

use std::collections::HashMap;
use std::sync::{Condvar, Mutex, MutexGuard};

use nalgebra::Isometry3;

use hoist_robot::Joints;

use crate::fake::kinematics;
use crate::robotiq::{self, Calibration, STROKE_M};
use crate::rtde::{RobotMode, RuntimeState, SafetyMode, TextMessage};

/// Control period of an e-Series controller (s).
pub const DT: f64 = 0.002;

/// The longest log entry or text message the fake keeps (bytes): texts quote clients (a
/// program's name, an RTDE client's message), and the log keeps 1000 of them.
pub const MAX_TEXT_BYTES: usize = 1024;

/// `text` cut to [`MAX_TEXT_BYTES`] at a character boundary, marked with `…`.
fn clip(mut text: String) -> String {
    if text.len() > MAX_TEXT_BYTES {
        let mut cut = MAX_TEXT_BYTES;
        while !text.is_char_boundary(cut) {
            cut -= 1;
        }
        text.truncate(cut);
        text.push('…');
    }
    text
}

/// UR3e joint speed limits (rad/s): 180°/s for base, shoulder, elbow; 360°/s for the wrists.
pub const UR3E_SPEED_LIMITS: Joints = hoist_robot::ur3e::MAX_JOINT_SPEED;

/// What the arm is doing.
#[derive(Clone, Debug, PartialEq)]
pub enum Motion {
    Idle,
    /// servoj: track `target` for `ticks_left` control cycles, smoothed over `lookahead_s`.
    Servo {
        target: Joints,
        ticks_left: u32,
        lookahead_s: f64,
    },
    /// movej: a synchronised trapezoidal profile from `start` to `goal`.
    MoveJ {
        start: Joints,
        goal: Joints,
        profile: Trapezoid,
        elapsed_s: f64,
    },
    /// movel: the TCP along a straight line, trapezoidal in path length.
    MoveL {
        start: [f64; 6],
        goal: [f64; 6],
        profile: Trapezoid,
        elapsed_s: f64,
    },
    /// stopj: decelerate every joint at `decel` rad/s².
    Stop {
        decel: f64,
    },
}

/// A rest-to-rest trapezoidal (or triangular) velocity profile over a distance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trapezoid {
    pub distance: f64,
    pub v: f64,
    pub a: f64,
    pub t_acc: f64,
    pub duration: f64,
}

impl Trapezoid {
    pub fn new(distance: f64, v: f64, a: f64) -> Trapezoid {
        let (v, a) = (v.max(1e-9), a.max(1e-9));
        let t_acc = v / a;
        if distance <= v * t_acc {
            // Triangular: never reaches v.
            let t_acc = (distance / a).sqrt();
            return Trapezoid {
                distance,
                v: a * t_acc,
                a,
                t_acc,
                duration: 2.0 * t_acc,
            };
        }
        Trapezoid {
            distance,
            v,
            a,
            t_acc,
            duration: distance / v + t_acc,
        }
    }

    /// Distance covered at time `t`.
    pub fn at(&self, t: f64) -> f64 {
        if self.distance <= 0.0 {
            return 0.0;
        }
        let t = t.clamp(0.0, self.duration);
        if t < self.t_acc {
            0.5 * self.a * t * t
        } else if t > self.duration - self.t_acc {
            let r = self.duration - t;
            self.distance - 0.5 * self.a * r * r
        } else {
            0.5 * self.a * self.t_acc * self.t_acc + self.v * (t - self.t_acc)
        }
    }
}

/// The Robotiq 2F-85 simulation (registers of the 2F-85 manual §4).
#[derive(Clone, Debug)]
pub struct GripperSim {
    pub act: i64,
    pub gto: i64,
    pub pre: i64,
    pub spe: i64,
    pub force: i64,
    /// Finger position (counts, fractional while moving).
    pub position: f64,
    pub sta: i64,
    pub obj: i64,
    pub flt: i64,
    activation_left_s: f64,
    pub activation_s: f64,
    /// Width (m) of an object between the fingers, if any (the rope).
    pub object_width_m: Option<f64>,
    pub calibration: Calibration,
    /// Values cannot be read (`VAR ?`): the arm is in an emergency stop.
    pub unreadable: bool,
}

impl GripperSim {
    pub fn new(activation_s: f64) -> GripperSim {
        let calibration = Calibration::default();
        GripperSim {
            act: 0,
            gto: 0,
            pre: 0,
            spe: 0,
            force: 0,
            position: calibration.open_counts,
            sta: robotiq::sta::RESET,
            obj: robotiq::obj::AT_REQUEST,
            flt: 0,
            activation_left_s: 0.0,
            activation_s,
            object_width_m: None,
            calibration,
            unreadable: false,
        }
    }

    pub fn width_m(&self) -> f64 {
        self.calibration.width_m(self.position)
    }

    /// Apply `SET var value`; `false` for an unknown variable.
    pub fn set(&mut self, var: &str, value: i64) -> bool {
        let v = value.clamp(0, 255);
        match var {
            "ACT" => {
                if v == 0 {
                    self.act = 0;
                    self.gto = 0;
                    self.sta = robotiq::sta::RESET;
                } else if self.act == 0 {
                    self.act = 1;
                    self.sta = robotiq::sta::ACTIVATING;
                    self.activation_left_s = self.activation_s;
                    self.flt = 0;
                }
            }
            "GTO" => {
                self.gto = v.min(1);
                if self.gto == 1 && self.act == 0 {
                    // 2F-85 manual, fault 0x07: the activation bit must be set first.
                    self.flt = 0x07;
                }
            }
            "POS" => self.pre = v,
            "SPE" => self.spe = v,
            "FOR" => self.force = v,
            "ATR" | "ARD" => {}
            _ => return false,
        }
        true
    }

    /// Answer `GET var`; `None` for an unknown variable.
    pub fn get(&self, var: &str) -> Option<i64> {
        Some(match var {
            "ACT" => self.act,
            "GTO" => self.gto,
            "PRE" => self.pre,
            "SPE" => self.spe,
            "FOR" => self.force,
            "POS" => self.position.round() as i64,
            "STA" => self.sta,
            "OBJ" => self.obj,
            "FLT" => self.flt,
            _ => return None,
        })
    }

    pub fn step(&mut self, dt: f64) {
        let c = self.calibration;
        let counts_per_m = (c.closed_counts - c.open_counts) / STROKE_M;
        if self.act == 0 {
            return;
        }
        if self.sta == robotiq::sta::ACTIVATING {
            // Activation opens and closes the fingers to find the stroke, ending open.
            self.activation_left_s -= dt;
            if self.activation_left_s <= 0.0 {
                self.sta = robotiq::sta::ACTIVE;
                self.position = c.open_counts;
                self.obj = robotiq::obj::AT_REQUEST;
            }
            return;
        }
        if self.gto == 0 {
            return;
        }
        let target = (self.pre as f64).clamp(c.open_counts, c.closed_counts);
        let step = robotiq::speed_m_s(self.spe as u8) * counts_per_m * dt;
        let obstacle = self
            .object_width_m
            .map(|w| c.closed_counts - w * counts_per_m);
        if target > self.position {
            let stop = match obstacle {
                Some(o) if o >= self.position - 1e-9 && o < target => Some(o),
                _ => None,
            };
            let limit = stop.unwrap_or(target);
            self.position = (self.position + step).min(limit);
            self.obj = if self.position < limit {
                robotiq::obj::MOVING
            } else if stop.is_some() {
                robotiq::obj::STOPPED_CLOSING
            } else {
                robotiq::obj::AT_REQUEST
            };
        } else if target < self.position {
            self.position = (self.position - step).max(target);
            self.obj = if self.position > target {
                robotiq::obj::MOVING
            } else {
                robotiq::obj::AT_REQUEST
            };
        } else if self.obj == robotiq::obj::STOPPED_CLOSING && obstacle.is_none() {
            self.obj = robotiq::obj::AT_REQUEST;
        }
        // A held object that slips out (removed) lets the fingers close on.
        if self.obj == robotiq::obj::STOPPED_CLOSING
            && obstacle.is_none_or(|o| (o - self.position).abs() > 1.0)
        {
            self.obj = robotiq::obj::MOVING;
        }
    }
}

/// A log line of the fake (program output, compile errors, safety events).
#[derive(Clone, Debug, PartialEq)]
pub struct LogEntry {
    pub time_s: f64,
    pub text: String,
}

/// Everything the fake controller knows, behind one mutex.
#[derive(Debug)]
pub struct State {
    pub tick: u64,
    pub time_s: f64,
    pub q: Joints,
    pub qd: Joints,
    pub target_q: Joints,
    pub motion: Motion,
    pub speed_limits: Joints,
    pub tcp: Isometry3<f64>,
    pub robot_mode: RobotMode,
    pub safety_mode: SafetyMode,
    pub protective_stop_at_s: Option<f64>,
    pub unlock_delay_s: f64,
    pub runtime: RuntimeState,
    /// Incremented to stop the running program.
    pub program_gen: u64,
    pub program_name: String,
    pub loaded_program: Option<(String, String)>,
    pub input_int: [i32; 48],
    pub input_double: [f64; 48],
    pub input_bits: [bool; 128],
    pub output_int: [i32; 48],
    pub output_double: [f64; 48],
    pub output_bits: [bool; 128],
    /// Input field name → RTDE connection that owns it.
    pub input_owner: HashMap<String, u64>,
    /// Input field name → time of its last write (s).
    pub input_written_s: HashMap<String, f64>,
    /// rtde_set_watchdog: (field, minimum frequency, action).
    pub rtde_watchdog: Option<(String, f64, String)>,
    /// External wrench at the TCP, base frame (N, N·m).
    pub wrench: [f64; 6],
    /// Text messages for RTDE clients, with a sequence number.
    pub messages: Vec<(u64, TextMessage)>,
    pub next_message: u64,
    pub log: Vec<LogEntry>,
    pub gripper: GripperSim,
    /// Incremented to close every connection.
    pub drop_gen: u64,
    pub refuse_until_s: f64,
    pub rtde_frozen: bool,
    pub shutdown: bool,
}

/// The state and the condition variable notified every control cycle.
#[derive(Debug)]
pub struct Shared {
    pub state: Mutex<State>,
    pub tick: Condvar,
}

impl Shared {
    pub fn lock(&self) -> MutexGuard<'_, State> {
        // A panicking connection thread must not take the whole fake down.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }
}

impl State {
    /// Whether a connection opened at drop generation `generation` must close now.
    pub fn closes(&self, generation: u64) -> bool {
        self.shutdown || self.drop_gen != generation
    }

    pub fn log(&mut self, text: impl Into<String>) {
        let text = clip(text.into());
        tracing::info!(target: "hoist_ur3e::fake", "{text}");
        self.log.push(LogEntry {
            time_s: self.time_s,
            text,
        });
        if self.log.len() > 1000 {
            self.log.drain(..500);
        }
    }

    /// Queue a text message for RTDE clients (and the log).
    pub fn message(&mut self, level: crate::rtde::MessageLevel, text: impl Into<String>) {
        let text = clip(text.into());
        self.log(text.clone());
        self.next_message += 1;
        self.messages.push((
            self.next_message,
            TextMessage {
                message: text,
                source: "Controller".into(),
                level,
            },
        ));
        if self.messages.len() > 100 {
            self.messages.drain(..50);
        }
    }

    /// Stop the running program (its thread sees the new generation and unwinds).
    pub fn stop_program(&mut self, why: &str) {
        if self.runtime == RuntimeState::Playing {
            self.log(format!("program {} stopped: {why}", self.program_name));
        }
        self.program_gen += 1;
        self.runtime = RuntimeState::Stopped;
    }

    /// A protective stop: the arm stops where it is, the program stops.
    pub fn protective_stop(&mut self, why: &str) {
        if self.safety_mode == SafetyMode::ProtectiveStop {
            return;
        }
        self.safety_mode = SafetyMode::ProtectiveStop;
        self.protective_stop_at_s = Some(self.time_s);
        self.motion = Motion::Idle;
        self.qd = [0.0; 6];
        self.target_q = self.q;
        self.message(
            crate::rtde::MessageLevel::Error,
            format!("protective stop: {why}"),
        );
        self.stop_program("protective stop");
    }

    /// An emergency stop: power to the motors is cut (brakes on), the program stops.
    pub fn emergency_stop(&mut self) {
        self.safety_mode = SafetyMode::RobotEmergencyStop;
        self.robot_mode = RobotMode::Idle;
        self.motion = Motion::Idle;
        self.qd = [0.0; 6];
        self.target_q = self.q;
        self.gripper.unreadable = true;
        self.message(crate::rtde::MessageLevel::Error, "emergency stop pressed");
        self.stop_program("emergency stop");
    }

    pub fn can_move(&self) -> bool {
        self.robot_mode == RobotMode::Running && self.safety_mode.allows_motion()
    }

    pub fn tcp_pose(&self) -> [f64; 6] {
        kinematics::tcp_pose(&self.q, &self.tcp)
    }

    /// One control cycle.
    pub fn step(&mut self) {
        self.tick += 1;
        self.time_s = self.tick as f64 * DT;
        self.gripper.step(DT);
        self.check_rtde_watchdog();
        if !self.can_move() {
            self.qd = [0.0; 6];
            self.motion = Motion::Idle;
            return;
        }
        let prev = self.q;
        let next: Joints = match self.motion.clone() {
            Motion::Idle => self.q,
            Motion::Servo {
                target,
                ticks_left,
                lookahead_s,
            } => {
                // servoj's lookahead_time smooths the target (URScript manual: "smoothens the
                // trajectory with this lookahead time"): modelled as a first-order filter with
                // that time constant, so the arm lags a moving target by about v · lookahead.
                let k = (DT / lookahead_s.max(DT)).min(1.0);
                let q: Joints = std::array::from_fn(|j| prev[j] + (target[j] - prev[j]) * k);
                self.motion = if ticks_left <= 1 {
                    Motion::Idle
                } else {
                    Motion::Servo {
                        target,
                        ticks_left: ticks_left - 1,
                        lookahead_s,
                    }
                };
                self.target_q = target;
                q
            }
            Motion::MoveJ {
                start,
                goal,
                profile,
                elapsed_s,
            } => {
                let t = elapsed_s + DT;
                let s = if profile.distance > 0.0 {
                    profile.at(t) / profile.distance
                } else {
                    1.0
                };
                self.motion = if t >= profile.duration {
                    Motion::Idle
                } else {
                    Motion::MoveJ {
                        start,
                        goal,
                        profile,
                        elapsed_s: t,
                    }
                };
                self.target_q = goal;
                std::array::from_fn(|j| start[j] + (goal[j] - start[j]) * s)
            }
            Motion::MoveL {
                start,
                goal,
                profile,
                elapsed_s,
            } => {
                let t = elapsed_s + DT;
                let s = if profile.distance > 0.0 {
                    profile.at(t) / profile.distance
                } else {
                    1.0
                };
                let (a, b) = (kinematics::from_pose(&start), kinematics::from_pose(&goal));
                let want = a.lerp_slerp(&b, s);
                self.motion = if t >= profile.duration {
                    Motion::Idle
                } else {
                    Motion::MoveL {
                        start,
                        goal,
                        profile,
                        elapsed_s: t,
                    }
                };
                self.ik_step(&want)
            }
            Motion::Stop { decel } => {
                let mut moving = false;
                let qd: Joints = std::array::from_fn(|j| {
                    let v = self.qd[j];
                    let dv = decel * DT;
                    let nv = if v.abs() <= dv {
                        0.0
                    } else {
                        v - dv * v.signum()
                    };
                    moving |= nv != 0.0;
                    nv
                });
                if !moving {
                    self.motion = Motion::Idle;
                }
                std::array::from_fn(|j| prev[j] + qd[j] * DT)
            }
        };
        let qd: Joints = std::array::from_fn(|j| (next[j] - prev[j]) / DT);
        // The controller's safety system: a joint faster than its limit is a protective stop.
        if let Some(j) = (0..6).find(|&j| qd[j].abs() > self.speed_limits[j] * 1.0001) {
            self.protective_stop(&format!(
                "joint {j} speed {:.2} rad/s exceeds its limit {:.2} rad/s",
                qd[j].abs(),
                self.speed_limits[j]
            ));
            return;
        }
        self.q = next;
        self.qd = qd;
        if matches!(self.motion, Motion::Idle) {
            self.target_q = self.q;
        }
    }

    /// One damped least-squares step of the joints toward the TCP pose `want`.
    fn ik_step(&self, want: &Isometry3<f64>) -> Joints {
        let mut q = self.q;
        for _ in 0..3 {
            let have = kinematics::frame(&q, 6) * self.tcp;
            let dp = want.translation.vector - have.translation.vector;
            let dr = (want.rotation * have.rotation.inverse()).scaled_axis();
            let err = nalgebra::Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z);
            let j = kinematics::jacobian(&q, &self.tcp);
            let jt = j.transpose();
            let damped = j * jt + nalgebra::Matrix6::identity() * 1e-6;
            let Some(inv) = damped.try_inverse() else {
                break;
            };
            let dq = jt * inv * err;
            for k in 0..6 {
                q[k] += dq[k];
            }
        }
        q
    }

    fn check_rtde_watchdog(&mut self) {
        let Some((field, min_hz, action)) = self.rtde_watchdog.clone() else {
            return;
        };
        if self.runtime != RuntimeState::Playing || action == "ignore" {
            return;
        }
        let last = self.input_written_s.get(&field).copied().unwrap_or(0.0);
        if self.time_s - last > 1.0 / min_hz.max(1e-6) {
            self.message(
                crate::rtde::MessageLevel::Error,
                format!("RTDE input watchdog: {field} not updated at {min_hz} Hz"),
            );
            self.motion = Motion::Stop { decel: 4.0 };
            self.rtde_watchdog = None;
            // "pause" and "stop" both end motion; the fake has no paused program state.
            self.stop_program("rtde watchdog");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trapezoid_reaches_the_distance() {
        let t = Trapezoid::new(1.0, 0.5, 1.0);
        assert!((t.at(t.duration) - 1.0).abs() < 1e-12);
        assert!((t.duration - (1.0 / 0.5 + 0.5)).abs() < 1e-12);
        let tri = Trapezoid::new(0.01, 1.0, 1.0);
        assert!((tri.at(tri.duration) - 0.01).abs() < 1e-12);
        assert!(tri.v < 1.0);
    }

    #[test]
    fn gripper_closes_on_an_object_and_reports_it() {
        let mut g = GripperSim::new(0.1);
        assert!(g.set("ACT", 1));
        for _ in 0..100 {
            g.step(DT);
        }
        assert_eq!(g.sta, robotiq::sta::ACTIVE);
        g.object_width_m = Some(0.012);
        g.set("POS", 255);
        g.set("SPE", 255);
        g.set("GTO", 1);
        // 73 mm at 150 mm/s: about 0.49 s.
        let mut t = 0.0;
        while g.obj == robotiq::obj::MOVING || t == 0.0 {
            g.step(DT);
            t += DT;
            assert!(t < 1.0, "gripper never stopped");
        }
        assert_eq!(g.obj, robotiq::obj::STOPPED_CLOSING);
        assert!((g.width_m() - 0.012).abs() < 0.001, "{}", g.width_m());
        assert!((0.45..0.55).contains(&t), "closing took {t} s");
        // The rope slips out: the fingers close on, no object any more.
        g.object_width_m = None;
        for _ in 0..200 {
            g.step(DT);
        }
        assert_eq!(g.obj, robotiq::obj::AT_REQUEST);
        assert!(g.width_m() < 1e-9);
        assert!(!g.set("XYZ", 1));
    }

    #[test]
    fn gto_without_activation_is_fault_7() {
        let mut g = GripperSim::new(0.1);
        g.set("GTO", 1);
        assert_eq!(g.get("FLT"), Some(7));
    }
}
