//! The wire format of BT.CPP's Groot2 protocol, version 2 (`groot2_protocol.h`): request and
//! reply headers, the STATUS buffer's codes, hooks as JSON, recorded transitions.
//!
//! Every request is a multipart ZMQ message whose first part is a 6-byte header (protocol,
//! request type, a 32-bit id chosen by the client); the reply's first part repeats it and adds
//! the server's 16-byte tree id. Integers are little-endian, as BT.CPP `memcpy`s them on x86.

use serde::{Deserialize, Serialize};

use crate::status::NodeStatus;

/// The protocol version spoken (`kProtocolID`).
pub const PROTOCOL_ID: u8 = 2;

/// Bytes of a request header.
pub const REQUEST_HEADER_LEN: usize = 6;

/// Bytes of a reply header: the request header and the tree id.
pub const REPLY_HEADER_LEN: usize = REQUEST_HEADER_LEN + 16;

/// What a request asks for (`Monitor::RequestType`, one ASCII letter on the wire).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RequestType {
    /// The tree XML with `_uid` and `_fullpath`, and the node models.
    FullTree,
    /// uid/status pairs of every node.
    Status,
    /// The named blackboards as msgpack.
    Blackboard,
    HookInsert,
    HookRemove,
    /// Sent by the server on the PUB socket when a hooked node is reached.
    BreakpointReached,
    BreakpointUnlock,
    HooksDump,
    RemoveAllHooks,
    DisableAllHooks,
    ToggleRecording,
    GetTransitions,
}

impl RequestType {
    pub fn from_byte(b: u8) -> Option<Self> {
        Some(match b {
            b'T' => RequestType::FullTree,
            b'S' => RequestType::Status,
            b'B' => RequestType::Blackboard,
            b'I' => RequestType::HookInsert,
            b'R' => RequestType::HookRemove,
            b'N' => RequestType::BreakpointReached,
            b'U' => RequestType::BreakpointUnlock,
            b'D' => RequestType::HooksDump,
            b'A' => RequestType::RemoveAllHooks,
            b'X' => RequestType::DisableAllHooks,
            b'r' => RequestType::ToggleRecording,
            b't' => RequestType::GetTransitions,
            _ => return None,
        })
    }

    pub fn byte(self) -> u8 {
        match self {
            RequestType::FullTree => b'T',
            RequestType::Status => b'S',
            RequestType::Blackboard => b'B',
            RequestType::HookInsert => b'I',
            RequestType::HookRemove => b'R',
            RequestType::BreakpointReached => b'N',
            RequestType::BreakpointUnlock => b'U',
            RequestType::HooksDump => b'D',
            RequestType::RemoveAllHooks => b'A',
            RequestType::DisableAllHooks => b'X',
            RequestType::ToggleRecording => b'r',
            RequestType::GetTransitions => b't',
        }
    }
}

/// The first part of a request (and of BREAKPOINT_REACHED on the PUB socket).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RequestHeader {
    pub protocol: u8,
    /// The raw type byte (an unknown one is answered with an error, not dropped).
    pub kind: u8,
    pub unique_id: u32,
}

impl RequestHeader {
    /// Parse a request's first part; `None` unless it is exactly 6 bytes.
    pub fn parse(b: &[u8]) -> Option<Self> {
        let b: &[u8; REQUEST_HEADER_LEN] = b.try_into().ok()?;
        Some(RequestHeader {
            protocol: b[0],
            kind: b[1],
            unique_id: u32::from_le_bytes([b[2], b[3], b[4], b[5]]),
        })
    }

    pub fn encode(&self) -> [u8; REQUEST_HEADER_LEN] {
        let id = self.unique_id.to_le_bytes();
        [self.protocol, self.kind, id[0], id[1], id[2], id[3]]
    }

    /// The reply's first part: this header (with our protocol id) and the tree id.
    pub fn reply(&self, tree_id: &[u8; 16]) -> [u8; REPLY_HEADER_LEN] {
        let mut out = [0u8; REPLY_HEADER_LEN];
        let h = RequestHeader {
            protocol: PROTOCOL_ID,
            ..*self
        };
        out[..REQUEST_HEADER_LEN].copy_from_slice(&h.encode());
        out[REQUEST_HEADER_LEN..].copy_from_slice(tree_id);
        out
    }
}

/// BT.CPP's numeric `NodeStatus`.
pub fn status_code(s: NodeStatus) -> u8 {
    match s {
        NodeStatus::Idle => 0,
        NodeStatus::Running => 1,
        NodeStatus::Success => 2,
        NodeStatus::Failure => 3,
        NodeStatus::Skipped => 4,
    }
}

/// The inverse of [`status_code`], and of the "idle after X" codes (10 + X) of the STATUS
/// buffer: the status, and the one it went idle from.
pub fn decode_status(code: u8) -> Option<(NodeStatus, Option<NodeStatus>)> {
    let s = |c| match c {
        0 => Some(NodeStatus::Idle),
        1 => Some(NodeStatus::Running),
        2 => Some(NodeStatus::Success),
        3 => Some(NodeStatus::Failure),
        4 => Some(NodeStatus::Skipped),
        _ => None,
    };
    match code {
        0..=4 => Some((s(code)?, None)),
        10..=14 => Some((NodeStatus::Idle, Some(s(code - 10)?))),
        _ => None,
    }
}

/// A node's entry in the STATUS buffer: its status, or 10 + the status it was in before it
/// last went IDLE (`IDLE_FROM_SUCCESS` = 12 ...); 0 for a node never reset.
pub fn buffer_code(status: NodeStatus, before_idle: NodeStatus) -> u8 {
    match (status, before_idle) {
        (NodeStatus::Idle, NodeStatus::Idle) => 0,
        (NodeStatus::Idle, prev) => 10 + status_code(prev),
        (s, _) => status_code(s),
    }
}

/// Where a hook runs: before the node's tick or after it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Position {
    Pre,
    Post,
}

impl Position {
    pub fn from_int(i: i64) -> Option<Self> {
        match i {
            0 => Some(Position::Pre),
            1 => Some(Position::Post),
            _ => None,
        }
    }
    pub fn as_int(self) -> i64 {
        match self {
            Position::Pre => 0,
            Position::Post => 1,
        }
    }
}

/// What a hook does: stop until the client unlocks it, or return a status at once.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Breakpoint,
    Replace,
}

/// A hook as JSON, the fields BT.CPP's `from_json(Hook)` reads (all required).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HookJson {
    pub enabled: bool,
    pub uid: u16,
    pub mode: i64,
    pub once: bool,
    pub desired_status: String,
    pub position: i64,
}

/// A BREAKPOINT_UNLOCK request's JSON.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub struct UnlockJson {
    pub uid: u16,
    pub desired_status: String,
    pub position: i64,
    pub remove_when_done: bool,
}

/// A HOOK_REMOVE request's JSON.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub struct RemoveJson {
    pub uid: u16,
    pub position: i64,
}

/// A hook, checked.
#[derive(Clone, Debug, PartialEq)]
pub struct Hook {
    pub enabled: bool,
    pub uid: u16,
    pub position: Position,
    pub mode: Mode,
    /// Remove the hook once it has run.
    pub once: bool,
    /// What the node returns instead of ticking; SKIPPED ticks it as usual.
    pub desired_status: NodeStatus,
}

impl Hook {
    /// Check a hook's JSON: the position and mode must be known, the status one of BT.CPP's.
    pub fn from_json(j: &HookJson) -> Result<Hook, String> {
        Ok(Hook {
            enabled: j.enabled,
            uid: j.uid,
            position: Position::from_int(j.position).ok_or_else(|| {
                format!("hook position {} is not 0 (pre) or 1 (post)", j.position)
            })?,
            mode: match j.mode {
                0 => Mode::Breakpoint,
                1 => Mode::Replace,
                m => {
                    return Err(format!(
                        "hook mode {m} is not 0 (breakpoint) or 1 (replace)"
                    ));
                }
            },
            once: j.once,
            desired_status: j.desired_status.parse()?,
        })
    }

    pub fn to_json(&self) -> HookJson {
        HookJson {
            enabled: self.enabled,
            uid: self.uid,
            mode: match self.mode {
                Mode::Breakpoint => 0,
                Mode::Replace => 1,
            },
            once: self.once,
            desired_status: self.desired_status.as_str().to_string(),
            position: self.position.as_int(),
        }
    }
}

/// The status an unlock asks for: SUCCESS or FAILURE, anything else SKIPPED (tick the node),
/// as BT.CPP reads it.
pub fn unlock_status(s: &str) -> NodeStatus {
    match s {
        "SUCCESS" => NodeStatus::Success,
        "FAILURE" => NodeStatus::Failure,
        _ => NodeStatus::Skipped,
    }
}

/// One recorded transition as GET_TRANSITIONS and `.btlog` files carry it: 6 bytes of
/// microseconds since the recording started, the node's uid, its new status.
pub fn encode_transition(out: &mut Vec<u8>, usec: u64, uid: u16, status: NodeStatus) {
    out.extend_from_slice(&usec.to_le_bytes()[..6]);
    out.extend_from_slice(&uid.to_le_bytes());
    out.push(status_code(status));
}

/// Bytes of one encoded transition.
pub const TRANSITION_LEN: usize = 9;

/// The inverse of [`encode_transition`] (the status as its raw code).
pub fn decode_transition(b: &[u8; TRANSITION_LEN]) -> (u64, u16, u8) {
    let mut t = [0u8; 8];
    t[..6].copy_from_slice(&b[..6]);
    (
        u64::from_le_bytes(t),
        u16::from_le_bytes([b[6], b[7]]),
        b[8],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headers_round_trip_little_endian() {
        let h = RequestHeader::parse(&[2, b'S', 0xd2, 0x04, 0, 0]).unwrap();
        assert_eq!(h.unique_id, 1234);
        assert_eq!(RequestType::from_byte(h.kind), Some(RequestType::Status));
        let r = h.reply(&[7; 16]);
        assert_eq!(&r[..6], &[2, b'S', 0xd2, 0x04, 0, 0]);
        assert_eq!(&r[6..], &[7; 16]);
        assert!(RequestHeader::parse(&[2, b'S', 0]).is_none());
    }

    #[test]
    fn idle_after_codes() {
        assert_eq!(buffer_code(NodeStatus::Idle, NodeStatus::Idle), 0);
        assert_eq!(buffer_code(NodeStatus::Idle, NodeStatus::Success), 12);
        assert_eq!(buffer_code(NodeStatus::Idle, NodeStatus::Running), 11);
        assert_eq!(buffer_code(NodeStatus::Running, NodeStatus::Running), 1);
        assert_eq!(
            decode_status(13),
            Some((NodeStatus::Idle, Some(NodeStatus::Failure)))
        );
        assert_eq!(decode_status(9), None);
    }

    #[test]
    fn transitions_are_nine_bytes() {
        let mut v = Vec::new();
        encode_transition(&mut v, 0x0102_0304_0506, 513, NodeStatus::Failure);
        assert_eq!(v, [6, 5, 4, 3, 2, 1, 1, 2, 3]);
        assert_eq!(
            decode_transition(v.as_slice().try_into().unwrap()),
            (0x0102_0304_0506, 513, 3)
        );
    }

    #[test]
    fn hooks_parse_as_btcpp_reads_them() {
        let j: HookJson = serde_json::from_str(
            r#"{"enabled":true,"uid":3,"mode":0,"once":false,"desired_status":"SKIPPED","position":0}"#,
        )
        .unwrap();
        let h = Hook::from_json(&j).unwrap();
        assert_eq!(h.position, Position::Pre);
        assert_eq!(h.mode, Mode::Breakpoint);
        assert_eq!(h.to_json(), j);
        let bad = HookJson {
            position: 2,
            ..j.clone()
        };
        assert!(Hook::from_json(&bad).unwrap_err().contains("position 2"));
        let bad = HookJson {
            desired_status: "DONE".into(),
            ..j
        };
        assert!(Hook::from_json(&bad).is_err());
        assert!(serde_json::from_str::<HookJson>(r#"{"uid":3}"#).is_err());
    }
}
