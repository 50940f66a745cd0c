//! The Rust side of the Python-vs-Rust step-loop benchmark (`python/benchmarks/step_loop.py`).

use std::time::Instant;

use drape_envs::Env;
use numpy::PyReadonlyArray2;
use pyo3::prelude::*;

use crate::convert::actions_from_py;
use crate::env::{build, config};
use crate::error::env_err;

/// Plays `actions` (float32, shape `(n, 6)`) on a fresh `id` reset with `seed`, resetting
/// (without a seed) whenever an episode ends, entirely in Rust with the GIL released:
/// `(seconds, sum of rewards)`. Building the env is not timed; the first reset is.
#[pyfunction]
#[pyo3(signature = (id, seed, actions, *, image_size = 64))]
pub fn rust_step_loop(
    py: Python<'_>,
    id: &str,
    seed: u64,
    actions: PyReadonlyArray2<'_, f32>,
    image_size: usize,
) -> PyResult<(f64, f64)> {
    let n = actions.as_array().nrows();
    let actions = actions_from_py(&actions, n)?;
    let mut env = build(py, id, &config(image_size, false, None))?;
    py.detach(|| {
        let start = Instant::now();
        let mut total = 0.0;
        env.reset(Some(seed), None)?;
        for a in &actions {
            let step = env.step(a)?;
            total += step.reward;
            if step.done() {
                env.reset(None, None)?;
            }
        }
        Ok((start.elapsed().as_secs_f64(), total))
    })
    .map_err(env_err)
}
