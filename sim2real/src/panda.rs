//! The Franka Emika Panda: forward kinematics from its published modified Denavit–Hartenberg
//! parameters (Craig's convention, as in Franka's documentation), its joint position and
//! velocity limits, and differential inverse kinematics (damped least squares on the
//! fingertip's position and the straight-down orientation, with a pull towards the ready pose
//! in the null space), all in the robot base frame.
//!
//! Used twice: the simulated cell's arm follows the streamed targets with
//! [`Panda::follow`] (within the joint speed limits, so it lags a target it cannot keep up
//! with), and the env refuses, before publishing anything, a motion with a target the arm
//! cannot reach ([`Panda::solve`] along the path).

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};

use crate::geometry::{Pose, Vec3};

/// Joints of the arm.
pub const JOINTS: usize = 7;

/// Joint angles (rad).
pub type Joints = [f64; JOINTS];

/// Modified DH parameters per joint: `(a_{i-1}, d_i, α_{i-1})` (m, m, rad); θ_i is the joint.
pub const MDH: [(f64, f64, f64); JOINTS] = [
    (0.0, 0.333, 0.0),
    (0.0, 0.0, -FRAC_PI_2),
    (0.0, 0.316, FRAC_PI_2),
    (0.0825, 0.0, FRAC_PI_2),
    (-0.0825, 0.384, -FRAC_PI_2),
    (0.0, 0.0, FRAC_PI_2),
    (0.088, 0.0, FRAC_PI_2),
];

/// Flange offset along joint 7's axis (m).
pub const FLANGE: f64 = 0.107;

/// Fingertip centre (the grasp point, the tool centre point) below the flange with the
/// standard Franka Hand (m); the hand is turned −45° about the flange's axis.
pub const TCP: f64 = 0.1034;

/// Lower joint limits (rad).
pub const Q_MIN: Joints = [
    -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973,
];

/// Upper joint limits (rad).
pub const Q_MAX: Joints = [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973];

/// Joint speed limits (rad/s).
pub const DQ_MAX: Joints = [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61];

/// The ready pose: fingertips about 0.49 m above the base, 0.31 m in front, pointing down.
pub const Q_READY: Joints = [
    0.0,
    -FRAC_PI_4,
    0.0,
    -3.0 * FRAC_PI_4,
    0.0,
    FRAC_PI_2,
    FRAC_PI_4,
];

/// The fingertip frame pointing straight down (its z axis along −z of the base, x along +x),
/// the orientation `RealEnv` commands: 180° about x.
pub const DOWN: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];

/// How close [`Panda::solve`] must come to a target to call it reachable.
pub const REACH_TOLERANCE: f64 = 1e-3;

/// Damping of the least-squares step (m): keeps steps bounded near singularities.
const DAMPING: f64 = 0.02;

/// Gain of the pull towards [`Q_READY`] in the null space of the task.
const POSTURE_GAIN: f64 = 0.1;

/// The frames of the arm at one configuration (base frame).
#[derive(Debug, Clone, PartialEq)]
pub struct Frames {
    /// Frames 1 to 7 (joint i turns about frame i's z axis through its origin).
    pub joints: [Pose; JOINTS],
    /// The flange.
    pub flange: Pose,
    /// The fingertip centre.
    pub tcp: Pose,
}

/// The arm: its configuration and the kinematics.
#[derive(Debug, Clone, PartialEq)]
pub struct Panda {
    /// Joint angles now.
    pub q: Joints,
}

impl Default for Panda {
    fn default() -> Self {
        Self { q: Q_READY }
    }
}

fn mdh(a: f64, d: f64, alpha: f64, theta: f64) -> Pose {
    let (sa, ca) = alpha.sin_cos();
    let (st, ct) = theta.sin_cos();
    Pose {
        rotation: [
            [ct, -st, 0.0],
            [st * ca, ct * ca, -sa],
            [st * sa, ct * sa, ca],
        ],
        translation: [a, -sa * d, ca * d],
    }
}

fn z_axis(p: &Pose) -> Vec3 {
    [p.rotation[0][2], p.rotation[1][2], p.rotation[2][2]]
}

fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// Forward kinematics at `q`.
pub fn frames(q: &Joints) -> Frames {
    let mut t = Pose::IDENTITY;
    let mut joints = [Pose::IDENTITY; JOINTS];
    for (i, &(a, d, alpha)) in MDH.iter().enumerate() {
        t = t.compose(&mdh(a, d, alpha, q[i]));
        joints[i] = t;
    }
    let flange = t.compose(&mdh(0.0, FLANGE, 0.0, 0.0));
    let tcp = flange.compose(&mdh(0.0, TCP, 0.0, -FRAC_PI_4));
    Frames {
        joints,
        flange,
        tcp,
    }
}

/// The task error towards `target` with the fingertips pointing [`DOWN`]: position (m) and
/// orientation (rad, small-angle axis).
fn error(f: &Frames, target: Vec3) -> [f64; 6] {
    let p = f.tcp.translation;
    let r = &f.tcp.rotation;
    let mut e = [
        target[0] - p[0],
        target[1] - p[1],
        target[2] - p[2],
        0.0,
        0.0,
        0.0,
    ];
    for k in 0..3 {
        let col = [r[0][k], r[1][k], r[2][k]];
        let want = [DOWN[0][k], DOWN[1][k], DOWN[2][k]];
        let c = cross(col, want);
        for j in 0..3 {
            e[3 + j] += 0.5 * c[j];
        }
    }
    e
}

/// The 6×7 geometric Jacobian of the fingertip (rows: linear then angular velocity).
fn jacobian(f: &Frames) -> [[f64; JOINTS]; 6] {
    let p = f.tcp.translation;
    let mut j = [[0.0; JOINTS]; 6];
    for (i, frame) in f.joints.iter().enumerate() {
        let z = z_axis(frame);
        let o = frame.translation;
        let v = cross(z, [p[0] - o[0], p[1] - o[1], p[2] - o[2]]);
        for k in 0..3 {
            j[k][i] = v[k];
            j[3 + k][i] = z[k];
        }
    }
    j
}

/// Solves the 6×6 system `a x = b` (Gaussian elimination with partial pivoting); `a` is
/// symmetric positive definite here (J Jᵀ + λ² I), so it always has a solution.
fn solve6(mut a: [[f64; 6]; 6], mut b: [f64; 6]) -> [f64; 6] {
    for col in 0..6 {
        let pivot = (col..6)
            .max_by(|&i, &k| a[i][col].abs().total_cmp(&a[k][col].abs()))
            .expect("rows left");
        a.swap(col, pivot);
        b.swap(col, pivot);
        let (pivot_row, pivot_b) = (a[col], b[col]);
        for (row, rhs) in a.iter_mut().zip(b.iter_mut()).skip(col + 1) {
            let f = row[col] / pivot_row[col];
            for (x, p) in row.iter_mut().zip(pivot_row).skip(col) {
                *x -= f * p;
            }
            *rhs -= f * pivot_b;
        }
    }
    let mut x = [0.0; 6];
    for row in (0..6).rev() {
        let s: f64 = (row + 1..6).map(|k| a[row][k] * x[k]).sum();
        x[row] = (b[row] - s) / a[row][row];
    }
    x
}

/// One damped least-squares step towards `target`, with the posture pull in the null space:
/// `dq = J⁺ e + (I − J⁺ J) k (q_ready − q)`, `J⁺ = Jᵀ (J Jᵀ + λ² I)⁻¹`.
fn step(q: &Joints, target: Vec3) -> (Joints, [f64; 6]) {
    let f = frames(q);
    let e = error(&f, target);
    let j = jacobian(&f);
    let mut jjt = [[0.0; 6]; 6];
    for (r, row) in jjt.iter_mut().enumerate() {
        for (c, x) in row.iter_mut().enumerate() {
            *x = (0..JOINTS).map(|i| j[r][i] * j[c][i]).sum();
        }
        row[r] += DAMPING * DAMPING;
    }
    let pinv = |v: [f64; 6]| -> Joints {
        let y = solve6(jjt, v);
        let mut out = [0.0; JOINTS];
        for (i, o) in out.iter_mut().enumerate() {
            *o = (0..6).map(|r| j[r][i] * y[r]).sum();
        }
        out
    };
    let task = pinv(e);
    let posture: Joints = std::array::from_fn(|i| POSTURE_GAIN * (Q_READY[i] - q[i]));
    let mut jp = [0.0; 6];
    for (r, x) in jp.iter_mut().enumerate() {
        *x = (0..JOINTS).map(|i| j[r][i] * posture[i]).sum();
    }
    let back = pinv(jp);
    (std::array::from_fn(|i| task[i] + posture[i] - back[i]), e)
}

fn clamp_to_limits(q: &mut Joints) {
    for i in 0..JOINTS {
        q[i] = q[i].clamp(Q_MIN[i], Q_MAX[i]);
    }
}

impl Panda {
    /// The frames at the current configuration.
    pub fn frames(&self) -> Frames {
        frames(&self.q)
    }

    /// The fingertip centre now (base frame).
    pub fn tcp(&self) -> Vec3 {
        self.frames().tcp.translation
    }

    /// Moves for `dt` seconds towards the fingertips at `target` pointing down, as a joint
    /// velocity controller would: least-squares steps whose joint motion stays within
    /// [`DQ_MAX`]` · dt` and the joint limits. Returns the distance left to the target (m).
    pub fn follow(&mut self, target: Vec3, dt: f64) -> f64 {
        let mut budget: Joints = std::array::from_fn(|i| DQ_MAX[i] * dt.max(0.0));
        for _ in 0..8 {
            let (dq, e) = step(&self.q, target);
            if norm(&e[..3]) < 1e-5 && norm(&e[3..]) < 1e-4 {
                break;
            }
            // the largest fraction of the step every joint's remaining budget allows
            let scale = (0..JOINTS)
                .map(|i| {
                    if dq[i].abs() < 1e-12 {
                        1.0
                    } else {
                        budget[i] / dq[i].abs()
                    }
                })
                .fold(1.0f64, f64::min);
            if scale <= 1e-9 {
                break;
            }
            for i in 0..JOINTS {
                self.q[i] += scale * dq[i];
                budget[i] -= (scale * dq[i]).abs();
            }
            clamp_to_limits(&mut self.q);
        }
        let p = self.tcp();
        norm(&[target[0] - p[0], target[1] - p[1], target[2] - p[2]])
    }

    /// The configuration that puts the fingertips at `target` pointing down, found by
    /// least-squares steps from `seed` within the joint limits; `None` if the arm cannot
    /// get within [`REACH_TOLERANCE`] of it.
    pub fn solve(target: Vec3, seed: &Joints) -> Option<Joints> {
        let mut q = *seed;
        for _ in 0..300 {
            let (dq, e) = step(&q, target);
            if norm(&e[..3]) < REACH_TOLERANCE * 0.1 && norm(&e[3..]) < 1e-3 {
                return Some(q);
            }
            // at most 0.2 rad per iteration: a long way off, straight steps overshoot
            let big = dq.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let s = if big > 0.2 { 0.2 / big } else { 1.0 };
            for i in 0..JOINTS {
                q[i] += s * dq[i];
            }
            clamp_to_limits(&mut q);
        }
        let e = error(&frames(&q), target);
        (norm(&e[..3]) < REACH_TOLERANCE && norm(&e[3..]) < 1e-2).then_some(q)
    }

    /// Checks that the arm can follow a path: each point is solved from the previous point's
    /// configuration (the first from `seed`). Returns the index and position of the first
    /// point it cannot reach.
    pub fn check_path(points: &[Vec3], seed: &Joints) -> std::result::Result<(), (usize, Vec3)> {
        let mut q = *seed;
        for (k, p) in points.iter().enumerate() {
            q = Self::solve(*p, &q).ok_or((k, *p))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ready_pose_points_down_half_a_metre_above_the_base() {
        let f = frames(&Q_READY);
        let p = f.tcp.translation;
        assert!((p[0] - 0.307).abs() < 0.002, "{p:?}");
        assert!(p[1].abs() < 1e-9, "{p:?}");
        assert!((p[2] - 0.487).abs() < 0.002, "{p:?}");
        for (r, want) in f.tcp.rotation.iter().zip(DOWN) {
            for (a, b) in r.iter().zip(want) {
                assert!((a - b).abs() < 1e-9, "{:?}", f.tcp.rotation);
            }
        }
    }

    #[test]
    fn the_jacobian_matches_finite_differences() {
        let q = [0.3, -0.5, 0.2, -2.0, 0.1, 1.8, 0.6];
        let j = jacobian(&frames(&q));
        for i in 0..JOINTS {
            let mut q2 = q;
            q2[i] += 1e-6;
            let (a, b) = (frames(&q).tcp.translation, frames(&q2).tcp.translation);
            for k in 0..3 {
                let fd = (b[k] - a[k]) / 1e-6;
                assert!((fd - j[k][i]).abs() < 1e-4, "joint {i} axis {k}");
            }
        }
    }

    #[test]
    fn table_targets_in_front_are_reachable_and_far_ones_are_not() {
        for target in [[0.45, 0.0, 0.0], [0.6, 0.2, 0.02], [0.3, -0.25, 0.1]] {
            let q = Panda::solve(target, &Q_READY).unwrap_or_else(|| panic!("{target:?}"));
            let p = frames(&q).tcp.translation;
            assert!(norm(&[p[0] - target[0], p[1] - target[1], p[2] - target[2]]) < 1e-3);
            assert!((0..JOINTS).all(|i| (Q_MIN[i]..=Q_MAX[i]).contains(&q[i])));
        }
        assert!(Panda::solve([0.95, 0.0, 0.0], &Q_READY).is_none());
        assert!(Panda::solve([0.0, 0.0, -0.3], &Q_READY).is_none());
    }

    #[test]
    fn following_respects_the_joint_speed_limits() {
        let mut arm = Panda::default();
        let before = arm.q;
        let left = arm.follow([0.5, 0.2, 0.05], 0.01);
        assert!(left > 0.05, "one 10 ms step cannot cover 0.5 m");
        for i in 0..JOINTS {
            assert!((arm.q[i] - before[i]).abs() <= DQ_MAX[i] * 0.01 + 1e-12);
        }
        let mut left = left;
        for _ in 0..300 {
            left = arm.follow([0.5, 0.2, 0.05], 0.01);
        }
        assert!(left < 1e-3, "{left}");
    }
}
