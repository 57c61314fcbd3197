//! The console view of a finished run: the pulling actions in the form of the paper's Table III
//! (one column per action: arm, distance, force, planning time), then one line of outcome.

use comfy_table::presets::UTF8_FULL_CONDENSED;
use comfy_table::{CellAlignment, Table};
use hoist_robot::ArmId;

use super::document::Report;
use super::records::PullKind;

/// Actions per table block; longer runs continue in another block.
const COLUMNS: usize = 10;

fn fmt(x: Option<f64>, digits: usize) -> String {
    x.map_or_else(|| "-".to_owned(), |v| format!("{v:.digits$}"))
}

/// The table and the outcome lines, ready to print.
pub fn render(report: &Report) -> String {
    let mut out = String::new();
    for (block, pulls) in report.pulls.chunks(COLUMNS).enumerate() {
        let first = block * COLUMNS + 1;
        let mut t = Table::new();
        t.load_style(UTF8_FULL_CONDENSED);
        let mut header = vec!["Item".to_owned()];
        header.extend((0..pulls.len()).map(|i| (first + i).to_string()));
        t.set_header(header);
        let row = |name: &str, f: &dyn Fn(&super::PullRecord) -> String| {
            let mut r = vec![name.to_owned()];
            r.extend(pulls.iter().map(f));
            r
        };
        t.add_row(row("Actn. Arm", &|p| {
            let arm = match p.arm {
                ArmId::Left => "Lft",
                ArmId::Right => "Rgt",
            };
            match p.kind {
                PullKind::Pull => arm.to_owned(),
                PullKind::Regrip => format!("{arm} (regrip)"),
            }
        }));
        t.add_row(row("Distance (mm)", &|p| format!("{:.1}", p.distance_mm)));
        t.add_row(row("Force (N)", &|p| format!("{:.2}", p.force_n)));
        t.add_row(row("Tilt after (deg)", &|p| fmt(p.tilt_after_deg, 1)));
        t.add_row(row("Time (s)", &|p| format!("{:.3}", p.planning_s.total())));
        for c in 1..=pulls.len() {
            if let Some(col) = t.column_mut(c) {
                col.set_cell_alignment(CellAlignment::Right);
            }
        }
        out.push_str(&t.to_string());
        out.push('\n');
    }
    if let Some(tb) = &report.tumble {
        out.push_str(&format!(
            "tumble: {} states, largest push {} N, planned in {:.3} s\n",
            tb.points.len(),
            fmt(tb.max_push_force_n, 1),
            tb.planning_s
        ));
    }
    let p = &report.plate;
    let s = &report.summary;
    let flipped = match p.flipped {
        Some(true) => " (flipped)",
        Some(false) => " (not flipped)",
        None => "",
    };
    out.push_str(&format!(
        "plate: tilt {}° → {}°{flipped}; max hand force {} N; rope drops {}\n",
        fmt(p.initial_tilt_deg, 1),
        fmt(p.final_tilt_deg, 1),
        fmt(s.max_hand_force_n, 1),
        s.rope_drops
            .map_or_else(|| "-".to_owned(), |n| n.to_string()),
    ));
    let factor = if s.wall_time_s > 0.0 && s.sim_time_s > 0.0 {
        format!(" ({:.0}× real time)", s.sim_time_s / s.wall_time_s)
    } else {
        String::new()
    };
    out.push_str(&format!(
        "time: {:.1} s on the {} clock in {:.2} s wall{factor}; planning {:.3} s\n",
        s.sim_time_s,
        report.run.backend.as_deref().unwrap_or("back end's"),
        s.wall_time_s,
        s.planning_time_s
    ));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::{PullKind, PullRecord, Status};

    #[test]
    fn one_column_per_action() {
        let mut r = Report::failed_before_start("t.xml", "x");
        r.status = Status::Success;
        r.pulls = (0..12)
            .map(|i| {
                let arm = if i % 2 == 0 {
                    ArmId::Right
                } else {
                    ArmId::Left
                };
                PullRecord {
                    distance_mm: 400.0 + i as f64,
                    force_n: 8.25,
                    ..PullRecord::new(arm, PullKind::Pull)
                }
            })
            .collect();
        let text = render(&r);
        assert!(text.contains("Actn. Arm"), "{text}");
        assert!(text.contains("Rgt") && text.contains("Lft"), "{text}");
        assert!(text.contains("411.0"), "{text}");
        // Twelve actions: a block of ten and a block of two, numbered on.
        assert_eq!(text.matches("Distance (mm)").count(), 2, "{text}");
        assert!(text.contains(" 12 "), "{text}");
        assert!(text.contains("max hand force - N"), "{text}");
    }
}
