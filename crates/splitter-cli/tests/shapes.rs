//! `--outline` and `--shape` end to end: shaped panes in every format,
//! the rectangle's corners equal to the default pane, bad outlines exit 2
//! with one line naming the problem and write nothing.

mod common;

use common::{fall_summary, simulate, splitter, stderr};

fn scratch(name: &str) -> std::path::PathBuf {
    common::scratch("shapes", name)
}

#[test]
fn the_rectangles_corners_as_an_outline_give_the_default_fracture() {
    for (extra, corners) in [
        (&[][..], "0,0 1.4,0 1.4,1.4 0,1.4"),
        (&[][..], "0,1.4 1.4,1.4 1.4,0 0,0"),
        (
            &["--glass", "laminated", "--strike", "0.7,0.7,60"][..],
            "0,0 1.4,0 1.4,1.4 0,1.4",
        ),
    ] {
        let mut default = vec!["break", "--seed", "3", "--velocity", "30"];
        default.extend_from_slice(extra);
        let mut shaped = default.clone();
        shaped.extend_from_slice(&["--outline", corners]);
        let (a, b) = (splitter(&default), splitter(&shaped));
        assert!(a.status.success() && b.status.success(), "{}", stderr(&b));
        assert_eq!(a.stdout, b.stdout, "{corners} {extra:?}");
        let doc: serde_json::Value = serde_json::from_slice(&a.stdout).unwrap();
        assert!(doc["pane"].get("outline").is_none());
    }
}

#[test]
fn a_shaped_pane_writes_its_outline_in_every_format() {
    let dir = scratch("formats");
    for shape in ["circle", "ellipse", "arch", "rounded", "car"] {
        let out = splitter(&[
            "break",
            "--shape",
            shape,
            "--width",
            "1.0",
            "--height",
            "0.8",
            "--velocity",
            "30",
        ]);
        assert!(out.status.success(), "{shape}: {}", stderr(&out));
        let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let outline = doc["pane"]["outline"].as_array().expect("pane.outline");
        assert!(outline.len() >= 8, "{shape}");
        for p in outline {
            let (x, y) = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
            assert!(
                (0.0..=1.0).contains(&x) && (0.0..=0.8).contains(&y),
                "{shape}"
            );
        }
        let area: f64 = doc["fragments"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f["area"].as_f64().unwrap())
            .sum();
        assert!(area < 0.8, "{shape}: pieces cover more than the outline");
        for ext in ["svg", "png", "glb"] {
            let path = dir.join(format!("{shape}.{ext}"));
            let out = splitter(&[
                "break",
                "--shape",
                shape,
                "--width",
                "1.0",
                "--height",
                "0.8",
                "-o",
                path.to_str().unwrap(),
            ]);
            assert!(out.status.success(), "{shape}.{ext}: {}", stderr(&out));
            let bytes = std::fs::read(&path).unwrap();
            assert!(bytes.len() > 100, "{shape}.{ext}");
            if ext == "svg" {
                assert!(String::from_utf8(bytes)
                    .unwrap()
                    .contains("<polygon points="));
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_outlines_exit_2_with_one_line_and_write_nothing() {
    let dir = scratch("bad");
    let path = dir.join("out.json");
    // The count is checked first: 4097 vertices at all.
    let many = "0,0 ".repeat(4097);
    for (args, says) in [
        (vec!["--outline", "0,0 1,0"], "at least 3"),
        (vec!["--outline", "0,0 1,0 NaN,1"], "vertex 2"),
        (vec!["--outline", "0,0 1,0 inf,1"], "vertex 2"),
        (vec!["--outline", "0,0 1,1 1,0 0,1"], "edge 0"),
        (
            vec!["--outline", "0,0 1,0 1,1 0.5,1 1,0.5 0,1"],
            "intersects itself",
        ),
        (vec!["--outline", "0,0 0.5,0.5 1,1"], "no area"),
        (
            vec!["--outline", "0,0 1,0 1,1 0.99999999,1 0,1"],
            "tolerance",
        ),
        (vec!["--outline", many.trim()], "at most 4096"),
        (vec!["--outline", "0,0 1,0 x,1"], "expected the outline"),
        (
            vec!["--outline", "0,0 1,0 0,1", "--width", "2"],
            "cannot be used with",
        ),
        (vec!["--shape", "star"], "unknown shape"),
        (
            vec!["--shape", "arch", "--width", "1", "--height", "0.4"],
            "arch",
        ),
        (
            vec![
                "--shape",
                "circle",
                "--width",
                "1",
                "--height",
                "1",
                "--at",
                "0.05,0.05",
            ],
            "outside the outline",
        ),
        (
            vec![
                "--outline",
                "0,0 1,0 1,1 0.6,1 0.6,0.3 0.4,0.3 0.4,1 0,1",
                "--at",
                "0.5,0.6",
            ],
            "outside the outline",
        ),
    ] {
        let mut all = vec!["break", "-o", path.to_str().unwrap()];
        all.extend(args.iter().copied());
        let out = splitter(&all);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!path.exists(), "{args:?} wrote a file");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `simulate` on a shaped pane: the room's opening is closed around the
/// outline (splitter-sim's fill), the summary is as for a rectangle and no
/// shard ends in the wall, the frame (the fill among it) or the held glass.
#[test]
fn simulate_takes_a_shape_and_writes_a_fall_summary() {
    let dir = scratch("simulate-shape");
    let path = dir.join("fall.json");
    let args = ["--shape", "circle", "--velocity", "30", "--seed", "1"];
    simulate(&[&args[..], &["--seconds", "5"]].concat(), &path);
    fall_summary(&path, 6);
    // The animated glTF as well.
    let glb = dir.join("fall.glb");
    simulate(&["--shape", "arch", "--seconds", "1"], &glb);
    assert_eq!(&std::fs::read(&glb).unwrap()[..4], b"glTF");
    // A strike outside the outline is refused as for `break`.
    let out = splitter(&["simulate", "--shape", "circle", "--at", "0.02,0.02"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bench_takes_a_shape() {
    let out = splitter(&[
        "bench",
        "--shape",
        "circle",
        "--strikes",
        "3",
        "--velocity",
        "30",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let line: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(line["fragments"].as_f64().unwrap() > 1.0);
}
