//! The fake's RTDE server (port 30004): the setup procedure and the synchronisation loop of the
//! RTDE guide, with every output field the guide lists for e-Series, so UR's own clients
//! (ur_rtde's RTDEReceiveInterface, UR's Python client) can stream from it.

use std::io::Write;
use std::net::{TcpListener, TcpStream};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

use crate::fake::accept::accept;
use crate::fake::kinematics;
use crate::fake::state::{DT, Shared, State};
use crate::rtde::client::PackageReader;
use crate::rtde::modes::{joint_mode, robot_status};
use crate::rtde::{
    ClientMessage, ControllerVersion, FieldType, MessageLevel, Recipe, RobotMode, ServerMessage,
    TextMessage, Value, input_type, output_type,
};

static CONNECTION_IDS: AtomicU64 = AtomicU64::new(1);

/// The value of output field `name` (of type `t`) in state `s`. Fields the fake does not model
/// (analog I/O, currents, temperatures, ...) report a plausible constant of their type.
pub fn output_value(name: &str, t: FieldType, s: &State) -> Value {
    let v6 = Value::Vector6d;
    let register = |prefix: &str| -> Option<usize> { name.strip_prefix(prefix)?.parse().ok() };
    if let Some(i) = register("output_int_register_") {
        return Value::Int32(s.output_int[i]);
    }
    if let Some(i) = register("output_double_register_") {
        return Value::Double(s.output_double[i]);
    }
    if let Some(i) = register("output_bit_register_") {
        return Value::Bool(s.output_bits[i]);
    }
    if let Some(i) = register("input_int_register_") {
        return Value::Int32(s.input_int[i]);
    }
    if let Some(i) = register("input_double_register_") {
        return Value::Double(s.input_double[i]);
    }
    if let Some(i) = register("input_bit_register_") {
        return Value::Bool(s.input_bits[i]);
    }
    let powered = matches!(
        s.robot_mode,
        RobotMode::Idle | RobotMode::Running | RobotMode::PowerOn | RobotMode::Backdrive
    );
    match name {
        "timestamp" => Value::Double(s.time_s),
        "actual_q" => v6(s.q),
        "actual_qd" | "target_qd" => v6(s.qd),
        "target_q" => v6(s.target_q),
        "actual_TCP_pose" => v6(s.tcp_pose()),
        "target_TCP_pose" => v6(kinematics::tcp_pose(&s.target_q, &s.tcp)),
        "actual_TCP_speed" | "target_TCP_speed" => {
            let j = kinematics::jacobian(&s.q, &s.tcp);
            let v = j * nalgebra::Vector6::from_column_slice(&s.qd);
            v6(std::array::from_fn(|i| v[i]))
        }
        "actual_TCP_force" | "ft_raw_wrench" => v6(s.wrench),
        "tcp_force_scalar" => {
            Value::Double((s.wrench[0].powi(2) + s.wrench[1].powi(2) + s.wrench[2].powi(2)).sqrt())
        }
        "tcp_offset" => v6(kinematics::to_pose(&s.tcp)),
        "robot_mode" => Value::Int32(s.robot_mode as i32),
        "safety_mode" | "safety_status" => Value::Int32(s.safety_mode as i32),
        "safety_status_bits" => Value::Uint32(s.safety_mode.status_bits()),
        "runtime_state" => Value::Uint32(s.runtime as u32),
        "robot_status_bits" => {
            let mut bits = 0;
            if powered {
                bits |= robot_status::POWER_ON;
            }
            if s.runtime == crate::rtde::RuntimeState::Playing {
                bits |= robot_status::PROGRAM_RUNNING;
            }
            Value::Uint32(bits)
        }
        "joint_mode" => Value::Vector6Int32(
            [match s.robot_mode {
                RobotMode::Running => joint_mode::RUNNING,
                RobotMode::Idle | RobotMode::PowerOn => joint_mode::IDLE,
                _ => joint_mode::POWER_OFF,
            }; 6],
        ),
        "speed_scaling" | "target_speed_fraction" => Value::Double(1.0),
        "joint_temperatures" => v6([32.0; 6]),
        "actual_execution_time" => Value::Double(0.3),
        "actual_main_voltage" => Value::Double(48.0),
        "actual_robot_voltage" => Value::Double(if powered { 48.0 } else { 0.0 }),
        "actual_joint_voltage" => v6([if powered { 48.0 } else { 0.0 }; 6]),
        "actual_tool_accelerometer" => Value::Vector3d([0.0, 0.0, 9.81]),
        "elbow_position" => {
            let p = kinematics::frame(&s.q, 3).translation.vector;
            Value::Vector3d([p.x, p.y, p.z])
        }
        // The 2F-85 with its coupling: 0.925 kg, centre of mass 58 mm out along the flange z.
        "payload" => Value::Double(0.925),
        "payload_cog" => Value::Vector3d([0.0, 0.0, 0.058]),
        "control_step" => Value::Uint64(s.tick),
        "output_bit_registers0_to_31" => Value::Uint32(bits32(&s.output_bits[0..32])),
        "output_bit_registers32_to_63" => Value::Uint32(bits32(&s.output_bits[32..64])),
        "input_bit_registers0_to_31" => Value::Uint32(bits32(&s.input_bits[0..32])),
        "input_bit_registers32_to_63" => Value::Uint32(bits32(&s.input_bits[32..64])),
        _ => t.zero(),
    }
}

fn bits32(bits: &[bool]) -> u32 {
    bits.iter()
        .enumerate()
        .fold(0, |acc, (i, b)| acc | ((*b as u32) << i))
}

/// Write an input field's value into the controller.
fn apply_input(s: &mut State, name: &str, v: &Value) {
    let register = |prefix: &str| -> Option<usize> { name.strip_prefix(prefix)?.parse().ok() };
    if let (Some(i), Value::Int32(x)) = (register("input_int_register_"), v) {
        s.input_int[i] = *x;
    } else if let (Some(i), Value::Double(x)) = (register("input_double_register_"), v) {
        s.input_double[i] = *x;
    } else if let (Some(i), Value::Bool(x)) = (register("input_bit_register_"), v) {
        s.input_bits[i] = *x;
    } else if let (Some(off), Value::Uint32(x)) = (
        match name {
            "input_bit_registers0_to_31" => Some(0),
            "input_bit_registers32_to_63" => Some(32),
            _ => None,
        },
        v,
    ) {
        for b in 0..32 {
            s.input_bits[off + b] = (x >> b) & 1 == 1;
        }
    }
    // Digital/analog outputs, speed slider and external F/T are accepted and not modelled.
    let now = s.time_s;
    s.input_written_s.insert(name.to_owned(), now);
}

/// Per-connection setup.
struct Session {
    id: u64,
    output: Option<(Recipe, u64)>,
    inputs: Vec<Recipe>,
    started: bool,
}

/// Client packages handled per controller cycle: a client that floods the port is served at
/// this rate rather than starving its own data stream.
const PACKAGES_PER_CYCLE: usize = 64;

/// Bytes a client may leave unread before the fake drops it (about 1 s of a 500 Hz stream of
/// every output field): a client that stops reading must not grow the fake's memory.
pub const MAX_UNSENT_BYTES: usize = 1 << 20;

pub fn serve(listener: TcpListener, shared: Arc<Shared>, version: ControllerVersion) {
    accept(listener, shared, "fake-ur-rtde", move |stream, shared| {
        connection(stream, shared, version)
    });
}

/// One client, served by this one thread until it leaves: each controller cycle, read what the
/// client sent (non-blocking) and answer it, then send the cycle's data package if one is due.
fn connection(mut stream: TcpStream, shared: Arc<Shared>, version: ControllerVersion) {
    let _ = stream.set_nodelay(true);
    if stream.set_nonblocking(true).is_err() {
        return;
    }
    let mut session = Session {
        id: CONNECTION_IDS.fetch_add(1, Ordering::Relaxed),
        output: None,
        inputs: Vec::new(),
        started: false,
    };
    let (generation, mut last_message, mut last_tick) = {
        let s = shared.lock();
        (s.drop_gen, s.next_message, s.tick)
    };
    let mut reader = PackageReader::default();
    let mut unsent: Vec<u8> = Vec::new();
    let mut last_slot = 0;
    loop {
        // Wait for the next controller cycle.
        let mut s = shared.lock();
        while s.tick == last_tick && !s.closes(generation) {
            s = shared
                .tick
                .wait_timeout(s, Duration::from_millis(50))
                .map(|(g, _)| g)
                .unwrap_or_else(|e| e.into_inner().0);
        }
        if s.closes(generation) {
            break;
        }
        last_tick = s.tick;
        drop(s);
        let mut open = true;
        for _ in 0..PACKAGES_PER_CYCLE {
            match reader.next(&mut stream) {
                Ok(Some((kind, payload))) => {
                    if let Some(answer) = handle(kind, &payload, &shared, &mut session, version) {
                        unsent.extend(answer.encode());
                    }
                }
                Ok(None) => break,
                Err(_) => {
                    open = false;
                    break;
                }
            }
        }
        if !open {
            break;
        }
        let s = shared.lock();
        if session.started {
            stream_cycle(&s, &session, &mut last_message, &mut last_slot, &mut unsent);
        } else {
            last_message = s.next_message;
            last_slot = 0;
        }
        drop(s);
        if !flush(&mut stream, &mut unsent) || unsent.len() > MAX_UNSENT_BYTES {
            break;
        }
    }
    // Release this client's input registers.
    shared
        .lock()
        .input_owner
        .retain(|_, owner| *owner != session.id);
    let _ = stream.shutdown(std::net::Shutdown::Both);
}

/// Write what the socket takes now; false if the client is gone.
fn flush(stream: &mut TcpStream, unsent: &mut Vec<u8>) -> bool {
    while !unsent.is_empty() {
        match stream.write(unsent) {
            Ok(0) => return false,
            Ok(n) => {
                unsent.drain(..n);
            }
            Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => return true,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(_) => return false,
        }
    }
    true
}

/// The answer to one client package (none for input data and text).
fn handle(
    kind: u8,
    payload: &[u8],
    shared: &Shared,
    ses: &mut Session,
    version: ControllerVersion,
) -> Option<ServerMessage> {
    let msg = match ClientMessage::decode(kind, payload) {
        Ok(m) => m,
        Err(e) => {
            return Some(ServerMessage::Text(TextMessage {
                message: format!("rejected package: {e}"),
                source: "RTDE".into(),
                level: MessageLevel::Error,
            }));
        }
    };
    let mut st = shared.lock();
    match msg {
        ClientMessage::RequestProtocolVersion(v) => {
            // Only protocol 2's layouts are implemented; refusing 1 is honest.
            Some(ServerMessage::ProtocolVersion { accepted: v == 2 })
        }
        ClientMessage::GetUrcontrolVersion => Some(ServerMessage::UrcontrolVersion(version)),
        ClientMessage::SetupOutputs {
            frequency_hz,
            names,
        } => {
            let types: Vec<Option<FieldType>> = names.iter().map(|n| output_type(n)).collect();
            let ok = types.iter().all(Option::is_some)
                && !names.is_empty()
                && frequency_hz > 0.0
                && frequency_hz <= 500.0;
            let type_names = types
                .iter()
                .map(|t| t.map_or("NOT_FOUND", FieldType::name).to_owned())
                .collect();
            if ok && !ses.started {
                let period = (1.0 / (frequency_hz * DT)).round().max(1.0) as u64;
                ses.output = Some((
                    Recipe {
                        id: 1,
                        names,
                        types: types.into_iter().flatten().collect(),
                    },
                    period,
                ));
                Some(ServerMessage::SetupOutputs {
                    recipe_id: 1,
                    types: type_names,
                })
            } else {
                Some(ServerMessage::SetupOutputs {
                    recipe_id: 0,
                    types: type_names,
                })
            }
        }
        ClientMessage::SetupInputs { names } => {
            let s = &mut *st;
            let types: Vec<String> = names
                .iter()
                .map(|n| match input_type(n) {
                    None => "NOT_FOUND".to_owned(),
                    Some(_) if s.input_owner.get(n).is_some_and(|o| *o != ses.id) => {
                        "IN_USE".to_owned()
                    }
                    Some(t) => t.name().to_owned(),
                })
                .collect();
            let ok = !names.is_empty()
                && types.iter().all(|t| t != "NOT_FOUND" && t != "IN_USE")
                && ses.inputs.len() < 255;
            if ok {
                for n in &names {
                    s.input_owner.insert(n.clone(), ses.id);
                }
                let id = ses.inputs.len() as u8 + 1;
                ses.inputs.push(Recipe {
                    id,
                    names,
                    types: types
                        .iter()
                        .filter_map(|t| FieldType::from_name(t).ok())
                        .collect(),
                });
                Some(ServerMessage::SetupInputs {
                    recipe_id: id,
                    types,
                })
            } else {
                Some(ServerMessage::SetupInputs {
                    recipe_id: 0,
                    types,
                })
            }
        }
        ClientMessage::Start => {
            let ok = ses.output.is_some() || !ses.inputs.is_empty();
            ses.started = ok;
            Some(ServerMessage::Start { accepted: ok })
        }
        ClientMessage::Pause => {
            ses.started = false;
            Some(ServerMessage::Pause { accepted: true })
        }
        ClientMessage::Data { recipe_id, values } => {
            let recipe = ses.inputs.iter().find(|r| r.id == recipe_id);
            match recipe.map(|r| (r, r.decode(&values))) {
                Some((r, Ok(vals))) => {
                    for (n, v) in r.names.iter().zip(&vals) {
                        apply_input(&mut st, n, v);
                    }
                    None
                }
                Some((_, Err(e))) => Some(ServerMessage::Text(TextMessage {
                    message: format!("input package rejected: {e}"),
                    source: "RTDE".into(),
                    level: MessageLevel::Error,
                })),
                None => Some(ServerMessage::Text(TextMessage {
                    message: format!("input package for unknown recipe {recipe_id}"),
                    source: "RTDE".into(),
                    level: MessageLevel::Error,
                })),
            }
        }
        ClientMessage::Text(t) => {
            st.log(format!(
                "rtde client message from {}: {}",
                t.source, t.message
            ));
            None
        }
    }
}

/// This cycle's output for a started client: the controller's new text messages, and one data
/// package per output period (a late cycle still carries its period's controller time, as a
/// real controller's would: clients rely on timestamps exactly one period apart).
fn stream_cycle(
    s: &State,
    ses: &Session,
    last_message: &mut u64,
    last_slot: &mut u64,
    out: &mut Vec<u8>,
) {
    let since = *last_message;
    for (seq, m) in s.messages.iter().filter(|(seq, _)| *seq > since) {
        out.extend(ServerMessage::Text(m.clone()).encode());
        *last_message = *seq;
    }
    let Some((recipe, period)) = &ses.output else {
        return;
    };
    let slot = s.tick / period;
    if s.rtde_frozen || slot <= *last_slot {
        return;
    }
    *last_slot = slot;
    let slot_time_s = (slot * period) as f64 * DT;
    let values: Vec<Value> = recipe
        .names
        .iter()
        .zip(&recipe.types)
        .map(|(n, t)| match n.as_str() {
            "timestamp" => Value::Double(slot_time_s),
            _ => output_value(n, *t, s),
        })
        .collect();
    if let Ok(bytes) = recipe.encode(&values) {
        out.extend(
            ServerMessage::Data {
                recipe_id: recipe.id,
                values: bytes,
            }
            .encode(),
        );
    }
}
