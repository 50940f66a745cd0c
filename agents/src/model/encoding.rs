//! What the planners, the dataset collection and the critic's training data share about the
//! model's encodings: the zero action and the small pulls of the action encoding, and the
//! distance between two latents.

/// The action encoding `{0}⁶` of Algorithm 2: a pick at the image centre, no pull.
pub const ZERO_ACTION: [f32; 6] = [0.0; 6];

/// A pull shrunk to this fraction of its length is a "small pull" (the datasets'
/// `--small-pulls`, the planners' small candidates).
pub const SMALL_PULL_SCALE: f32 = 0.1;

/// Shrinks the pull of the action encoding `action` (its Δv, Δu; the pick and the height stay)
/// to a small pull.
pub fn shrink_to_small_pull(action: &mut [f32; 6]) {
    action[3] *= SMALL_PULL_SCALE;
    action[4] *= SMALL_PULL_SCALE;
}

/// ‖a − b‖² of two latents of equal size.
pub fn squared_distance(a: &[f32], b: &[f32]) -> f32 {
    debug_assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}
