//! Shards as solids (meshes and mass properties) and their glTF export.

use splitter::{export, Fracture, MassProperties, Model, Pane, Shard, ShardMesh, Strike};
use std::collections::HashMap;

fn broken(velocity: f64, seed: u64) -> Fracture {
    let pane = Pane::default();
    let fracture = Fracture::of(
        &pane,
        &Strike::new(pane.center(), velocity, seed),
        &Model::splitter_2004(),
    )
    .unwrap();
    assert!(fracture.fragments().len() > 10);
    fracture
}

fn corner(mesh: &ShardMesh, i: u32) -> [f64; 3] {
    let p = &mesh.positions[3 * i as usize..3 * i as usize + 3];
    [p[0] as f64, p[1] as f64, p[2] as f64]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Enclosed volume by the divergence theorem, m³ (positive when the
/// triangles face outwards).
fn volume(mesh: &ShardMesh) -> f64 {
    let o = corner(mesh, 0);
    mesh.indices
        .chunks_exact(3)
        .map(|t| {
            let [a, b, c] = [corner(mesh, t[0]), corner(mesh, t[1]), corner(mesh, t[2])];
            dot(sub(a, o), cross(sub(b, o), sub(c, o))) / 6.0
        })
        .sum()
}

/// Every directed edge, keyed by its end positions, must meet its reverse
/// exactly once: the surface is closed and consistently oriented.
fn assert_watertight(mesh: &ShardMesh) {
    let key = |i: u32| {
        let p = &mesh.positions[3 * i as usize..3 * i as usize + 3];
        [p[0].to_bits(), p[1].to_bits(), p[2].to_bits()]
    };
    let mut balance: HashMap<_, i32> = HashMap::new();
    for t in mesh.indices.chunks_exact(3) {
        for k in 0..3 {
            let (a, b) = (key(t[k]), key(t[(k + 1) % 3]));
            *balance.entry((a, b)).or_default() += 1;
            *balance.entry((b, a)).or_default() -= 1;
        }
    }
    let open = balance.values().filter(|&&n| n != 0).count();
    assert_eq!(open, 0, "{open} directed edges without a reverse partner");
}

fn assert_normals_outward(mesh: &ShardMesh) {
    for t in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [corner(mesh, t[0]), corner(mesh, t[1]), corner(mesh, t[2])];
        let face = cross(sub(b, a), sub(c, a));
        for &i in t {
            let n = &mesh.normals[3 * i as usize..3 * i as usize + 3];
            let n = [n[0] as f64, n[1] as f64, n[2] as f64];
            assert!((dot(n, n) - 1.0).abs() < 1e-6, "normal not unit: {n:?}");
            // Rounding to f32 (about 6e-8 m here) may flip a sliver that
            // is exactly counter-clockwise in f64; its height stays below a
            // micron. Anything taller facing inwards is a wrong winding.
            let longest = [sub(b, a), sub(c, b), sub(a, c)]
                .iter()
                .map(|e| dot(*e, *e).sqrt())
                .fold(0.0, f64::max);
            let height = dot(n, face) / longest;
            assert!(
                height > -1e-6,
                "normal {n:?} against face {face:?} at {a:?} {b:?} {c:?}"
            );
        }
    }
}

#[test]
fn intact_pane_is_a_box_with_the_textbook_inertia() {
    let pane = Pane::default();
    let fracture = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
    let shard = fracture.shards().next().unwrap();
    let (w, h, t) = (pane.width, pane.height, pane.thickness);
    let mass = 2500.0 * w * h * t;
    let m = shard.mass;
    assert!((m.mass - mass).abs() < 1e-9 * mass);
    assert!((m.center[0] - w / 2.0).abs() < 1e-12 && (m.center[1] - h / 2.0).abs() < 1e-12);
    let expect = [
        mass * (h * h + t * t) / 12.0,
        mass * (w * w + t * t) / 12.0,
        mass * (w * w + h * h) / 12.0,
    ];
    for axis in 0..3 {
        let got = m.inertia[axis][axis];
        assert!(
            (got - expect[axis]).abs() < 1e-9 * expect[axis],
            "{got} vs {expect:?}"
        );
    }
    assert!(m.inertia[0][1].abs() < 1e-12 * expect[2]);
    assert!((volume(&shard.mesh) - w * h * t).abs() < 1e-6 * w * h * t);
    // Front and back faces map the pane onto the unit square.
    let mesh = &shard.mesh;
    let faces = (0..mesh.vertex_count()).filter(|&i| mesh.normals[3 * i + 2] != 0.0);
    let uv_max = faces
        .flat_map(|i| [mesh.uvs[2 * i], mesh.uvs[2 * i + 1]])
        .fold(0f32, f32::max);
    assert!((uv_max - 1.0).abs() < 1e-6, "{uv_max}");
}

#[test]
fn every_shard_is_closed_outward_and_holds_its_area_times_thickness() {
    for (velocity, seed) in [(20.0, 3), (25.0, 7), (40.0, 11)] {
        let fracture = broken(velocity, seed);
        let t = fracture.pane().thickness;
        for (fragment, shard) in fracture.fragments().iter().zip(fracture.shards()) {
            let mesh = &shard.mesh;
            assert_eq!(mesh.positions.len(), mesh.normals.len());
            assert_eq!(mesh.uvs.len() / 2, mesh.vertex_count());
            assert!(mesh
                .indices
                .iter()
                .all(|&i| (i as usize) < mesh.vertex_count()));
            let walls: usize = std::iter::once(&fragment.outer)
                .chain(&fragment.holes)
                .map(Vec::len)
                .sum();
            assert_eq!(
                mesh.triangle_count(),
                2 * fragment.triangles.len() + 2 * walls
            );
            assert_watertight(mesh);
            assert_normals_outward(mesh);
            let expected = fragment.area * t;
            let got = volume(mesh);
            // Rounding positions to f32 moves each face by up to an ulp
            // (6e-8 m below 1 m): the volume may change by surface × that.
            let perimeter: f64 = std::iter::once(&fragment.outer)
                .chain(&fragment.holes)
                .map(|ring| {
                    (0..ring.len())
                        .map(|i| ring[i].distance(ring[(i + 1) % ring.len()]))
                        .sum::<f64>()
                })
                .sum();
            let surface = 2.0 * fragment.area + perimeter * t;
            assert!(
                (got - expected).abs() < surface * 1.2e-7,
                "fragment {}: volume {got} vs {expected}",
                fragment.id
            );
        }
    }
}

/// The inertia of the whole pane about its centre, summed over the shards
/// with the parallel-axis theorem.
fn pane_inertia(shards: impl Iterator<Item = Shard>, about: [f64; 3]) -> (f64, [[f64; 3]; 3]) {
    let mut total = [[0.0; 3]; 3];
    let mut mass = 0.0;
    for shard in shards {
        let MassProperties {
            mass: m,
            center,
            inertia,
        } = shard.mass;
        let d = sub(center, about);
        let dd = dot(d, d);
        for i in 0..3 {
            for j in 0..3 {
                let delta = if i == j { 1.0 } else { 0.0 };
                total[i][j] += inertia[i][j] + m * (dd * delta - d[i] * d[j]);
            }
        }
        mass += m;
    }
    (mass, total)
}

#[test]
fn shard_masses_and_inertias_add_up_to_the_intact_pane() {
    let intact = Fracture::new(&Pane::default(), &Model::splitter_2004()).unwrap();
    let about = [0.7, 0.7, 0.0];
    let (mass0, inertia0) = pane_inertia(intact.shards(), about);
    for (velocity, seed) in [(20.0, 1), (35.0, 4)] {
        let (mass, inertia) = pane_inertia(broken(velocity, seed).shards(), about);
        assert!((mass - mass0).abs() < 1e-9 * mass0, "{mass} vs {mass0}");
        for i in 0..3 {
            for j in 0..3 {
                let scale = inertia0[2][2];
                assert!(
                    (inertia[i][j] - inertia0[i][j]).abs() < 1e-9 * scale,
                    "[{i}][{j}] {} vs {}",
                    inertia[i][j],
                    inertia0[i][j]
                );
            }
        }
    }
}

fn read_u32(bytes: &[u8], at: usize) -> usize {
    u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()) as usize
}

#[test]
fn glb_has_one_node_and_mesh_per_fragment_with_consistent_buffers() {
    let fracture = broken(30.0, 5);
    let bytes = export::glb(&fracture);
    assert_eq!(&bytes[0..4], b"glTF");
    assert_eq!(read_u32(&bytes, 4), 2);
    assert_eq!(read_u32(&bytes, 8), bytes.len());
    let json_len = read_u32(&bytes, 12);
    assert_eq!(&bytes[16..20], b"JSON");
    let doc: serde_json::Value = serde_json::from_slice(&bytes[20..20 + json_len]).unwrap();
    let bin_at = 20 + json_len;
    let bin_len = read_u32(&bytes, bin_at);
    assert_eq!(&bytes[bin_at + 4..bin_at + 8], b"BIN\0");
    assert_eq!(bin_at + 8 + bin_len, bytes.len());
    assert!(doc["buffers"][0]["byteLength"].as_u64().unwrap() as usize <= bin_len);

    let nodes = doc["nodes"].as_array().unwrap();
    assert_eq!(nodes.len(), fracture.fragments().len());
    assert_eq!(doc["meshes"].as_array().unwrap().len(), nodes.len());
    for (node, fragment) in nodes.iter().zip(fracture.fragments()) {
        let state = if fragment.loose { "loose" } else { "held" };
        assert_eq!(node["name"], format!("fragment-{}-{state}", fragment.id));
        assert_eq!(node["extras"]["loose"], fragment.loose);
        let area = node["extras"]["area_m2"].as_f64().unwrap();
        assert!((area - fragment.area).abs() <= 1e-15 * fragment.area);
    }
    // The scene's extras: every crack and when it formed (single precision).
    let extras = &doc["scenes"][0]["extras"];
    let cracks: Vec<_> = fracture.cracks().collect();
    let times: Vec<_> = fracture.crack_times().collect();
    assert_eq!(extras["cracks"].as_array().unwrap().len(), cracks.len());
    assert_eq!(
        extras["crack_strikes"].as_array().unwrap().len(),
        cracks.len()
    );
    assert_eq!(extras["crack_speed_m_s"], 1500.0);
    for (k, t) in extras["crack_times"].as_array().unwrap().iter().enumerate() {
        for end in 0..2 {
            assert_eq!(t[end].as_f64().unwrap() as f32, times[k][end] as f32);
            let p = &extras["cracks"][k][end];
            assert_eq!(p[0].as_f64().unwrap() as f32, cracks[k][end].x as f32);
        }
    }
    for accessor in doc["accessors"].as_array().unwrap() {
        let view = &doc["bufferViews"][accessor["bufferView"].as_u64().unwrap() as usize];
        let width = match accessor["type"].as_str().unwrap() {
            "VEC3" => 12,
            "VEC2" => 8,
            _ => 4,
        };
        let count = accessor["count"].as_u64().unwrap();
        assert_eq!(view["byteLength"].as_u64().unwrap(), count * width);
        let end = view["byteOffset"].as_u64().unwrap() + count * width;
        assert!(end as usize <= bin_len);
    }
}

#[test]
fn glb_is_deterministic() {
    assert_eq!(export::glb(&broken(25.0, 9)), export::glb(&broken(25.0, 9)));
}

#[test]
fn bulk_buffers_hold_every_shard_in_order_with_local_indices() {
    use splitter::{solid::ShardBuffers, Glass};
    for glass in Glass::ALL {
        let pane = Pane::default().with_glass(glass);
        let fracture = Fracture::of(
            &pane,
            &Strike::new(pane.center(), 40.0, 5),
            &Model::splitter_2004(),
        )
        .unwrap();
        let shards: Vec<Shard> = fracture.shards().collect();
        let bulk: ShardBuffers = fracture.shards().collect();
        assert_eq!(bulk.len(), shards.len());
        assert!(shards.len() > 10, "{glass}: {} shards", shards.len());
        assert_eq!(bulk.vertex_offsets.len(), shards.len() + 1);
        assert_eq!(bulk.index_offsets.len(), shards.len() + 1);
        assert_eq!(
            bulk.vertex_count(),
            *bulk.vertex_offsets.last().unwrap() as usize
        );
        assert_eq!(bulk.normals.len(), bulk.positions.len());
        assert_eq!(bulk.uvs.len(), 2 * bulk.vertex_count());
        assert_eq!(
            bulk.indices.len(),
            *bulk.index_offsets.last().unwrap() as usize
        );
        for (i, shard) in shards.iter().enumerate() {
            let (v0, v1) = (
                bulk.vertex_offsets[i] as usize,
                bulk.vertex_offsets[i + 1] as usize,
            );
            let (i0, i1) = (
                bulk.index_offsets[i] as usize,
                bulk.index_offsets[i + 1] as usize,
            );
            let mesh = &shard.mesh;
            assert_eq!(&bulk.positions[3 * v0..3 * v1], &mesh.positions[..]);
            assert_eq!(&bulk.normals[3 * v0..3 * v1], &mesh.normals[..]);
            assert_eq!(&bulk.uvs[2 * v0..2 * v1], &mesh.uvs[..]);
            assert_eq!(&bulk.indices[i0..i1], &mesh.indices[..]);
            assert!(bulk.indices[i0..i1].iter().all(|&k| (k as usize) < v1 - v0));
            assert_eq!((bulk.ids[i], bulk.loose[i] == 1), (shard.id, shard.loose));
            assert_eq!((bulk.area[i], bulk.mass[i]), (shard.area, shard.mass.mass));
            assert_eq!(&bulk.center[3 * i..3 * i + 3], &shard.mass.center[..]);
            let t = &shard.mass.inertia;
            assert_eq!(
                &bulk.inertia[6 * i..6 * i + 6],
                &[t[0][0], t[1][1], t[2][2], t[0][1], t[0][2], t[1][2]]
            );
        }
    }
    let empty = ShardBuffers::default();
    assert!(empty.is_empty() && empty.vertex_offsets == [0] && empty.index_offsets == [0]);
}
