//! Any bytes as a scenario file: load it (every problem collected), and when it loads, print it
//! with `hoist scenario show`'s resolution, load that again, and build its simulated world.
//! Must never panic, hang or run out of memory (errors are fine).
#![no_main]

use std::path::Path;

use hoist::scenario::{load_str, show};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(s) = load_str(text, Path::new("fuzz.yaml"), Path::new("."), &[]) else { return };
    let shown = show::to_yaml(&s).expect("a loaded scenario prints");
    let again = load_str(&shown, Path::new("shown.yaml"), Path::new("."), &[])
        .unwrap_or_else(|e| panic!("the shown scenario does not load: {e}\n{shown}"));
    assert_eq!(again.planner, s.planner);
    let _ = s.build_sim();
});
