//! Second stage: range checks on the parsed file and conversion to SI — the simulator's
//! [`SimConfig`] and the planner's [`PlannerSettings`]. Every problem is collected with its key
//! path, so a file with several mistakes reports them all at once.

use std::path::{Path, PathBuf};

use hoist_robot::ArmId;
use hoist_sim::{Com, Fault, HookCorner, Obstacle, SimConfig};
use nalgebra::{Point3, Vector3};
use serde_json::Value;

use super::expect::{Bound, Expect, FailureExpect, NODE_STATUSES, REPORT_ROOTS};
use super::file::{ArmFile, ComFile, ComName, FaultFile, HookFile, ScenarioFile};
use super::{PlannerSettings, Scenario, Substitutions};

/// Collected problems: (key path, message).
#[derive(Default)]
pub struct Checks {
    pub problems: Vec<(String, String)>,
}

impl Checks {
    fn fail(&mut self, key: impl Into<String>, message: impl Into<String>) {
        self.problems.push((key.into(), message.into()));
    }

    fn positive(&mut self, key: &str, v: f64) -> f64 {
        if !(v.is_finite() && v > 0.0) {
            self.fail(key, format!("must be positive, got {v}"));
        }
        v
    }

    fn non_negative(&mut self, key: &str, v: f64) -> f64 {
        if !(v.is_finite() && v >= 0.0) {
            self.fail(key, format!("must not be negative, got {v}"));
        }
        v
    }

    fn within(&mut self, key: &str, v: f64, lo: f64, hi: f64, what: &str) -> f64 {
        if !(v.is_finite() && v >= lo && v <= hi) {
            self.fail(key, format!("must be in {what}, got {v}"));
        }
        v
    }

    fn finite<const N: usize>(&mut self, key: &str, v: [f64; N]) -> [f64; N] {
        if v.iter().any(|x| !x.is_finite()) {
            self.fail(key, "must be finite numbers");
        }
        v
    }

    fn weights(&mut self, key: &str, w: [f64; 3]) -> [f64; 3] {
        if w.iter().any(|x| !(x.is_finite() && *x >= 0.0)) {
            self.fail(key, format!("weights must not be negative, got {w:?}"));
        } else if w.iter().all(|x| *x == 0.0) {
            self.fail(key, "weights must not all be zero");
        }
        w
    }
}

fn mm(v: f64) -> f64 {
    v * 1e-3
}

fn point_mm(v: [f64; 3]) -> Point3<f64> {
    Point3::new(mm(v[0]), mm(v[1]), mm(v[2]))
}

fn arm(a: ArmFile) -> ArmId {
    match a {
        ArmFile::Left => ArmId::Left,
        ArmFile::Right => ArmId::Right,
    }
}

/// Check `file` and build the scenario; `dir` resolves relative paths.
pub fn build(file: &ScenarioFile, dir: &Path) -> (Option<Scenario>, Checks) {
    let mut c = Checks::default();
    let mut cfg = SimConfig::default();

    // plate
    let p = &file.plate;
    let plate = &mut cfg.plate;
    plate.h = mm(c.positive("plate.h_mm", p.h_mm));
    plate.l = mm(c.positive("plate.l_mm", p.l_mm));
    plate.w = mm(c.positive("plate.w_mm", p.w_mm));
    plate.mass_kg = c.positive("plate.mass_kg", p.mass_kg);
    plate.mu_table = c.within("plate.mu_table", p.mu_table, 0.0, 2.0, "[0, 2]");
    plate.mu_finger = c.within("plate.mu_finger", p.mu_finger, 0.0, 2.0, "[0, 2]");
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
        let v = c.finite("plate.center_mm", v);
        [mm(v[0]), mm(v[1])]
    });

    // pulley
    if let Some(q) = &file.pulley {
        if let Some(f) = q.falls {
            if f == 0 || f > 12 {
                c.fail("pulley.falls", format!("must be between 1 and 12, got {f}"));
            }
            cfg.layout.falls = f;
        }
        if let Some(v) = q.pin_mm {
            cfg.layout.pulley_pin = point_mm(c.finite("pulley.pin_mm", v));
        }
        if let Some(v) = q.guide_mm {
            cfg.layout.guide_sheave = point_mm(c.finite("pulley.guide_mm", v));
        }
        let cr = &mut cfg.crane;
        if let Some(v) = q.efficiency {
            if !(v > 0.0 && v <= 1.0) {
                c.fail("pulley.efficiency", format!("must be in (0, 1], got {v}"));
            }
            cr.efficiency = v;
        }
        if let Some(v) = q.guide_friction {
            cr.guide_friction = c.within("pulley.guide_friction", v, 0.0, 2.0, "[0, 2]");
        }
        if let Some(v) = q.rope_diameter_mm {
            cr.rope_diameter = mm(c.within("pulley.rope_diameter_mm", v, 1.0, 50.0, "[1, 50] mm"));
        }
        if let Some(v) = q.bridle_mm {
            if v.is_nan() || v <= 0.5 * p.l_mm {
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
            cr.slack = mm(c.non_negative("pulley.slack_mm", v));
        }
        if let Some(v) = q.hanging_mm {
            cr.hanging = Some(mm(c.positive("pulley.hanging_mm", v)));
        }
    }

    // table
    if let Some(t) = &file.table {
        if let Some(v) = t.top_mm {
            cfg.layout.table.top_z = mm(c.finite("table.top_mm", [v])[0]);
        }
        for (key, val, dst) in [
            ("table.x_mm", t.x_mm, &mut cfg.layout.table.x),
            ("table.y_mm", t.y_mm, &mut cfg.layout.table.y),
        ] {
            if let Some(v) = val {
                if v[0].is_nan() || v[1].is_nan() || v[0] >= v[1] {
                    c.fail(key, format!("must be [min, max] with min < max, got {v:?}"));
                }
                *dst = [mm(v[0]), mm(v[1])];
            }
        }
    }

    // camera
    if let Some(cam) = &file.camera {
        if let Some(v) = cam.noise_mm {
            cfg.camera.noise = mm(c.non_negative("camera.noise_mm", v));
        }
        if let Some(v) = cam.dropout {
            if !(0.0..1.0).contains(&v) {
                c.fail("camera.dropout", format!("must be in [0, 1), got {v}"));
            }
            cfg.camera.dropout = v;
        }
        let lc = &mut cfg.layout.camera;
        if let Some(v) = cam.position_mm {
            lc.position = point_mm(c.finite("camera.position_mm", v));
        }
        if let Some(v) = cam.look_at_mm {
            lc.look_at = point_mm(c.finite("camera.look_at_mm", v));
        }
        if (lc.look_at - lc.position).norm() < 1e-6 {
            c.fail(
                "camera.look_at_mm",
                "must differ from the camera's position",
            );
        }
        if let Some(v) = cam.fov_deg {
            lc.fov_y = c
                .within("camera.fov_deg", v, 1.0, 170.0, "[1, 170]°")
                .to_radians();
        }
        for (key, val, dst) in [
            ("camera.width_px", cam.width_px, &mut lc.width_px),
            ("camera.height_px", cam.height_px, &mut lc.height_px),
        ] {
            if let Some(v) = val {
                if !(1..=4096).contains(&v) {
                    c.fail(key, format!("must be in [1, 4096], got {v}"));
                }
                *dst = v;
            }
        }
    }

    // obstacles
    for (i, o) in file.obstacles.iter().enumerate() {
        let size = c.finite(&format!("obstacles[{i}].size_mm"), o.size_mm);
        if size.iter().any(|s| *s <= 0.0) {
            c.fail(
                format!("obstacles[{i}].size_mm"),
                format!("sizes must be positive, got {size:?}"),
            );
        }
        cfg.obstacles.push(Obstacle {
            center: point_mm(c.finite(&format!("obstacles[{i}].center_mm"), o.center_mm)),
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
                let q = q.map(f64::to_radians);
                for (j, v) in q.iter().enumerate() {
                    if !(v.is_finite() && v.abs() <= hoist_sim::arm::Q_LIMIT[j] + 1e-9) {
                        c.fail(
                            key,
                            format!(
                                "joint {} at {:.1}° exceeds ±{:.0}°",
                                j + 1,
                                v.to_degrees(),
                                hoist_sim::arm::Q_LIMIT[j].to_degrees()
                            ),
                        );
                    }
                }
                cfg.initial_q[i] = q;
            }
        }
    }

    // planner
    let mut planner = PlannerSettings::default();
    if let Some(pl) = &file.planner {
        if let Some(w) = pl.weights {
            planner.weights = c.weights("planner.weights", w);
        }
        if let Some(v) = pl.threshold_deg {
            if !(v > 0.0 && v < 90.0) {
                c.fail(
                    "planner.threshold_deg",
                    format!("must be in (0, 90)°, got {v}"),
                );
            }
            planner.threshold = v.to_radians();
        }
        if let Some(v) = pl.goal_samples {
            if v == 0 {
                c.fail("planner.goal_samples", "must be at least 1");
            }
            planner.goal_samples = v as usize;
        }
        if let Some(v) = pl.v_max_mm_s {
            planner.v_max = mm(c.positive("planner.v_max_mm_s", v));
        }
        if let Some(v) = pl.gamma_deg {
            planner.gamma = c
                .within("planner.gamma_deg", v, 1e-9, 180.0, "(0, 180]°")
                .to_radians();
        }
        if let Some(v) = pl.push_force_max_n {
            planner.push_force_max_n = c.positive("planner.push_force_max_n", v);
        }
        if let Some(v) = pl.hand_force_max_n {
            planner.hand_force_max_n = c.positive("planner.hand_force_max_n", v);
        }
        if let Some(v) = pl.seed {
            planner.seed = v;
        }
        if let Some(v) = pl.tilt_step_deg {
            planner.tilt_step = c
                .within("planner.tilt_step_deg", v, 0.1, 45.0, "[0.1, 45]°")
                .to_radians();
        }
        if let Some(w) = pl.tumble_weights {
            planner.tumble_weights = c.weights("planner.tumble_weights", w);
        }
    }
    cfg.seed = planner.seed;

    let mut time_limit_s = super::DEFAULT_TIME_LIMIT_S;
    if let Some(s) = &file.sim {
        if let Some(hz) = s.rate_hz {
            cfg.physics.dt = 1.0 / c.within("sim.rate_hz", hz, 100.0, 10_000.0, "[100, 10000] Hz");
        }
        if let Some(t) = s.time_limit_s {
            time_limit_s = c.positive("sim.time_limit_s", t);
        }
    }

    // faults
    for (i, f) in file.faults.iter().enumerate() {
        let key = |field: &str| format!("faults[{i}].{field}");
        let fault = match *f {
            FaultFile::GraspSlip {
                arm: a,
                grasp,
                after_s,
                hold_n,
            } => {
                if grasp == 0 {
                    c.fail(key("grasp_slip.grasp"), "grasps are counted from 1");
                }
                Fault::GraspSlip {
                    arm: arm(a),
                    grasp,
                    after_s: c.non_negative(&key("grasp_slip.after_s"), after_s),
                    hold_n: c.non_negative(&key("grasp_slip.hold_n"), hold_n),
                }
            }
            FaultFile::RopeLost { arm: a, at_s } => Fault::RopeLost {
                arm: a.map(arm),
                at_s: c.non_negative(&key("rope_lost.at_s"), at_s),
            },
            FaultFile::MotionFail {
                arm: a,
                motion,
                at_fraction,
            } => {
                if motion == 0 {
                    c.fail(key("motion_fail.motion"), "motions are counted from 1");
                }
                Fault::MotionFail {
                    arm: arm(a),
                    motion,
                    at_fraction: c.within(
                        &key("motion_fail.at_fraction"),
                        at_fraction,
                        0.0,
                        1.0,
                        "[0, 1]",
                    ),
                }
            }
            FaultFile::CameraOutliers {
                fraction,
                from_s,
                until_s,
            } => {
                if until_s < from_s {
                    c.fail(key("camera_outliers.until_s"), "must not be before from_s");
                }
                Fault::CameraOutliers {
                    fraction: c.within(
                        &key("camera_outliers.fraction"),
                        fraction,
                        0.0,
                        1.0,
                        "[0, 1]",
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
                if until_s < from_s {
                    c.fail(key("camera_noise.until_s"), "must not be before from_s");
                }
                Fault::CameraNoise {
                    noise: mm(c.non_negative(&key("camera_noise.noise_mm"), noise_mm)),
                    from_s,
                    until_s,
                }
            }
            FaultFile::ProtectiveStop { arm: a, at_s } => Fault::ProtectiveStop {
                arm: arm(a),
                at_s: c.non_negative(&key("protective_stop.at_s"), at_s),
            },
        };
        cfg.faults.push(fault);
    }

    let expect = file.expect.as_ref().map(|e| expect(e, &mut c));
    let substitutions = file
        .substitutions
        .as_ref()
        .map(|s| substitutions(s, dir, &mut c));
    let plugins: Vec<PathBuf> = file.plugins.iter().map(|p| dir.join(p)).collect();
    let tree = file.tree.as_ref().map(|t| dir.join(t));

    if c.problems.is_empty()
        && let Err(hoist_sim::SimError::Config { field, reason }) = cfg.validate()
    {
        c.fail(sim_field_key(&field), reason);
    }
    if !c.problems.is_empty() {
        return (None, c);
    }
    let scenario = Scenario {
        name: file.name.clone(),
        source: None,
        tree,
        sim: cfg,
        planner,
        expect,
        substitutions: substitutions.flatten(),
        plugins,
        time_limit_s,
    };
    (Some(scenario), c)
}

/// Map the simulator's own field names to scenario keys.
fn sim_field_key(field: &str) -> String {
    match field {
        "plate.center" => "plate.center_mm".to_owned(),
        "plate.h" => "plate.h_mm".to_owned(),
        "plate.l" => "plate.l_mm".to_owned(),
        "plate.w" => "plate.w_mm".to_owned(),
        "sim.dt" => "sim.rate_hz".to_owned(),
        other => other.to_owned(),
    }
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
                _ => c.fail(path, format!("must be success or failure, got {val}")),
            },
            "flipped" => match val.as_bool() {
                Some(b) => e.flipped = Some(b),
                None => c.fail(path, format!("must be true or false, got {val}")),
            },
            "failure" => {
                let Value::Object(f) = val else {
                    c.fail(path, "must be {node: NAME, reason: TEXT}");
                    continue;
                };
                let mut fe = FailureExpect::default();
                for (k, v) in f {
                    match (k.as_str(), v.as_str()) {
                        ("node", Some(s)) => fe.node = Some(s.to_owned()),
                        ("reason", Some(s)) => fe.reason = Some(s.to_owned()),
                        ("node" | "reason", None) => {
                            c.fail(format!("{path}.{k}"), "must be a string")
                        }
                        _ => c.fail(
                            format!("{path}.{k}"),
                            "unknown key (expected node or reason)",
                        ),
                    }
                }
                e.failure = Some(fe);
            }
            "nodes" => {
                let Value::Object(nodes) = val else {
                    c.fail(path, "must map node names to statuses");
                    continue;
                };
                for (name, status) in nodes {
                    match status.as_str().map(str::to_ascii_lowercase) {
                        Some(s) if NODE_STATUSES.contains(&s.as_str()) => {
                            e.nodes.push((name.clone(), s))
                        }
                        _ => c.fail(
                            format!("{path}.{name}"),
                            format!("must be one of {}, got {status}", NODE_STATUSES.join(", ")),
                        ),
                    }
                }
            }
            field => {
                let root = field.split('.').next().unwrap_or_default();
                if !REPORT_ROOTS.contains(&root) {
                    c.fail(
                        path,
                        format!(
                            "unknown check: expected status, flipped, failure, nodes or a report field under {}",
                            REPORT_ROOTS.join(", ")
                        ),
                    );
                    continue;
                }
                match bound(val) {
                    Ok(b) => e.fields.push((field.to_owned(), b)),
                    Err(m) => c.fail(path, m),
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
                        format!("substitutions.{k}"),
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
