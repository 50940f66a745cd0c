//! Keypoints detected from an observation's mask and depth alone (no simulator state), so the
//! same code runs on the real robot's images.
//!
//! - Cloth corners: for each corner of the image frame, the object pixel nearest to it, counted
//!   as its distance to the frame corner minus its distance to the mask's centroid. The second
//!   term makes the criterion sharp on a turned cloth, whose edge near a corner runs almost
//!   tangent to a circle around the frame corner (by distance alone the detection slid up to
//!   8 px along the edge at 20–25° turns). On a folded cloth several layers meet at a corner;
//!   among the pixels within one pixel of the best score, the one nearest the camera (smallest
//!   depth) is returned: the top layer, the one a gripper reaching for the surface takes.
//! - Rope endpoints: the two ends of the longest path through the mask (see
//!   [`rope_endpoints`]).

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
    let n = pixels.len() as f64;
    let cu = pixels.iter().map(|p| p.0 as f64 + 0.5).sum::<f64>() / n;
    let cv = pixels.iter().map(|p| p.1 as f64 + 0.5).sum::<f64>() / n;
    Some(FrameCorner::ALL.map(|corner| {
        let (fu, fv) = corner.uv(w, h);
        let dist = |&(c, r): &(usize, usize)| {
            let (u, v) = (c as f64 + 0.5, r as f64 + 0.5);
            ((u - fu).powi(2) + (v - fv).powi(2)).sqrt()
                - ((u - cu).powi(2) + (v - cv).powi(2)).sqrt()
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

/// The two rope endpoints, or `None` if the mask is empty.
///
/// The two ends of the longest path through the largest connected part of the mask: the pixel
/// farthest (8-connected geodesic distance) from an arbitrary object pixel, and the pixel
/// farthest from that one. Where the rope crosses itself the path can cut across the crossing
/// and end on the loop instead of at the end (measured in the tests: see the README).
pub fn rope_endpoints(obs: &Observation) -> Option<[Keypoint; 2]> {
    let pixels = object_pixels(obs);
    let w = obs.width();
    // the largest connected part
    let mut best: Option<(Vec<usize>, usize)> = None;
    let mut seen = vec![false; w * obs.height()];
    for &p in &pixels {
        if seen[p.1 * w + p.0] {
            continue;
        }
        let dist = geodesic(obs, p);
        let size = dist.iter().filter(|d| **d != usize::MAX).count();
        for (i, d) in dist.iter().enumerate() {
            if *d != usize::MAX {
                seen[i] = true;
            }
        }
        if best.as_ref().is_none_or(|b| size > b.1) {
            best = Some((dist, size));
        }
    }
    let (from_seed, _) = best?;
    let far = |reach: &[usize]| {
        (0..reach.len())
            .filter(|&i| reach[i] != usize::MAX)
            .max_by_key(|&i| (reach[i], std::cmp::Reverse(i)))
    };
    let a = far(&from_seed)?;
    let b = far(&geodesic(obs, (a % w, a / w)))?;
    Some([
        Keypoint::at(obs, a % w, a / w),
        Keypoint::at(obs, b % w, b / w),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corners_of_a_square_and_ends_of_an_l() {
        let mut obs = Observation::blank(32, 32);
        for r in 8..24 {
            for c in 10..26 {
                obs.mask[[r, c]] = 1;
            }
        }
        let k = cloth_corners(&obs).unwrap();
        let at: Vec<_> = k.iter().map(|k| (k.col, k.row)).collect();
        assert_eq!(at, vec![(10, 8), (25, 8), (25, 23), (10, 23)]);
        // an L-shaped rope two pixels wide
        let mut rope = Observation::blank(32, 32);
        for c in 4..20 {
            rope.mask[[5, c]] = 1;
            rope.mask[[6, c]] = 1;
        }
        for r in 5..28 {
            rope.mask[[r, 18]] = 1;
            rope.mask[[r, 19]] = 1;
        }
        let [a, b] = rope_endpoints(&rope).unwrap();
        let mut ends = [(a.col, a.row), (b.col, b.row)];
        ends.sort();
        assert!(ends[0].0 == 4 && (5..=6).contains(&ends[0].1), "{ends:?}");
        assert!(
            (18..=19).contains(&ends[1].0) && ends[1].1 == 27,
            "{ends:?}"
        );
        assert!(rope_endpoints(&Observation::blank(8, 8)).is_none());
        assert!(cloth_corners(&Observation::blank(8, 8)).is_none());
    }
}
