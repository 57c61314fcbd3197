//! Answering one Groot2 request (BT.CPP's `Groot2Publisher::serverLoop`, one case per request
//! type), apart from the sockets so it can be tested alone.

use std::time::{Instant, SystemTime, UNIX_EPOCH};

use super::protocol::{
    Hook, HookJson, Mode, PROTOCOL_ID, Position, RemoveJson, RequestHeader, RequestType,
    UnlockJson, encode_transition, unlock_status,
};
use super::shared::{HookSlot, Shared, State};
use crate::loggers::blackboard_json::select;
use crate::status::NodeStatus;

/// The reply to a request's parts: its parts.
pub fn handle(
    shared: &Shared,
    tree_xml: &str,
    tree_id: &[u8; 16],
    parts: &[&[u8]],
) -> Vec<Vec<u8>> {
    let error = |msg: &str| vec![b"error".to_vec(), msg.as_bytes().to_vec()];
    {
        let mut st = shared.lock();
        st.last_request = Some(Instant::now());
        let Some(header) = parts.first().and_then(|p| RequestHeader::parse(p)) else {
            shared.warn_once(
                &mut st,
                "header",
                "a Groot2 client sent a request without a 6-byte header; answered with an error",
            );
            return error("wrong request header");
        };
        if header.protocol != PROTOCOL_ID {
            let msg = format!(
                "a Groot2 client speaks protocol {}, this server {PROTOCOL_ID}; answered with an error",
                header.protocol
            );
            shared.warn_once(&mut st, "protocol", &msg);
            return error(&format!(
                "wrong protocol id {} (this server speaks {PROTOCOL_ID})",
                header.protocol
            ));
        }
    }
    let header = RequestHeader::parse(parts[0]).expect("checked above");
    let reply = header.reply(tree_id).to_vec();
    let Some(kind) = RequestType::from_byte(header.kind) else {
        return refused(shared, error("Request not recognized"));
    };
    let second = || -> Result<&[u8], Vec<Vec<u8>>> {
        match parts {
            [_, p] => Ok(p),
            _ => Err(error("must be 2 parts message")),
        }
    };
    let json = |p: &[u8]| -> Result<serde_json::Value, Vec<Vec<u8>>> {
        serde_json::from_slice(p).map_err(|e| error(&format!("malformed JSON: {e}")))
    };
    let result: Result<Vec<Vec<u8>>, Vec<Vec<u8>>> = (|| match kind {
        RequestType::FullTree => Ok(vec![reply, tree_xml.as_bytes().to_vec()]),
        RequestType::Status => {
            let st = shared.fresh();
            Ok(vec![reply, st.status.clone()])
        }
        RequestType::Blackboard => {
            let names = second()?;
            let names = String::from_utf8_lossy(names);
            let st = shared.fresh();
            let dump = select(&st.blackboards, &names);
            let bytes = rmp_serde::to_vec(&dump).map_err(|e| error(&e.to_string()))?;
            Ok(vec![reply, bytes])
        }
        RequestType::HookInsert => {
            let j = json(second()?)?;
            let list = match j {
                serde_json::Value::Array(v) => v,
                one => vec![one],
            };
            let hooks: Vec<Hook> = list
                .into_iter()
                .map(|j| {
                    serde_json::from_value::<HookJson>(j)
                        .map_err(|e| e.to_string())
                        .and_then(|h| Hook::from_json(&h))
                })
                .collect::<Result<_, String>>()
                .map_err(|e| error(&format!("bad hook: {e}")))?;
            let mut st = shared.lock();
            for h in hooks {
                insert_hook(shared, &mut st, h);
            }
            Ok(vec![reply])
        }
        RequestType::BreakpointUnlock => {
            let u: UnlockJson = serde_json::from_value(json(second()?)?)
                .map_err(|e| error(&format!("bad unlock: {e}")))?;
            let pos = position(u.position)?;
            let mut st = shared.lock();
            let slot = st
                .hooks
                .get_mut(&(pos, u.uid))
                .filter(|_| shared.uids.contains(&u.uid))
                .ok_or_else(|| error("Node ID not found"))?;
            slot.hook.desired_status = unlock_status(&u.desired_status);
            slot.hook.once |= u.remove_when_done;
            if slot.hook.mode == Mode::Breakpoint {
                slot.ready = true;
            }
            shared.cv.notify_all();
            Ok(vec![reply])
        }
        RequestType::RemoveAllHooks => {
            let mut st = shared.lock();
            st.hooks.clear();
            changed(shared, &mut st);
            Ok(vec![reply])
        }
        RequestType::DisableAllHooks => {
            let mut st = shared.lock();
            shared.enable_all(&mut st, false);
            Ok(vec![reply])
        }
        RequestType::HookRemove => {
            let r: RemoveJson = serde_json::from_value(json(second()?)?)
                .map_err(|e| error(&format!("bad hook removal: {e}")))?;
            let pos = position(r.position)?;
            let mut st = shared.lock();
            st.hooks
                .remove(&(pos, r.uid))
                .ok_or_else(|| error("Node ID not found"))?;
            changed(shared, &mut st);
            Ok(vec![reply])
        }
        RequestType::HooksDump => {
            let st = shared.lock();
            let mut all: Vec<&HookSlot> = st.hooks.values().collect();
            all.sort_by_key(|s| (s.hook.position.as_int(), s.hook.uid));
            let list: Vec<HookJson> = all.iter().map(|s| s.hook.to_json()).collect();
            let text = serde_json::to_string(&list).map_err(|e| error(&e.to_string()))?;
            Ok(vec![reply, text.into_bytes()])
        }
        RequestType::ToggleRecording => {
            let cmd = second()?;
            let mut st = shared.lock();
            let mut out = vec![reply];
            match cmd {
                b"start" => {
                    st.recording = true;
                    st.transitions.clear();
                    let now = SystemTime::now()
                        .duration_since(UNIX_EPOCH)
                        .map(|d| d.as_micros())
                        .unwrap_or(0);
                    out.push(now.to_string().into_bytes());
                }
                b"stop" => st.recording = false,
                _ => {}
            }
            shared.want();
            Ok(out)
        }
        RequestType::GetTransitions => {
            let taken = std::mem::take(&mut shared.lock().transitions);
            let mut bytes = Vec::with_capacity(taken.len() * 9);
            for (usec, uid, code) in taken {
                encode_transition(&mut bytes, usec, uid, NodeStatus::Idle);
                *bytes.last_mut().expect("9 bytes written") = code;
            }
            Ok(vec![reply, bytes])
        }
        RequestType::BreakpointReached => Err(error("Request not recognized")),
    })();
    result.unwrap_or_else(|e| refused(shared, e))
}

/// An error reply, said once (whatever the request) so a confused client shows up in the log
/// without flooding it.
fn refused(shared: &Shared, reply: Vec<Vec<u8>>) -> Vec<Vec<u8>> {
    let why = reply
        .get(1)
        .map(|m| String::from_utf8_lossy(m).into_owned())
        .unwrap_or_default();
    let mut st = shared.lock();
    shared.warn_once(
        &mut st,
        "refused",
        &format!("a Groot2 client sent a request this server cannot answer ({why}); answered with an error"),
    );
    reply
}

fn position(i: i64) -> Result<Position, Vec<Vec<u8>>> {
    Position::from_int(i).ok_or_else(|| {
        vec![
            b"error".to_vec(),
            format!("hook position {i} is not 0 (pre) or 1 (post)").into_bytes(),
        ]
    })
}

/// The tick thread must re-read the hooks; a breakpoint that is gone lets its node go.
fn changed(shared: &Shared, st: &mut State) {
    st.hooks_generation += 1;
    shared.want();
    shared.cv.notify_all();
}

/// HOOK_INSERT of one hook: an existing one at the same place is updated (a breakpoint turned
/// into a replacement is released), a new one is added if its uid is a node of the tree (BT.CPP
/// ignores the others without an error).
fn insert_hook(shared: &Shared, st: &mut State, h: Hook) {
    let key = (h.position, h.uid);
    match st.hooks.get_mut(&key) {
        Some(slot) => {
            let was_breakpoint = slot.hook.mode == Mode::Breakpoint;
            slot.hook = h;
            if was_breakpoint && slot.hook.mode == Mode::Replace {
                slot.ready = true;
            }
        }
        None if shared.uids.contains(&h.uid) => {
            st.hooks.insert(
                key,
                HookSlot {
                    hook: h,
                    ready: false,
                },
            );
        }
        None => return,
    }
    changed(shared, st);
}
