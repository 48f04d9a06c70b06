//! The Voronoi cells straight into the arrangement and out as fragments.
//!
//! Every Delaunay triangle's circumcentre is computed once, so neighbouring
//! cells share their corners bit for bit. Corners closer than the
//! arrangement's tolerance are one corner (union-find over the Delaunay
//! edges whose Voronoi edge is that short; the group's lowest triangle
//! gives the position), and the Voronoi edges between them vanish. Each
//! remaining Voronoi edge is clipped to the pane once, from its endpoints
//! in a canonical order (lower group first), so both cells it parts see the
//! same frame crossing. Each crack is recorded as a side of the two seeds'
//! cells it parts, and the cells are chained from their sides (see
//! [`super::cells`]), going along the frame between an exit and the next
//! entry.
//!
//! A corner within two tolerances of the border is moved onto it (it is a
//! frame vertex then, and its sides beyond the frame vanish). A hull
//! edge's Voronoi ray is an edge to a point far off the pane, clipped like
//! the others, so a hull seed's open cell may reach into the pane too.
//!
//! Nothing is committed unless every check passes, each exact or
//! conservative (otherwise the caller dices by [`Arrangement::extend`]):
//! - no corner within two tolerances of a pane corner, no frame crossing
//!   within two tolerances of a pane corner or of another frame vertex, no
//!   side touching the frame two tolerances long or less, and interior
//!   sides longer than the tolerance (the merge): the one-tolerance rule
//!   holds without further snapping;
//! - every cell a strictly convex counter-clockwise ring (exact `orient`);
//! - every crack a side of exactly two cells, once each way, and every
//!   frame piece a side of exactly one;
//! - the cells' areas summing to the pane's.
//!
//! Separation ([`Arrangement::is_well_separated`]) is claimed only when
//! every ring vertex is a tolerance or more from the lines of the sides
//! next to its neighbours (for a convex cell the nearest sides it is not
//! on; a vertex near an edge is near a side of one of its own cells).
//!
//! The fragments are exactly those [`crate::fragments::build`] would find
//! on the same arrangement: same rings from the same first vertex (the
//! origin of the ring's lowest half-edge, which is also the face key), same
//! area and frame contact bits, in key order (a unit test compares them).

use super::border::Border;
use super::cells::{self, CellSide, Frame, Sides};
use crate::arrangement::Arrangement;
use crate::fragments::Faces;
use crate::frame_box::{FrameBox, Side};
use crate::geometry::Point;
use spade::{DelaunayTriangulation, Point2, Triangulation};

const NONE: u32 = u32::MAX;

/// The group of the point at infinity a hull edge's Voronoi ray runs to.
const FAR: u32 = u32::MAX - 1;

type Delaunay = DelaunayTriangulation<Point2<f64>>;

/// Dices the intact `arrangement` along `delaunay`'s Voronoi cells, or
/// returns `None` (changing nothing) when a check fails or the
/// arrangement is not intact. `impact`: the strike's number and origin,
/// from which the break spreads (see [`Arrangement::insert_planar`]).
pub(super) fn dice(
    arrangement: &mut Arrangement,
    delaunay: &Delaunay,
    impact: (u32, Point),
) -> Option<Faces> {
    if arrangement.vertices().len() != 4 || arrangement.edges().len() != 4 {
        return None;
    }
    let pane = arrangement.pane().clone();
    let tol = arrangement.tolerance();
    let border = Border {
        frame: FrameBox::of(&pane),
        band: crate::tolerance::CLOSE * tol,
    };
    let mut corners = Corners::merged(delaunay, tol);
    let mut cut = Cut::new(delaunay.num_vertices(), corners.centre.len());
    for edge in delaunay.undirected_edges() {
        cut.add(edge, &mut corners, &border)?;
    }
    let frame = FrameChain::along(&mut cut.crossings, 4 + cut.points.len(), border.band)?;
    let sides = cut.sides_of_cells();
    let position = |v: u32| {
        if v < 4 {
            pane.corners()[v as usize]
        } else {
            cut.points[v as usize - 4]
        }
    };
    let cells = cells::build(&sides, &frame.numbering(cut.cracks.len()), position, tol)?;
    if (cells.area - pane.area()).abs() > 1e-9 * pane.area() {
        return None;
    }
    let separated = cells.separated;
    let out = cells.fragments();
    let [s0, s1, s2, s3] = &frame.sides;
    arrangement
        .insert_planar(
            &cut.points,
            [&s0[..], &s1[..], &s2[..], &s3[..]],
            &cut.cracks,
            separated,
            impact,
        )
        .then_some(out)
}

/// The Voronoi corners: every inner Delaunay face's circumcentre, computed
/// once, and grouped where closer than the tolerance.
struct Corners {
    /// Circumcentre per Delaunay face index (inner faces only), metres.
    centre: Vec<Point>,
    /// Union-find parents over face indices: a group's root is its lowest
    /// face.
    parent: Vec<u32>,
    /// Per undirected Delaunay edge: the groups of the faces on its two
    /// sides ([`FAR`] for the outer face), or `NONE` for neither.
    groups: Vec<[u32; 2]>,
}

impl Corners {
    /// Every corner of `delaunay`'s cells, merged within `tol` (metres).
    fn merged(delaunay: &Delaunay, tol: f64) -> Self {
        let faces = delaunay.num_all_faces();
        let mut centre = vec![Point::default(); faces];
        for face in delaunay.inner_faces() {
            let c = face.circumcenter();
            centre[face.fix().index()] = Point::new(c.x, c.y);
        }
        let mut corners = Corners {
            centre,
            parent: (0..faces as u32).collect(),
            groups: vec![[NONE; 2]; delaunay.num_undirected_edges()],
        };
        for edge in delaunay.undirected_edges() {
            let d = edge.as_directed();
            let inner = |f: spade::handles::FaceHandle<'_, _, _, _, _, _>| {
                f.as_inner().map(|f| f.fix().index() as u32)
            };
            let slot = &mut corners.groups[edge.fix().index()];
            let (l, r) = match (inner(d.face()), inner(d.rev().face())) {
                (Some(l), Some(r)) => (l, r),
                // A hull edge: its Voronoi edge is a ray from the inner
                // face's corner out to a point at infinity.
                (Some(l), None) => {
                    *slot = [l, FAR];
                    continue;
                }
                (None, Some(r)) => {
                    *slot = [FAR, r];
                    continue;
                }
                (None, None) => continue,
            };
            *slot = [l, r];
            let gap = corners.centre[l as usize] - corners.centre[r as usize];
            if gap.dot(gap) <= tol * tol {
                let (a, b) = (corners.root(l), corners.root(r));
                let (lo, hi) = (a.min(b), a.max(b));
                corners.parent[hi as usize] = lo;
            }
        }
        corners
    }

    /// Root of `f`'s group (the lowest face index in it; [`FAR`] stays
    /// itself), halving paths.
    fn root(&mut self, mut f: u32) -> u32 {
        if f == FAR {
            return FAR;
        }
        let parent = &mut self.parent;
        while parent[f as usize] != f {
            let up = parent[parent[f as usize] as usize];
            parent[f as usize] = up;
            f = up;
        }
        f
    }
}

/// The clipped Voronoi edges: the vertices and cracks to insert, the frame
/// crossings, and which cells each crack parts.
struct Cut {
    /// New vertices: vertex id `4 + i` is `points[i]`, metres.
    points: Vec<Point>,
    /// Vertex id of each corner group once made, else `NONE`.
    vertex_of: Vec<u32>,
    /// Frame crossings per [`Side`]: (position along it, vertex id).
    crossings: [Vec<(f64, u32)>; 4],
    /// Each crack's two vertex ids.
    cracks: Vec<[u32; 2]>,
    /// Per crack: the seed whose cell has it as a side forwards, and the
    /// one that has it backwards.
    parted: Vec<[u32; 2]>,
    /// Each seed's count of sides so far.
    sides: Sides,
}

impl Cut {
    /// Nothing cut yet, for `seeds` seeds and `faces` Delaunay faces.
    fn new(seeds: usize, faces: usize) -> Self {
        Cut {
            points: Vec::with_capacity(2 * seeds),
            vertex_of: vec![NONE; faces],
            crossings: Default::default(),
            cracks: Vec::with_capacity(3 * seeds),
            parted: Vec::with_capacity(3 * seeds),
            sides: Sides::new(seeds),
        }
    }

    /// Adds the Voronoi edge of Delaunay edge `edge` as a crack, clipped to
    /// the pane once, from its endpoints in a canonical order (lower group
    /// first), so both cells it parts see the same frame crossing. Adds
    /// nothing when it vanishes (merged corners), lies off the pane or
    /// along the frame. `None` when a check fails.
    fn add(
        &mut self,
        edge: spade::handles::UndirectedEdgeHandle<'_, Point2<f64>, (), (), ()>,
        corners: &mut Corners,
        border: &Border,
    ) -> Option<()> {
        let [a, b] = corners.groups[edge.fix().index()];
        if a == NONE {
            return Some(());
        }
        let (a, b) = (corners.root(a), corners.root(b));
        if a == b {
            return Some(());
        }
        // FAR is above every face index: a ray runs from its corner out.
        let (lo, hi) = (a.min(b), a.max(b));
        let p = corners.centre[lo as usize];
        let q = if hi == FAR {
            // Outwards: to the right of the hull edge with the inner face
            // on its left.
            let d = edge.as_directed();
            let d = if a == FAR { d.rev() } else { d };
            let [u, v] = d.positions();
            let out = Point::new(v.y - u.y, u.x - v.x);
            let length = out.length();
            if length == 0.0 || !length.is_finite() {
                return None;
            }
            p + out * (border.reach(p) / length)
        } else {
            corners.centre[hi as usize]
        };
        if !border.near(p, q) {
            return Some(());
        }
        let ((p, sp), (q, sq)) = (border.place(p)?, border.place(q)?);
        if sp.is_some() && sp == sq {
            // Both ends on one side: the frame is already there.
            return Some(());
        }
        // Both ends more than two tolerances inside: nothing to clip (the
        // clip would give exactly this).
        let inside = |c| border.frame.inside(c);
        let clipped = if sp.is_none() && sq.is_none() && inside(p) && inside(q) {
            Some(((0.0, None), (1.0, None)))
        } else {
            border.frame.clip(p, q)
        };
        let Some(((t0, s0), (t1, s1))) = clipped else {
            return Some(());
        };
        let u = match s0 {
            None => self.corner(lo, p, sp, border),
            Some(side) => self.crossing(side, p + (q - p) * t0, border)?,
        };
        let v = match s1 {
            None => self.corner(hi, q, sq, border),
            Some(side) => self.crossing(side, p + (q - p) * t1, border)?,
        };
        let (pu, pv) = (self.points[u as usize - 4], self.points[v as usize - 4]);
        let on_frame = s0.or(s1).or(sp).or(sq).is_some();
        if on_frame && pu.distance(pv) <= border.band {
            return None;
        }
        self.cracks.push([u, v]);
        // A cell's side runs from the right face's corner to the left
        // face's: forwards (u to v, from the lower group) for the seed
        // whose right face is the lower group.
        let d = edge.as_directed();
        let (from, to) = (d.from().fix().index(), d.to().fix().index());
        self.parted.push(if b == lo {
            [from as u32, to as u32]
        } else {
            [to as u32, from as u32]
        });
        self.sides.count(from);
        self.sides.count(to);
        Some(())
    }

    /// The vertex of corner group `group` at `at` (made on first use; a
    /// frame crossing too when it was `snapped` onto a side).
    fn corner(&mut self, group: u32, at: Point, snapped: Option<Side>, border: &Border) -> u32 {
        let v = &mut self.vertex_of[group as usize];
        if *v == NONE {
            *v = 4 + self.points.len() as u32;
            self.points.push(at);
            if let Some(side) = snapped {
                self.crossings[side.index()].push((border.frame.along(side, at), *v));
            }
        }
        *v
    }

    /// A new vertex where a crack crosses side `side` near `x`; `None`
    /// within the band of a pane corner.
    fn crossing(&mut self, side: Side, x: Point, border: &Border) -> Option<u32> {
        let x = border.frame.onto(side, x);
        let along = border.frame.along(side, x);
        if !border.clear_of_corners(side, along) {
            return None;
        }
        let v = 4 + self.points.len() as u32;
        self.points.push(x);
        self.crossings[side.index()].push((along, v));
        Some(v)
    }

    /// Each crack placed as a side of the two cells it parts: forwards
    /// (its even half-edge) in one, backwards (its odd one) in the other.
    fn sides_of_cells(&mut self) -> Sides {
        let mut sides = std::mem::replace(&mut self.sides, Sides::new(0));
        sides.finish_counting();
        let mut fill = vec![0u32; sides.seeds()];
        for (k, (&[forwards, backwards], &[u, v])) in
            self.parted.iter().zip(&self.cracks).enumerate()
        {
            let half = 2 * k as u32;
            let forwards_side = CellSide {
                from: u,
                to: v,
                half,
            };
            let backwards_side = CellSide {
                from: v,
                to: u,
                half: half + 1,
            };
            sides.place(forwards as usize, forwards_side, &mut fill);
            sides.place(backwards as usize, backwards_side, &mut fill);
        }
        sides
    }
}

/// The frame after the cut: per side, corner `i`, the crossings in order,
/// corner `i + 1`, numbered as [`Arrangement::insert_planar`] numbers its
/// edges (the four sides' first pieces keep ids 0–3, the other pieces
/// follow side by side).
struct FrameChain {
    /// Per vertex id: (next vertex counter-clockwise along the frame,
    /// frame edge id), or `(NONE, NONE)` off the frame.
    next: Vec<(u32, u32)>,
    /// The crossings' vertex ids per side, in order.
    sides: [Vec<u32>; 4],
    /// The edge id of the first crack (frame edges come before).
    first_crack: u32,
}

impl FrameChain {
    /// Sorts each side's `crossings` and chains the frame over `vertices`
    /// vertex ids; `None` when two crossings on a side are within `band`
    /// (metres).
    fn along(crossings: &mut [Vec<(f64, u32)>; 4], vertices: usize, band: f64) -> Option<Self> {
        let mut next = vec![(NONE, NONE); vertices];
        let mut sides: [Vec<u32>; 4] = Default::default();
        let mut next_edge = 4u32;
        for i in 0..4 {
            let list = &mut crossings[i];
            list.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
            if list.windows(2).any(|p| p[1].0 - p[0].0 <= band) {
                return None;
            }
            sides[i] = list.iter().map(|&(_, v)| v).collect();
            let mut from = i as u32;
            let mut id = i as u32;
            for &v in sides[i].iter().chain([&(((i + 1) % 4) as u32)]) {
                next[from as usize] = (v, id);
                from = v;
                id = next_edge;
                next_edge += 1;
            }
            next_edge -= 1;
        }
        Some(FrameChain {
            next,
            sides,
            first_crack: next_edge,
        })
    }

    /// The numbering [`cells::build`] needs, with `cracks` cracks after
    /// the frame edges.
    fn numbering(&self, cracks: usize) -> Frame<'_> {
        Frame {
            next: &self.next,
            first_crack: self.first_crack,
            edge_count: self.first_crack as usize + cracks,
        }
    }
}
