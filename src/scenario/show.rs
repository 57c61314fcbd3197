//! `hoist scenario show FILE`: a loaded scenario as YAML, every default filled in, in the
//! file's units (mm, deg, kg, N, s) — what the run will use. The layout's defaults are SI
//! (`hoist_robot::Layout`); here they are shown in mm, rounded to the nanometre so that the
//! conversion's last-bit noise does not show.

use super::Scenario;
use super::file::{
    ArmsFile, CameraFile, ComFile, ComName, HookFile, PulleyFile, ScenarioFile, TableFile,
};

fn mm(m: f64) -> f64 {
    (m * 1e9).round() / 1e6
}

fn deg(rad: f64) -> f64 {
    (rad.to_degrees() * 1e9).round() / 1e9
}

fn point(p: &nalgebra::Point3<f64>) -> [f64; 3] {
    [mm(p.x), mm(p.y), mm(p.z)]
}

/// The scenario's file with every absent key set to what the run uses.
pub fn resolved(s: &Scenario) -> ScenarioFile {
    let mut f = s.file.clone();
    let cfg = &s.sim;
    let layout = &cfg.layout;
    let p = &mut f.plate;
    p.mu_table.get_or_insert(cfg.plate.mu_table);
    p.mu_finger.get_or_insert(cfg.plate.mu_finger);
    p.com.get_or_insert(ComFile::Named(ComName::Center));
    p.hook.get_or_insert(HookFile::TopLeft);
    let [cx, cy] = cfg
        .plate
        .center
        .unwrap_or_else(|| cfg.plate.default_center(layout));
    p.center_mm.get_or_insert([mm(cx), mm(cy)]);
    let c = &cfg.crane;
    let q = f.pulley.get_or_insert_with(PulleyFile::default);
    q.falls.get_or_insert(layout.falls);
    q.pin_mm.get_or_insert(point(&layout.pulley_pin));
    q.guide_mm.get_or_insert(point(&layout.guide_sheave));
    q.efficiency.get_or_insert(c.efficiency);
    q.guide_friction.get_or_insert(c.guide_friction);
    q.rope_diameter_mm.get_or_insert(mm(c.rope_diameter));
    q.bridle_mm
        .get_or_insert(mm(c.bridle_len.unwrap_or(cfg.plate.l)));
    q.slack_mm.get_or_insert(mm(c.slack));
    q.hanging_mm.get_or_insert(mm(c.hanging.unwrap_or(
        layout.guide_sheave.z - layout.table.top_z + hoist_sim::config::DEFAULT_COILED_M,
    )));
    let t = f.table.get_or_insert_with(TableFile::default);
    t.top_mm.get_or_insert(mm(layout.table.top_z));
    t.x_mm.get_or_insert(layout.table.x.map(mm));
    t.y_mm.get_or_insert(layout.table.y.map(mm));
    let cam = f.camera.get_or_insert_with(CameraFile::default);
    cam.noise_mm.get_or_insert(mm(cfg.camera.noise));
    cam.dropout.get_or_insert(cfg.camera.dropout);
    cam.position_mm
        .get_or_insert(point(&layout.camera.position));
    cam.look_at_mm.get_or_insert(point(&layout.camera.look_at));
    cam.fov_deg.get_or_insert(deg(layout.camera.fov_y));
    cam.width_px.get_or_insert(layout.camera.width_px);
    cam.height_px.get_or_insert(layout.camera.height_px);
    let a = f.arms.get_or_insert_with(ArmsFile::default);
    a.left_q_deg.get_or_insert(cfg.initial_q[0].map(deg));
    a.right_q_deg.get_or_insert(cfg.initial_q[1].map(deg));
    f
}

/// [`resolved`] as YAML.
pub fn to_yaml(s: &Scenario) -> Result<String, String> {
    serde_saphyr::to_string(&resolved(s)).map_err(|e| e.to_string())
}
