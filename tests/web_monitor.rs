//! The web monitor in a real browser: `hoist run --monitor` of a short simulated run, headless
//! Chromium loads the page while the run goes on, and the page it ends with shows the tree's
//! node names, the statuses the stream sent (a node that failed, with its reason, and the
//! rest), the plate's tilt and the run's log. Without `chromium` (`.ci/run` installs it) the
//! test says so and passes.

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::support::{fixture, repo};

fn chromium() -> Option<&'static str> {
    ["chromium", "chromium-browser"].into_iter().find(|c| {
        Command::new(c)
            .arg("--version")
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success())
    })
}

#[test]
fn the_monitor_page_shows_the_run_in_chromium() {
    let Some(browser) = chromium() else {
        eprintln!("skipped: no chromium (apt-get install -y chromium)");
        return;
    };
    let mut run = Command::new(env!("CARGO_BIN_EXE_hoist"))
        .current_dir(repo())
        .arg("run")
        .arg(fixture("monitor/recover.xml"))
        .args(["--monitor", "127.0.0.1:0", "--pace", "0.1", "--quiet"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("hoist runs");
    let mut err = BufReader::new(run.stderr.take().unwrap());
    let mut line = String::new();
    let start = Instant::now();
    let url = loop {
        line.clear();
        assert!(
            err.read_line(&mut line).unwrap() > 0,
            "hoist ended without a monitor"
        );
        if let Some(u) = line.trim().strip_prefix("monitor: ") {
            break u.to_string();
        }
        assert!(start.elapsed() < Duration::from_secs(30));
    };
    let profile = tempfile::tempdir().unwrap();
    // Virtual time waits for the event stream, which ends with the run: the DOM is the page
    // as the whole run left it.
    let out = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
            "--virtual-time-budget=5000",
            "--dump-dom",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .arg(&url)
        .stderr(Stdio::null())
        .output()
        .expect("chromium runs");
    let status = run.wait().unwrap();
    assert!(status.success(), "the run failed");
    let dom = String::from_utf8_lossy(&out.stdout);
    for name in ["demo", "try_then_recover", "broken", "recovered", "Sleep"] {
        assert!(
            dom.contains(&format!(">{name}</text>")),
            "no node {name} in:\n{dom}"
        );
    }
    // uid 5 is the broken script (the fifth element): it failed and the tree moved on.
    assert!(
        dom.contains(r#"class="node k-action s-idle-failure" id="n5""#),
        "{dom}"
    );
    assert!(
        dom.contains(r#"class="node k-control s-idle-success" id="n1""#),
        "{dom}"
    );
    assert!(
        dom.contains("missing_key"),
        "the failure reason is not shown:\n{dom}"
    );
    let tilt = dom
        .split(r#"<b id="tilt">"#)
        .nth(1)
        .and_then(|s| s.split('<').next())
        .unwrap_or_default();
    assert!(
        tilt.ends_with('°') && tilt.trim_end_matches('°').parse::<f64>().is_ok(),
        "tilt shown as {tilt:?}"
    );
    assert!(dom.contains("run over: SUCCESS"), "{dom}");
    assert!(dom.contains(r#"class="badge SUCCESS""#), "{dom}");
}
