//! Binding a parsed script to blackboard entries, and evaluating it with BT.CPP 4's rules:
//! arithmetic on numbers gives doubles, comparisons give 1.0/0.0, strings compare with
//! strings, a string compared with a number is read as a number (or an enum), and the first
//! `:=` into a new entry sets its type.

use std::collections::HashMap;
use std::sync::Arc;

use super::ast::{AssignOp, BinOp, CmpOp, Expr, Script, UnOp};
use crate::blackboard::{Blackboard, EntryId};
use crate::value::{Value, parse_f64};

/// Scripting enums registered by the host: name -> integer value.
pub type Enums = HashMap<String, i64>;

#[derive(Clone, Debug)]
enum CExpr {
    Lit(Value),
    Var(EntryId, Arc<str>),
    Unary(UnOp, Box<CExpr>),
    Binary(BinOp, Box<CExpr>, Box<CExpr>),
    Compare(Vec<CmpOp>, Vec<CExpr>),
    If(Box<CExpr>, Box<CExpr>, Box<CExpr>),
    Assign(AssignOp, EntryId, Arc<str>, Box<CExpr>),
}

/// A script whose names are bound to blackboard entries (or enum constants).
#[derive(Clone, Debug)]
pub struct CompiledScript {
    source: Arc<str>,
    exprs: Vec<CExpr>,
    /// Enum names, for strings read as numbers (`'BLUE' == BLUE`).
    enums: Arc<Enums>,
}

type R = Result<Option<Value>, String>;

impl CompiledScript {
    /// Bind every name: enums first (as BT.CPP does), then blackboard keys through `resolve`.
    pub fn compile(
        script: &Script,
        enums: &Enums,
        resolve: &mut dyn FnMut(&str) -> EntryId,
    ) -> Self {
        fn go(e: &Expr, enums: &Enums, resolve: &mut dyn FnMut(&str) -> EntryId) -> CExpr {
            let mut b = |x: &Expr| Box::new(go(x, enums, resolve));
            match e {
                Expr::Literal(v) => CExpr::Lit(v.clone()),
                Expr::Name(n) => match enums.get(n) {
                    Some(v) => CExpr::Lit(Value::Double(*v as f64)),
                    None => CExpr::Var(resolve(n), Arc::from(n.as_str())),
                },
                Expr::Unary(op, a) => CExpr::Unary(*op, b(a)),
                Expr::Binary(op, l, r) => {
                    let l = b(l);
                    CExpr::Binary(*op, l, b(r))
                }
                Expr::Compare(ops, xs) => CExpr::Compare(
                    ops.clone(),
                    xs.iter().map(|x| go(x, enums, resolve)).collect(),
                ),
                Expr::If(c, t, f) => {
                    let c = b(c);
                    let t = b(t);
                    CExpr::If(c, t, b(f))
                }
                Expr::Assign(op, n, rhs) => {
                    let rhs = b(rhs);
                    CExpr::Assign(*op, resolve(n), Arc::from(n.as_str()), rhs)
                }
            }
        }
        CompiledScript {
            enums: Arc::new(enums.clone()),
            source: Arc::from(script.source.as_str()),
            exprs: script.exprs.iter().map(|e| go(e, enums, resolve)).collect(),
        }
    }

    pub fn source(&self) -> &str {
        &self.source
    }

    /// Run the script; its value is the last expression's (`None`: an empty entry).
    pub fn eval(&self, bb: &mut Blackboard) -> R {
        let mut last = None;
        for e in &self.exprs {
            last =
                eval(e, bb, &self.enums).map_err(|m| format!("script \"{}\": {m}", self.source))?;
        }
        Ok(last)
    }

    /// Run the script and read its value as a boolean (conditions).
    pub fn eval_bool(&self, bb: &mut Blackboard) -> Result<bool, String> {
        let v = self.eval(bb)?;
        eval_truthy(&v).map_err(|m| format!("script \"{}\": {m}", self.source))
    }
}

/// BT.CPP's `Any::cast<bool>`: an integer must be 0 or 1, a double is true when not zero
/// (negative doubles are refused), a string must spell a boolean.
pub fn eval_truthy(v: &Option<Value>) -> Result<bool, String> {
    match v {
        None => Err("the result is not initialized".into()),
        Some(v) => cast_bool(v),
    }
}

fn cast_bool(v: &Value) -> Result<bool, String> {
    match v {
        Value::Bool(b) => Ok(*b),
        Value::Int(0) => Ok(false),
        Value::Int(1) => Ok(true),
        Value::Int(i) => Err(format!("the integer {i} can't be cast to bool")),
        Value::Double(d) if *d < 0.0 => Err(format!("the number {d} can't be cast to bool")),
        Value::Double(d) => Ok(*d != 0.0),
        Value::Str(s) => Err(format!("the string '{s}' can't be cast to bool")),
        other => Err(format!("a {} can't be cast to bool", other.type_name())),
    }
}

fn not_init(side: &str, op: &str) -> String {
    format!("the {side} operand of the operator [{op}] is not initialized")
}

fn num(b: bool) -> Value {
    Value::Double(if b { 1.0 } else { 0.0 })
}

/// A string read as a number: `true`/`false`, an enum, or a numeric literal.
fn string_to_double(s: &str, en: &Enums) -> Result<f64, String> {
    match s {
        "true" => Ok(1.0),
        "false" => Ok(0.0),
        _ => match en.get(s) {
            Some(v) => Ok(*v as f64),
            None => parse_f64(s),
        },
    }
}

/// A number as a double; an integer a double cannot hold exactly is refused (BT.CPP).
fn num_of(v: &Value) -> Result<f64, String> {
    match v {
        // Every integer up to 2^53 is exact as a double: the common case needs no check.
        Value::Int(i) if i.unsigned_abs() <= 1 << 53 => Ok(*i as f64),
        Value::Int(i) => {
            let d = *i as f64;
            if d as i128 != i128::from(*i) {
                return Err(format!(
                    "the integer {i} can't be converted to a double without losing precision"
                ));
            }
            Ok(d)
        }
        other => other
            .as_f64()
            .ok_or_else(|| format!("a {} is not a number", other.type_name())),
    }
}

fn to_i64(v: f64) -> Result<i64, String> {
    if v.fract() != 0.0 || !v.is_finite() || v.abs() > 9.2e18 {
        Err("binary operators are not allowed if one of the operands is not an integer".into())
    } else {
        Ok(v as i64)
    }
}

/// The longest string a script may build (bytes): doubling a string in a loop ends in a
/// FAILURE naming the limit, not in the host's memory running out.
pub const MAX_STRING_BYTES: usize = 1 << 20;

fn bounded(s: String) -> Result<Value, String> {
    if s.len() > MAX_STRING_BYTES {
        return Err(format!(
            "a string of {} bytes is longer than the {MAX_STRING_BYTES} a script may build",
            s.len()
        ));
    }
    Ok(Value::str(&s))
}

fn eval(e: &CExpr, bb: &mut Blackboard, en: &Enums) -> R {
    match e {
        CExpr::Lit(v) => Ok(Some(v.clone())),
        CExpr::Var(id, name) => {
            let entry = bb.entry(*id);
            if !entry.exists {
                return Err(format!("variable not found: {name}"));
            }
            Ok(entry.value.clone())
        }
        CExpr::Unary(op, a) => {
            let v = eval(a, bb, en)?;
            match v {
                Some(v) if v.is_number() => {
                    let d = num_of(&v)?;
                    Ok(Some(match op {
                        UnOp::Negate => Value::Double(-d),
                        UnOp::Complement => {
                            if d > i64::MAX as f64 || d < i64::MIN as f64 {
                                return Err("number out of range for bitwise operation".into());
                            }
                            Value::Double(!(d as i64) as f64)
                        }
                        UnOp::Not => num(d == 0.0),
                    }))
                }
                Some(Value::Str(_)) => Err("invalid operator for std::string".into()),
                _ => Err("unary operator on an uninitialized or non-numeric value".into()),
            }
        }
        CExpr::Binary(op, l, r) => {
            let lv = eval(l, bb, en)?.ok_or_else(|| not_init("left", op.as_str()))?;
            let rv = eval(r, bb, en)?.ok_or_else(|| not_init("right", op.as_str()))?;
            binary(*op, &lv, &rv).map(Some)
        }
        CExpr::Compare(ops, xs) => {
            let mut lhs = eval(&xs[0], bb, en)?;
            for (i, op) in ops.iter().enumerate() {
                let rhs = eval(&xs[i + 1], bb, en)?;
                let l = lhs.as_ref().ok_or_else(|| not_init("left", op.as_str()))?;
                let r = rhs.as_ref().ok_or_else(|| not_init("right", op.as_str()))?;
                if !compare(*op, l, r, en)? {
                    return Ok(Some(num(false)));
                }
                lhs = rhs;
            }
            Ok(Some(num(true)))
        }
        CExpr::If(c, t, f) => {
            let cv = eval(c, bb, en)?;
            let valid = match &cv {
                // BT.CPP reads a string condition as a number.
                Some(Value::Str(s)) => parse_f64(s)? != 0.0,
                Some(v) => {
                    v.as_f64()
                        .ok_or_else(|| format!("a {} is not a condition", v.type_name()))?
                        != 0.0
                }
                None => return Err("the condition is not initialized".into()),
            };
            if valid {
                eval(t, bb, en)
            } else {
                eval(f, bb, en)
            }
        }
        CExpr::Assign(op, id, name, rhs) => assign(*op, *id, name, rhs, bb, en),
    }
}

fn binary(op: BinOp, lv: &Value, rv: &Value) -> Result<Value, String> {
    if lv.is_number() && rv.is_number() {
        let (a, b) = (num_of(lv)?, num_of(rv)?);
        return Ok(match op {
            BinOp::Plus => Value::Double(a + b),
            BinOp::Minus => Value::Double(a - b),
            BinOp::Times => Value::Double(a * b),
            BinOp::Div => Value::Double(a / b),
            BinOp::BitAnd => Value::Double((to_i64(a)? & to_i64(b)?) as f64),
            BinOp::BitOr => Value::Double((to_i64(a)? | to_i64(b)?) as f64),
            BinOp::BitXor => Value::Double((to_i64(a)? ^ to_i64(b)?) as f64),
            BinOp::And | BinOp::Or => {
                let (x, y) = (cast_bool(lv)?, cast_bool(rv)?);
                num(if op == BinOp::And { x && y } else { x || y })
            }
            BinOp::Concat => {
                return Err("operation [..] not permitted between two numbers".into());
            }
        });
    }
    match (op, lv, rv) {
        (BinOp::Plus, Value::Str(a), Value::Str(b)) => bounded(format!("{a}{b}")),
        (BinOp::Concat, l, r)
            if (l.is_string() || l.is_number()) && (r.is_string() || r.is_number()) =>
        {
            bounded(l.to_text() + &r.to_text())
        }
        _ => Err(format!(
            "operation [{}] not permitted between {} and {}",
            op.as_str(),
            lv.type_name(),
            rv.type_name()
        )),
    }
}

fn compare(op: CmpOp, l: &Value, r: &Value, en: &Enums) -> Result<bool, String> {
    fn ord<T: PartialOrd>(op: CmpOp, a: T, b: T, eq: bool) -> bool {
        match op {
            CmpOp::Eq => eq,
            CmpOp::Ne => !eq,
            CmpOp::Lt => a < b,
            CmpOp::Gt => a > b,
            CmpOp::Le => a <= b,
            CmpOp::Ge => a >= b,
        }
    }
    const EPS: f64 = f32::EPSILON as f64;
    let numbers = |a: f64, b: f64| ord(op, a, b, (a - b).abs() <= EPS);
    match (l, r) {
        (Value::Str(a), Value::Str(b)) => Ok(ord(op, &**a, &**b, a == b)),
        (Value::Str(a), b) if b.is_number() => Ok(numbers(string_to_double(a, en)?, num_of(b)?)),
        (a, Value::Str(b)) if a.is_number() => Ok(numbers(num_of(a)?, string_to_double(b, en)?)),
        (a, b) if a.is_number() && b.is_number() => Ok(numbers(num_of(a)?, num_of(b)?)),
        (a, b) => Err(format!(
            "can't mix different types in comparison: left operand [{}], right operand [{}]",
            a.type_name(),
            b.type_name()
        )),
    }
}

fn assign(
    op: AssignOp,
    id: EntryId,
    name: &str,
    rhs: &CExpr,
    bb: &mut Blackboard,
    en: &Enums,
) -> R {
    if !bb.entry(id).exists {
        if op == AssignOp::Create {
            bb.entry_mut(id).exists = true;
        } else {
            return Err(format!(
                "the blackboard entry [{name}] doesn't exist yet; use [:=] to create it"
            ));
        }
    }
    let value = eval(rhs, bb, en)?.ok_or_else(|| not_init("right", op.as_str()))?;
    let entry = bb.entry(id);
    let ty = entry.ty;
    let dst = entry.value.clone();
    let result = match op {
        AssignOp::Create | AssignOp::Existing => match (&dst, &value) {
            (None, _) if ty.is_none_or(|t| !t.strongly_typed) => value,
            (dst, Value::Str(s)) if !dst.as_ref().is_some_and(Value::is_string) => {
                if let Some(t) = ty.filter(|t| t.strongly_typed) {
                    t.parse(s).map_err(|e| {
                        format!("can't assign to entry [{name}] of type {}: {e}", t.name)
                    })?
                } else if dst.as_ref().is_some_and(Value::is_number) {
                    Value::Double(string_to_double(s, en)?)
                } else {
                    value
                }
            }
            (None, _) => convert_into_type(name, ty, value)?,
            (Some(d), v) => copy_into(name, d, v)?,
        },
        _ => {
            let d = dst.ok_or_else(|| not_init("left", op.as_str()))?;
            let tmp = if value.is_number() {
                let a = d.as_f64().ok_or_else(|| {
                    "this assignment operator can't be used with a non-numeric type".to_string()
                })?;
                let b = value.as_f64().unwrap_or(0.0);
                Value::Double(match op {
                    AssignOp::Plus => a + b,
                    AssignOp::Minus => a - b,
                    AssignOp::Times => a * b,
                    _ => a / b,
                })
            } else if let (AssignOp::Plus, Value::Str(b)) = (op, &value) {
                Value::str(&(d.to_text() + b))
            } else {
                return Err("operator not supported for strings".into());
            };
            copy_into(name, &d, &tmp)?
        }
    };
    bb.set(id, result.clone());
    Ok(Some(result))
}

/// A first value written into an empty entry that a typed port declared.
fn convert_into_type(
    name: &str,
    ty: Option<crate::value::PortType>,
    v: Value,
) -> Result<Value, String> {
    let Some(t) = ty else { return Ok(v) };
    match t.name {
        "double" | "float" => v.as_f64().map(Value::Double),
        "int" | "unsigned int" | "long" | "unsigned long" | "size_t" => v
            .as_f64()
            .filter(|d| d.fract() == 0.0)
            .map(|d| Value::Int(d as i64)),
        "bool" => v.as_f64().map(|d| Value::Bool(d != 0.0)),
        _ => Some(v.clone()),
    }
    .ok_or_else(|| {
        format!(
            "can't assign a {} to entry [{name}] of type {}",
            v.type_name(),
            t.name
        )
    })
}

/// BT.CPP's `Any::copyInto`: keep the destination's type, converting numbers when exact.
fn copy_into(name: &str, dst: &Value, v: &Value) -> Result<Value, String> {
    let fail = || {
        format!(
            "error assigning a value to entry [{name}] with type [{}]: the right operand has type [{}] and can't be converted",
            dst.type_name(),
            v.type_name()
        )
    };
    Ok(match (dst, v) {
        (Value::Str(_), Value::Str(_)) => v.clone(),
        (Value::Int(_), x) if x.is_number() => {
            let d = x.as_f64().unwrap_or(0.0);
            if d.fract() != 0.0 {
                return Err(fail());
            }
            Value::Int(d as i64)
        }
        (Value::Double(_), x) if x.is_number() => Value::Double(x.as_f64().unwrap_or(0.0)),
        (Value::Bool(_), Value::Bool(b)) => Value::Bool(*b),
        (Value::Bool(_), x) if x.is_number() => {
            // BT.CPP stores booleans as integers; arithmetic on them gives numbers.
            let d = x.as_f64().unwrap_or(0.0);
            if d == 0.0 || d == 1.0 {
                Value::Bool(d != 0.0)
            } else {
                Value::Double(d)
            }
        }
        (Value::Queue(_), Value::Queue(_)) => v.clone(),
        (Value::Custom(a), Value::Custom(b)) if a.type_name() == b.type_name() => v.clone(),
        _ => return Err(fail()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::blackboard::ScopeId;
    use crate::script::parse;

    fn run(bb: &mut Blackboard, src: &str) -> Result<Option<Value>, String> {
        let enums: Enums = [("RED".to_string(), 1), ("BLUE".to_string(), 2)].into();
        let script = parse(src).unwrap();
        let c = CompiledScript::compile(&script, &enums, &mut |k| bb.resolve(ScopeId::ROOT, k));
        c.eval(bb)
    }

    fn get(bb: &Blackboard, k: &str) -> serde_json::Value {
        bb.get_root(k).map(Value::to_json).unwrap_or_default()
    }

    #[test]
    fn arithmetic_and_assignment_follow_bt_cpp() {
        let mut bb = Blackboard::new();
        run(&mut bb, "a := 1; b := a + 2 * 3; c := 7 / 2; a += 4").unwrap();
        assert_eq!(get(&bb, "a"), serde_json::json!(5)); // stays an integer
        assert_eq!(get(&bb, "b"), serde_json::json!(7.0));
        assert_eq!(get(&bb, "c"), serde_json::json!(3.5));
        assert!(
            run(&mut bb, "a += 0.5")
                .unwrap_err()
                .contains("can't be converted")
        );
        assert!(
            run(&mut bb, "zz = 1")
                .unwrap_err()
                .contains("doesn't exist")
        );
        assert!(
            run(&mut bb, "q := nope + 1")
                .unwrap_err()
                .contains("variable not found")
        );
    }

    #[test]
    fn strings_comparisons_and_enums() {
        let mut bb = Blackboard::new();
        run(&mut bb, "s := 'n=' .. 3; t := 'a' + 'b'; color := BLUE").unwrap();
        assert_eq!(get(&bb, "s"), serde_json::json!("n=3"));
        assert_eq!(get(&bb, "t"), serde_json::json!("ab"));
        let v = run(&mut bb, "(color == BLUE) && (1 < 2) && ('abc' < 'abd')").unwrap();
        assert_eq!(v.unwrap().as_f64(), Some(1.0));
        let v = run(&mut bb, "'2' == 2").unwrap();
        assert_eq!(v.unwrap().as_f64(), Some(1.0));
        assert!(run(&mut bb, "'x' == 2").is_err());
        let v = run(&mut bb, "color == 2 ? 'yes' : 'no'").unwrap();
        assert_eq!(v.unwrap().to_json(), serde_json::json!("yes"));
        assert_eq!(run(&mut bb, "!true").unwrap().unwrap().as_f64(), Some(0.0));
        assert_eq!(
            run(&mut bb, "5 & 3 | 8").unwrap().unwrap().as_f64(),
            Some(9.0)
        );
    }
}
