//! The Rust side of the Python-vs-Rust step-loop benchmark (`python/benchmarks/step_loop.py`).

use std::time::Instant;

use drape_envs::Env;
use numpy::PyReadonlyArray2;
use pyo3::prelude::*;

use crate::convert::actions_from_py;
use crate::env::{build, config};
use crate::error::env_err;

/// CPU time consumed by the calling thread so far, in seconds (what Python's
/// `time.thread_time()` reads), which other load on the machine disturbs far less than wall time.
fn thread_cpu_seconds() -> f64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `t` is a valid, writable timespec; the clock id is a constant the kernel knows.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    if rc != 0 {
        return f64::NAN;
    }
    t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9
}

/// Plays `actions` (float32, shape `(n, 6)`) on a fresh `id` reset with `seed`, resetting
/// (without a seed) whenever an episode ends, entirely in Rust with the GIL released:
/// `(wall seconds, thread CPU seconds, sum of rewards)`. Building the env is not timed; the
/// first reset is.
#[pyfunction]
#[pyo3(signature = (id, seed, actions, *, image_size = 64))]
pub fn rust_step_loop(
    py: Python<'_>,
    id: &str,
    seed: u64,
    actions: PyReadonlyArray2<'_, f32>,
    image_size: usize,
) -> PyResult<(f64, f64, f64)> {
    let n = actions.as_array().nrows();
    let actions = actions_from_py(&actions, n)?;
    let mut env = build(py, id, &config(image_size, false, None))?;
    py.detach(|| {
        let start = Instant::now();
        let cpu = thread_cpu_seconds();
        let mut total = 0.0;
        env.reset(Some(seed))?;
        for a in &actions {
            let step = env.step(a)?;
            total += step.reward;
            if step.done() {
                env.reset(None)?;
            }
        }
        Ok((
            start.elapsed().as_secs_f64(),
            thread_cpu_seconds() - cpu,
            total,
        ))
    })
    .map_err(env_err)
}
