//! A tree-walking interpreter for the parsed URScript subset.
//!
//! Values follow the URScript manual ("Variables and types"): int, float, bool, string,
//! lists (`[...]`, here any length) and poses (`p[x, y, z, rx, ry, rz]`). Builtins are served by
//! a [`Machine`] (the fake controller), with their keyword arguments resolved against the
//! signatures of the URScript manual's "Module motion" / "Module interfaces" / "Module
//! internals" / "Module urmath" entries.

use std::collections::HashMap;
use std::rc::Rc;

use crate::urscript::ScriptError;
use crate::urscript::parser::{Expr, Function, Program, Scope, Stmt};

#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    None,
    Int(i64),
    Float(f64),
    Bool(bool),
    Str(String),
    List(Vec<Value>),
    Pose([f64; 6]),
}

impl Value {
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::None => "none",
            Value::Int(_) => "int",
            Value::Float(_) => "float",
            Value::Bool(_) => "bool",
            Value::Str(_) => "string",
            Value::List(_) => "list",
            Value::Pose(_) => "pose",
        }
    }

    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Int(i) => Some(*i as f64),
            Value::Float(f) => Some(*f),
            Value::Bool(b) => Some(*b as u8 as f64),
            _ => None,
        }
    }

    /// A 6-vector from a list of numbers or a pose.
    pub fn as_vector6(&self) -> Option<[f64; 6]> {
        match self {
            Value::Pose(p) => Some(*p),
            Value::List(items) if items.len() == 6 => {
                let mut out = [0.0; 6];
                for (o, v) in out.iter_mut().zip(items) {
                    *o = v.as_f64()?;
                }
                Some(out)
            }
            _ => None,
        }
    }

    fn truthy(&self, line: usize) -> Result<bool, ScriptError> {
        match self {
            Value::Bool(b) => Ok(*b),
            Value::Int(i) => Ok(*i != 0),
            Value::Float(f) => Ok(*f != 0.0),
            other => Err(ScriptError::Runtime {
                line,
                reason: format!("a {} is not a condition", other.type_name()),
            }),
        }
    }

    /// About how many bytes the value holds (strings by length, 16 per item).
    pub fn weight(&self) -> usize {
        match self {
            Value::Str(s) => 16 + s.len(),
            Value::List(items) => 16 + items.iter().map(Value::weight).sum::<usize>(),
            _ => 16,
        }
    }

    /// `self`, or a runtime error if it weighs more than [`MAX_VALUE_BYTES`].
    fn bounded(self, line: usize) -> Result<Value, ScriptError> {
        if self.weight() > MAX_VALUE_BYTES {
            return runtime(
                line,
                format!(
                    "a {} of about {} bytes is larger than {MAX_VALUE_BYTES}",
                    self.type_name(),
                    self.weight()
                ),
            );
        }
        Ok(self)
    }

    /// Text as `textmsg` prints it.
    pub fn display(&self) -> String {
        match self {
            Value::None => "None".into(),
            Value::Int(i) => i.to_string(),
            Value::Float(f) => format!("{f}"),
            Value::Bool(b) => if *b { "True" } else { "False" }.into(),
            Value::Str(s) => s.clone(),
            Value::List(items) => format!(
                "[{}]",
                items
                    .iter()
                    .map(Value::display)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            Value::Pose(p) => format!(
                "p[{}]",
                p.iter()
                    .map(|x| format!("{x}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        }
    }
}

/// What the interpreter needs from the controller it runs on.
pub trait Machine {
    /// Called before every statement; an `Err` aborts the program (it was stopped, or ran too
    /// long without giving the controller a cycle).
    fn step(&mut self) -> Result<(), ScriptError>;

    /// Execute builtin `name` with all its arguments resolved positionally. `None` if the
    /// machine has no such builtin.
    fn call(
        &mut self,
        name: &str,
        args: &[Value],
        line: usize,
    ) -> Option<Result<Value, ScriptError>>;
}

/// Parameter names and defaults of the builtins (URScript manual signatures).
fn signature(name: &str) -> Option<&'static [(&'static str, Option<f64>)]> {
    Some(match name {
        "movej" => &[
            ("q", None),
            ("a", Some(1.4)),
            ("v", Some(1.05)),
            ("t", Some(0.0)),
            ("r", Some(0.0)),
        ],
        "movel" => &[
            ("pose", None),
            ("a", Some(1.2)),
            ("v", Some(0.25)),
            ("t", Some(0.0)),
            ("r", Some(0.0)),
        ],
        "servoj" => &[
            ("q", None),
            ("a", Some(0.0)),
            ("v", Some(0.0)),
            ("t", Some(0.002)),
            ("lookahead_time", Some(0.1)),
            ("gain", Some(300.0)),
        ],
        "stopj" | "stopl" => &[("a", None)],
        "sleep" => &[("t", None)],
        "rtde_set_watchdog" => &[
            ("variable_name", None),
            ("min_frequency", None),
            ("action", None),
        ],
        _ => return None,
    })
}

enum Flow {
    Normal,
    Return(Value),
    Break,
    Continue,
    Halt,
}

/// Runs one program on a [`Machine`].
pub struct Interpreter<'m, M: Machine> {
    machine: &'m mut M,
    globals: HashMap<String, Value>,
    frames: Vec<HashMap<String, Value>>,
    functions: HashMap<String, Rc<Function>>,
    depth: usize,
}

fn runtime<T>(line: usize, reason: impl Into<String>) -> Result<T, ScriptError> {
    Err(ScriptError::Runtime {
        line,
        reason: reason.into(),
    })
}

impl<'m, M: Machine> Interpreter<'m, M> {
    pub fn new(machine: &'m mut M) -> Self {
        Interpreter {
            machine,
            globals: HashMap::new(),
            frames: Vec::new(),
            functions: HashMap::new(),
            depth: 0,
        }
    }

    /// Run `program`: its top-level statements; a program that is only function definitions
    /// runs its first function (what the controller does with `def prog(): ... end`).
    pub fn run(&mut self, program: &Program) -> Result<(), ScriptError> {
        let only_defs = program.body.iter().all(|s| matches!(s, Stmt::Def(_)));
        self.frames.push(HashMap::new());
        let flow = self.block(&program.body)?;
        if matches!(flow, Flow::Halt) {
            return Ok(());
        }
        if only_defs && let Some(Stmt::Def(f)) = program.body.first() {
            let f = Rc::new(f.clone());
            return match self.invoke(&f, Vec::new(), 0) {
                Err(ScriptError::Halted) => Ok(()),
                r => r.map(|_| ()),
            };
        }
        Ok(())
    }

    fn block(&mut self, body: &[Stmt]) -> Result<Flow, ScriptError> {
        for s in body {
            match self.stmt(s)? {
                Flow::Normal => {}
                other => return Ok(other),
            }
        }
        Ok(Flow::Normal)
    }

    fn stmt(&mut self, s: &Stmt) -> Result<Flow, ScriptError> {
        self.machine.step()?;
        match s {
            Stmt::Assign {
                name,
                index,
                value,
                scope,
                line,
            } => {
                let v = self.eval(value)?;
                match index {
                    None => self.assign(name, v, *scope, *line)?,
                    Some(i) => {
                        let i = self.eval(i)?;
                        let Some(slot) = self.lookup_mut(name) else {
                            return runtime(*line, format!("variable '{name}' is not defined"));
                        };
                        let i = match i {
                            Value::Int(i) if i >= 0 => i as usize,
                            other => {
                                return runtime(*line, format!("bad index {}", other.display()));
                            }
                        };
                        match slot {
                            Value::List(items) if i < items.len() => {
                                let old = std::mem::replace(&mut items[i], v);
                                if slot.weight() > MAX_VALUE_BYTES {
                                    if let Value::List(items) = slot {
                                        items[i] = old;
                                    }
                                    return runtime(
                                        *line,
                                        format!(
                                            "{name} would be larger than {MAX_VALUE_BYTES} bytes"
                                        ),
                                    );
                                }
                            }
                            Value::Pose(p) if i < 6 => {
                                p[i] = v.as_f64().ok_or(ScriptError::Runtime {
                                    line: *line,
                                    reason: "pose elements are numbers".into(),
                                })?
                            }
                            _ => return runtime(*line, format!("index {i} out of range")),
                        }
                    }
                }
                Ok(Flow::Normal)
            }
            Stmt::Expr(e) => {
                self.eval(e)?;
                Ok(Flow::Normal)
            }
            Stmt::If {
                branches,
                otherwise,
            } => {
                for (cond, body) in branches {
                    if self.eval(cond)?.truthy(expr_line(cond))? {
                        return self.block(body);
                    }
                }
                self.block(otherwise)
            }
            Stmt::While { cond, body } => {
                while self.eval(cond)?.truthy(expr_line(cond))? {
                    match self.block(body)? {
                        Flow::Break => break,
                        Flow::Normal | Flow::Continue => {}
                        other => return Ok(other),
                    }
                    self.machine.step()?;
                }
                Ok(Flow::Normal)
            }
            Stmt::Def(f) => {
                self.functions.insert(f.name.clone(), Rc::new(f.clone()));
                Ok(Flow::Normal)
            }
            Stmt::Return(e) => Ok(Flow::Return(match e {
                Some(e) => self.eval(e)?,
                None => Value::None,
            })),
            Stmt::Halt => Ok(Flow::Halt),
            Stmt::Break => Ok(Flow::Break),
            Stmt::Continue => Ok(Flow::Continue),
        }
    }

    fn assign(
        &mut self,
        name: &str,
        v: Value,
        scope: Scope,
        line: usize,
    ) -> Result<(), ScriptError> {
        let exists = match scope {
            Scope::Global => self.globals.contains_key(name),
            Scope::Local => self.frames.last().is_some_and(|f| f.contains_key(name)),
            Scope::Auto => self.lookup(name).is_some(),
        };
        if !exists {
            self.new_variable(line)?;
        }
        match scope {
            Scope::Global => {
                self.globals.insert(name.to_owned(), v);
            }
            Scope::Local => {
                if let Some(f) = self.frames.last_mut() {
                    f.insert(name.to_owned(), v);
                }
            }
            Scope::Auto => {
                if let Some(slot) = self.frames.last_mut().and_then(|f| f.get_mut(name)) {
                    *slot = v;
                } else if let Some(slot) = self.globals.get_mut(name) {
                    *slot = v;
                } else if let Some(f) = self.frames.last_mut() {
                    f.insert(name.to_owned(), v);
                }
            }
        }
        Ok(())
    }

    /// Count one more variable, refused past [`MAX_VARIABLES`].
    fn new_variable(&mut self, line: usize) -> Result<(), ScriptError> {
        let held = self.globals.len() + self.frames.iter().map(HashMap::len).sum::<usize>();
        if held >= MAX_VARIABLES {
            return runtime(line, format!("more than {MAX_VARIABLES} variables"));
        }
        Ok(())
    }

    fn lookup_mut(&mut self, name: &str) -> Option<&mut Value> {
        if self.frames.last().is_some_and(|f| f.contains_key(name)) {
            return self.frames.last_mut().and_then(|f| f.get_mut(name));
        }
        self.globals.get_mut(name)
    }

    fn lookup(&self, name: &str) -> Option<&Value> {
        self.frames
            .last()
            .and_then(|f| f.get(name))
            .or_else(|| self.globals.get(name))
    }

    fn invoke(
        &mut self,
        f: &Rc<Function>,
        args: Vec<Value>,
        line: usize,
    ) -> Result<Value, ScriptError> {
        if args.len() > f.params.len() {
            return runtime(
                line,
                format!(
                    "{}() takes {} arguments, {} given",
                    f.name,
                    f.params.len(),
                    args.len()
                ),
            );
        }
        if self.depth >= MAX_CALL_DEPTH {
            return runtime(
                line,
                format!("functions call each other deeper than {MAX_CALL_DEPTH} levels"),
            );
        }
        let mut frame = HashMap::new();
        for (i, (p, default)) in f.params.iter().enumerate() {
            let v = match (args.get(i), default) {
                (Some(v), _) => v.clone(),
                (None, Some(d)) => self.eval(d)?,
                (None, None) => {
                    return runtime(line, format!("{}() misses argument '{p}'", f.name));
                }
            };
            frame.insert(p.clone(), v);
        }
        if !frame.is_empty() {
            self.new_variable(line)?;
        }
        self.frames.push(frame);
        self.depth += 1;
        let flow = self.block(&f.body);
        self.depth -= 1;
        self.frames.pop();
        match flow? {
            Flow::Return(v) => Ok(v),
            Flow::Halt => Err(ScriptError::Halted),
            _ => Ok(Value::None),
        }
    }

    fn eval(&mut self, e: &Expr) -> Result<Value, ScriptError> {
        Ok(match e {
            Expr::Int(i) => Value::Int(*i),
            Expr::Float(f) => Value::Float(*f),
            Expr::Bool(b) => Value::Bool(*b),
            Expr::Str(s) => Value::Str(s.clone()),
            Expr::Var(name) => match self.lookup(name) {
                Some(v) => v.clone(),
                None => return runtime(0, format!("variable '{name}' is not defined")),
            },
            Expr::List(items) => Value::List(
                items
                    .iter()
                    .map(|i| self.eval(i))
                    .collect::<Result<_, _>>()?,
            )
            .bounded(0)?,
            Expr::Pose(items) => {
                if items.len() != 6 {
                    return runtime(0, format!("a pose has 6 elements, not {}", items.len()));
                }
                let mut p = [0.0; 6];
                for (o, i) in p.iter_mut().zip(items) {
                    *o = self.eval(i)?.as_f64().ok_or(ScriptError::Runtime {
                        line: 0,
                        reason: "pose elements are numbers".into(),
                    })?;
                }
                Value::Pose(p)
            }
            Expr::Index(base, index) => {
                let b = self.eval(base)?;
                let i = self.eval(index)?;
                let Value::Int(i) = i else {
                    return runtime(0, format!("index must be an int, not {}", i.type_name()));
                };
                let i = usize::try_from(i).map_err(|_| ScriptError::Runtime {
                    line: 0,
                    reason: format!("negative index {i}"),
                })?;
                match b {
                    Value::List(items) => items.get(i).cloned().ok_or(ScriptError::Runtime {
                        line: 0,
                        reason: format!("index {i} out of range"),
                    })?,
                    Value::Pose(p) => Value::Float(*p.get(i).ok_or(ScriptError::Runtime {
                        line: 0,
                        reason: format!("index {i} out of range"),
                    })?),
                    other => return runtime(0, format!("cannot index a {}", other.type_name())),
                }
            }
            Expr::Unary(op, x) => {
                let v = self.eval(x)?;
                match (*op, v) {
                    ("-", Value::Int(i)) => Value::Int(i.checked_neg().ok_or_else(overflow)?),
                    ("-", Value::Float(f)) => Value::Float(-f),
                    ("-", Value::List(items)) => Value::List(
                        items
                            .into_iter()
                            .map(|v| match v {
                                Value::Int(i) => {
                                    i.checked_neg().map(Value::Int).ok_or_else(overflow)
                                }
                                Value::Float(f) => Ok(Value::Float(-f)),
                                o => runtime(0, format!("cannot negate a {}", o.type_name())),
                            })
                            .collect::<Result<_, _>>()?,
                    ),
                    ("not", v) => Value::Bool(!v.truthy(0)?),
                    (_, v) => return runtime(0, format!("cannot negate a {}", v.type_name())),
                }
            }
            Expr::Binary(op, l, r) => {
                if *op == "and" {
                    let lv = self.eval(l)?.truthy(0)?;
                    return Ok(Value::Bool(lv && self.eval(r)?.truthy(0)?));
                }
                if *op == "or" {
                    let lv = self.eval(l)?.truthy(0)?;
                    return Ok(Value::Bool(lv || self.eval(r)?.truthy(0)?));
                }
                let (a, b) = (self.eval(l)?, self.eval(r)?);
                binary(op, a, b)?
            }
            Expr::Call {
                name,
                args,
                kwargs,
                line,
            } => {
                let mut values: Vec<Value> = args
                    .iter()
                    .map(|a| self.eval(a))
                    .collect::<Result<_, _>>()?;
                if let Some(f) = self.functions.get(name).cloned() {
                    if !kwargs.is_empty() {
                        let mut full: Vec<Option<Value>> = values.into_iter().map(Some).collect();
                        full.resize(f.params.len(), None);
                        for (k, e) in kwargs {
                            let Some(i) = f.params.iter().position(|(p, _)| p == k) else {
                                return runtime(*line, format!("{name}() has no parameter '{k}'"));
                            };
                            full[i] = Some(self.eval(e)?);
                        }
                        // Fill gaps with defaults by truncating at the first missing one.
                        values = Vec::new();
                        for (i, v) in full.into_iter().enumerate() {
                            match v {
                                Some(v) => values.push(v),
                                None => match &f.params[i].1 {
                                    Some(d) => values.push(self.eval(d)?),
                                    None => {
                                        return runtime(
                                            *line,
                                            format!("{name}() misses argument '{}'", f.params[i].0),
                                        );
                                    }
                                },
                            }
                        }
                    }
                    return self.invoke(&f, values, *line);
                }
                if let Some(sig) = signature(name) {
                    let mut full: Vec<Option<Value>> = values.into_iter().map(Some).collect();
                    if full.len() > sig.len() {
                        return runtime(
                            *line,
                            format!("{name}() takes at most {} arguments", sig.len()),
                        );
                    }
                    full.resize(sig.len(), None);
                    for (k, e) in kwargs {
                        let Some(i) = sig.iter().position(|(p, _)| p == k) else {
                            return runtime(*line, format!("{name}() has no parameter '{k}'"));
                        };
                        full[i] = Some(self.eval(e)?);
                    }
                    values = Vec::with_capacity(sig.len());
                    for (v, (p, d)) in full.into_iter().zip(sig) {
                        match (v, d) {
                            (Some(v), _) => values.push(v),
                            (None, Some(d)) => values.push(Value::Float(*d)),
                            (None, None) if name == "rtde_set_watchdog" && *p == "action" => {
                                values.push(Value::Str("pause".into()))
                            }
                            (None, None) => {
                                return runtime(*line, format!("{name}() misses argument '{p}'"));
                            }
                        }
                    }
                } else if !kwargs.is_empty() {
                    return runtime(*line, format!("{name}() takes no keyword arguments here"));
                }
                match self.machine.call(name, &values, *line) {
                    Some(r) => r?,
                    None => return runtime(*line, format!("unknown function '{name}'")),
                }
            }
        })
    }
}

fn expr_line(e: &Expr) -> usize {
    match e {
        Expr::Call { line, .. } => *line,
        _ => 0,
    }
}

/// The largest string or list a program may build (bytes, [`Value::weight`]): `s = s + s` or
/// `a[0] = a` in a loop must end in an error, not in the fake's memory running out.
pub const MAX_VALUE_BYTES: usize = 65_536;

/// The most variables a program may hold at once (globals and every frame's locals); with
/// [`MAX_VALUE_BYTES`] this bounds a program's memory.
pub const MAX_VARIABLES: usize = 4096;

/// The deepest a program's functions may call each other (with [`crate::urscript::parser::MAX_NESTING`]
/// this bounds the interpreter's stack; the fake runs programs on a thread sized for both).
pub const MAX_CALL_DEPTH: usize = 64;

fn overflow() -> ScriptError {
    ScriptError::Runtime {
        line: 0,
        reason: "integer overflow".into(),
    }
}

fn binary(op: &str, a: Value, b: Value) -> Result<Value, ScriptError> {
    use Value::*;
    let num = |v: &Value| v.as_f64();
    Ok(match (op, &a, &b) {
        ("+", Str(x), y) => {
            let more = y.weight();
            if x.len() + more > MAX_VALUE_BYTES {
                return runtime(
                    0,
                    format!(
                        "a string of about {} bytes is larger than {MAX_VALUE_BYTES}",
                        x.len() + more
                    ),
                );
            }
            Str(format!("{x}{}", y.display()))
        }
        ("+", Pose(x), Pose(y)) => Pose(std::array::from_fn(|i| x[i] + y[i])),
        ("-", Pose(x), Pose(y)) => Pose(std::array::from_fn(|i| x[i] - y[i])),
        ("+" | "-", List(x), List(y)) if x.len() == y.len() => List(
            x.iter()
                .zip(y)
                .map(|(p, q)| binary(op, p.clone(), q.clone()))
                .collect::<Result<_, _>>()?,
        ),
        ("*" | "/", List(x), s) if num(s).is_some() => List(
            x.iter()
                .map(|p| binary(op, p.clone(), s.clone()))
                .collect::<Result<_, _>>()?,
        ),
        (_, Int(x), Int(y)) => match op {
            "+" => Int(x.checked_add(*y).ok_or_else(overflow)?),
            "-" => Int(x.checked_sub(*y).ok_or_else(overflow)?),
            "*" => Int(x.checked_mul(*y).ok_or_else(overflow)?),
            // URScript: int / int is a float division.
            "/" if *y == 0 => return runtime(0, "division by zero"),
            "/" => Float(*x as f64 / *y as f64),
            "%" if *y == 0 => return runtime(0, "division by zero"),
            "%" => Int(x.checked_rem_euclid(*y).ok_or_else(overflow)?),
            "==" => Bool(x == y),
            "!=" => Bool(x != y),
            "<" => Bool(x < y),
            ">" => Bool(x > y),
            "<=" => Bool(x <= y),
            ">=" => Bool(x >= y),
            _ => return runtime(0, format!("unknown operator {op}")),
        },
        ("==", Bool(x), Bool(y)) => Bool(x == y),
        ("!=", Bool(x), Bool(y)) => Bool(x != y),
        ("==", Str(x), Str(y)) => Bool(x == y),
        ("!=", Str(x), Str(y)) => Bool(x != y),
        _ => match (num(&a), num(&b)) {
            (Some(x), Some(y)) => match op {
                "+" => Float(x + y),
                "-" => Float(x - y),
                "*" => Float(x * y),
                "/" if y == 0.0 => return runtime(0, "division by zero"),
                "/" => Float(x / y),
                "%" => Float(x.rem_euclid(y)),
                "==" => Bool(x == y),
                "!=" => Bool(x != y),
                "<" => Bool(x < y),
                ">" => Bool(x > y),
                "<=" => Bool(x <= y),
                ">=" => Bool(x >= y),
                _ => return runtime(0, format!("unknown operator {op}")),
            },
            _ => {
                return runtime(
                    0,
                    format!(
                        "cannot apply {op} to {} and {}",
                        a.type_name(),
                        b.type_name()
                    ),
                );
            }
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::urscript::parser::parse;

    /// A machine with registers and a clock, recording calls.
    #[derive(Default)]
    struct Recorder {
        calls: Vec<(String, Vec<Value>)>,
        regs: HashMap<i64, i64>,
        steps: usize,
    }

    impl Machine for Recorder {
        fn step(&mut self) -> Result<(), ScriptError> {
            self.steps += 1;
            if self.steps > 10_000 {
                return Err(ScriptError::Stopped("too many steps".into()));
            }
            Ok(())
        }
        fn call(
            &mut self,
            name: &str,
            args: &[Value],
            _line: usize,
        ) -> Option<Result<Value, ScriptError>> {
            self.calls.push((name.to_owned(), args.to_vec()));
            Some(Ok(match name {
                "read_input_integer_register" => {
                    let Value::Int(i) = args[0] else { return None };
                    Value::Int(*self.regs.get(&i).unwrap_or(&0))
                }
                "write_output_integer_register" => {
                    let (Value::Int(i), Value::Int(v)) = (&args[0], &args[1]) else {
                        return None;
                    };
                    self.regs.insert(100 + i, *v);
                    Value::None
                }
                "movej" | "sync" | "textmsg" => Value::None,
                _ => return None,
            }))
        }
    }

    #[test]
    fn runs_loops_functions_and_keyword_builtins() {
        let src = "def prog():\n  global n = 0\n  def twice(x, k=2):\n    return x * k\n  end\n  while n < 3:\n    n = n + 1\n  end\n  write_output_integer_register(1, twice(n))\n  movej([0, -1.57, 0, 0, 0, 0], v=0.5)\n  if n == 3 and not False:\n    textmsg(\"n=\", n)\n  elif n > 3:\n    halt\n  else:\n    sync()\n  end\nend\n";
        let program = parse(src).unwrap();
        let mut m = Recorder::default();
        Interpreter::new(&mut m).run(&program).unwrap();
        assert_eq!(m.regs.get(&101), Some(&6));
        let movej = m.calls.iter().find(|(n, _)| n == "movej").unwrap();
        // q, a (default 1.4), v (keyword), t, r.
        assert_eq!(movej.1[1], Value::Float(1.4));
        assert_eq!(movej.1[2], Value::Float(0.5));
        assert!(
            m.calls
                .iter()
                .any(|(n, a)| n == "textmsg" && a[1] == Value::Int(3))
        );
    }

    #[test]
    fn runtime_errors_and_stops_surface() {
        let program = parse("def p():\n  x = y + 1\nend\n").unwrap();
        let err = Interpreter::new(&mut Recorder::default())
            .run(&program)
            .unwrap_err();
        assert!(err.to_string().contains("'y' is not defined"), "{err}");
        let program = parse("def p():\n  nosuch(1)\nend\n").unwrap();
        let err = Interpreter::new(&mut Recorder::default())
            .run(&program)
            .unwrap_err();
        assert!(
            err.to_string().contains("unknown function 'nosuch'"),
            "{err}"
        );
        // An endless loop without a physical instruction is stopped by the machine.
        let program = parse("def p():\n  while True:\n    x = 1\n  end\nend\n").unwrap();
        let err = Interpreter::new(&mut Recorder::default())
            .run(&program)
            .unwrap_err();
        assert!(matches!(err, ScriptError::Stopped(_)));
        // halt ends the program normally: nothing after it runs.
        let program = parse("def p():\n  halt\n  nosuch()\nend\n").unwrap();
        assert!(
            Interpreter::new(&mut Recorder::default())
                .run(&program)
                .is_ok()
        );
    }
}
