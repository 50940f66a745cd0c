//! How evenly a collection's shards keep its workers busy.
//!
//! [`collect`](super::collect()) hands the shards out in order, each worker taking the next one
//! when it is free. When the shards do not split evenly over the workers (50 trajectories in
//! shards of 32 on two workers: one worker collects 32 while the other finishes its 18 and
//! waits), the run takes longer than its work needs, and a samples-per-second figure measured
//! on it understates the collector. The shard size is part of the dataset (each shard has its
//! own seed), so the collector does not change it by itself; it can only say which size would
//! balance.

/// The share of the workers' time spent collecting when shards of `lens` trajectories go in
/// order to `workers` workers, each taking the next shard when it is free, and every trajectory
/// takes the same time: 1.0 when the work splits evenly, 0.78 for shards of 32 and 18 on two
/// workers. No shards count as balanced (1.0).
pub fn busy_share(lens: &[usize], workers: usize) -> f64 {
    let mut finish = vec![0usize; workers.max(1)];
    for &len in lens {
        if let Some(free) = finish.iter_mut().min() {
            *free += len;
        }
    }
    let end = finish.iter().copied().max().unwrap_or(0);
    if end == 0 {
        return 1.0;
    }
    lens.iter().sum::<usize>() as f64 / (end * finish.len()) as f64
}

/// The shard lengths of `trajectories` in shards of `size` (the last one shorter).
pub fn shard_lens(trajectories: usize, size: usize) -> Vec<usize> {
    let size = size.max(1);
    (0..trajectories.div_ceil(size))
        .map(|i| size.min(trajectories - i * size))
        .collect()
}

/// The busy share below which [`balanced_shard_size`] proposes another size.
pub const BUSY_SHARE_FLOOR: f64 = 0.9;

/// For `trajectories` in shards of `size` on `workers` workers whose [`busy_share`] is below
/// [`BUSY_SHARE_FLOOR`]: the smaller shard size that keeps them busiest (the largest such size),
/// if it is at least 5 points busier (with fewer trajectories than workers none is).
pub fn balanced_shard_size(trajectories: usize, size: usize, workers: usize) -> Option<usize> {
    let busy = |s| busy_share(&shard_lens(trajectories, s), workers);
    let now = busy(size);
    if now >= BUSY_SHARE_FLOOR {
        return None;
    }
    let (best, share) = (1..size)
        .rev()
        .map(|s| (s, busy(s)))
        .fold((size, now), |acc, c| if c.1 > acc.1 { c } else { acc });
    (share >= now + 0.05).then_some(best)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uneven_shards_leave_a_worker_waiting() {
        // 50 trajectories in shards of 32 and 18: the second worker waits for 14 of 32
        assert_eq!(shard_lens(50, 32), vec![32, 18]);
        assert!((busy_share(&[32, 18], 2) - 50.0 / 64.0).abs() < 1e-12);
        // even shards, or many of them, keep both busy
        assert_eq!(busy_share(&[25, 25], 2), 1.0);
        let many = shard_lens(2000, 32);
        assert_eq!(many.len(), 63);
        assert!(busy_share(&many, 2) > 0.99);
        // one worker is always busy; nothing to collect counts as balanced
        assert_eq!(busy_share(&[32, 18], 1), 1.0);
        assert_eq!(busy_share(&[], 2), 1.0);
    }

    #[test]
    fn the_proposed_size_balances_and_is_only_offered_when_needed() {
        assert_eq!(balanced_shard_size(50, 32, 2), Some(25));
        assert_eq!(balanced_shard_size(2000, 32, 2), None);
        assert_eq!(balanced_shard_size(50, 25, 2), None);
        // three workers, 40 trajectories: shards of 32 and 8 leave two waiting
        let s = balanced_shard_size(40, 32, 3).expect("a size that balances");
        assert!(busy_share(&shard_lens(40, s), 3) >= 0.95);
        // 11 trajectories cannot split evenly over two workers: 6 and 5 is the best there is
        assert_eq!(balanced_shard_size(11, 8, 2), Some(6));
        // a single trajectory cannot keep two workers busy
        assert_eq!(balanced_shard_size(1, 32, 2), None);
    }
}
