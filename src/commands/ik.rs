//! `hoist ik`: JSON lines of flange poses in, JSON lines of all IK solutions out.
//!
//! Each input line is `{"pose": [16 numbers]}`, a 4×4 homogeneous matrix in row-major order:
//! world ← flange (`--frame world`, the default) or the UR controller's base ← flange
//! (`--frame base`, as URScript). Each output line is `{"solutions": [[q1..q6], ...]}` (rad,
//! canonical: every joint in (−π, π]); an unreachable pose gives `{"solutions": []}`. Blank
//! lines are skipped. The first malformed line stops the command with its line number and
//! exit code 2.

use std::io::{BufRead, Read, Write};

use hoist_robot::{ArmId, Layout, Robot, ik};
use nalgebra::{Matrix3, Matrix4, Rotation3, UnitQuaternion};
use serde::Deserialize;

use crate::cli::{ArmArg, IkArgs, IkFrame};
use crate::exit::Outcome;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Request {
    pose: Vec<f64>,
}

/// Run `hoist ik` on stdin/stdout.
pub fn run(args: &IkArgs) -> Outcome {
    let stdin = std::io::stdin();
    let stdout = std::io::stdout();
    match run_on(args, stdin.lock(), &mut stdout.lock()) {
        Ok(()) => Outcome::Success,
        Err(msg) => {
            eprintln!("error: {msg}");
            Outcome::BadInput
        }
    }
}

/// The longest request line (bytes): a pose is about 200; a line that never ends (`< /dev/zero`)
/// must not grow without bound.
const MAX_LINE_BYTES: u64 = 64 * 1024;

fn run_on(args: &IkArgs, mut input: impl BufRead, out: &mut impl Write) -> Result<(), String> {
    let robot = Robot::new(Layout::default()).map_err(|e| e.to_string())?;
    let arm = match args.arm {
        ArmArg::Left => ArmId::Left,
        ArmArg::Right => ArmId::Right,
    };
    let mut bytes = Vec::new();
    for n in 1.. {
        bytes.clear();
        let read = (&mut input)
            .take(MAX_LINE_BYTES + 1)
            .read_until(b'\n', &mut bytes)
            .map_err(|e| format!("stdin line {n}: {e}"))?;
        if read == 0 {
            break;
        }
        if bytes.len() as u64 > MAX_LINE_BYTES {
            return Err(format!(
                "stdin line {n}: longer than {MAX_LINE_BYTES} bytes"
            ));
        }
        let line = std::str::from_utf8(&bytes)
            .map_err(|_| format!("stdin line {n}: not UTF-8 text"))?
            .trim_end_matches(['\n', '\r']);
        if line.trim().is_empty() {
            continue;
        }
        let pose = parse_pose(line).map_err(|e| format!("stdin line {n}: {e}"))?;
        // The CLI's contract is the flange pose; world poses go through the arm's base.
        let base_pose = match args.frame {
            IkFrame::Base => pose,
            IkFrame::World => robot.base(arm).inv_mul(&pose),
        };
        let sols = ik::solve(&base_pose);
        let list: Vec<[f64; 6]> = sols.iter().map(|s| s.q).collect();
        let json = serde_json::json!({ "solutions": list });
        writeln!(out, "{json}").map_err(|e| format!("stdout: {e}"))?;
    }
    out.flush().map_err(|e| format!("stdout: {e}"))
}

/// Parse and check one request line into a rigid transform.
fn parse_pose(line: &str) -> Result<nalgebra::Isometry3<f64>, String> {
    let req: Request = serde_json::from_str(line).map_err(|e| {
        format!(
            "column {}: {} (expected {{\"pose\": [16 numbers, 4x4 row-major]}})",
            e.column(),
            e
        )
    })?;
    if req.pose.len() != 16 {
        return Err(format!(
            "\"pose\" has {} numbers, expected 16 (a 4x4 matrix, row-major)",
            req.pose.len()
        ));
    }
    let m = Matrix4::from_row_slice(&req.pose);
    let last = [m[(3, 0)], m[(3, 1)], m[(3, 2)], m[(3, 3)]];
    if (last[0].abs() + last[1].abs() + last[2].abs() + (last[3] - 1.0).abs()) > 1e-9 {
        return Err(format!(
            "\"pose\" last row is {last:?}, expected [0, 0, 0, 1]"
        ));
    }
    let r: Matrix3<f64> = m.fixed_view::<3, 3>(0, 0).into_owned();
    let ortho = (r.transpose() * r - Matrix3::identity()).norm();
    if ortho > 1e-6 || r.determinant() < 0.0 {
        return Err(format!(
            "\"pose\" rotation is not a proper rotation matrix (|RᵀR − I| = {ortho:.2e}, det = {:.4})",
            r.determinant()
        ));
    }
    let rot = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    Ok(nalgebra::Isometry3::from_parts(
        nalgebra::Translation3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]),
        rot,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run_text(frame: IkFrame, text: &str) -> Result<String, String> {
        let args = IkArgs {
            arm: ArmArg::Left,
            frame,
        };
        let mut out = Vec::new();
        run_on(&args, text.as_bytes(), &mut out)?;
        Ok(String::from_utf8(out).unwrap())
    }

    #[test]
    fn base_frame_pose_gives_solutions_that_reach_it() {
        let q = [0.3, -1.1, 0.7, -0.4, 1.3, 2.2];
        let t = hoist_robot::fk::flange_pose(&q).to_homogeneous();
        let flat: Vec<f64> = (0..16).map(|i| t[(i / 4, i % 4)]).collect();
        let out = run_text(
            IkFrame::Base,
            &serde_json::json!({ "pose": flat }).to_string(),
        )
        .unwrap();
        let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
        let sols = v["solutions"].as_array().unwrap();
        assert_eq!(sols.len(), 4, "ur-analytic-ik finds 4 for this pose");
        assert!(sols.iter().any(|s| {
            s.as_array()
                .unwrap()
                .iter()
                .zip(q)
                .all(|(a, b)| (a.as_f64().unwrap() - b).abs() < 1e-9)
        }));
    }

    #[test]
    fn absurd_translations_and_endless_lines_are_answered() {
        // Issue 16: 1e155 gave 8 solutions of null joints; a line without end grew unbounded.
        let far = "{\"pose\": [1,0,0,1e155, 0,1,0,0, 0,0,1,0, 0,0,0,1]}\n";
        assert_eq!(
            run_text(IkFrame::World, far).unwrap(),
            "{\"solutions\":[]}\n"
        );
        let endless = "[".repeat(MAX_LINE_BYTES as usize + 10);
        let err = run_text(IkFrame::Base, &endless).unwrap_err();
        assert_eq!(
            err,
            format!("stdin line 1: longer than {MAX_LINE_BYTES} bytes")
        );
    }

    #[test]
    fn bad_line_names_its_number() {
        let good = "{\"pose\": [1,0,0,0.3, 0,1,0,0.1, 0,0,1,0.2, 0,0,0,1]}";
        let err =
            run_text(IkFrame::Base, &format!("{good}\n\n{{\"pose\": [1, 2]}}\n")).unwrap_err();
        assert!(
            err.starts_with("stdin line 3:") && err.contains("16"),
            "{err}"
        );
        let err = run_text(
            IkFrame::Base,
            "{\"pose\": [2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}",
        )
        .unwrap_err();
        assert!(err.contains("rotation"), "{err}");
        let err = run_text(IkFrame::Base, "{\"pos\": []}").unwrap_err();
        assert!(err.starts_with("stdin line 1: column"), "{err}");
    }
}
