//! `--set KEY=VALUE`: one scenario value replaced for one run, before validation. KEY is a dotted
//! path (`planner.threshold_deg`, `obstacles.0.center_mm`); VALUE is YAML (`55`, `[1, 0, 0]`,
//! `quarter`, `{max: 30}`).

use serde_json::Value;

/// Split `KEY=VALUE` and parse VALUE as YAML.
pub fn parse_assignment(assignment: &str) -> Result<(Vec<String>, Value), String> {
    let (key, value) = assignment.split_once('=').ok_or("expected KEY=VALUE")?;
    let key = key.trim();
    if key.is_empty() || key.split('.').any(str::is_empty) {
        return Err(format!("'{key}' is not a dotted key path"));
    }
    let value: Value = if value.trim().is_empty() {
        Value::Null
    } else {
        // Read as scenario files are read: duplicate keys, NaN and limits in plain words.
        let doc = hoist_config::Document::parse(value, "VALUE")
            .map_err(|p| format!("the value is not YAML: {}", messages(&p.0)))?;
        let r = doc.read::<Value>();
        match r.value {
            Some(v) if r.problems.is_empty() => v,
            _ => return Err(format!("the value: {}", messages(&r.problems))),
        }
    };
    Ok((key.split('.').map(str::to_owned).collect(), value))
}

/// Problems of a value, without its (one-line) position.
fn messages(problems: &[hoist_config::Problem]) -> String {
    let text: Vec<String> = problems
        .iter()
        .map(|p| match p.key.as_str() {
            "" => p.message.clone(),
            k => format!("{k}: {}", p.message),
        })
        .collect();
    text.join("; ")
}

/// Put `value` at `path` in `doc`, creating mappings on the way.
pub fn apply(doc: &mut Value, path: &[String], value: Value) -> Result<(), String> {
    let mut here = doc;
    for (i, part) in path.iter().enumerate() {
        let last = i + 1 == path.len();
        if let Value::Array(items) = here {
            let idx: usize = part
                .parse()
                .map_err(|_| format!("'{part}' is not an index into a list"))?;
            let len = items.len();
            let item = items
                .get_mut(idx)
                .ok_or_else(|| format!("index {idx} is out of range (the list has {len})"))?;
            if last {
                *item = value;
                return Ok(());
            }
            here = item;
            continue;
        }
        if here.is_null() {
            if let Ok(idx) = part.parse::<usize>() {
                return Err(format!("index {idx} is out of range (the list is empty)"));
            }
            *here = Value::Object(serde_json::Map::new());
        }
        let Value::Object(map) = here else {
            return Err(format!("'{}' is not a mapping", path[..i].join(".")));
        };
        if last {
            map.insert(part.clone(), value);
            return Ok(());
        }
        here = map.entry(part.clone()).or_insert(Value::Null);
    }
    Ok(())
}
