//! Port types of the generic skills, checked when a tree loads: an arm name, a joint vector in
//! degrees, a gripper action. Each is stored on the blackboard as its literal text, so a
//! `std::string` output (BT.CPP's rule: a string converts) can feed it.

use hoist_engine::{PortValue, Value};
use hoist_robot::{ArmId, Joints};

fn text(v: &Value, what: &str) -> Result<String, String> {
    match v {
        Value::Str(s) => Ok(s.to_string()),
        other => Err(format!("holds a {}, not {what}", other.type_name())),
    }
}

/// `left` or `right`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArmPort(pub ArmId);

impl PortValue for ArmPort {
    fn type_name() -> &'static str {
        "hoist::Arm"
    }
    fn from_value(v: &Value) -> Result<Self, String> {
        Self::parse(&text(v, "an arm (left or right)")?)
    }
    fn into_value(self) -> Value {
        Value::str(self.0.name())
    }
    fn parse(s: &str) -> Result<Self, String> {
        s.trim().parse::<ArmId>().map(ArmPort)
    }
    fn allowed_values() -> &'static [&'static str] {
        &["left", "right"]
    }
}

/// Six joint angles in degrees, base to wrist 3: BT.CPP's vector literal `0;-90;90;-90;-90;0`
/// or a JSON array `[0, -90, 90, -90, -90, 0]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointsDeg(pub [f64; 6]);

impl JointsDeg {
    /// The joints in radians.
    pub fn radians(&self) -> Joints {
        self.0.map(f64::to_radians)
    }
}

impl PortValue for JointsDeg {
    fn type_name() -> &'static str {
        "hoist::JointsDeg"
    }
    fn from_value(v: &Value) -> Result<Self, String> {
        Self::parse(&text(v, "six joint angles")?)
    }
    fn into_value(self) -> Value {
        let parts: Vec<String> = self.0.iter().map(|x| x.to_string()).collect();
        Value::str(&parts.join(";"))
    }
    fn parse(s: &str) -> Result<Self, String> {
        let t = s.trim();
        let numbers: Vec<f64> = if t.starts_with('[') {
            serde_json::from_str(t)
                .map_err(|e| format!("\"{s}\" is not a JSON list of numbers: {e}"))?
        } else {
            t.split(';')
                .map(|p| {
                    p.trim()
                        .parse::<f64>()
                        .map_err(|_| format!("\"{}\" in \"{s}\" is not a number", p.trim()))
                })
                .collect::<Result<_, _>>()?
        };
        let q: [f64; 6] = numbers.as_slice().try_into().map_err(|_| {
            format!(
                "\"{s}\" has {} numbers, expected 6 joint angles in degrees (e.g. 0;-90;90;-90;-90;0)",
                numbers.len()
            )
        })?;
        if let Some(bad) = q.iter().find(|x| !x.is_finite()) {
            return Err(format!("\"{s}\": {bad} is not a finite angle"));
        }
        Ok(JointsDeg(q))
    }
}

/// `open` or `close`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GripperAction {
    Open,
    Close,
}

impl PortValue for GripperAction {
    fn type_name() -> &'static str {
        "hoist::GripperAction"
    }
    fn from_value(v: &Value) -> Result<Self, String> {
        Self::parse(&text(v, "a gripper action (open or close)")?)
    }
    fn into_value(self) -> Value {
        Value::str(match self {
            GripperAction::Open => "open",
            GripperAction::Close => "close",
        })
    }
    fn parse(s: &str) -> Result<Self, String> {
        match s.trim() {
            "open" => Ok(GripperAction::Open),
            "close" => Ok(GripperAction::Close),
            other => Err(format!(
                "unknown gripper action '{other}' (expected 'open' or 'close')"
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_parse_or_say_why_not() {
        assert_eq!(ArmPort::parse("right"), Ok(ArmPort(ArmId::Right)));
        assert!(ArmPort::parse("lft").unwrap_err().contains("left"));
        let q = JointsDeg::parse("0;-90;90;-90;-90;0").unwrap();
        assert_eq!(q.0, [0.0, -90.0, 90.0, -90.0, -90.0, 0.0]);
        assert_eq!(JointsDeg::parse("[0, -90, 90, -90, -90, 0]"), Ok(q));
        assert_eq!(JointsDeg::from_value(&q.into_value()), Ok(q));
        assert!(
            JointsDeg::parse("1;2;3")
                .unwrap_err()
                .contains("has 3 numbers")
        );
        assert!(
            JointsDeg::parse("1;2;x;4;5;6")
                .unwrap_err()
                .contains("\"x\"")
        );
        assert_eq!(GripperAction::parse("close"), Ok(GripperAction::Close));
        assert!(GripperAction::parse("shut").is_err());
    }
}
