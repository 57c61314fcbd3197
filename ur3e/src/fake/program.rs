//! Running URScript programs on the fake: the builtins of the URScript manual that hoist's
//! programs use, executed against the kinematic arm in control-cycle time.

use std::sync::Arc;

use crate::fake::state::{DT, Motion, Shared, State, Trapezoid};
use crate::rtde::{MessageLevel, RuntimeState};
use crate::urscript::{Interpreter, Machine, Program, ScriptError, Value};

/// Statements a program may run between two control cycles before the controller stops it
/// (the real controller's "runtime too much behind" protective measure).
const MAX_STATEMENTS_PER_CYCLE: u32 = 20_000;

/// One running program.
struct Runner {
    shared: Arc<Shared>,
    generation: u64,
    statements: u32,
}

fn bad(line: usize, reason: impl Into<String>) -> ScriptError {
    ScriptError::Runtime {
        line,
        reason: reason.into(),
    }
}

fn int_arg(args: &[Value], i: usize, line: usize) -> Result<i64, ScriptError> {
    match args.get(i) {
        Some(Value::Int(v)) => Ok(*v),
        Some(Value::Float(f)) if f.fract() == 0.0 => Ok(*f as i64),
        other => Err(bad(
            line,
            format!("argument {i} must be an int, not {other:?}"),
        )),
    }
}

fn num_arg(args: &[Value], i: usize, line: usize) -> Result<f64, ScriptError> {
    args.get(i)
        .and_then(Value::as_f64)
        .ok_or_else(|| bad(line, format!("argument {i} must be a number")))
}

fn register(args: &[Value], line: usize, lo: i64, hi: i64) -> Result<usize, ScriptError> {
    let i = int_arg(args, 0, line)?;
    if !(lo..=hi).contains(&i) {
        return Err(bad(line, format!("register {i} outside {lo}..{hi}")));
    }
    Ok(i as usize)
}

impl Runner {
    fn alive(&self, s: &State) -> Result<(), ScriptError> {
        if s.program_gen != self.generation || s.shutdown {
            return Err(ScriptError::Stopped("stopped by the controller".into()));
        }
        Ok(())
    }

    /// Block until `n` control cycles have passed (or the program is stopped).
    fn wait_ticks(&mut self, n: u64) -> Result<(), ScriptError> {
        self.statements = 0;
        let mut s = self.shared.lock();
        let until = s.tick + n.max(1);
        while s.tick < until {
            self.alive(&s)?;
            s = self.shared.tick.wait(s).unwrap_or_else(|e| e.into_inner());
        }
        self.alive(&s)
    }

    /// Block until the arm's motion is over.
    fn wait_motion(&mut self) -> Result<(), ScriptError> {
        self.statements = 0;
        let mut s = self.shared.lock();
        let start = s.tick;
        loop {
            self.alive(&s)?;
            if matches!(s.motion, Motion::Idle) && s.tick > start {
                return Ok(());
            }
            s = self.shared.tick.wait(s).unwrap_or_else(|e| e.into_inner());
        }
    }

    fn start_motion(&mut self, m: Motion, line: usize) -> Result<(), ScriptError> {
        let mut s = self.shared.lock();
        self.alive(&s)?;
        if !s.can_move() {
            return Err(bad(
                line,
                format!(
                    "the arm cannot move (robot mode {:?}, safety mode {:?})",
                    s.robot_mode, s.safety_mode
                ),
            ));
        }
        s.motion = m;
        Ok(())
    }

    fn builtin(
        &mut self,
        name: &str,
        args: &[Value],
        line: usize,
    ) -> Option<Result<Value, ScriptError>> {
        self.dispatch(name, args, line).transpose()
    }

    fn dispatch(
        &mut self,
        name: &str,
        a: &[Value],
        line: usize,
    ) -> Result<Option<Value>, ScriptError> {
        let joints = |i: usize| {
            a.get(i)
                .and_then(Value::as_vector6)
                .ok_or_else(|| bad(line, format!("{name}: argument {i} must be 6 numbers")))
        };
        Ok(Some(match name {
            "servoj" => {
                let q = joints(0)?;
                let t = num_arg(a, 3, line)?;
                let lookahead_s = num_arg(a, 4, line)?;
                if !(0.03..=0.2).contains(&lookahead_s) {
                    return Err(bad(
                        line,
                        format!("servoj: lookahead_time {lookahead_s} outside [0.03, 0.2]"),
                    ));
                }
                let ticks = (t / DT).round().max(1.0) as u32;
                self.start_motion(
                    Motion::Servo {
                        target: q,
                        ticks_left: ticks,
                        lookahead_s,
                    },
                    line,
                )?;
                self.wait_ticks(ticks as u64)?;
                Value::None
            }
            "movej" => {
                let goal = joints(0)?;
                let (acc, vel) = (num_arg(a, 1, line)?, num_arg(a, 2, line)?);
                let start = self.shared.lock().q;
                // Synchronised joint move: the joint with the longest way sets the profile.
                let dist = (0..6)
                    .map(|j| (goal[j] - start[j]).abs())
                    .fold(0.0, f64::max);
                let profile = Trapezoid::new(dist, vel, acc);
                self.start_motion(
                    Motion::MoveJ {
                        start,
                        goal,
                        profile,
                        elapsed_s: 0.0,
                    },
                    line,
                )?;
                self.wait_motion()?;
                Value::None
            }
            "movel" => {
                let goal = joints(0)?;
                let (acc, vel) = (num_arg(a, 1, line)?, num_arg(a, 2, line)?);
                let start = self.shared.lock().tcp_pose();
                let dist = ((goal[0] - start[0]).powi(2)
                    + (goal[1] - start[1]).powi(2)
                    + (goal[2] - start[2]).powi(2))
                .sqrt();
                let profile = Trapezoid::new(dist.max(1e-6), vel, acc);
                self.start_motion(
                    Motion::MoveL {
                        start,
                        goal,
                        profile,
                        elapsed_s: 0.0,
                    },
                    line,
                )?;
                self.wait_motion()?;
                Value::None
            }
            "stopj" | "stopl" => {
                let decel = num_arg(a, 0, line)?.max(0.1);
                {
                    let mut s = self.shared.lock();
                    self.alive(&s)?;
                    if s.can_move() {
                        s.motion = Motion::Stop { decel };
                    }
                }
                self.wait_motion()?;
                Value::None
            }
            "sync" => {
                self.wait_ticks(1)?;
                Value::None
            }
            "sleep" => {
                let t = num_arg(a, 0, line)?;
                self.wait_ticks((t / DT).ceil() as u64)?;
                Value::None
            }
            "textmsg" => {
                let text: String = a.iter().map(Value::display).collect();
                self.shared.lock().log(format!("textmsg: {text}"));
                Value::None
            }
            "popup" => {
                let text = a.first().map(Value::display).unwrap_or_default();
                self.shared
                    .lock()
                    .message(MessageLevel::Info, format!("popup: {text}"));
                Value::None
            }
            "read_input_integer_register" => {
                let i = register(a, line, 0, 47)?;
                Value::Int(self.shared.lock().input_int[i] as i64)
            }
            "read_input_float_register" => {
                let i = register(a, line, 0, 47)?;
                Value::Float(self.shared.lock().input_double[i])
            }
            "read_input_boolean_register" => {
                let i = register(a, line, 0, 127)?;
                Value::Bool(self.shared.lock().input_bits[i])
            }
            "write_output_integer_register" => {
                let i = register(a, line, 0, 47)?;
                let v = int_arg(a, 1, line)?;
                self.shared.lock().output_int[i] = v as i32;
                Value::None
            }
            "write_output_float_register" => {
                let i = register(a, line, 0, 47)?;
                let v = num_arg(a, 1, line)?;
                self.shared.lock().output_double[i] = v;
                Value::None
            }
            "write_output_boolean_register" => {
                let i = register(a, line, 0, 127)?;
                let v = matches!(a.get(1), Some(Value::Bool(true)));
                self.shared.lock().output_bits[i] = v;
                Value::None
            }
            "rtde_set_watchdog" => {
                let Some(Value::Str(field)) = a.first() else {
                    return Err(bad(
                        line,
                        "rtde_set_watchdog: variable_name must be a string",
                    ));
                };
                if crate::rtde::input_type(field).is_none() {
                    return Err(bad(line, format!("rtde_set_watchdog: no input '{field}'")));
                }
                let hz = num_arg(a, 1, line)?;
                let action = match a.get(2) {
                    Some(Value::Str(s)) if ["ignore", "pause", "stop"].contains(&s.as_str()) => {
                        s.clone()
                    }
                    other => {
                        return Err(bad(
                            line,
                            format!("rtde_set_watchdog: bad action {other:?}"),
                        ));
                    }
                };
                let mut s = self.shared.lock();
                // The watchdog counts from now, not from the last write before the program.
                let now = s.time_s;
                s.input_written_s.insert(field.clone(), now);
                s.rtde_watchdog = Some((field.clone(), hz, action));
                Value::None
            }
            "get_actual_joint_positions" => Value::List(
                self.shared
                    .lock()
                    .q
                    .iter()
                    .map(|x| Value::Float(*x))
                    .collect(),
            ),
            "get_target_joint_positions" => Value::List(
                self.shared
                    .lock()
                    .target_q
                    .iter()
                    .map(|x| Value::Float(*x))
                    .collect(),
            ),
            "get_actual_tcp_pose" => Value::Pose(self.shared.lock().tcp_pose()),
            "norm" => match a.first() {
                Some(v) if v.as_f64().is_some() => Value::Float(v.as_f64().unwrap_or(0.0).abs()),
                Some(Value::List(items)) => {
                    let mut sum = 0.0;
                    for i in items {
                        let x = i
                            .as_f64()
                            .ok_or_else(|| bad(line, "norm of a non-number list"))?;
                        sum += x * x;
                    }
                    Value::Float(sum.sqrt())
                }
                _ => return Err(bad(line, "norm needs a number or a list")),
            },
            "fabs" => Value::Float(num_arg(a, 0, line)?.abs()),
            "sqrt" => {
                let x = num_arg(a, 0, line)?;
                if x < 0.0 {
                    return Err(bad(line, "sqrt of a negative number"));
                }
                Value::Float(x.sqrt())
            }
            _ => return Ok(None),
        }))
    }
}

impl Machine for Runner {
    fn step(&mut self) -> Result<(), ScriptError> {
        self.statements += 1;
        if self.statements > MAX_STATEMENTS_PER_CYCLE {
            return Err(ScriptError::Stopped(
                "runtime too much behind: a loop runs without any motion or sync()".into(),
            ));
        }
        if self.statements.is_multiple_of(64) {
            let s = self.shared.lock();
            self.alive(&s)?;
        }
        Ok(())
    }

    fn call(
        &mut self,
        name: &str,
        args: &[Value],
        line: usize,
    ) -> Option<Result<Value, ScriptError>> {
        self.builtin(name, args, line)
    }
}

/// Stack of a program's thread: room for the interpreter at the parser's deepest nesting in
/// each of the deepest calls (`urscript::parser::MAX_NESTING`, `interpreter::MAX_CALL_DEPTH`);
/// only what a program uses is ever touched.
pub const PROGRAM_STACK_BYTES: usize = 256 << 20;

/// Start `program` (named `name`) in its own thread, stopping whatever program runs.
/// Returns `Err` with the reason if the robot cannot run programs now.
pub fn start(shared: &Arc<Shared>, name: String, program: Program) -> Result<(), String> {
    let generation = {
        let mut s = shared.lock();
        s.stop_program("a new program was sent");
        if !s.can_move() {
            let why = format!(
                "cannot start {name}: robot mode {:?}, safety mode {:?}",
                s.robot_mode, s.safety_mode
            );
            s.message(MessageLevel::Error, why.clone());
            return Err(why);
        }
        s.program_gen += 1;
        s.runtime = RuntimeState::Playing;
        s.program_name = name.clone();
        s.rtde_watchdog = None;
        s.log(format!("program {name} started"));
        s.program_gen
    };
    let shared = Arc::clone(shared);
    std::thread::Builder::new()
        .name("fake-ur-program".into())
        .stack_size(PROGRAM_STACK_BYTES)
        .spawn(move || {
            let mut runner = Runner {
                shared: Arc::clone(&shared),
                generation,
                statements: 0,
            };
            let result = Interpreter::new(&mut runner).run(&program);
            let mut s = shared.lock();
            match result {
                Ok(()) | Err(ScriptError::Halted) => s.log(format!("program {name} finished")),
                Err(ScriptError::Stopped(why)) => s.log(format!("program {name}: {why}")),
                Err(e) => {
                    // A runtime error stops the program, and the arm with it.
                    s.message(MessageLevel::Error, format!("program {name}: {e}"));
                    if s.can_move() && !matches!(s.motion, Motion::Idle) {
                        s.motion = Motion::Stop { decel: 4.0 };
                    }
                }
            }
            if s.program_gen == generation {
                s.runtime = RuntimeState::Stopped;
                s.rtde_watchdog = None;
            }
        })
        .map_err(|e| format!("cannot start a program thread: {e}"))?;
    Ok(())
}
