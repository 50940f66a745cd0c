//! Keypoints detected from an observation's mask and depth alone (no simulator state), so the
//! same code runs on the real robot's images.
//!
//! - Cloth corners: for each corner of the image frame, the object pixel nearest to it. On a
//!   folded cloth several layers meet at a corner; among the object pixels within one pixel of
//!   the nearest, the one nearest the camera (smallest depth) is returned: the top layer, the one
//!   a gripper reaching for the surface takes.
//! - Rope endpoints: the two ends of the longest path through the mask (the farthest pixel, by
//!   8-connected geodesic distance, from any pixel, and the farthest from that one), in the
//!   largest connected part of the mask.

use std::collections::VecDeque;

use drape_envs::Observation;
use serde::{Deserialize, Serialize};

/// A detected keypoint: the centre of an object pixel and the depth seen there.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Keypoint {
    /// Pixel column.
    pub col: usize,
    /// Pixel row.
    pub row: usize,
    /// Depth at the pixel (metres along the optical axis).
    pub depth: f32,
}

impl Keypoint {
    fn at(obs: &Observation, col: usize, row: usize) -> Self {
        Self {
            col,
            row,
            depth: obs.depth[[row, col]],
        }
    }

    /// Sub-pixel image coordinates of the pixel centre `(u, v)`.
    pub fn uv(&self) -> (f64, f64) {
        (self.col as f64 + 0.5, self.row as f64 + 0.5)
    }

    /// Distance in pixels to image point `(u, v)`.
    pub fn distance_to(&self, u: f64, v: f64) -> f64 {
        let (a, b) = self.uv();
        ((a - u).powi(2) + (b - v).powi(2)).sqrt()
    }
}

/// A corner of the image frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum FrameCorner {
    /// Top left (row 0, column 0).
    TopLeft,
    /// Top right.
    TopRight,
    /// Bottom right.
    BottomRight,
    /// Bottom left.
    BottomLeft,
}

impl FrameCorner {
    /// All four, clockwise from the top left: the order of [`cloth_corners`]'s result.
    pub const ALL: [FrameCorner; 4] = [
        FrameCorner::TopLeft,
        FrameCorner::TopRight,
        FrameCorner::BottomRight,
        FrameCorner::BottomLeft,
    ];

    /// Index in [`FrameCorner::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// Image coordinates `(u, v)` of the frame corner of a `width`×`height` image.
    pub fn uv(self, width: usize, height: usize) -> (f64, f64) {
        let (w, h) = (width as f64, height as f64);
        match self {
            FrameCorner::TopLeft => (0.0, 0.0),
            FrameCorner::TopRight => (w, 0.0),
            FrameCorner::BottomRight => (w, h),
            FrameCorner::BottomLeft => (0.0, h),
        }
    }
}

/// The object pixels of `obs` as `(col, row)`.
fn object_pixels(obs: &Observation) -> Vec<(usize, usize)> {
    obs.mask
        .indexed_iter()
        .filter(|(_, m)| **m != 0)
        .map(|((r, c), _)| (c, r))
        .collect()
}

/// The four cloth corners, in [`FrameCorner::ALL`] order, or `None` if the mask is empty.
pub fn cloth_corners(obs: &Observation) -> Option<[Keypoint; 4]> {
    let pixels = object_pixels(obs);
    if pixels.is_empty() {
        return None;
    }
    let (w, h) = (obs.width(), obs.height());
    Some(FrameCorner::ALL.map(|corner| {
        let (fu, fv) = corner.uv(w, h);
        let dist = |&(c, r): &(usize, usize)| {
            ((c as f64 + 0.5 - fu).powi(2) + (r as f64 + 0.5 - fv).powi(2)).sqrt()
        };
        let nearest = pixels.iter().map(dist).fold(f64::INFINITY, f64::min);
        let &(c, r) = pixels
            .iter()
            .filter(|p| dist(p) <= nearest + 1.0)
            .min_by(|a, b| {
                obs.depth[[a.1, a.0]]
                    .total_cmp(&obs.depth[[b.1, b.0]])
                    .then(dist(a).total_cmp(&dist(b)))
            })
            .expect("the nearest pixel qualifies");
        Keypoint::at(obs, c, r)
    }))
}

/// 8-connected geodesic distances (in steps) from `start` through the mask; `usize::MAX` where
/// unreachable.
fn geodesic(obs: &Observation, start: (usize, usize)) -> Vec<usize> {
    let (w, h) = (obs.width(), obs.height());
    let mut dist = vec![usize::MAX; w * h];
    let mut queue = VecDeque::from([start]);
    dist[start.1 * w + start.0] = 0;
    while let Some((c, r)) = queue.pop_front() {
        let d = dist[r * w + c];
        for dr in -1i64..=1 {
            for dc in -1i64..=1 {
                let (nc, nr) = (c as i64 + dc, r as i64 + dr);
                if nc < 0 || nr < 0 || nc >= w as i64 || nr >= h as i64 {
                    continue;
                }
                let (nc, nr) = (nc as usize, nr as usize);
                if obs.mask[[nr, nc]] != 0 && dist[nr * w + nc] == usize::MAX {
                    dist[nr * w + nc] = d + 1;
                    queue.push_back((nc, nr));
                }
            }
        }
    }
    dist
}

/// The reachable pixel farthest from `start` (ties: the first in row-major order).
fn farthest(obs: &Observation, start: (usize, usize)) -> ((usize, usize), usize, usize) {
    let w = obs.width();
    let dist = geodesic(obs, start);
    let reached = dist.iter().filter(|d| **d != usize::MAX).count();
    let (i, d) = dist
        .iter()
        .enumerate()
        .filter(|(_, d)| **d != usize::MAX)
        .fold(
            (0, 0),
            |best, (i, &d)| if d > best.1 { (i, d) } else { best },
        );
    ((i % w, i / w), d, reached)
}

/// The two rope endpoints, or `None` if the mask is empty.
pub fn rope_endpoints(obs: &Observation) -> Option<[Keypoint; 2]> {
    let pixels = object_pixels(obs);
    // the largest connected part: start from each not yet reached pixel
    let mut best: Option<((usize, usize), usize)> = None;
    let mut seen = vec![false; obs.width() * obs.height()];
    for &p in &pixels {
        if seen[p.1 * obs.width() + p.0] {
            continue;
        }
        let dist = geodesic(obs, p);
        let size = dist.iter().filter(|d| **d != usize::MAX).count();
        for (i, d) in dist.iter().enumerate() {
            if *d != usize::MAX {
                seen[i] = true;
            }
        }
        if best.is_none_or(|b| size > b.1) {
            best = Some((p, size));
        }
    }
    let (seed, _) = best?;
    let (a, _, _) = farthest(obs, seed);
    let (b, _, _) = farthest(obs, a);
    Some([Keypoint::at(obs, a.0, a.1), Keypoint::at(obs, b.0, b.1)])
}
