//! [`Weights`]: three non-negative weights as a port type that reads the spellings people write —
//! ω = [ω_length, ω_load, ω_grasps] of the lifting's goal quality Q = ωᵀf (paper eq. J), and
//! [k1, k2, k3] of the tumbling objective k1|F0|² + k2|F1|² + k3|T|².

use hoist_engine::{PortValue, Value};
use serde::{Deserialize, Serialize};

/// The weights of Q = ω_length·f_length + ω_load·f_load + ω_grasps·f_grasps.
///
/// Literals: `1;1;1` (BT.CPP's vector spelling), `1,1,1` or `[1, 1, 1]`; on the blackboard also a
/// JSON array of three numbers. Every weight must be finite and ≥ 0, and one must be positive.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Weights(pub [f64; 3]);

impl Weights {
    /// The paper's default, ω = [1, 1, 1].
    pub const EQUAL: Weights = Weights([1.0, 1.0, 1.0]);

    /// ω_length, ω_load, ω_grasps.
    pub fn length(&self) -> f64 {
        self.0[0]
    }
    pub fn load(&self) -> f64 {
        self.0[1]
    }
    pub fn grasps(&self) -> f64 {
        self.0[2]
    }

    fn checked(w: [f64; 3]) -> Result<Weights, String> {
        if w.iter().any(|v| !v.is_finite() || *v < 0.0) {
            return Err(format!("weights {w:?} must be finite and ≥ 0"));
        }
        if w.iter().all(|v| *v == 0.0) {
            return Err("at least one weight must be positive".into());
        }
        Ok(Weights(w))
    }

    fn from_json(v: &serde_json::Value) -> Result<Weights, String> {
        let arr = v
            .as_array()
            .filter(|a| a.len() == 3)
            .ok_or_else(|| format!("{v} is not a list of three weights"))?;
        let mut w = [0.0; 3];
        for (slot, x) in w.iter_mut().zip(arr) {
            *slot = x
                .as_f64()
                .ok_or_else(|| format!("{x} in {v} is not a number"))?;
        }
        Self::checked(w)
    }
}

impl PortValue for Weights {
    fn type_name() -> &'static str {
        "hoist::Weights"
    }

    fn from_value(v: &Value) -> Result<Self, String> {
        match v {
            Value::Str(s) => Self::parse(s),
            other => Self::from_json(&other.to_json()),
        }
    }

    fn into_value(self) -> Value {
        // Stored as its literal, so traces and `hoist tick` show `1;1;1`.
        Value::str(&format!("{};{};{}", self.0[0], self.0[1], self.0[2]))
    }

    fn parse(s: &str) -> Result<Self, String> {
        let t = s.trim();
        let inner = t
            .strip_prefix("json:")
            .unwrap_or(t)
            .trim()
            .trim_start_matches('[')
            .trim_end_matches(']');
        let parts: Vec<&str> = inner
            .split([';', ','])
            .map(str::trim)
            .filter(|p| !p.is_empty())
            .collect();
        if parts.len() != 3 {
            return Err(format!(
                "\"{s}\" is not three weights (write them as \"1;1;1\" or \"[1, 1, 1]\")"
            ));
        }
        let mut w = [0.0; 3];
        for (slot, p) in w.iter_mut().zip(&parts) {
            *slot = p
                .parse::<f64>()
                .map_err(|_| format!("\"{p}\" in \"{s}\" is not a number"))?;
        }
        Self::checked(w)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_spelling_parses() {
        for s in ["1;0;0", "1,0,0", "[1, 0, 0]", "json:[1,0,0]", " 1 ; 0 ; 0 "] {
            assert_eq!(Weights::parse(s), Ok(Weights([1.0, 0.0, 0.0])), "{s}");
        }
        let v = Value::Custom(hoist_engine::value::CustomValue::new(serde_json::json!([
            0, 1, 0.5
        ])));
        assert_eq!(Weights::from_value(&v), Ok(Weights([0.0, 1.0, 0.5])));
        assert_eq!(
            Weights::from_value(&Weights([0.0, 0.0, 1.0]).into_value()),
            Ok(Weights([0.0, 0.0, 1.0]))
        );
    }

    #[test]
    fn bad_weights_say_why() {
        assert!(Weights::parse("1;1").unwrap_err().contains("three weights"));
        assert!(Weights::parse("1;x;1").unwrap_err().contains("\"x\""));
        assert!(Weights::parse("0;0;0").unwrap_err().contains("positive"));
        assert!(Weights::parse("1;-1;0").unwrap_err().contains("≥ 0"));
    }
}
