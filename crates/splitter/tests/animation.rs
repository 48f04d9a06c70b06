//! `export::animated_glb` and `ShardTrack`: keyframes checked on the way
//! in, exact repeats left out, meshes about the centre of mass.

use splitter::export::{self, Pose, ShardTrack};
use splitter::{Error, Fracture, Model, Pane, Strike};

fn broken() -> Fracture {
    let pane = Pane::default();
    Fracture::of(
        &pane,
        &Strike::new(pane.center(), 30.0, 4),
        &Model::splitter_2004(),
    )
    .unwrap()
}

const REST: Pose = Pose {
    translation: [0.0, 0.85, 0.0],
    rotation: [0.0, 0.0, 0.0, 1.0],
};

fn track(fracture: &Fracture) -> ShardTrack {
    let fragment = fracture.fragments().iter().find(|f| f.loose).unwrap();
    ShardTrack::new(fragment, fracture.pane())
}

/// The JSON chunk of a `.glb`.
fn json_of(glb: &[u8]) -> serde_json::Value {
    let len = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
    serde_json::from_slice(&glb[20..20 + len]).unwrap()
}

#[test]
fn a_keyframe_out_of_order_or_not_finite_or_not_unit_is_rejected_and_not_kept() {
    let fracture = broken();
    let mut t = track(&fracture);
    t.push(0.0, REST).unwrap();
    t.push(0.1, REST).unwrap();
    let tilted = Pose {
        rotation: [0.0, 0.0, 0.6, 0.6],
        ..REST
    };
    let nan = Pose {
        translation: [f32::NAN, 0.0, 0.0],
        ..REST
    };
    for (time, pose) in [
        (0.1, REST),
        (0.05, REST),
        (f64::NAN, REST),
        (f64::INFINITY, REST),
        (1e300, REST),
        (0.2, tilted),
        (0.2, nan),
    ] {
        let e = t.push(time, pose).unwrap_err();
        assert!(
            matches!(e, Error::NotFinite { .. } | Error::OutOfRange { .. }),
            "{e}"
        );
        assert_eq!(t.keyframe_count(), 2, "{time} {pose:?}");
    }
    let mut first = track(&fracture);
    assert!(first.push(-0.1, REST).is_err());
    assert_eq!(first.keyframe_count(), 0);
}

#[test]
fn a_shard_at_rest_keeps_the_first_and_last_keyframe_of_its_rest() {
    let fracture = broken();
    let mut t = track(&fracture);
    for k in 0..10 {
        t.push(f64::from(k) / 30.0, REST).unwrap();
    }
    assert_eq!(t.keyframe_count(), 2);
    let moved = Pose {
        translation: [0.0, 0.5, 0.0],
        ..REST
    };
    t.push(10.0 / 30.0, moved).unwrap();
    assert_eq!(t.keyframe_count(), 3);
    // −0 is not 0 to a reader: the same numbers, other bits, are kept.
    let signed = Pose {
        rotation: [-0.0, 0.0, 0.0, 1.0],
        ..moved
    };
    t.push(11.0 / 30.0, signed).unwrap();
    t.push(12.0 / 30.0, moved).unwrap();
    assert_eq!(t.keyframe_count(), 5);
}

#[test]
fn an_animated_shard_is_a_mesh_about_its_centre_of_mass_placed_by_its_pose() {
    let fracture = broken();
    let mut t = track(&fracture);
    let turned = Pose {
        translation: [0.1, 0.2, 0.3],
        // 90° about z.
        rotation: [
            0.0,
            0.0,
            std::f32::consts::FRAC_1_SQRT_2,
            std::f32::consts::FRAC_1_SQRT_2,
        ],
    };
    t.push(0.0, REST).unwrap();
    t.push(0.5, turned).unwrap();
    let glb = export::animated_glb(&fracture, [0.0, 0.85, 0.0], &[t]);
    let json = json_of(&glb);
    let nodes = json["nodes"].as_array().unwrap();
    assert_eq!(nodes.len(), fracture.fragments().len() + 1);
    let held = &nodes[0];
    assert_eq!(held["translation"], serde_json::json!([0.0, 0.85f32, 0.0]));
    let node = nodes.last().unwrap();
    let c: Vec<f64> = (0..3)
        .map(|k| node["extras"]["center_of_mass_m"][k].as_f64().unwrap())
        .collect();
    // At rest the node sits at the centre of mass, in the world.
    let at: Vec<f64> = (0..3)
        .map(|k| node["translation"][k].as_f64().unwrap())
        .collect();
    assert!((at[0] - c[0]).abs() < 1e-6 && (at[1] - 0.85 - c[1]).abs() < 1e-6);
    // The mesh's bounds straddle the node's origin.
    let mesh = node["mesh"].as_u64().unwrap() as usize;
    let position = json["meshes"][mesh]["primitives"][0]["attributes"]["POSITION"]
        .as_u64()
        .unwrap() as usize;
    let (min, max) = (
        &json["accessors"][position]["min"],
        &json["accessors"][position]["max"],
    );
    for k in 0..2 {
        assert!(min[k].as_f64().unwrap() < 0.0 && max[k].as_f64().unwrap() > 0.0);
    }
    // One animation, a translation and a rotation channel, LINEAR, times
    // with min and max.
    let animation = &json["animations"][0];
    assert_eq!(animation["channels"].as_array().unwrap().len(), 2);
    let sampler = &animation["samplers"][0];
    assert_eq!(sampler["interpolation"], "LINEAR");
    let input = &json["accessors"][sampler["input"].as_u64().unwrap() as usize];
    assert_eq!(input["min"], serde_json::json!([0.0]));
    assert_eq!(input["max"], serde_json::json!([0.5]));
    assert_eq!(
        node["extras"]["end_pose"]["translation"],
        serde_json::json!([0.1f32, 0.2f32, 0.3f32])
    );
}

#[test]
fn without_tracks_there_is_no_animation_and_the_static_export_is_unchanged() {
    let fracture = broken();
    let json = json_of(&export::animated_glb(&fracture, [0.0; 3], &[]));
    assert!(json.get("animations").is_none());
    let plain = json_of(&export::glb(&fracture));
    assert!(plain.get("animations").is_none());
    assert_eq!(json["meshes"], plain["meshes"]);
    assert_eq!(json["accessors"], plain["accessors"]);
}
