//! Robotiq 2F-85 through the Robotiq URCap's socket server (port 63352 on the controller).
//!
//! Protocol (Robotiq URCap socket commands, as used by ur_rtde's `robotiq_gripper.cpp` and
//! Robotiq's own URCap examples): ASCII lines. `SET VAR n [VAR n ...]\n` answers `ack\n`;
//! `GET VAR\n` answers `VAR n\n` (`VAR ?` when the value cannot be read, e.g. during an
//! emergency stop). Variables mirror the gripper registers of the 2F-85 manual (§4.4):
//! `ACT` activate, `GTO` go to, `POS` position request 0–255 (0 open), `SPE` speed, `FOR` force,
//! `STA` status (0 reset, 1 activating, 3 active), `PRE` position request echo, `OBJ` object
//! detection (0 moving, 1 stopped on an object while opening, 2 while closing, 3 at the
//! requested position), `FLT` fault code.

use std::io::{BufRead, BufReader, Write};
use std::net::{SocketAddr, TcpStream};
use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};

use crate::error::Ur3eError;

/// The 2F-85's full stroke between the fingertips (m).
pub const STROKE_M: f64 = 0.085;
/// Finger speed range of the 2F-85 (m/s): `SPE` 0 → 20 mm/s, 255 → 150 mm/s.
pub const SPEED_RANGE_M_S: (f64, f64) = (0.020, 0.150);
/// Grip force range of the 2F-85 (N): `FOR` 0 → 20 N, 255 → 235 N.
pub const FORCE_RANGE_N: (f64, f64) = (20.0, 235.0);

/// Position counts ↔ opening. After activation a 2F-85 reads about 3 counts fully open and
/// about 230 with the fingertips touching (Robotiq knowledge base, "encoder values of the
/// adaptive gripper"), not 0 and 255: the linear map between these two is the calibration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Calibration {
    /// Counts reading at the full 85 mm opening (below `closed_counts`).
    #[schemars(range(min = crate::robot_file::ranges::GRIPPER_COUNTS.0, max = crate::robot_file::ranges::GRIPPER_COUNTS.1))]
    pub open_counts: f64,
    /// Counts reading with the fingertips closed (0 mm).
    #[schemars(range(min = crate::robot_file::ranges::GRIPPER_COUNTS.0, max = crate::robot_file::ranges::GRIPPER_COUNTS.1))]
    pub closed_counts: f64,
}

impl Default for Calibration {
    fn default() -> Self {
        Calibration {
            open_counts: 3.0,
            closed_counts: 230.0,
        }
    }
}

impl Calibration {
    /// Position request for an opening of `width_m` (clamped to the stroke). A full close is
    /// requested as 255, so the fingers press on whatever they meet.
    pub fn counts(&self, width_m: f64) -> u8 {
        if width_m <= 0.0 {
            return 255;
        }
        let w = width_m.clamp(0.0, STROKE_M);
        let c = self.closed_counts - (self.closed_counts - self.open_counts) * w / STROKE_M;
        c.round().clamp(0.0, 255.0) as u8
    }

    /// Opening (m) for a position reading.
    pub fn width_m(&self, counts: f64) -> f64 {
        let w = (self.closed_counts - counts) / (self.closed_counts - self.open_counts) * STROKE_M;
        w.clamp(0.0, STROKE_M)
    }
}

/// `SPE` for a finger speed (m/s).
pub fn speed_counts(speed_m_s: f64) -> u8 {
    let (lo, hi) = SPEED_RANGE_M_S;
    ((speed_m_s.clamp(lo, hi) - lo) / (hi - lo) * 255.0).round() as u8
}

/// Finger speed (m/s) for `SPE`.
pub fn speed_m_s(counts: u8) -> f64 {
    let (lo, hi) = SPEED_RANGE_M_S;
    lo + (hi - lo) * counts as f64 / 255.0
}

/// `FOR` for a grip force (N).
pub fn force_counts(force_n: f64) -> u8 {
    let (lo, hi) = FORCE_RANGE_N;
    ((force_n.clamp(lo, hi) - lo) / (hi - lo) * 255.0).round() as u8
}

/// `OBJ` values.
pub mod obj {
    pub const MOVING: i64 = 0;
    pub const STOPPED_OPENING: i64 = 1;
    pub const STOPPED_CLOSING: i64 = 2;
    pub const AT_REQUEST: i64 = 3;
}

/// `STA` values.
pub mod sta {
    pub const RESET: i64 = 0;
    pub const ACTIVATING: i64 = 1;
    pub const ACTIVE: i64 = 3;
}

/// Parse a `GET` reply `VAR n`. `Ok(None)` for `VAR ?` (value not readable now).
pub fn parse_get_reply(var: &str, reply: &str) -> Result<Option<i64>, String> {
    let mut it = reply.split_whitespace();
    match (it.next(), it.next()) {
        (Some(v), Some("?")) if v == var => Ok(None),
        (Some(v), Some(n)) if v == var => n
            .parse()
            .map(Some)
            .map_err(|_| format!("'{reply}' is not '{var} <number>'")),
        _ => Err(format!("expected '{var} <number>', got '{reply}'")),
    }
}

/// A gripper reading.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Status {
    pub sta: i64,
    pub obj: i64,
    pub pos: i64,
    pub pre: i64,
    pub flt: i64,
    pub gto: i64,
}

/// A connected URCap socket client.
#[derive(Debug)]
pub struct RobotiqClient {
    reader: BufReader<TcpStream>,
    writer: TcpStream,
    endpoint: String,
}

impl RobotiqClient {
    pub fn connect(addr: SocketAddr, timeout: Duration) -> Result<RobotiqClient, Ur3eError> {
        let endpoint = format!("gripper {addr}");
        let stream =
            TcpStream::connect_timeout(&addr, timeout).map_err(|e| Ur3eError::io(&endpoint, e))?;
        stream
            .set_read_timeout(Some(timeout))
            .map_err(|e| Ur3eError::io(&endpoint, e))?;
        stream
            .set_nodelay(true)
            .map_err(|e| Ur3eError::io(&endpoint, e))?;
        let writer = stream
            .try_clone()
            .map_err(|e| Ur3eError::io(&endpoint, e))?;
        Ok(RobotiqClient {
            reader: BufReader::new(stream),
            writer,
            endpoint,
        })
    }

    pub fn endpoint(&self) -> &str {
        &self.endpoint
    }

    fn fail(&self, reason: impl Into<String>) -> Ur3eError {
        Ur3eError::Gripper {
            endpoint: self.endpoint.clone(),
            reason: reason.into(),
        }
    }

    fn line(&mut self, command: &str) -> Result<String, Ur3eError> {
        self.writer
            .write_all(command.as_bytes())
            .map_err(|e| Ur3eError::io(&self.endpoint, e))?;
        let mut reply = String::new();
        let n = self
            .reader
            .read_line(&mut reply)
            .map_err(|e| Ur3eError::io(&self.endpoint, e))?;
        if n == 0 {
            return Err(Ur3eError::io(
                &self.endpoint,
                std::io::Error::new(std::io::ErrorKind::UnexpectedEof, "connection closed"),
            ));
        }
        Ok(reply.trim_end().to_owned())
    }

    /// `SET A n B m ...`, expecting `ack`.
    pub fn set(&mut self, vars: &[(&str, i64)]) -> Result<(), Ur3eError> {
        let mut cmd = String::from("SET");
        for (k, v) in vars {
            cmd.push_str(&format!(" {k} {v}"));
        }
        cmd.push('\n');
        let reply = self.line(&cmd)?;
        if reply == "ack" {
            Ok(())
        } else {
            Err(self.fail(format!("'{}' answered '{reply}'", cmd.trim_end())))
        }
    }

    /// `GET VAR`.
    pub fn get(&mut self, var: &str) -> Result<i64, Ur3eError> {
        let reply = self.line(&format!("GET {var}\n"))?;
        match parse_get_reply(var, &reply) {
            Ok(Some(v)) => Ok(v),
            Ok(None) => Err(self.fail(format!("{var} cannot be read in the gripper's state"))),
            Err(e) => Err(self.fail(e)),
        }
    }

    pub fn status(&mut self) -> Result<Status, Ur3eError> {
        Ok(Status {
            sta: self.get("STA")?,
            obj: self.get("OBJ")?,
            pos: self.get("POS")?,
            pre: self.get("PRE")?,
            flt: self.get("FLT")?,
            gto: self.get("GTO")?,
        })
    }

    /// The activation sequence (2F-85 manual §4.7 "Picking example", URCap socket form):
    /// reset (`ACT 0`) if not active, `ACT 1`, wait for `STA 3`. A gripper that is already
    /// active is left alone: re-activating moves the fingers, which would drop a held rope.
    pub fn activate(&mut self, timeout: Duration) -> Result<(), Ur3eError> {
        if self.get("STA")? == sta::ACTIVE && self.get("ACT")? == 1 {
            return Ok(());
        }
        self.set(&[("ACT", 0)])?;
        self.set(&[("ACT", 1)])?;
        let deadline = Instant::now() + timeout;
        loop {
            if self.get("STA")? == sta::ACTIVE {
                return Ok(());
            }
            let flt = self.get("FLT")?;
            if flt != 0 {
                return Err(self.fail(format!("activation fault {flt:#04x}")));
            }
            if Instant::now() > deadline {
                return Err(self.fail(format!("not active {timeout:?} after ACT 1")));
            }
            std::thread::sleep(Duration::from_millis(10));
        }
    }

    /// Start moving to `position` counts with `speed`/`force` counts (`SET POS SPE FOR GTO 1`).
    pub fn move_to(&mut self, position: u8, speed: u8, force: u8) -> Result<(), Ur3eError> {
        self.set(&[
            ("POS", position as i64),
            ("SPE", speed as i64),
            ("FOR", force as i64),
            ("GTO", 1),
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn calibration_maps_stroke_to_counts() {
        let c = Calibration::default();
        assert_eq!(c.counts(STROKE_M), 3);
        assert_eq!(c.counts(0.0), 255);
        // 42.5 mm is half way between 3 and 230 counts.
        assert_eq!(c.counts(0.0425), 117);
        assert!((c.width_m(3.0) - 0.085).abs() < 1e-12);
        assert!(c.width_m(255.0).abs() < 1e-12);
        assert!((c.width_m(c.counts(0.03) as f64) - 0.03).abs() < 0.0004);
    }

    #[test]
    fn speed_and_force_ranges() {
        assert_eq!(speed_counts(0.15), 255);
        assert_eq!(speed_counts(0.0), 0);
        assert!((speed_m_s(255) - 0.15).abs() < 1e-12);
        assert_eq!(force_counts(20.0), 0);
        assert_eq!(force_counts(235.0), 255);
    }

    #[test]
    fn parses_socket_replies() {
        // The URCap socket's reply forms: "POS 230", "OBJ 2", "STA ?" during an e-stop.
        assert_eq!(parse_get_reply("POS", "POS 230"), Ok(Some(230)));
        assert_eq!(parse_get_reply("OBJ", "OBJ 2"), Ok(Some(2)));
        assert_eq!(parse_get_reply("STA", "STA ?"), Ok(None));
        assert!(parse_get_reply("POS", "OBJ 2").is_err());
        assert!(parse_get_reply("POS", "ack").is_err());
    }
}
