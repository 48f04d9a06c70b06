//! The `splitter` binary end to end: formats, exit codes, no partial files.

mod common;

use std::process::Command;

use common::{fall_summary, simulate, splitter, stderr};

fn scratch(name: &str) -> std::path::PathBuf {
    common::scratch("cli", name)
}

#[test]
fn break_writes_the_fracture_schema_to_stdout() {
    let out = splitter(&["break", "--velocity", "20", "--seed", "1"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["schema"], "splitter.fracture/1");
    assert_eq!(doc["pane"]["width"], 1.4);
    assert_eq!(doc["pane"]["thickness"], 0.006);
    let strike = &doc["strikes"][0];
    assert_eq!(strike["at"], serde_json::json!([0.7, 0.7]));
    assert_eq!(strike["velocity"], 20.0);
    assert_eq!(strike["seed"], 1);
    assert_eq!(strike["broke"], true);
    let cracks = doc["cracks"].as_array().unwrap();
    assert!(cracks.len() > 50);
    for c in cracks {
        let c = c.as_array().unwrap();
        assert_eq!(c.len(), 2);
        assert_eq!(c[0].as_array().unwrap().len(), 2);
    }
    // One [t0, t1] per crack, seconds, the front running from the impact
    // at 1500 m/s: never before the straight run from it.
    let times = doc["crack_times"].as_array().unwrap();
    let strikes = doc["crack_strikes"].as_array().unwrap();
    assert_eq!(times.len(), cracks.len());
    assert_eq!(strikes.len(), cracks.len());
    for (c, t) in cracks.iter().zip(times) {
        for end in 0..2 {
            let (x, y) = (c[end][0].as_f64().unwrap(), c[end][1].as_f64().unwrap());
            let earliest = (x - 0.7).hypot(y - 0.7) / 1500.0;
            assert!(t[end].as_f64().unwrap() >= earliest * (1.0 - 1e-9));
        }
        assert!(
            t[1].as_f64() >= t[0].as_f64(),
            "a grown crack runs from its first point"
        );
    }
    assert!(strikes.iter().all(|s| s == 0));
    let fragments = doc["fragments"].as_array().unwrap();
    let area: f64 = fragments.iter().map(|f| f["area"].as_f64().unwrap()).sum();
    assert!((area - 1.96).abs() < 1e-9, "areas sum to {area}");
    assert!(fragments.iter().any(|f| f["loose"] == true));
    for f in fragments {
        assert!(f["outer"].as_array().unwrap().len() >= 3);
        assert!(f["holes"].is_array() && f["cracks"].is_array() && f["id"].is_u64());
    }
}

#[test]
fn json_keeps_full_float_precision() {
    let out = splitter(&["break", "--at", "0.123456789012345,0.7", "--velocity", "15"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["strikes"][0]["at"][0].as_f64(), Some(0.123456789012345));
}

#[test]
fn an_unbroken_pane_is_one_held_fragment() {
    let out = splitter(&["break", "--velocity", "1"]);
    assert!(out.status.success());
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["strikes"][0]["broke"], false);
    assert_eq!(doc["cracks"].as_array().unwrap().len(), 0);
    let fragments = doc["fragments"].as_array().unwrap();
    assert_eq!(fragments.len(), 1);
    assert_eq!(fragments[0]["loose"], false);
}

#[test]
fn the_extension_picks_the_format() {
    let dir = scratch("formats");
    for (name, magic) in [
        ("a.json", b"{".as_slice()),
        ("a.svg", b"<svg".as_slice()),
        ("a.png", b"\x89PNG".as_slice()),
        ("a.glb", b"glTF".as_slice()),
    ] {
        let path = dir.join(name);
        let out = splitter(&["break", "--seed", "3", "-o", path.to_str().unwrap()]);
        assert!(out.status.success(), "{name}: {}", stderr(&out));
        let bytes = std::fs::read(&path).unwrap();
        assert!(bytes.starts_with(magic), "{name}");
    }
    // No temporary file is left behind.
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 4, "{names:?}");
}

#[test]
fn bad_input_exits_2_with_one_line_and_writes_nothing() {
    let dir = scratch("bad");
    let target = dir.join("out.json");
    let t = target.to_str().unwrap();
    let txt = dir.join("out.txt");
    let svg = dir.join("g.svg");
    let (txt, svg) = (txt.to_str().unwrap(), svg.to_str().unwrap());
    let cases: &[&[&str]] = &[
        &["break", "--velocity", "NaN", "-o", t],
        &["break", "--velocity", "inf", "-o", t],
        &["break", "--velocity", "-3", "-o", t],
        &["break", "--velocity", "2500", "-o", t],
        &["break", "--width", "0", "-o", t],
        &["break", "--height", "-1", "-o", t],
        &["break", "--thickness", "0", "-o", t],
        &["break", "--thickness", "0.0004", "-o", t],
        &["break", "--thickness", "2.2e-308", "-o", t],
        &["break", "--width", "100", "--height", "0.5", "-o", t],
        &["break", "--at", "2,0.5", "-o", t],
        &["break", "--at", "0.5", "-o", t],
        &["break", "--at", "a,b", "-o", t],
        &["break", "--velocity", "fast", "-o", t],
        &["break", "-o", txt],
        &["gallery", "-o", svg],
        &["bench", "--strikes", "0"],
        &["bench", "--step-scale", "0"],
        &["bench", "--velocity", "NaN"],
    ];
    for args in cases {
        let out = splitter(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        let err = stderr(&out);
        assert!(!err.trim().is_empty(), "{args:?}: silent");
        assert!(out.stdout.is_empty(), "{args:?}: wrote to stdout");
    }
    // Our own validation errors are exactly one line and name the value.
    let out = splitter(&["break", "--velocity", "2500", "-o", t]);
    let err = stderr(&out);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("2500") && err.contains("2000"), "{err}");
    let out = splitter(&["break", "--at", "2,0.5"]);
    assert!(stderr(&out).contains("off the pane"));
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        0,
        "a file was written"
    );
}

#[test]
fn clap_errors_are_one_line_too() {
    let cases: &[&[&str]] = &[
        &["break", "--velocity", "fast"],
        &["break", "--width"],
        &["break", "--colour", "red"],
        &["brake"],
        &[],
        &["bench", "--strikes", "-1"],
        &["break", "--at", "0.1,0.2", "extra"],
    ];
    for args in cases {
        let out = splitter(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        let err = stderr(&out);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("error: "), "{args:?}: {err}");
    }
    // clap's suggestion stays on the line.
    assert!(stderr(&splitter(&["brake"])).contains("'break'"));
}

#[test]
fn negative_zero_is_a_point_on_the_frame() {
    for args in [
        ["break", "--strike", "-0.0,0.5,20"],
        ["break", "--at", "-0.0,0.5"],
    ] {
        let out = splitter(&args);
        assert!(out.status.success(), "{args:?}: {}", stderr(&out));
        let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(json["strikes"][0]["at"][0].as_f64(), Some(0.0), "{args:?}");
    }
    // Truly negative is still off the pane.
    let out = splitter(&["break", "--at", "-0.1,0.5"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("off the pane"));
}

#[test]
fn help_states_the_limits_and_the_exit_codes() {
    for cmd in [&["--help"][..], &["break", "--help"], &["bench", "--help"]] {
        let out = splitter(cmd);
        assert!(out.status.success());
        let text = String::from_utf8(out.stdout).unwrap();
        for needle in [
            "0.5 to 100 mm",
            "250 000 pieces",
            "1 a file could not be written",
            "2 bad input",
        ] {
            assert!(text.contains(needle), "{cmd:?}: no '{needle}' in {text}");
        }
    }
}

#[test]
fn a_failed_run_leaves_an_existing_file_untouched() {
    let dir = scratch("keep");
    let path = dir.join("keep.json");
    std::fs::write(&path, b"precious").unwrap();
    let out = splitter(&["break", "--velocity", "-1", "-o", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(std::fs::read(&path).unwrap(), b"precious");
}

#[test]
fn bench_prints_one_json_line() {
    let out = splitter(&["bench", "--strikes", "5", "--velocity", "20"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.trim_end().lines().count(), 1);
    let line: serde_json::Value = serde_json::from_str(text.trim()).unwrap();
    for key in ["median_us", "p95_us", "segments", "fragments"] {
        assert!(line[key].as_f64().unwrap() > 0.0, "{key}");
    }
    assert_eq!(line["strikes"], 5);
    let all_pairs = splitter(&[
        "bench",
        "--strikes",
        "3",
        "--all-pairs",
        "--step-scale",
        "0.5",
    ]);
    assert!(all_pairs.status.success());
}

#[test]
fn gallery_draws_one_png() {
    let dir = scratch("gallery");
    let path = dir.join("gallery.png");
    let out = splitter(&["gallery", "-o", path.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    let bytes = std::fs::read(&path).unwrap();
    assert!(bytes.starts_with(b"\x89PNG"));
    // Width and height from the IHDR chunk: a 4 × 2 grid of panels.
    let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
    assert!(w > 1500 && h > 800 && w > h, "{w}×{h}");
}

#[test]
fn help_is_there_with_units() {
    for cmd in ["break", "gallery", "bench"] {
        let out = splitter(&[cmd, "--help"]);
        assert!(out.status.success());
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(
            text.contains("metres") || text.contains("m/s"),
            "{cmd}: {text}"
        );
    }
}

#[test]
fn a_closed_stdout_is_not_a_panic() {
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_splitter"))
        .args(["break", "--velocity", "40"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // the reader goes away, as with `| head -c 1`
    let out = child.wait_with_output().unwrap();
    assert_ne!(out.status.code(), Some(101), "panicked: {}", stderr(&out));
    assert!(!stderr(&out).contains("panicked"), "{}", stderr(&out));
}

#[test]
fn simulate_writes_a_fall_summary_measured_from_the_final_poses() {
    let dir = scratch("simulate");
    let path = dir.join("fall.json");
    simulate(
        &["--velocity", "20", "--seed", "2", "--seconds", "5"],
        &path,
    );
    let doc = fall_summary(&path, 6);
    assert!(doc["max_shard_overlap_m"].as_f64().unwrap() >= 0.0);
    let (median, p90) = (
        doc["step_ms"]["median"].as_f64().unwrap(),
        doc["step_ms"]["p90"].as_f64().unwrap(),
    );
    assert!(median > 0.0 && p90 >= median, "{doc}");
    assert_eq!(doc["seconds"], 5.0);
}

#[test]
fn simulate_rejects_bad_input_with_exit_code_2() {
    let dir = scratch("simulate-bad");
    let glb = dir.join("fall.glb");
    let svg = dir.join("fall.svg");
    let txt = dir.join("fall.txt");
    for args in [
        vec!["simulate", "--seconds", "0"],
        vec!["simulate", "--seconds", "nan"],
        vec!["simulate", "--projectile-mass", "-1"],
        vec!["simulate", "--velocity", "-3"],
        vec!["simulate", "--release", "later"],
        vec!["simulate", "-o", svg.to_str().unwrap()],
        vec!["simulate", "-o", txt.to_str().unwrap()],
        vec!["simulate", "--seconds", "61", "-o", glb.to_str().unwrap()],
        vec!["simulate", "--seconds", "-1", "-o", glb.to_str().unwrap()],
        vec!["simulate", "--seconds", "inf", "-o", glb.to_str().unwrap()],
        vec!["simulate", "--seconds", "nan", "-o", glb.to_str().unwrap()],
    ] {
        let out = splitter(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert_eq!(
            stderr(&out).lines().count(),
            1,
            "{args:?}: {}",
            stderr(&out)
        );
    }
    assert!(!glb.exists() && !svg.exists() && !txt.exists());
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        0,
        "nothing written"
    );
}

/// The JSON chunk of a `.glb` and its binary chunk.
fn glb_chunks(bytes: &[u8]) -> (serde_json::Value, &[u8]) {
    let word = |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()) as usize;
    assert_eq!(&bytes[0..4], b"glTF");
    assert_eq!(word(8), bytes.len());
    let json_len = word(12);
    let json = serde_json::from_slice(&bytes[20..20 + json_len]).unwrap();
    (json, &bytes[28 + json_len..])
}

/// Accessor `index` of a `.glb` as floats.
fn glb_floats(json: &serde_json::Value, bin: &[u8], index: usize) -> Vec<f32> {
    let accessor = &json["accessors"][index];
    let view = &json["bufferViews"][accessor["bufferView"].as_u64().unwrap() as usize];
    let start = view["byteOffset"].as_u64().unwrap() as usize;
    let len = view["byteLength"].as_u64().unwrap() as usize;
    bin[start..start + len]
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes(b.try_into().unwrap()))
        .collect()
}

#[test]
fn simulate_writes_an_animated_glb_with_a_30_hz_track_per_falling_shard() {
    let dir = scratch("simulate-glb");
    let path = dir.join("fall.glb");
    simulate(
        &["--velocity", "25", "--seed", "2", "--seconds", "3"],
        &path,
    );
    let bytes = std::fs::read(&path).unwrap();
    let (json, bin) = glb_chunks(&bytes);
    let animation = &json["animations"][0];
    assert_eq!(animation["name"], "fall");
    assert_eq!(json["animations"].as_array().unwrap().len(), 1);
    let nodes = json["nodes"].as_array().unwrap();
    let falling: Vec<usize> = (0..nodes.len())
        .filter(|&i| nodes[i]["extras"].get("end_pose").is_some())
        .collect();
    assert!(falling.len() > 5, "{} falling", falling.len());
    assert!(falling.len() < nodes.len(), "some glass stays held");
    let channels = animation["channels"].as_array().unwrap();
    assert_eq!(channels.len(), 2 * falling.len());
    let mut moved = 0;
    for channel in channels {
        let node = channel["target"]["node"].as_u64().unwrap() as usize;
        assert!(falling.contains(&node), "held glass is static");
        let sampler = &animation["samplers"][channel["sampler"].as_u64().unwrap() as usize];
        assert_eq!(sampler["interpolation"], "LINEAR");
        let input = sampler["input"].as_u64().unwrap() as usize;
        let times = glb_floats(&json, bin, input);
        assert_eq!(json["accessors"][input]["min"][0].as_f64(), Some(0.0));
        assert_eq!(
            json["accessors"][input]["max"][0].as_f64().unwrap() as f32,
            3.0
        );
        assert!(times.windows(2).all(|w| w[1] > w[0]), "strictly increasing");
        // Kept keyframes lie on the 30 Hz grid.
        assert!(times
            .iter()
            .all(|t| ((t * 30.0).round() - t * 30.0).abs() < 1e-3));
        let output = glb_floats(&json, bin, sampler["output"].as_u64().unwrap() as usize);
        let end_pose = &nodes[node]["extras"]["end_pose"];
        if channel["target"]["path"] == "rotation" {
            assert_eq!(output.len(), 4 * times.len());
            for q in output.chunks_exact(4) {
                let norm = q.iter().map(|v| v * v).sum::<f32>().sqrt();
                assert!((norm - 1.0).abs() < 1e-5, "{q:?}");
            }
            // The last keyframe is the simulator's final rotation, bit for
            // bit (serde_json's parser may miss the nearest double by an
            // ulp, so the JSON's numbers are compared in single precision).
            let last = &output[output.len() - 4..];
            let end: Vec<f32> = (0..4)
                .map(|k| end_pose["rotation"][k].as_f64().unwrap() as f32)
                .collect();
            assert_eq!(last, end);
        } else {
            assert_eq!(output.len(), 3 * times.len());
            let (first, last) = (&output[..3], &output[output.len() - 3..]);
            if (0..3).any(|k| (first[k] - last[k]).abs() > 0.1) {
                moved += 1;
            }
        }
    }
    assert!(
        moved * 2 > falling.len(),
        "most shards fell: {moved} of {}",
        falling.len()
    );
}

#[test]
fn simulate_glb_leaves_out_only_exact_repeats_of_shards_at_rest() {
    let dir = scratch("simulate-glb-rest");
    let path = dir.join("fall.glb");
    simulate(
        &["--velocity", "25", "--seed", "2", "--seconds", "8"],
        &path,
    );
    let bytes = std::fs::read(&path).unwrap();
    let (json, bin) = glb_chunks(&bytes);
    let animation = &json["animations"][0];
    let full = 8 * 30 + 1;
    let mut shorter = 0;
    for channel in animation["channels"].as_array().unwrap() {
        let sampler = &animation["samplers"][channel["sampler"].as_u64().unwrap() as usize];
        let times = glb_floats(&json, bin, sampler["input"].as_u64().unwrap() as usize);
        let width = if channel["target"]["path"] == "rotation" {
            4
        } else {
            3
        };
        let values = glb_floats(&json, bin, sampler["output"].as_u64().unwrap() as usize);
        assert!(times.len() <= full);
        if times.len() < full {
            shorter += 1;
        }
        // Where a 30 Hz keyframe was left out, the keyframes either side of
        // the gap are equal: the shard did not move in between.
        for (k, w) in times.windows(2).enumerate() {
            if w[1] - w[0] > 1.5 / 30.0 {
                let (a, b) = (
                    &values[k * width..][..width],
                    &values[(k + 1) * width..][..width],
                );
                let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(a), bits(b), "a gap over a moving shard at {} s", w[0]);
            }
        }
    }
    assert!(
        shorter > 0,
        "after 8 s some shard is asleep and its repeats are left out"
    );
}

#[test]
fn simulate_glb_is_the_same_bytes_every_run() {
    let dir = scratch("simulate-glb-twice");
    let run = |name: &str| {
        let path = dir.join(name);
        let out = splitter(&[
            "simulate",
            "--strike",
            "0.7,0.7,30",
            "--strike",
            "0.3,1.1,12",
            "--seed",
            "5",
            "--seconds",
            "2",
            "--shard-contacts",
            "--convex-parts",
            "-o",
            path.to_str().unwrap(),
        ]);
        assert!(out.status.success(), "{}", stderr(&out));
        std::fs::read(path).unwrap()
    };
    let (a, b) = (run("a.glb"), run("b.glb"));
    assert!(a.len() > 10_000);
    assert!(a == b, "two runs of the same fall differ");
}
