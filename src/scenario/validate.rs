//! Second stage: range checks on the parsed file ([`super::file::ranges`]) and the simulator's
//! [`SimConfig`] built from it — the one place the file's mm and degrees become SI. Every
//! problem is collected with its key, so a file with several mistakes reports them all at once.

use std::path::{Path, PathBuf};

use hoist_config::Checks;
use hoist_robot::ArmId;
use hoist_sim::{Com, Fault, HookCorner, Obstacle, SimConfig};
use nalgebra::{Point3, Vector3};
use serde_json::Value;

use super::expect::{Bound, Expect, FailureExpect, NODE_STATUSES, REPORT_ROOTS};
use super::file::{ArmFile, ComFile, ComName, FaultFile, HookFile, ScenarioFile, ranges};
use super::{Scenario, Substitutions};

/// `[lo, hi]`.
fn within(c: &mut Checks, key: &str, v: f64, (lo, hi): (f64, f64), unit: &str) -> f64 {
    c.range(key, v, lo, hi, unit)
}

/// `(lo, hi]`.
fn above(c: &mut Checks, key: &str, v: f64, (lo, hi): (f64, f64), unit: &str) -> f64 {
    c.above(key, v, lo, hi, unit)
}

fn count(c: &mut Checks, key: &str, v: u32, (lo, hi): (u32, u32)) -> u32 {
    if !(lo..=hi).contains(&v) {
        c.fail(key, format!("must be from {lo} to {hi}, got {v}"));
    }
    v
}

fn world_mm(c: &mut Checks, key: &str, v: [f64; 3]) -> Point3<f64> {
    let (lo, hi) = ranges::WORLD_MM;
    let v = c.each(key, v, lo, hi, "mm");
    Point3::new(mm(v[0]), mm(v[1]), mm(v[2]))
}

fn weights(c: &mut Checks, key: &str, w: [f64; 3]) -> [f64; 3] {
    let (lo, hi) = ranges::WEIGHT;
    c.each(key, w, lo, hi, "");
    if w.iter().all(|x| *x == 0.0) {
        c.fail(key, "weights must not all be zero");
    }
    w
}

fn mm(v: f64) -> f64 {
    v * 1e-3
}

fn arm(a: ArmFile) -> ArmId {
    match a {
        ArmFile::Left => ArmId::Left,
        ArmFile::Right => ArmId::Right,
    }
}

/// Check `file` and build the scenario; `dir` resolves relative paths. Problems go to `c`;
/// the scenario is `None` if there are any. `read_cleanly`: the file had no problems before
/// these checks (so placeholders hold nothing that the simulator's own checks could trip on).
pub fn build(
    file: &ScenarioFile,
    dir: &Path,
    c: &mut Checks,
    read_cleanly: bool,
) -> Option<Scenario> {
    let mut cfg = SimConfig::default();

    // plate
    let p = &file.plate;
    let plate = &mut cfg.plate;
    plate.h = mm(within(c, "plate.h_mm", p.h_mm, ranges::PLATE_SIDE_MM, "mm"));
    plate.l = mm(within(c, "plate.l_mm", p.l_mm, ranges::PLATE_SIDE_MM, "mm"));
    plate.w = mm(within(
        c,
        "plate.w_mm",
        p.w_mm,
        ranges::PLATE_THICKNESS_MM,
        "mm",
    ));
    plate.mass_kg = above(c, "plate.mass_kg", p.mass_kg, ranges::MASS_KG, "kg");
    if let Some(mu) = p.mu_table {
        plate.mu_table = within(c, "plate.mu_table", mu, ranges::FRICTION, "");
    }
    if let Some(mu) = p.mu_finger {
        plate.mu_finger = within(c, "plate.mu_finger", mu, ranges::FRICTION, "");
    }
    plate.com = match &p.com {
        None | Some(ComFile::Named(ComName::Center)) => Com::Center,
        Some(ComFile::Named(ComName::Quarter)) => Com::Quarter,
        Some(ComFile::At([u, v])) => {
            if !(*u >= 0.0 && *u <= p.h_mm && *v >= 0.0 && *v <= p.w_mm) {
                c.fail(
                    "plate.com",
                    format!(
                        "[{u}, {v}] mm lies outside the plate's side ({} × {} mm)",
                        p.h_mm, p.w_mm
                    ),
                );
            }
            Com::At {
                u: mm(*u),
                v: mm(*v),
            }
        }
    };
    plate.hook = match p.hook {
        None | Some(HookFile::TopLeft) => HookCorner::TopLeft,
        Some(HookFile::TopRight) => HookCorner::TopRight,
    };
    plate.center = p.center_mm.map(|v| {
        let (lo, hi) = ranges::WORLD_MM;
        let v = c.each("plate.center_mm", v, lo, hi, "mm");
        [mm(v[0]), mm(v[1])]
    });

    // pulley
    if let Some(q) = &file.pulley {
        if let Some(f) = q.falls {
            cfg.layout.falls = count(c, "pulley.falls", f, ranges::FALLS);
        }
        if let Some(v) = q.pin_mm {
            cfg.layout.pulley_pin = world_mm(c, "pulley.pin_mm", v);
        }
        if let Some(v) = q.guide_mm {
            cfg.layout.guide_sheave = world_mm(c, "pulley.guide_mm", v);
        }
        let cr = &mut cfg.crane;
        if let Some(v) = q.efficiency {
            cr.efficiency = above(c, "pulley.efficiency", v, ranges::EFFICIENCY, "");
        }
        if let Some(v) = q.guide_friction {
            cr.guide_friction = within(c, "pulley.guide_friction", v, ranges::FRICTION, "");
        }
        if let Some(v) = q.rope_diameter_mm {
            cr.rope_diameter = mm(within(
                c,
                "pulley.rope_diameter_mm",
                v,
                ranges::ROPE_DIAMETER_MM,
                "mm",
            ));
        }
        if let Some(v) = q.bridle_mm {
            within(c, "pulley.bridle_mm", v, ranges::ROPE_MM, "mm");
            if v <= 0.5 * p.l_mm {
                c.fail(
                    "pulley.bridle_mm",
                    format!(
                        "{v} mm legs cannot reach both ends of the {} mm hooked edge",
                        p.l_mm
                    ),
                );
            }
            cr.bridle_len = Some(mm(v));
        }
        if let Some(v) = q.slack_mm {
            cr.slack = mm(within(c, "pulley.slack_mm", v, ranges::ROPE_MM, "mm"));
        }
        if let Some(v) = q.hanging_mm {
            cr.hanging = Some(mm(above(c, "pulley.hanging_mm", v, ranges::ROPE_MM, "mm")));
        }
    }

    // table
    if let Some(t) = &file.table {
        let (lo, hi) = ranges::WORLD_MM;
        if let Some(v) = t.top_mm {
            cfg.layout.table.top_z = mm(within(c, "table.top_mm", v, (lo, hi), "mm"));
        }
        for (key, val, dst) in [
            ("table.x_mm", t.x_mm, &mut cfg.layout.table.x),
            ("table.y_mm", t.y_mm, &mut cfg.layout.table.y),
        ] {
            if let Some(v) = val {
                let v = c.each(key, v, lo, hi, "mm");
                if v[0] >= v[1] {
                    c.fail(key, format!("must be [min, max] with min < max, got {v:?}"));
                }
                *dst = [mm(v[0]), mm(v[1])];
            }
        }
    }

    // camera
    if let Some(cam) = &file.camera {
        if let Some(v) = cam.noise_mm {
            cfg.camera.noise = mm(within(c, "camera.noise_mm", v, ranges::NOISE_MM, "mm"));
        }
        if let Some(v) = cam.dropout {
            let (lo, hi) = ranges::FRACTION;
            if !(lo..hi).contains(&v) {
                c.fail(
                    "camera.dropout",
                    format!("must be from {lo} to below {hi}, got {v}"),
                );
            }
            cfg.camera.dropout = v;
        }
        let lc = &mut cfg.layout.camera;
        if let Some(v) = cam.position_mm {
            lc.position = world_mm(c, "camera.position_mm", v);
        }
        if let Some(v) = cam.look_at_mm {
            lc.look_at = world_mm(c, "camera.look_at_mm", v);
        }
        if (lc.look_at - lc.position).norm() < 1e-6 {
            c.fail(
                "camera.look_at_mm",
                "must differ from the camera's position",
            );
        }
        if let Some(v) = cam.fov_deg {
            lc.fov_y = within(c, "camera.fov_deg", v, ranges::FOV_DEG, "°").to_radians();
        }
        for (key, val, dst) in [
            ("camera.width_px", cam.width_px, &mut lc.width_px),
            ("camera.height_px", cam.height_px, &mut lc.height_px),
        ] {
            if let Some(v) = val {
                *dst = count(c, key, v, ranges::PIXELS);
            }
        }
    }

    // obstacles
    for (i, o) in file.obstacles.iter().enumerate() {
        let (lo, hi) = ranges::OBSTACLE_MM;
        let key = format!("obstacles[{i}].size_mm");
        let size = o.size_mm;
        if !size.iter().all(|s| *s > lo && *s <= hi) {
            c.fail(
                &key,
                format!("sizes must be above {lo} and at most {hi} mm, got {size:?}"),
            );
        }
        cfg.obstacles.push(Obstacle {
            center: world_mm(c, &format!("obstacles[{i}].center_mm"), o.center_mm),
            size: Vector3::new(mm(size[0]), mm(size[1]), mm(size[2])),
        });
    }

    // arms
    if let Some(a) = &file.arms {
        for (key, val, i) in [
            ("arms.left_q_deg", a.left_q_deg, 0),
            ("arms.right_q_deg", a.right_q_deg, 1),
        ] {
            if let Some(q) = val {
                for (j, v) in q.iter().enumerate() {
                    let limit = hoist_sim::arm::Q_LIMIT[j].to_degrees();
                    if v.abs() > limit + 1e-7 {
                        c.fail(key, format!("joint {} at {v}° exceeds ±{limit:.0}°", j + 1));
                    }
                }
                cfg.initial_q[i] = q.map(f64::to_radians);
            }
        }
    }

    // planner: checked here, kept in the file's units (the tree reads them as written)
    let pl = &file.planner;
    weights(c, "planner.weights", pl.weights);
    let (lo, hi) = ranges::THRESHOLD_DEG;
    if !(pl.threshold_deg > lo && pl.threshold_deg < hi) {
        c.fail(
            "planner.threshold_deg",
            format!(
                "must be above {lo} and below {hi}°, got {}",
                pl.threshold_deg
            ),
        );
    }
    count(
        c,
        "planner.goal_samples",
        pl.goal_samples,
        ranges::GOAL_SAMPLES,
    );
    above(
        c,
        "planner.v_max_mm_s",
        pl.v_max_mm_s,
        ranges::V_MAX_MM_S,
        "mm/s",
    );
    above(c, "planner.gamma_deg", pl.gamma_deg, ranges::GAMMA_DEG, "°");
    above(
        c,
        "planner.push_force_max_n",
        pl.push_force_max_n,
        ranges::FORCE_N,
        "N",
    );
    above(
        c,
        "planner.hand_force_max_n",
        pl.hand_force_max_n,
        ranges::FORCE_N,
        "N",
    );
    within(
        c,
        "planner.tilt_step_deg",
        pl.tilt_step_deg,
        ranges::TILT_STEP_DEG,
        "°",
    );
    weights(c, "planner.tumble_weights", pl.tumble_weights);
    cfg.seed = pl.seed;

    cfg.physics.dt = 1.0 / within(c, "sim.rate_hz", file.sim.rate_hz, ranges::RATE_HZ, "Hz");
    let time_limit_s = above(
        c,
        "sim.time_limit_s",
        file.sim.time_limit_s,
        ranges::TIME_LIMIT_S,
        "s",
    );

    // faults
    for (i, f) in file.faults.iter().enumerate() {
        let key = |field: &str| format!("faults[{i}].{field}");
        let t = ranges::FAULT_S;
        let fault = match *f {
            FaultFile::GraspSlip {
                arm: a,
                grasp,
                after_s,
                hold_n,
            } => Fault::GraspSlip {
                arm: arm(a),
                grasp: count(c, &key("grasp_slip.grasp"), grasp, ranges::COUNT),
                after_s: within(c, &key("grasp_slip.after_s"), after_s, t, "s"),
                hold_n: within(c, &key("grasp_slip.hold_n"), hold_n, ranges::HOLD_N, "N"),
            },
            FaultFile::RopeLost { arm: a, at_s } => Fault::RopeLost {
                arm: a.map(arm),
                at_s: within(c, &key("rope_lost.at_s"), at_s, t, "s"),
            },
            FaultFile::MotionFail {
                arm: a,
                motion,
                at_fraction,
            } => Fault::MotionFail {
                arm: arm(a),
                motion: count(c, &key("motion_fail.motion"), motion, ranges::COUNT),
                at_fraction: within(
                    c,
                    &key("motion_fail.at_fraction"),
                    at_fraction,
                    ranges::FRACTION,
                    "",
                ),
            },
            FaultFile::CameraOutliers {
                fraction,
                from_s,
                until_s,
            } => {
                within(c, &key("camera_outliers.from_s"), from_s, t, "s");
                within(c, &key("camera_outliers.until_s"), until_s, t, "s");
                if until_s < from_s {
                    c.fail(&key("camera_outliers.until_s"), "must not be before from_s");
                }
                Fault::CameraOutliers {
                    fraction: within(
                        c,
                        &key("camera_outliers.fraction"),
                        fraction,
                        ranges::FRACTION,
                        "",
                    ),
                    from_s,
                    until_s,
                }
            }
            FaultFile::CameraNoise {
                noise_mm,
                from_s,
                until_s,
            } => {
                within(c, &key("camera_noise.from_s"), from_s, t, "s");
                within(c, &key("camera_noise.until_s"), until_s, t, "s");
                if until_s < from_s {
                    c.fail(&key("camera_noise.until_s"), "must not be before from_s");
                }
                Fault::CameraNoise {
                    noise: mm(within(
                        c,
                        &key("camera_noise.noise_mm"),
                        noise_mm,
                        ranges::NOISE_MM,
                        "mm",
                    )),
                    from_s,
                    until_s,
                }
            }
            FaultFile::ProtectiveStop { arm: a, at_s } => Fault::ProtectiveStop {
                arm: arm(a),
                at_s: within(c, &key("protective_stop.at_s"), at_s, t, "s"),
            },
        };
        cfg.faults.push(fault);
    }

    let expect = file.expect.as_ref().map(|e| expect(e, c));
    let substitutions = file
        .substitutions
        .as_ref()
        .and_then(|s| substitutions(s, dir, c));
    let plugins: Vec<PathBuf> = file.plugins.iter().map(|p| dir.join(p)).collect();
    let tree = file.tree.as_ref().map(|t| dir.join(t));

    // The simulator's own consistency checks (the plate on the table, ...), once every value
    // is in range.
    if read_cleanly
        && c.problems.is_empty()
        && let Err(hoist_sim::SimError::Config { field, reason }) = cfg.validate()
    {
        let (key, reason) = sim_field_key(&field, file, reason);
        c.fail(&key, reason);
    }
    if !c.problems.is_empty() {
        return None;
    }
    Some(Scenario {
        name: file.name.clone(),
        source: None,
        tree,
        sim: cfg,
        planner: file.planner.clone(),
        expect,
        substitutions,
        plugins,
        time_limit_s,
        file: file.clone(),
    })
}

/// The scenario key of a simulator field, and the reason as the file's author reads it: a
/// plate placed by default (no `center_mm` in the file) that misses the table is the plate's
/// size or the pin's position, not a `center_mm` the file does not have.
fn sim_field_key(field: &str, file: &ScenarioFile, reason: String) -> (String, String) {
    let key = match field {
        "plate.center" if file.plate.center_mm.is_none() => {
            return (
                "plate".to_owned(),
                format!(
                    "placed by default (under the pulley pin, beside the table's far edge), {}: check h_mm, l_mm, w_mm, pulley.pin_mm and table, or give center_mm",
                    reason.replace("the plate at", "its centre at")
                ),
            );
        }
        "plate.center" => "plate.center_mm",
        "plate.h" => "plate.h_mm",
        "plate.l" => "plate.l_mm",
        "plate.w" => "plate.w_mm",
        "sim.dt" => "sim.rate_hz",
        other => other,
    };
    (key.to_owned(), reason)
}

fn expect(v: &Value, c: &mut Checks) -> Expect {
    let mut e = Expect::default();
    let Value::Object(map) = v else {
        c.fail("expect", "must be a mapping of checks");
        return e;
    };
    for (key, val) in map {
        let path = format!("expect.{key}");
        match key.as_str() {
            "status" => match val.as_str() {
                Some(s @ ("success" | "failure")) => e.status = Some(s.to_owned()),
                _ => c.fail(&path, format!("must be success or failure, got {val}")),
            },
            "flipped" => match val.as_bool() {
                Some(b) => e.flipped = Some(b),
                None => c.fail(&path, format!("must be true or false, got {val}")),
            },
            "failure" => {
                let Value::Object(f) = val else {
                    c.fail(&path, "must be {node: NAME, reason: TEXT}");
                    continue;
                };
                let mut fe = FailureExpect::default();
                for (k, v) in f {
                    match (k.as_str(), v.as_str()) {
                        ("node", Some(s)) => fe.node = Some(s.to_owned()),
                        ("reason", Some(s)) => fe.reason = Some(s.to_owned()),
                        ("node" | "reason", None) => {
                            c.fail(&format!("{path}.{k}"), "must be a string")
                        }
                        _ => c.fail(
                            &format!("{path}.{k}"),
                            "unknown key (expected node or reason)",
                        ),
                    }
                }
                e.failure = Some(fe);
            }
            "nodes" => {
                let Value::Object(nodes) = val else {
                    c.fail(&path, "must map node names to statuses");
                    continue;
                };
                for (name, status) in nodes {
                    match status.as_str().map(str::to_ascii_lowercase) {
                        Some(s) if NODE_STATUSES.contains(&s.as_str()) => {
                            e.nodes.push((name.clone(), s))
                        }
                        _ => c.fail(
                            &format!("{path}.{name}"),
                            format!("must be one of {}, got {status}", NODE_STATUSES.join(", ")),
                        ),
                    }
                }
            }
            field => {
                let root = field.split('.').next().unwrap_or_default();
                if !REPORT_ROOTS.contains(&root) {
                    c.fail(
                        &path,
                        format!(
                            "unknown check: expected status, flipped, failure, nodes or a report field under {}",
                            REPORT_ROOTS.join(", ")
                        ),
                    );
                    continue;
                }
                match bound(val) {
                    Ok(b) => e.fields.push((field.to_owned(), b)),
                    Err(m) => c.fail(&path, m),
                }
            }
        }
    }
    e
}

fn bound(v: &Value) -> Result<Bound, String> {
    let Value::Object(map) = v else {
        return Ok(Bound::Equals(v.clone()));
    };
    let mut min = None;
    let mut max = None;
    for (k, x) in map {
        let n = x
            .as_f64()
            .ok_or_else(|| format!("{k} must be a number, got {x}"))?;
        match k.as_str() {
            "min" => min = Some(n),
            "max" => max = Some(n),
            "eq" => return Ok(Bound::Equals(x.clone())),
            _ => return Err(format!("unknown bound '{k}' (expected min, max or eq)")),
        }
    }
    if let (Some(lo), Some(hi)) = (min, max)
        && lo > hi
    {
        return Err(format!("min {lo} is above max {hi}"));
    }
    if min.is_none() && max.is_none() {
        return Err("a bound needs min, max or eq".to_owned());
    }
    Ok(Bound::Range { min, max })
}

fn substitutions(v: &Value, dir: &Path, c: &mut Checks) -> Option<Substitutions> {
    match v {
        Value::String(p) => Some(Substitutions::File(dir.join(p))),
        Value::Object(map) => {
            for k in map.keys() {
                if k != "TestNodeConfigs" && k != "SubstitutionRules" {
                    c.fail(
                        &format!("substitutions.{k}"),
                        "unknown key (BehaviorTree.CPP rules have TestNodeConfigs and SubstitutionRules)",
                    );
                }
            }
            if !map.contains_key("SubstitutionRules") {
                c.fail("substitutions", "needs SubstitutionRules");
            }
            Some(Substitutions::Inline(v.clone()))
        }
        _ => {
            c.fail("substitutions", "must be a file path or the rules inline");
            None
        }
    }
}
