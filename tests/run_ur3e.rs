//! `hoist run --backend ur3e` against two fake UR3e controllers on loopback (ephemeral ports):
//! trees/ur3e_smoke.xml moves both arms, works both grippers and reads both wrists; a
//! protective stop and a dropped connection injected during the pull halt the tree with the
//! back end's reason while the gripper holding the rope stays closed.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use hoist_robot::{ArmId, Layout};
use hoist_ur3e::rtde::RuntimeState;
use hoist_ur3e::{FakeController, FakeSettings};

use crate::support::repo;

/// The rope's diameter as the fake's gripper sees it (m).
const ROPE_M: f64 = 0.012;

/// Two fakes, both arms at the layout's home, the rope between the left fingers' path.
fn fakes() -> (FakeController, FakeController) {
    let home = Layout::default().home;
    let start = |arm: ArmId| {
        FakeController::start(FakeSettings {
            initial_q: home[arm.index()],
            unlock_delay_s: 0.0,
            gripper_activation_s: 0.05,
            ..FakeSettings::default()
        })
        .expect("fake controller on ephemeral ports")
    };
    let (left, right) = (start(ArmId::Left), start(ArmId::Right));
    left.set_object_between_fingers(Some(ROPE_M));
    (left, right)
}

/// A robot file for the two fakes (timeouts loosened for a loaded 2-core machine).
fn robot_file(dir: &Path, left: &FakeController, right: &FakeController) -> PathBuf {
    let arm = |f: &FakeController, y: f64, roll: f64| {
        let p = f.ports();
        format!(
            "    host: 127.0.0.1\n    ports: {{rtde: {}, secondary: {}, realtime: {}, dashboard: {}, gripper: {}}}\n    base: {{xyz_mm: [0, {y}, 1610.5], rpy_deg: [{roll}, 0, 0]}}\n    joint_speed_limit_deg_s: 180\n    tcp_force_limit_n: 30\n",
            p.rtde, p.secondary, p.realtime, p.dashboard, p.gripper
        )
    };
    let text = format!(
        "arms:\n  left:\n{}  right:\n{}settings:\n  watchdog_ms: 200\n  stream_timeout_ms: 150\n  connect_timeout_ms: 3000\n  reconnect: {{attempts: 2, initial_backoff_ms: 50, max_backoff_ms: 200}}\n",
        arm(left, 258.5, -135.0),
        arm(right, -258.5, 135.0)
    );
    let path = dir.join("robot.yaml");
    std::fs::write(&path, text).expect("write the robot file");
    path
}

fn start_run(robot: &Path, report: &Path) -> Child {
    Command::new(env!("CARGO_BIN_EXE_hoist"))
        .args([
            "run",
            "trees/ur3e_smoke.xml",
            "--backend",
            "ur3e",
            "--robot",
        ])
        .arg(robot)
        .arg("--report")
        .arg(report)
        .arg("--quiet")
        .current_dir(repo())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start hoist run")
}

fn finish(child: Child) -> (i32, String) {
    let out = child.wait_with_output().expect("hoist run ends");
    (
        out.status.code().unwrap_or(-1),
        format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ),
    )
}

fn read_report(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).expect("report written")).expect("JSON")
}

/// The rope is still between closed fingers on the left controller.
fn assert_rope_held(left: &FakeController) {
    let (width, object) = left.gripper();
    assert!(
        object && (width - ROPE_M).abs() < 1e-3,
        "the left gripper let go of the rope: width {width} m, object {object}"
    );
}

/// Wait until the left arm is pulling (its base joint past 160° on the way from 154° to 188°).
fn wait_for_the_pull(left: &FakeController) {
    let started = left.wait_until(Duration::from_secs(60), |v| {
        v.gripper_obj == 2 && v.q[0] > 160f64.to_radians()
    });
    assert!(
        started,
        "the pull never started: {}",
        left.side_channel("state")
    );
}

#[test]
fn smoke_tree_moves_both_arms_works_both_grippers_and_reads_force() {
    let (left, right) = fakes();
    left.set_tcp_wrench([0.0, 0.0, -12.0, 0.0, 0.0, 0.0]);
    let dir = tempfile::tempdir().expect("tmp");
    let robot = robot_file(dir.path(), &left, &right);
    let report = dir.path().join("report.json");
    let (code, out) = finish(start_run(&robot, &report));
    assert_eq!(code, 0, "{out}");
    let r = read_report(&report);
    assert_eq!(r["status"], "success", "{r:#}");
    assert_eq!(r["run"]["backend"], "ur3e");
    let bb = &r["blackboard"];
    assert_eq!(bb["left_holds"], true, "{bb}");
    assert_eq!(
        bb["right_holds"], false,
        "the right gripper closed on nothing: {bb}"
    );
    let f = bb["left_force_n"].as_f64().expect("left force read");
    assert!((f - 12.0).abs() < 1e-6, "{bb}");
    assert!(
        bb["right_force_n"].as_f64().expect("right force") < 1e-6,
        "{bb}"
    );
    assert!(r["summary"]["max_hand_force_n"].as_f64().unwrap_or(0.0) >= 12.0 - 1e-6);
    // Where the arms really are: the left at the end of the pull, the right back home.
    let low = [187.96, -34.35, 78.01, 38.45, 45.55, 101.19].map(f64::to_radians);
    let home = Layout::default().home[1];
    for (q, want) in [
        (left.joint_positions(), low),
        (right.joint_positions(), home),
    ] {
        let err = q
            .iter()
            .zip(want)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(err < 0.01, "{q:?} is not {want:?}");
    }
    assert_rope_held(&left);
}

#[test]
fn protective_stop_halts_the_tree_and_the_rope_stays_held() {
    let (left, right) = fakes();
    let dir = tempfile::tempdir().expect("tmp");
    let robot = robot_file(dir.path(), &left, &right);
    let report = dir.path().join("report.json");
    let child = start_run(&robot, &report);
    wait_for_the_pull(&left);
    left.protective_stop("collision (injected by the test)");
    let (code, out) = finish(child);
    assert_eq!(code, 1, "{out}");
    let r = read_report(&report);
    assert_eq!(r["status"], "failure");
    let reason = r["failure"]["reason"].as_str().unwrap_or_default();
    assert!(reason.contains("left arm: protective stop"), "{r:#}");
    assert!(
        r["failure"]["node"]
            .as_str()
            .unwrap_or_default()
            .ends_with("pull"),
        "{r:#}"
    );
    assert_rope_held(&left);
    // The arm stopped where the stop caught it, short of the pull's end.
    assert!(left.joint_positions()[0] < 186f64.to_radians());
}

#[test]
fn dropped_connection_halts_the_tree_and_the_rope_stays_held() {
    let (left, right) = fakes();
    let dir = tempfile::tempdir().expect("tmp");
    let robot = robot_file(dir.path(), &left, &right);
    let report = dir.path().join("report.json");
    let child = start_run(&robot, &report);
    wait_for_the_pull(&left);
    left.drop_connections(Duration::from_secs(3));
    let (code, out) = finish(child);
    assert_eq!(code, 1, "{out}");
    let r = read_report(&report);
    let reason = r["failure"]["reason"].as_str().unwrap_or_default();
    assert!(reason.contains("left arm: connection lost"), "{r:#}");
    assert_rope_held(&left);
    // The control program's watchdog stops the arm once the host has gone quiet.
    assert!(
        left.wait_until(Duration::from_secs(2), |v| v.runtime
            == RuntimeState::Stopped),
        "the control program kept running: {}",
        left.side_channel("state")
    );
    let q0 = left.joint_positions()[0];
    std::thread::sleep(Duration::from_millis(300));
    assert!(
        (left.joint_positions()[0] - q0).abs() < 1e-6,
        "the arm kept moving"
    );
    assert!(q0 < 186f64.to_radians(), "the arm ran its pull to the end");
}

/// docs/real-robot.md's dry run, as written: two `hoist ur3e fake-controller` processes (the
/// left one started with the rope between its fingers, `--object-mm 12`; without it the smoke
/// tree's grasp fails, which the guide once did not say) and `ur3e/robot.example.yaml` with
/// their port offsets — only the timeouts loosened for a loaded test machine.
#[test]
fn the_guides_dry_run_passes_with_the_cli_fakes() {
    use std::io::{BufRead, BufReader};
    // Offsets away from the guide's 0 and 100 and from other test processes, 100 apart as
    // in the guide (the script ports 30002–30004 are neighbours).
    let base = 1000 + (std::process::id() % 150) as u16 * 5;
    let start = |offset: u16, object: bool| {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_hoist"));
        cmd.args([
            "ur3e",
            "fake-controller",
            "--port-offset",
            &offset.to_string(),
        ]);
        if object {
            cmd.args(["--object-mm", "12"]);
        }
        let mut child = cmd
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("start a fake controller");
        // Keep reading its stdout (a closed pipe would fail the fake's next line).
        let (tx, rx) = std::sync::mpsc::channel();
        let stdout = child.stdout.take().unwrap();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines() {
                let _ = tx.send(line.unwrap_or_default());
            }
        });
        let first = rx.recv_timeout(Duration::from_secs(30)).unwrap_or_default();
        if !first.starts_with("fake UR3e controller on") {
            let _ = child.kill();
            let out = child.wait_with_output().unwrap();
            panic!("{first}{}", String::from_utf8_lossy(&out.stderr));
        }
        child
    };
    let mut fakes = [start(base, true), start(base + 100, false)];
    let example = std::fs::read_to_string(repo().join("ur3e/robot.example.yaml")).unwrap();
    let text = example
        .replace(
            "port_offset: 100\n",
            &format!("port_offset: {}\n", base + 100),
        )
        .replace("port_offset: 0\n", &format!("port_offset: {base}\n"))
        .replace("watchdog_ms: 100", "watchdog_ms: 200")
        .replace("stream_timeout_ms: 20 ", "stream_timeout_ms: 150 ")
        .replace("connect_timeout_ms: 2000", "connect_timeout_ms: 5000");
    assert!(
        text.contains(&format!("port_offset: {base}\n"))
            && text.contains(&format!("port_offset: {}\n", base + 100)),
        "{text}"
    );
    let dir = tempfile::tempdir().unwrap();
    let robot = dir.path().join("robot.yaml");
    std::fs::write(&robot, text).unwrap();
    let report = dir.path().join("report.json");
    let (code, out) = finish(start_run(&robot, &report));
    for f in &mut fakes {
        let _ = f.kill();
        let _ = f.wait();
    }
    assert_eq!(code, 0, "{out}");
    assert_eq!(read_report(&report)["blackboard"]["left_holds"], true);
}
