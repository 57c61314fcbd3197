//! The fake's dashboard server (port 29999), with the replies of UR's dashboard server
//! documentation ("Dashboard Server e-Series, port 29999").

use std::net::TcpListener;
use std::sync::Arc;

use crate::fake::line_server::{self, Handler, Reply};
use crate::fake::program;
use crate::fake::state::{Motion, Shared};
use crate::rtde::{ControllerVersion, MessageLevel, RobotMode, RuntimeState, SafetyMode};

pub fn serve(listener: TcpListener, shared: Arc<Shared>, version: ControllerVersion) {
    let handler: Handler = Arc::new(move |shared: &Arc<Shared>, command: &str| Reply {
        text: execute(shared, command, version),
        close: command == "quit",
    });
    line_server::serve(
        listener,
        shared,
        "fake-ur-dashboard",
        Some("Connected: Universal Robots Dashboard Server"),
        handler,
    );
}

/// The reply to one dashboard command.
pub fn execute(shared: &Arc<Shared>, command: &str, version: ControllerVersion) -> String {
    let mut s = shared.lock();
    let v = version;
    match command {
        "power on" => {
            if s.safety_mode.is_emergency_stop() {
                return "Failed to execute: power on".into();
            }
            if s.robot_mode == RobotMode::PowerOff {
                s.robot_mode = RobotMode::Idle;
                s.gripper.unreadable = false;
            }
            "Powering on".into()
        }
        "power off" => {
            s.stop_program("power off");
            s.robot_mode = RobotMode::PowerOff;
            s.motion = Motion::Idle;
            "Powering off".into()
        }
        "brake release" => {
            if s.robot_mode == RobotMode::Idle && !s.safety_mode.is_emergency_stop() {
                s.robot_mode = RobotMode::Running;
            }
            "Brake releasing".into()
        }
        "play" => {
            let Some((name, src)) = s.loaded_program.clone() else {
                return "Failed to execute: play".into();
            };
            drop(s);
            match crate::urscript::parse(&src).map(|p| program::start(shared, name, p)) {
                Ok(Ok(())) => "Starting program".into(),
                _ => "Failed to execute: play".into(),
            }
        }
        "stop" => {
            s.stop_program("dashboard stop");
            if s.can_move() {
                s.motion = Motion::Stop { decel: 4.0 };
            }
            "Stopped".into()
        }
        "pause" => {
            if s.runtime != RuntimeState::Playing {
                return "Failed to execute: pause".into();
            }
            s.stop_program("dashboard pause");
            s.runtime = RuntimeState::Paused;
            "Pausing program".into()
        }
        "unlock protective stop" => {
            if s.safety_mode != SafetyMode::ProtectiveStop {
                return "Protective stop releasing".into();
            }
            let since = s.time_s - s.protective_stop_at_s.unwrap_or(0.0);
            if since < s.unlock_delay_s {
                return "Cannot unlock protective stop until 5s after occurrence. Always inspect cause of protective stop before unlocking".into();
            }
            s.safety_mode = SafetyMode::Normal;
            s.protective_stop_at_s = None;
            s.message(MessageLevel::Info, "protective stop released");
            "Protective stop releasing".into()
        }
        "close safety popup" => "closing safety popup".into(),
        "close popup" => "closing popup".into(),
        "restart safety" => {
            s.safety_mode = SafetyMode::Normal;
            s.robot_mode = RobotMode::PowerOff;
            s.stop_program("restart safety");
            "Restarting safety".into()
        }
        "robotmode" => format!("Robotmode: {}", s.robot_mode.dashboard_name()),
        "safetystatus" => format!("Safetystatus: {}", s.safety_mode.dashboard_name()),
        "safetymode" => format!("Safetymode: {}", s.safety_mode.dashboard_name()),
        "running" => format!("Program running: {}", s.runtime == RuntimeState::Playing),
        "programState" => {
            let state = match s.runtime {
                RuntimeState::Playing => "PLAYING",
                RuntimeState::Paused => "PAUSED",
                _ => "STOPPED",
            };
            let name = if s.program_name.is_empty() {
                "<unnamed>".to_owned()
            } else {
                s.program_name.clone()
            };
            format!("{state} {name}")
        }
        "get loaded program" => match &s.loaded_program {
            Some((name, _)) => format!("Loaded program: {name}"),
            None => "No program loaded".into(),
        },
        "PolyscopeVersion" => format!(
            "URSoftware {}.{}.{}.{} (fake controller)",
            v.major, v.minor, v.bugfix, v.build
        ),
        "version" => format!("{}.{}.{}.{}", v.major, v.minor, v.bugfix, v.build),
        "is in remote control" => "true".into(),
        "get robot model" => "UR3".into(),
        "get serial number" => "20235500000".into(),
        "isProgramSaved" => "true".into(),
        "quit" => "Disconnected".into(),
        other => {
            if let Some(path) = other.strip_prefix("load ") {
                let path = path.trim();
                return match std::fs::read_to_string(path) {
                    Ok(src) => {
                        s.loaded_program = Some((path.to_owned(), src));
                        format!("Loading program: {path}")
                    }
                    Err(_) => format!("File not found: {path}"),
                };
            }
            if let Some(text) = other.strip_prefix("addToLog ") {
                s.log(format!("dashboard log: {text}"));
                return "Added log message".into();
            }
            if let Some(text) = other.strip_prefix("popup ") {
                s.log(format!("popup: {text}"));
                return "showing popup".into();
            }
            format!("could not understand: '{other}'")
        }
    }
}
