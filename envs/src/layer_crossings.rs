//! Layers that pass through each other: where an edge of a cloth's triangle mesh pierces one of
//! its triangles.
//!
//! A cloth that folds or crumples lies in layers that collision keeps about two flex radii
//! apart. When a step lets one layer through another (too large a timestep, too loose a solve,
//! too few contacts), the mesh ends up intersecting itself: some edge crosses a triangle it
//! does not belong to. Physically no cloth does that, and the pictures of such a state cannot
//! be reached on the real cell, so a change of dynamics must leave none. [`crossings`] finds
//! them exactly (segment against triangle), with a bounding-box test first; it costs about a
//! millisecond for the 9×9 cloth.
//!
//! Each crossing carries how far apart, in edges of the mesh, the edge and the triangle are.
//! A coarse mesh creased sharply (a corner flipped over, a tight fold along the border) pushes
//! an edge through a triangle one or two cells away: that is the crease passing through its
//! own neighbourhood, which collision between elements so close cannot prevent (the -v0 cloth
//! shows it after most pulls). One layer passing through another is a crossing between parts
//! at least [`LAYER_HOPS`] edges apart.

use crate::camera::Vec3;

/// Crossings between parts of the mesh at least this many edges apart are one layer passing
/// through another; closer ones are a crease folding through its neighbourhood.
pub const LAYER_HOPS: usize = 3;

/// One edge of the mesh crossing one of its triangles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Crossing {
    /// The edge's two vertices (smaller index first).
    pub edge: [usize; 2],
    /// The triangle's three vertices, as in the mesh.
    pub triangle: [usize; 3],
    /// The fewest mesh edges between a vertex of the edge and a vertex of the triangle.
    pub hops: usize,
}

impl Crossing {
    /// Whether this is one layer passing through another (at least [`LAYER_HOPS`] apart).
    pub fn is_layer(&self) -> bool {
        self.hops >= LAYER_HOPS
    }
}

/// The fewest edges between every pair of vertices of the mesh (breadth-first search from
/// each vertex; `usize::MAX` between parts that are not connected).
pub fn hop_distances(n_vertices: usize, triangles: &[[usize; 3]]) -> Vec<Vec<usize>> {
    let mut next = vec![Vec::new(); n_vertices];
    for [a, b] in edges(triangles) {
        next[a].push(b);
        next[b].push(a);
    }
    (0..n_vertices)
        .map(|from| {
            let mut d = vec![usize::MAX; n_vertices];
            d[from] = 0;
            let mut queue = std::collections::VecDeque::from([from]);
            while let Some(v) = queue.pop_front() {
                for &w in &next[v] {
                    if d[w] == usize::MAX {
                        d[w] = d[v] + 1;
                        queue.push_back(w);
                    }
                }
            }
            d
        })
        .collect()
}

/// The unique edges of `triangles`, each with its smaller vertex index first, sorted.
pub fn edges(triangles: &[[usize; 3]]) -> Vec<[usize; 2]> {
    let mut e: Vec<[usize; 2]> = triangles
        .iter()
        .flat_map(|t| [[t[0], t[1]], [t[1], t[2]], [t[2], t[0]]])
        .map(|[a, b]| [a.min(b), a.max(b)])
        .collect();
    e.sort_unstable();
    e.dedup();
    e
}

/// Every edge of the mesh (`points`, `triangles`) that crosses a triangle it shares no vertex
/// with. An empty list means the mesh does not intersect itself.
pub fn crossings(points: &[Vec3], triangles: &[[usize; 3]]) -> Vec<Crossing> {
    crossings_with(points, triangles, &hop_distances(points.len(), triangles))
}

/// [`crossings`] with the mesh's [`hop_distances`] computed once beforehand.
pub fn crossings_with(
    points: &[Vec3],
    triangles: &[[usize; 3]],
    hops: &[Vec<usize>],
) -> Vec<Crossing> {
    let boxes: Vec<([f64; 3], [f64; 3])> = triangles
        .iter()
        .map(|t| bounds(t.iter().map(|&i| points[i])))
        .collect();
    let mut found = Vec::new();
    for edge in edges(triangles) {
        let (p, q) = (points[edge[0]], points[edge[1]]);
        let (lo, hi) = bounds([p, q].into_iter());
        for (t, (tlo, thi)) in triangles.iter().zip(&boxes) {
            if t.contains(&edge[0]) || t.contains(&edge[1]) {
                continue;
            }
            if (0..3).any(|k| hi[k] < tlo[k] || lo[k] > thi[k]) {
                continue;
            }
            if segment_crosses_triangle(p, q, [points[t[0]], points[t[1]], points[t[2]]]) {
                let hops = edge
                    .iter()
                    .flat_map(|&a| t.iter().map(move |&b| hops[a][b]))
                    .min()
                    .expect("an edge and a triangle have vertices");
                found.push(Crossing {
                    edge,
                    triangle: *t,
                    hops,
                });
            }
        }
    }
    found
}

/// The vertices of the edges in `crossings`, sorted and without repeats: the vertices that
/// ended up on the wrong side of a layer.
pub fn crossing_vertices(crossings: &[Crossing]) -> Vec<usize> {
    let mut v: Vec<usize> = crossings.iter().flat_map(|c| c.edge).collect();
    v.sort_unstable();
    v.dedup();
    v
}

fn bounds(points: impl Iterator<Item = Vec3>) -> ([f64; 3], [f64; 3]) {
    points.fold(
        ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]),
        |(mut lo, mut hi), p| {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
            (lo, hi)
        },
    )
}

fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Whether the segment pq passes through the interior of triangle `t` (Möller–Trumbore with the
/// ray parameter limited to the segment). A segment lying in the triangle's plane does not
/// count: touching is not passing through.
fn segment_crosses_triangle(p: Vec3, q: Vec3, t: [Vec3; 3]) -> bool {
    let d = sub(q, p);
    let (e1, e2) = (sub(t[1], t[0]), sub(t[2], t[0]));
    let h = cross(d, e2);
    let det = dot(e1, h);
    let scale = dot(d, d).sqrt() * dot(e1, e1).sqrt() * dot(e2, e2).sqrt();
    if det.abs() <= 1e-12 * scale {
        return false;
    }
    let s = sub(p, t[0]);
    let u = dot(s, h) / det;
    if !(0.0..=1.0).contains(&u) {
        return false;
    }
    let qv = cross(s, e1);
    let v = dot(d, qv) / det;
    if v < 0.0 || u + v > 1.0 {
        return false;
    }
    let at = dot(e2, qv) / det;
    (0.0..=1.0).contains(&at)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A flat n×n grid of unit spacing at height `z`, offset by `first` in vertex indices.
    fn sheet(n: usize, z: f64, first: usize) -> (Vec<Vec3>, Vec<[usize; 3]>) {
        let at = |i: usize, j: usize| first + i * n + j;
        let points = (0..n * n)
            .map(|k| [(k / n) as f64, (k % n) as f64, z])
            .collect();
        let mut tris = Vec::new();
        for i in 0..n - 1 {
            for j in 0..n - 1 {
                tris.push([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
                tris.push([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
            }
        }
        (points, tris)
    }

    #[test]
    fn a_flat_sheet_and_two_stacked_sheets_have_no_crossings() {
        let (p, t) = sheet(5, 0.0, 0);
        assert!(crossings(&p, &t).is_empty());
        let (mut p2, mut t2) = sheet(5, 0.0, 0);
        let (top, top_t) = sheet(5, 0.01, 25);
        p2.extend(top);
        t2.extend(top_t);
        assert!(crossings(&p2, &t2).is_empty());
        assert_eq!(edges(&t).len(), 2 * 5 * 4 + 16);
    }

    #[test]
    fn a_vertex_pushed_through_the_sheet_below_is_found() {
        let (mut p, mut t) = sheet(5, 0.0, 0);
        let (top, top_t) = sheet(5, 0.01, 25);
        p.extend(top);
        t.extend(top_t);
        // the middle vertex of the top sheet dips 5 cm below the bottom one
        p[25 + 12][2] = -0.05;
        let found = crossings(&p, &t);
        assert!(!found.is_empty());
        // the two sheets are not connected: every crossing is between layers
        assert!(found.iter().all(|c| c.hops == usize::MAX && c.is_layer()));
        let v = crossing_vertices(&found);
        assert!(v.contains(&37), "{v:?}");
        assert!(
            found
                .iter()
                .all(|c| c.edge.contains(&37) || c.triangle.contains(&37))
        );
    }

    #[test]
    fn a_corner_folded_through_its_own_neighbourhood_is_a_crease_not_a_layer() {
        let (mut p, t) = sheet(5, 0.0, 0);
        // the corner's edge (0, 0)–(0, 1) is folded over and pushed down through the cell
        // beside it, one edge away
        p[0] = [1.6, 0.4, -0.1];
        p[1] = [1.6, 0.4, 0.1];
        let found = crossings(&p, &t);
        assert!(!found.is_empty());
        assert!(found.iter().all(|c| !c.is_layer()), "{found:?}");
        let d = hop_distances(25, &t);
        assert_eq!((d[0][24], d[0][4], d[0][6]), (4, 4, 1));
    }

    #[test]
    fn a_segment_in_the_plane_or_beside_the_triangle_does_not_cross() {
        let t = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        assert!(segment_crosses_triangle(
            [0.2, 0.2, -1.0],
            [0.2, 0.2, 1.0],
            t
        ));
        assert!(!segment_crosses_triangle(
            [0.2, 0.2, 0.5],
            [0.2, 0.2, 1.0],
            t
        ));
        assert!(!segment_crosses_triangle(
            [0.9, 0.9, -1.0],
            [0.9, 0.9, 1.0],
            t
        ));
        assert!(!segment_crosses_triangle(
            [-0.5, 0.2, 0.0],
            [0.5, 0.2, 0.0],
            t
        ));
    }
}
