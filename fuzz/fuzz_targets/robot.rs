//! Any bytes as a robot file: parse and check it (every problem collected). A file that loads
//! has only finite numbers in its poses. Must never panic.
#![no_main]

use std::path::Path;

use hoist_ur3e::RobotFile;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(f) = RobotFile::parse(text, Path::new("fuzz.yaml")) {
        for a in &f.arms {
            assert!(a.base.translation.vector.iter().all(|x| x.is_finite()));
            assert!(a.tcp.rotation.coords.iter().all(|x| x.is_finite()));
        }
    }
});
