//! Task metrics: mask IoU (the thesis's score) and a ground-truth shape distance that respects
//! the object's symmetries.

use ndarray::Array2;

use crate::camera::Vec3;
use crate::obs::Observation;
use crate::scenes::{SceneKind, cloth};

/// Share of the object's pixels in `folded` that lie nearer the camera than the flat object's
/// surface in `flat` by more than `margin` metres: how much of a folded cloth shows a second
/// layer in depth.
pub fn upper_layer_share(flat: &Observation, folded: &Observation, margin: f32) -> f64 {
    let surface = flat
        .depth
        .iter()
        .zip(&flat.mask)
        .filter(|(_, m)| **m != 0)
        .map(|(d, _)| *d)
        .fold(0.0f32, f32::max);
    let upper = folded
        .depth
        .iter()
        .zip(&folded.mask)
        .filter(|(d, m)| **m != 0 && **d < surface - margin)
        .count();
    upper as f64 / folded.mask_area().max(1) as f64
}

/// Intersection over union of two binary masks of the same shape; 1 when both are empty.
pub fn iou(a: &Array2<u8>, b: &Array2<u8>) -> f64 {
    assert_eq!(a.dim(), b.dim(), "masks must have the same shape");
    iou_of(a, b)
}

/// [`iou`] of two masks given as their pixels in the same order (nonzero = object), e.g. rows
/// of a dataset's mask array; 1 when both are empty.
pub fn iou_of<'a>(a: impl IntoIterator<Item = &'a u8>, b: impl IntoIterator<Item = &'a u8>) -> f64 {
    let (mut inter, mut union) = (0usize, 0usize);
    for (&x, &y) in a.into_iter().zip(b) {
        let (x, y) = (x != 0, y != 0);
        inter += usize::from(x && y);
        union += usize::from(x || y);
    }
    if union == 0 {
        1.0
    } else {
        inter as f64 / union as f64
    }
}

/// Mean distance (metres, in the table plane) between corresponding vertices of `current` and
/// `goal`, minimised over the object's symmetries: a rope read in either direction, a cloth under
/// any of the 8 symmetries of its square grid (4 rotations, each also mirrored: the cloth is the
/// same on both sides).
pub fn shape_distance(kind: SceneKind, current: &[Vec3], goal: &[Vec3]) -> f64 {
    assert_eq!(current.len(), goal.len(), "vertex counts must match");
    let n = current.len();
    let mean = |perm: &dyn Fn(usize) -> usize| {
        (0..n)
            .map(|i| planar_dist(current[perm(i)], goal[i]))
            .sum::<f64>()
            / n as f64
    };
    match kind {
        SceneKind::Rope => mean(&|i| i).min(mean(&|i| n - 1 - i)),
        SceneKind::Cloth => {
            let g = cloth::GRID;
            let maps: [&dyn Fn(usize, usize) -> (usize, usize); 8] = [
                &|i, j| (i, j),
                &|i, j| (j, g - 1 - i),
                &|i, j| (g - 1 - i, g - 1 - j),
                &|i, j| (g - 1 - j, i),
                &|i, j| (i, g - 1 - j),
                &|i, j| (j, i),
                &|i, j| (g - 1 - i, j),
                &|i, j| (g - 1 - j, g - 1 - i),
            ];
            maps.iter()
                .map(|m| {
                    mean(&|k| {
                        let (i, j) = m(k / g, k % g);
                        cloth::vertex(i, j)
                    })
                })
                .fold(f64::INFINITY, f64::min)
        }
    }
}

fn planar_dist(a: Vec3, b: Vec3) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenes::SceneKind;

    #[test]
    fn iou_of_known_masks() {
        let mut a = Array2::zeros((4, 4));
        let mut b = Array2::zeros((4, 4));
        a[[0, 0]] = 1;
        a[[0, 1]] = 1;
        b[[0, 1]] = 1;
        b[[0, 2]] = 1;
        assert!((iou(&a, &b) - 1.0 / 3.0).abs() < 1e-12);
        assert_eq!(iou(&a, &a), 1.0);
    }

    #[test]
    fn shape_distance_ignores_symmetries_but_not_shape_changes() {
        let rope = SceneKind::Rope.spec().points;
        let reversed: Vec<_> = rope.iter().rev().copied().collect();
        assert!(shape_distance(SceneKind::Rope, &reversed, &rope) < 1e-12);
        let shifted: Vec<_> = rope.iter().map(|p| [p[0], p[1] + 0.01, p[2]]).collect();
        assert!((shape_distance(SceneKind::Rope, &shifted, &rope) - 0.01).abs() < 1e-12);

        let cloth = SceneKind::Cloth.spec().points;
        // rotate the cloth by 90° about the origin: same shape, vertices renamed
        let rotated: Vec<_> = cloth.iter().map(|p| [-p[1], p[0], p[2]]).collect();
        assert!(shape_distance(SceneKind::Cloth, &rotated, &cloth) < 1e-9);
        let mut bent = cloth.clone();
        bent[0][0] += 0.1;
        assert!(shape_distance(SceneKind::Cloth, &bent, &cloth) > 1e-3);
    }
}
