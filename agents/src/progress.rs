//! Progress reporting from long jobs (collection, training) without tying the library to a
//! terminal: the command line passes a progress bar, tests pass [`NoProgress`].

/// Receives the progress of a long job. Called from worker threads, hence `Sync`.
pub trait Progress: Sync {
    /// The job has `total` units of work (`unit` names them, e.g. "trajectories").
    fn start(&self, total: u64, unit: &str);
    /// `n` more units are done.
    fn advance(&self, n: u64);
    /// A short status line (the latest loss, a resumed shard count).
    fn message(&self, _text: &str) {}
    /// The job is over.
    fn finish(&self) {}
}

/// Ignores all progress.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoProgress;

impl Progress for NoProgress {
    fn start(&self, _total: u64, _unit: &str) {}
    fn advance(&self, _n: u64) {}
}
