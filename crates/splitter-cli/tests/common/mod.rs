//! What the CLI's end-to-end tests share: running the binary, a scratch
//! folder per test, and the bounds every `simulate` summary must keep.

#![allow(dead_code)] // each test binary uses its own subset

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `splitter ARGS`, its output captured.
pub fn splitter(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_splitter"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// A fresh, empty directory for one test's files (`suite` keeps the test
/// binaries, which run at the same time, apart).
pub fn scratch(suite: &str, name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("splitter-{suite}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The process's standard error as text.
pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Runs `splitter simulate ARGS -o OUT` and asserts it succeeded.
pub fn simulate(args: &[&str], out: &Path) {
    let mut all = vec!["simulate"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["-o", out.to_str().unwrap()]);
    let run = splitter(&all);
    assert!(run.status.success(), "{args:?}: {}", stderr(&run));
}

/// Reads a `simulate -o fall.json` summary and checks what every fall must
/// keep: its schema, at least `min_bodies` bodies, no more asleep than
/// there are, true corners at most 2.5 mm under the floor (the floor
/// guard's 2 mm plus the collider's 0.5 mm inset), and no shard more than
/// 1 mm into a wall, the frame or the held glass.
pub fn fall_summary(path: &Path, min_bodies: u64) -> serde_json::Value {
    let doc: serde_json::Value = serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap();
    assert_eq!(doc["schema"], "splitter.fall/1");
    let bodies = doc["bodies"].as_u64().unwrap();
    assert!(bodies >= min_bodies, "{doc}");
    assert!(doc["asleep"].as_u64().unwrap() <= bodies);
    let floor = doc["max_floor_penetration_m"].as_f64().unwrap();
    assert!((0.0..=0.0025).contains(&floor), "{doc}");
    for key in [
        "max_wall_overlap_m",
        "max_frame_overlap_m",
        "max_held_overlap_m",
    ] {
        let v = doc[key].as_f64().unwrap();
        assert!((0.0..=0.001).contains(&v), "{key}: {doc}");
    }
    doc
}
