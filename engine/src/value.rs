//! Typed blackboard values and the conversions between them (BT.CPP's `Any` and
//! `convertFromString`).
//!
//! Numbers, booleans and strings are stored inline; any other Rust type a node declares as a
//! port type is stored behind an `Arc` (no JSON round trip per access) and serialised to JSON
//! only for traces and reports.

use std::any::{Any, TypeId};
use std::collections::VecDeque;
use std::fmt;
use std::marker::PhantomData;
use std::sync::{Arc, Mutex};

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::status::NodeStatus;

/// One value on the blackboard (or a converted port literal).
#[derive(Clone)]
pub enum Value {
    Bool(bool),
    Int(i64),
    Double(f64),
    Str(Arc<str>),
    /// A queue shared by reference, as BT.CPP's `std::shared_ptr<std::deque<T>>`: the Loop
    /// nodes pop from the very queue that is on the blackboard.
    Queue(SharedQueue),
    /// Any other registered port type.
    Custom(CustomValue),
}

/// The shared queue behind [`Value::Queue`].
pub type SharedQueue = Arc<Mutex<VecDeque<Value>>>;

/// A value of a user type, type-erased. Cloning clones the `Arc`, not the value.
#[derive(Clone)]
pub struct CustomValue {
    type_name: &'static str,
    data: Arc<dyn Any + Send + Sync>,
    to_json: fn(&(dyn Any + Send + Sync)) -> serde_json::Value,
}

impl CustomValue {
    /// Wrap a value of a registered custom type.
    pub fn new<T: CustomPortType>(value: T) -> Self {
        Self::from_arc(Arc::new(value))
    }

    /// Wrap an already shared value.
    pub fn from_arc<T: CustomPortType>(value: Arc<T>) -> Self {
        CustomValue {
            type_name: T::TYPE_NAME,
            data: value,
            to_json: custom_to_json::<T>,
        }
    }

    pub fn type_name(&self) -> &'static str {
        self.type_name
    }

    /// The value as `T`, if it is one.
    pub fn downcast<T: 'static + Send + Sync>(&self) -> Option<Arc<T>> {
        self.data.clone().downcast::<T>().ok()
    }

    pub fn to_json(&self) -> serde_json::Value {
        (self.to_json)(&*self.data)
    }
}

fn custom_to_json<T: CustomPortType>(v: &(dyn Any + Send + Sync)) -> serde_json::Value {
    match v.downcast_ref::<T>() {
        Some(t) => serde_json::to_value(t)
            .unwrap_or_else(|e| serde_json::Value::String(format!("<unserialisable: {e}>"))),
        None => serde_json::Value::Null,
    }
}

impl Value {
    /// Name of the stored type as it appears in messages.
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Bool(_) => "bool",
            Value::Int(_) => "int",
            Value::Double(_) => "double",
            Value::Str(_) => "std::string",
            Value::Queue(_) => "queue",
            Value::Custom(c) => c.type_name,
        }
    }

    pub fn is_number(&self) -> bool {
        matches!(self, Value::Bool(_) | Value::Int(_) | Value::Double(_))
    }

    pub fn is_string(&self) -> bool {
        matches!(self, Value::Str(_))
    }

    /// Numeric view (booleans are 0/1, as in BT.CPP's scripting).
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Bool(b) => Some(f64::from(u8::from(*b))),
            Value::Int(i) => Some(*i as f64),
            Value::Double(d) => Some(*d),
            _ => None,
        }
    }

    pub fn as_str(&self) -> Option<&str> {
        match self {
            Value::Str(s) => Some(s),
            _ => None,
        }
    }

    /// A string value.
    pub fn str(s: &str) -> Value {
        Value::Str(Arc::from(s))
    }

    /// JSON for traces, reports and `hoist tick`.
    pub fn to_json(&self) -> serde_json::Value {
        match self {
            Value::Bool(b) => serde_json::Value::Bool(*b),
            Value::Int(i) => serde_json::Value::from(*i),
            Value::Double(d) => serde_json::Number::from_f64(*d)
                .map(serde_json::Value::Number)
                .unwrap_or_else(|| serde_json::Value::String(d.to_string())),
            Value::Str(s) => serde_json::Value::String(s.to_string()),
            Value::Queue(q) => {
                let q = q.lock().unwrap_or_else(|e| e.into_inner());
                serde_json::Value::Array(q.iter().map(Value::to_json).collect())
            }
            Value::Custom(c) => c.to_json(),
        }
    }

    /// The value as text, as BT.CPP's `Any::cast<std::string>` gives it.
    pub fn to_text(&self) -> String {
        match self {
            Value::Bool(b) => if *b { "1" } else { "0" }.to_string(),
            Value::Int(i) => i.to_string(),
            // std::to_string, as BT.CPP's `Any::cast<std::string>`.
            Value::Double(d) => format!("{d:.6}"),
            Value::Str(s) => s.to_string(),
            other => other.to_json().to_string(),
        }
    }

    /// Same type and (numerically) same value.
    pub fn same_as(&self, other: &Value) -> bool {
        match (self, other) {
            (Value::Str(a), Value::Str(b)) => a == b,
            (a, b) if a.is_number() && b.is_number() => a.as_f64() == b.as_f64(),
            (a, b) => a.to_json() == b.to_json(),
        }
    }
}

impl fmt::Debug for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}({})", self.type_name(), self.to_json())
    }
}

impl PartialEq for Value {
    fn eq(&self, other: &Value) -> bool {
        self.same_as(other)
    }
}

/// A Rust type that can be a port's type: converted from XML literals, stored on the blackboard
/// and read back with `get_input::<T>`.
///
/// Implemented for the numbers, `bool`, `String`, [`NodeStatus`], [`Value`] (an untyped port,
/// BT.CPP's `AnyTypeAllowed`) and the Loop queues; for your own types implement
/// [`CustomPortType`] instead, which gives this trait for free.
pub trait PortValue: Sized + Clone + Send + Sync + 'static {
    /// Type name as written in TreeNodesModel (`"double"`, `"std::string"`, ...).
    fn type_name() -> &'static str;
    /// Convert from the value found on the blackboard.
    fn from_value(v: &Value) -> Result<Self, String>;
    fn into_value(self) -> Value;
    /// Convert from an XML/YAML literal (BT.CPP's `convertFromString`).
    fn parse(s: &str) -> Result<Self, String>;
    /// Whether ports of this type take part in type checks (false for untyped ports).
    fn strongly_typed() -> bool {
        true
    }
    /// The literals a port of this type accepts when they are a fixed set (an enum's names),
    /// shown in node models and schemas; empty when any literal that parses will do.
    fn allowed_values() -> &'static [&'static str] {
        &[]
    }
}

/// Declare a structured Rust type as a port type (a rope model, ranked goal pairs, poses...).
///
/// Values are stored behind an `Arc` and handed out by clone (or `Arc` with
/// `get_input_arc`); literals in trees are JSON, written `json:{"x": 1}` as in BT.CPP 4 (a
/// bare `{...}` is a blackboard key); traces serialise them with serde.
///
/// ```
/// use hoist_engine::CustomPortType;
/// #[derive(Clone, serde::Serialize, serde::Deserialize)]
/// struct Pose { xyz_m: [f64; 3] }
/// impl CustomPortType for Pose { const TYPE_NAME: &'static str = "hoist::Pose"; }
/// ```
pub trait CustomPortType: Clone + Serialize + DeserializeOwned + Send + Sync + 'static {
    /// Type name used in node models and in type-mismatch messages.
    const TYPE_NAME: &'static str;
}

impl<T: CustomPortType> PortValue for T {
    fn type_name() -> &'static str {
        T::TYPE_NAME
    }
    fn from_value(v: &Value) -> Result<Self, String> {
        match v {
            Value::Custom(c) => match c.downcast::<T>() {
                Some(t) => Ok((*t).clone()),
                None => Err(format!(
                    "holds a value of type {}, not {}",
                    c.type_name(),
                    T::TYPE_NAME
                )),
            },
            Value::Str(s) => T::parse(s),
            other => serde_json::from_value(other.to_json()).map_err(|e| {
                format!(
                    "holds a {}, which is not a {}: {e}",
                    other.type_name(),
                    T::TYPE_NAME
                )
            }),
        }
    }
    fn into_value(self) -> Value {
        Value::Custom(CustomValue::new(self))
    }
    fn parse(s: &str) -> Result<Self, String> {
        // `json:` as in BT.CPP 4 (a bare `{...}` would be read as a blackboard key).
        let text = s.strip_prefix("json:").unwrap_or(s);
        serde_json::from_str(text)
            .map_err(|e| format!("\"{s}\" is not a JSON {}: {e}", T::TYPE_NAME))
    }
}

impl CustomPortType for serde_json::Value {
    const TYPE_NAME: &'static str = "json";
}

fn number_from_value(v: &Value, what: &str) -> Result<f64, String> {
    match v {
        Value::Str(s) => parse_f64(s),
        other => other
            .as_f64()
            .ok_or_else(|| format!("holds a {}, not a {what}", other.type_name())),
    }
}

/// Parse a whole string as a finite double, strictly: no surrounding spaces, no `+`, no
/// trailing characters (BT.CPP uses `std::stod`, which ignores them: we report them instead),
/// and not `nan` or `inf` (a port or script value is a quantity; NaN would pass every check).
pub fn parse_f64(s: &str) -> Result<f64, String> {
    let plain = !s.starts_with(['+', ' ', '\t']) && !s.ends_with([' ', '\t', '\n', '\r']);
    match s.parse::<f64>() {
        Ok(v) if plain && v.is_finite() => Ok(v),
        Ok(_) if plain => Err(format!("\"{s}\" is not a finite number")),
        _ => Err(format!("\"{s}\" is not a number")),
    }
}

/// Parse a whole string as an integer, strictly: decimal digits with an optional `-`, nothing
/// around them (no `0x3`, `+3` or ` 3`; BT.CPP's ports read integers with `std::from_chars`,
/// which refuses these too). A number too large for 64 bits says so.
pub fn parse_i64(s: &str) -> Result<i64, String> {
    let digits = s.strip_prefix('-').unwrap_or(s);
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return Err(format!("\"{s}\" is not an integer"));
    }
    s.parse::<i64>().map_err(|_| {
        format!(
            "{s} is out of range: the engine's integers are from {} to {}",
            i64::MIN,
            i64::MAX
        )
    })
}

/// `i` does not fit a port whose type holds `min..=max`: say which values do (an unsigned port
/// takes what the engine's 64-bit signed integers hold).
fn out_of_range(i: i64, name: &str, min: i128, max: i128) -> String {
    let max = max.min(i128::from(i64::MAX));
    format!("{i} is out of range for {name} ({min} to {max})")
}

macro_rules! int_port_value {
    ($t:ty, $name:expr) => {
        impl PortValue for $t {
            fn type_name() -> &'static str {
                $name
            }
            fn from_value(v: &Value) -> Result<Self, String> {
                let i: i64 = match v {
                    Value::Int(i) => *i,
                    Value::Bool(b) => i64::from(*b),
                    Value::Str(s) => parse_i64(s)?,
                    Value::Double(d) => {
                        if d.fract() != 0.0 || !d.is_finite() {
                            return Err(format!("holds {d}, which is not an integer"));
                        }
                        *d as i64
                    }
                    other => return Err(format!("holds a {}, not a number", other.type_name())),
                };
                <$t>::try_from(i)
                    .map_err(|_| out_of_range(i, $name, <$t>::MIN as i128, <$t>::MAX as i128))
            }
            fn into_value(self) -> Value {
                Value::Int(self as i64)
            }
            fn parse(s: &str) -> Result<Self, String> {
                let i = parse_i64(s)?;
                <$t>::try_from(i)
                    .map_err(|_| out_of_range(i, $name, <$t>::MIN as i128, <$t>::MAX as i128))
            }
        }
    };
}

int_port_value!(i32, "int");
int_port_value!(u32, "unsigned int");
int_port_value!(i64, "long");
int_port_value!(u64, "unsigned long");
int_port_value!(usize, "size_t");

impl PortValue for f64 {
    fn type_name() -> &'static str {
        "double"
    }
    fn from_value(v: &Value) -> Result<Self, String> {
        number_from_value(v, "number")
    }
    fn into_value(self) -> Value {
        Value::Double(self)
    }
    fn parse(s: &str) -> Result<Self, String> {
        parse_f64(s)
    }
}

impl PortValue for f32 {
    fn type_name() -> &'static str {
        "float"
    }
    fn from_value(v: &Value) -> Result<Self, String> {
        number_from_value(v, "number").map(|d| d as f32)
    }
    fn into_value(self) -> Value {
        Value::Double(f64::from(self))
    }
    fn parse(s: &str) -> Result<Self, String> {
        parse_f64(s).map(|d| d as f32)
    }
}

/// BT.CPP's `convertFromString<bool>`: 0/1, true/false, TRUE/FALSE, True/False.
pub fn parse_bool(s: &str) -> Result<bool, String> {
    match s {
        "1" | "true" | "TRUE" | "True" => Ok(true),
        "0" | "false" | "FALSE" | "False" => Ok(false),
        _ => Err(format!("\"{s}\" is not a boolean (true/false/1/0)")),
    }
}

impl PortValue for bool {
    fn type_name() -> &'static str {
        "bool"
    }
    fn from_value(v: &Value) -> Result<Self, String> {
        match v {
            Value::Bool(b) => Ok(*b),
            Value::Int(i) => Ok(*i != 0),
            Value::Double(d) => Ok(*d != 0.0),
            Value::Str(s) => parse_bool(s),
            other => Err(format!("holds a {}, not a bool", other.type_name())),
        }
    }
    fn into_value(self) -> Value {
        Value::Bool(self)
    }
    fn parse(s: &str) -> Result<Self, String> {
        parse_bool(s)
    }
}

impl PortValue for String {
    fn type_name() -> &'static str {
        "std::string"
    }
    fn from_value(v: &Value) -> Result<Self, String> {
        match v {
            Value::Str(s) => Ok(s.to_string()),
            Value::Bool(_) | Value::Int(_) | Value::Double(_) => Ok(v.to_text()),
            other => Err(format!("holds a {}, not a string", other.type_name())),
        }
    }
    fn into_value(self) -> Value {
        Value::Str(Arc::from(self))
    }
    fn parse(s: &str) -> Result<Self, String> {
        Ok(s.to_string())
    }
}

impl PortValue for NodeStatus {
    fn type_name() -> &'static str {
        "BT::NodeStatus"
    }
    fn from_value(v: &Value) -> Result<Self, String> {
        match v {
            Value::Str(s) => s.parse(),
            other => Err(format!("holds a {}, not a status", other.type_name())),
        }
    }
    fn into_value(self) -> Value {
        Value::str(self.as_str())
    }
    fn parse(s: &str) -> Result<Self, String> {
        s.parse()
    }
    fn allowed_values() -> &'static [&'static str] {
        &["IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED"]
    }
}

/// An untyped port (BT.CPP's `AnyTypeAllowed`): takes whatever is there.
impl PortValue for Value {
    fn type_name() -> &'static str {
        "BT::AnyTypeAllowed"
    }
    fn from_value(v: &Value) -> Result<Self, String> {
        Ok(v.clone())
    }
    fn into_value(self) -> Value {
        self
    }
    fn parse(s: &str) -> Result<Self, String> {
        Ok(Value::str(s))
    }
    fn strongly_typed() -> bool {
        false
    }
}

/// A queue of `T` shared with the blackboard (the `queue` port of LoopInt/LoopDouble/...).
/// Literals are `;`-separated (`"1;2;3"`), as in BT.CPP.
pub struct Queue<T> {
    pub shared: SharedQueue,
    _t: PhantomData<fn() -> T>,
}

impl<T> Clone for Queue<T> {
    fn clone(&self) -> Self {
        Queue {
            shared: self.shared.clone(),
            _t: PhantomData,
        }
    }
}

impl<T: PortValue> Queue<T> {
    pub fn new(items: impl IntoIterator<Item = T>) -> Self {
        let q: VecDeque<Value> = items.into_iter().map(T::into_value).collect();
        Queue {
            shared: Arc::new(Mutex::new(q)),
            _t: PhantomData,
        }
    }

    /// Pop the front element, converted to `T`.
    pub fn pop_front(&self) -> Option<Result<T, String>> {
        let v = self
            .shared
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .pop_front()?;
        Some(T::from_value(&v))
    }
}

/// Element types a [`Queue`] can hold, with BT.CPP's type name of the queue.
pub trait QueueElement: PortValue {
    const QUEUE_TYPE_NAME: &'static str;
}
impl QueueElement for i32 {
    const QUEUE_TYPE_NAME: &'static str = "std::shared_ptr<std::deque<int, std::allocator<int> > >";
}
impl QueueElement for f64 {
    const QUEUE_TYPE_NAME: &'static str =
        "std::shared_ptr<std::deque<double, std::allocator<double> > >";
}
impl QueueElement for bool {
    const QUEUE_TYPE_NAME: &'static str =
        "std::shared_ptr<std::deque<bool, std::allocator<bool> > >";
}
impl QueueElement for String {
    const QUEUE_TYPE_NAME: &'static str = "std::shared_ptr<std::deque<std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> >, std::allocator<std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> > > > >";
}

impl<T: QueueElement> PortValue for Queue<T> {
    fn type_name() -> &'static str {
        T::QUEUE_TYPE_NAME
    }
    fn from_value(v: &Value) -> Result<Self, String> {
        match v {
            Value::Queue(q) => Ok(Queue {
                shared: q.clone(),
                _t: PhantomData,
            }),
            Value::Str(s) => Self::parse(s),
            other => Err(format!("holds a {}, not a queue", other.type_name())),
        }
    }
    fn into_value(self) -> Value {
        Value::Queue(self.shared)
    }
    fn parse(s: &str) -> Result<Self, String> {
        let items = if s.is_empty() {
            Vec::new()
        } else {
            s.split(';').map(T::parse).collect::<Result<Vec<_>, _>>()?
        };
        Ok(Queue::new(items))
    }
}

/// Type descriptor of a port: its name, identity and literal converter.
#[derive(Clone, Copy)]
pub struct PortType {
    pub name: &'static str,
    pub id: TypeId,
    pub strongly_typed: bool,
    /// [`PortValue::allowed_values`] of the type.
    pub allowed: &'static [&'static str],
    parse: fn(&str) -> Result<Value, String>,
}

fn parse_as<T: PortValue>(s: &str) -> Result<Value, String> {
    T::parse(s).map(T::into_value)
}

impl PortType {
    pub fn of<T: PortValue>() -> PortType {
        PortType {
            name: T::type_name(),
            id: TypeId::of::<T>(),
            strongly_typed: T::strongly_typed(),
            allowed: T::allowed_values(),
            parse: parse_as::<T>,
        }
    }

    /// Convert a literal to a value of this type.
    pub fn parse(&self, s: &str) -> Result<Value, String> {
        (self.parse)(s)
    }

    /// Whether two port types may share one blackboard entry (BT.CPP's rule: equal types, or
    /// either side untyped, or the first one a string, which converts).
    pub fn compatible_with(&self, other: &PortType) -> bool {
        !self.strongly_typed
            || !other.strongly_typed
            || self.id == other.id
            || self.id == TypeId::of::<String>()
    }
}

impl fmt::Debug for PortType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_convert_like_bt_cpp() {
        assert_eq!(i32::parse("42"), Ok(42));
        assert!(i32::parse("4.2").is_err());
        assert!(u32::parse("-1").is_err());
        assert_eq!(f64::parse("2.5"), Ok(2.5));
        assert!(f64::parse("2.5m").is_err());
        assert_eq!(bool::parse("True"), Ok(true));
        assert!(bool::parse("yes").is_err());
        assert_eq!(NodeStatus::parse("SKIPPED"), Ok(NodeStatus::Skipped));
    }

    #[test]
    fn numbers_convert_between_int_and_double_only_when_exact() {
        assert_eq!(i32::from_value(&Value::Double(3.0)), Ok(3));
        assert!(i32::from_value(&Value::Double(3.5)).is_err());
        assert_eq!(f64::from_value(&Value::Int(3)), Ok(3.0));
        assert_eq!(String::from_value(&Value::Int(3)), Ok("3".to_string()));
    }

    #[derive(Clone, serde::Serialize, serde::Deserialize, PartialEq, Debug)]
    struct Pose {
        x: f64,
    }
    impl CustomPortType for Pose {
        const TYPE_NAME: &'static str = "test::Pose";
    }

    #[test]
    fn custom_types_round_trip_without_json() {
        let v = Pose { x: 1.5 }.into_value();
        assert_eq!(Pose::from_value(&v), Ok(Pose { x: 1.5 }));
        assert_eq!(v.to_json(), serde_json::json!({"x": 1.5}));
        assert_eq!(Pose::parse(r#"{"x": 2}"#), Ok(Pose { x: 2.0 }));
        assert!(i32::from_value(&v).is_err());
    }

    #[test]
    fn queue_literals_split_on_semicolons() {
        let q = Queue::<i32>::parse("1;2;3").unwrap();
        assert_eq!(q.pop_front(), Some(Ok(1)));
        assert_eq!(
            Value::Queue(q.shared.clone()).to_json(),
            serde_json::json!([2, 3])
        );
    }
}
