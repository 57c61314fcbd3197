//! Substitution rules in BT.CPP's JSON format, for tree-level tests: replace nodes (by
//! instance name, registration ID or a wildcard on the full path) with scripted test nodes
//! or with another registered node.
//!
//! ```json
//! {
//!   "TestNodeConfigs": {
//!     "SlowSuccess": {"return_status": "SUCCESS", "async_delay": 200,
//!                     "success_script": "done := true", "post_script": "calls += 1"}
//!   },
//!   "SubstitutionRules": {
//!     "Pull": "SlowSuccess",
//!     "lift/detect_*": "AlwaysFailure"
//!   }
//! }
//! ```

use std::path::Path;
use std::time::Duration;

use crate::error::{Diagnostic, Diagnostics, Location, Pos, Problem};
use crate::status::NodeStatus;

/// BT.CPP's `TestNodeConfig`.
#[derive(Clone, Debug, PartialEq)]
pub struct TestNodeConfig {
    pub return_status: NodeStatus,
    /// Return RUNNING for this long (on the tree's clock) before completing.
    pub async_delay: Duration,
    pub success_script: Option<String>,
    pub failure_script: Option<String>,
    pub post_script: Option<String>,
}

impl Default for TestNodeConfig {
    fn default() -> Self {
        TestNodeConfig {
            return_status: NodeStatus::Success,
            async_delay: Duration::ZERO,
            success_script: None,
            failure_script: None,
            post_script: None,
        }
    }
}

/// What a matching node becomes.
#[derive(Clone, Debug, PartialEq)]
pub enum Substitute {
    /// A scripted test node.
    Test(String, TestNodeConfig),
    /// Another registered node ID.
    Node(String),
}

/// An ordered list of `filter -> substitute` rules.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SubstitutionRules {
    pub rules: Vec<(String, Substitute)>,
    /// The file the rules came from, for messages.
    pub file: Option<std::path::PathBuf>,
}

impl SubstitutionRules {
    /// Parse BT.CPP's JSON (`TestNodeConfigs` and `SubstitutionRules`).
    pub fn from_json(text: &str, file: &Path) -> Result<Self, Diagnostics> {
        let bad = |line: usize, col: usize, reason: String| {
            Diagnostics(vec![Diagnostic {
                location: Location {
                    file: file.to_path_buf(),
                    pos: Pos::new(line as u32, col as u32),
                },
                node_path: None,
                problem: Problem::MalformedRules { reason },
            }])
        };
        let json: serde_json::Value =
            serde_json::from_str(text).map_err(|e| bad(e.line(), e.column(), e.to_string()))?;
        // serde_json's Value has no positions: point at the key in the text for messages.
        let key_pos = |key: &str| -> (usize, usize) {
            let needle = format!("\"{key}\"");
            match text.find(&needle) {
                Some(off) => {
                    let before = &text[..off];
                    let line = before.matches('\n').count() + 1;
                    let col = off - before.rfind('\n').map(|i| i + 1).unwrap_or(0) + 1;
                    (line, col)
                }
                None => (1, 1),
            }
        };
        let err_at = |key: &str, reason: String| {
            let (l, c) = key_pos(key);
            bad(l, c, reason)
        };
        let obj = json
            .as_object()
            .ok_or_else(|| bad(1, 1, "the top level must be an object".into()))?;
        let mut configs = Vec::new();
        if let Some(tc) = obj.get("TestNodeConfigs") {
            let tc = tc.as_object().ok_or_else(|| {
                err_at(
                    "TestNodeConfigs",
                    "TestNodeConfigs must be an object".into(),
                )
            })?;
            for (name, cfg) in tc {
                let cfg = cfg.as_object().ok_or_else(|| {
                    err_at(
                        name,
                        format!("test node config \"{name}\" must be an object"),
                    )
                })?;
                let mut c = TestNodeConfig::default();
                for (k, v) in cfg {
                    let text = || {
                        v.as_str().map(str::to_string).ok_or_else(|| {
                            err_at(k, format!("\"{k}\" of \"{name}\" must be a string"))
                        })
                    };
                    match k.as_str() {
                        "return_status" => {
                            c.return_status = text()?.parse().map_err(|e: String| err_at(k, e))?;
                            if c.return_status == NodeStatus::Idle {
                                return Err(err_at(k, "a test node can not return IDLE".into()));
                            }
                        }
                        "async_delay" => {
                            let ms = v.as_u64().ok_or_else(|| {
                                err_at(k, format!("\"async_delay\" of \"{name}\" must be a number of milliseconds"))
                            })?;
                            c.async_delay = Duration::from_millis(ms);
                        }
                        "success_script" => c.success_script = Some(text()?),
                        "failure_script" => c.failure_script = Some(text()?),
                        "post_script" => c.post_script = Some(text()?),
                        other => {
                            return Err(err_at(
                                other,
                                format!("unknown key \"{other}\" in test node config \"{name}\""),
                            ));
                        }
                    }
                }
                if !cfg.contains_key("return_status") {
                    return Err(err_at(
                        name,
                        format!("test node config \"{name}\" needs return_status"),
                    ));
                }
                configs.push((name.clone(), c));
            }
        }
        let mut rules = Vec::new();
        let sr = obj
            .get("SubstitutionRules")
            .ok_or_else(|| bad(1, 1, "missing \"SubstitutionRules\"".into()))?
            .as_object()
            .ok_or_else(|| {
                err_at(
                    "SubstitutionRules",
                    "SubstitutionRules must be an object".into(),
                )
            })?;
        for (filter, target) in sr {
            let target = target.as_str().ok_or_else(|| {
                err_at(
                    filter,
                    format!("the rule for \"{filter}\" must be a string"),
                )
            })?;
            let sub = match configs.iter().find(|(n, _)| n == target) {
                Some((n, c)) => Substitute::Test(n.clone(), c.clone()),
                None => Substitute::Node(target.to_string()),
            };
            rules.push((filter.clone(), sub));
        }
        for (k, _) in obj {
            if k != "TestNodeConfigs" && k != "SubstitutionRules" {
                return Err(err_at(k, format!("unknown top-level key \"{k}\"")));
            }
        }
        Ok(SubstitutionRules {
            rules,
            file: Some(file.to_path_buf()),
        })
    }

    /// Read rules from a JSON file (a regular file within [`crate::document::MAX_FILE_BYTES`]).
    pub fn load(path: &Path) -> Result<Self, Diagnostics> {
        let text = crate::document::read_text(path).map_err(|d| Diagnostics(vec![d]))?;
        Self::from_json(&text, path)
    }

    /// The first rule matching a node (BT.CPP: the filter equals the instance name or the ID,
    /// or matches the full path with `*` and `?` wildcards).
    pub fn find(&self, name: &str, id: &str, path: &str) -> Option<&Substitute> {
        self.rules
            .iter()
            .find(|(f, _)| f == name || f == id || wildcard_match(path, f))
            .map(|(_, s)| s)
    }
}

/// `*` matches any run of characters (including none), `?` any one character.
pub fn wildcard_match(text: &str, pattern: &str) -> bool {
    let t: Vec<char> = text.chars().collect();
    let p: Vec<char> = pattern.chars().collect();
    // Classic two-pointer match with backtracking to the last star: linear-ish, no recursion.
    let (mut i, mut j) = (0, 0);
    let mut star: Option<(usize, usize)> = None;
    while i < t.len() {
        if j < p.len() && (p[j] == '?' || p[j] == t[i]) {
            i += 1;
            j += 1;
        } else if j < p.len() && p[j] == '*' {
            star = Some((j, i));
            j += 1;
        } else if let Some((sj, si)) = star {
            j = sj + 1;
            i = si + 1;
            star = Some((sj, si + 1));
        } else {
            return false;
        }
    }
    while j < p.len() && p[j] == '*' {
        j += 1;
    }
    j == p.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wildcards_match_like_bt_cpp() {
        assert!(wildcard_match("lift/detect_rope::3", "lift/detect_*"));
        assert!(wildcard_match("abc", "a?c"));
        assert!(wildcard_match("abc", "*"));
        assert!(!wildcard_match("abc", "a?"));
        assert!(wildcard_match("a/b/c", "*c"));
        assert!(!wildcard_match("a/b/c", "*d"));
    }

    #[test]
    fn parses_bt_cpp_rules() {
        let r = SubstitutionRules::from_json(
            r#"{"TestNodeConfigs": {"T": {"return_status": "FAILURE", "async_delay": 100,
                 "failure_script": "x := 1"}},
               "SubstitutionRules": {"Pull": "T", "a/*": "AlwaysSuccess"}}"#,
            Path::new("rules.json"),
        )
        .unwrap();
        match r.find("x", "Pull", "p") {
            Some(Substitute::Test(n, c)) => {
                assert_eq!(n, "T");
                assert_eq!(c.return_status, NodeStatus::Failure);
                assert_eq!(c.async_delay, Duration::from_millis(100));
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(
            r.find("n", "X", "a/b"),
            Some(&Substitute::Node("AlwaysSuccess".into()))
        );
        assert_eq!(r.find("n", "X", "b/a"), None);
    }

    #[test]
    fn reports_bad_rules_with_positions() {
        let e = SubstitutionRules::from_json(
            "{\"TestNodeConfigs\": {\"T\": {\"return_status\": \"MAYBE\"}},\n \"SubstitutionRules\": {}}",
            Path::new("r.json"),
        )
        .unwrap_err();
        let msg = e.to_string();
        assert!(msg.starts_with("r.json:1:"), "{msg}");
        assert!(msg.contains("MAYBE"), "{msg}");
    }
}
