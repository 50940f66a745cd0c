//! `drape._drape`: the Rust half of the `drape` Python package.
//!
//! It exposes the environments of `drape-envs` (every id, the tracking ones built with the
//! oracle's reference demonstrations through `drape_oracle::make`) as two small classes,
//! [`env::RustEnv`] and [`vector::RustVectorEnv`], that the Python half (`drape/env.py`,
//! `drape/vector.py`) wraps into Gymnasium's `Env` and `VectorEnv`. The split keeps the
//! Gymnasium protocol (spaces, seeding bookkeeping, wrappers) in Python, where Gymnasium's own
//! checker sees it, and everything that costs time in Rust, with the GIL released.
//!
//! Design decisions:
//! - Observations are handed to numpy without copying (`into_pyarray` takes ownership of the
//!   `ndarray` buffers), so a step costs one small allocation per image on the Python side.
//! - `info` is converted from its JSON form value by value (numbers, strings, lists, dicts).
//! - Errors are mapped to Python exceptions by kind in [`error`]: bad actions and bad
//!   arguments raise `ValueError`, a step that needs a reset raises `RuntimeError`, anything
//!   else `drape.DrapeError`.
#![deny(missing_docs)]

use pyo3::prelude::*;

pub mod bench;
pub mod convert;
pub mod env;
pub mod error;
pub mod vector;

/// One registered environment as `drape.EnvInfo` takes it: `(id, description, horizon,
/// stages, stage_budget, standing, deprecation)`.
type RegistryEntry = (
    String,
    String,
    usize,
    Option<usize>,
    Option<usize>,
    &'static str,
    Option<String>,
);

/// Every registered environment as `(id, description, horizon, stages, stage_budget,
/// standing, deprecation)`: `stages` and `stage_budget` are `None` for the short-horizon
/// tasks, `standing` is `"current"`, `"thesis reference"`, `"deprecated"` or `"preview"` (an id
/// of a newer MuJoCo line, listed only where the package links that line), and `deprecation`
/// the warning a deprecated id gives (else `None`). The ids of a MuJoCo line this package does
/// not link are left out: it could not make them, and Gymnasium would call every id below them
/// out of date.
#[pyfunction]
fn registry() -> Vec<RegistryEntry> {
    drape_envs::registry()
        .into_iter()
        .filter(|s| s.task.dynamics.runs_here())
        .map(|s| {
            let tracking = s.task.tracking;
            let standing = s.standing().name();
            let deprecation = s.deprecation();
            (
                s.id,
                s.description,
                s.task.horizon,
                tracking.map(|t| t.stages()),
                tracking.map(|t| t.budget()),
                standing,
                deprecation,
            )
        })
        .collect()
}

/// The env ids of a benchmark suite on a dynamics version (`v0`, `v1`; by default the
/// suites' own, `drape_envs::protocol::SUITE_DYNAMICS`), for `drape.bench`. A `ValueError`
/// names the suites for an unknown name and the versions for an unknown version.
#[pyfunction]
#[pyo3(signature = (name, dynamics=None))]
fn suite_tasks(name: &str, dynamics: Option<&str>) -> PyResult<Vec<String>> {
    let dynamics = match dynamics {
        None => drape_envs::protocol::SUITE_DYNAMICS,
        Some(text) => text
            .parse()
            .map_err(pyo3::exceptions::PyValueError::new_err)?,
    };
    drape_envs::protocol::suite_tasks_on(name, dynamics).ok_or_else(|| {
        pyo3::exceptions::PyValueError::new_err(format!(
            "unknown suite {name:?}; use one of {}",
            drape_envs::protocol::SUITE_NAMES.join(", ")
        ))
    })
}

/// The dynamics version the suites run on unless told otherwise (`"v4"`, the current cloth).
#[pyfunction]
fn suite_dynamics() -> String {
    drape_envs::protocol::SUITE_DYNAMICS.to_string()
}

/// The names of the benchmark suites.
#[pyfunction]
fn suite_names() -> Vec<&'static str> {
    drape_envs::protocol::SUITE_NAMES.to_vec()
}

/// The `(env, agent)` seeds of trial `trial` of a run with base seed `seed`, as the Rust
/// runner draws them (`drape_envs::protocol::trial_seeds`).
#[pyfunction]
fn trial_seeds(seed: u64, trial: u64) -> (u64, u64) {
    drape_envs::protocol::trial_seeds(seed, trial)
}

/// The base seed of a benchmark run of `trials` trials on `split` (`"dev"` or `"test"`):
/// `seed` if given, else the split's first seed (`drape_envs::protocol::run_base_seed`). A
/// `ValueError` names the allowed splits, or the split's range when the seeds would leave it.
#[pyfunction]
#[pyo3(signature = (split, seed, trials))]
fn run_base_seed(split: &str, seed: Option<u64>, trials: u64) -> PyResult<u64> {
    let split: drape_envs::protocol::Split = split
        .parse()
        .map_err(pyo3::exceptions::PyValueError::new_err)?;
    drape_envs::protocol::run_base_seed(split, seed, trials)
        .map_err(pyo3::exceptions::PyValueError::new_err)
}

/// The protocol version records carry (`drape_envs::protocol::PROTOCOL_VERSION`).
#[pyfunction]
fn protocol_version() -> u32 {
    drape_envs::protocol::PROTOCOL_VERSION
}

/// The split (`"dev"`, `"test"`) whose range holds env seed `seed`, or `None`.
#[pyfunction]
fn split_of_seed(seed: u64) -> Option<&'static str> {
    drape_envs::protocol::Split::of_seeds(seed, 1).map(|s| s.name())
}

/// The protocol's seed ranges as `(name, start, end)`, half-open
/// (`drape_envs::protocol::SEED_RANGES`).
#[pyfunction]
fn seed_ranges() -> Vec<(&'static str, u64, u64)> {
    drape_envs::protocol::SEED_RANGES
        .iter()
        .map(|r| (r.name, r.start, r.end))
        .collect()
}

/// The Python module `drape._drape`.
#[pymodule]
fn _drape(m: &Bound<'_, PyModule>) -> PyResult<()> {
    // Python users get the deprecation of an old id from `drape.env` through Python's
    // `warnings`, where they look and can filter it, instead of a line on standard error
    drape_envs::deprecation::set_warnings(false);
    m.add("DrapeError", m.py().get_type::<error::DrapeError>())?;
    m.add("IMAGE_CHANNELS", drape_envs::obs::IMAGE_CHANNELS.to_vec())?;
    m.add("OBS_TYPES", convert::ObsType::names())?;
    m.add_class::<env::RustEnv>()?;
    m.add_class::<vector::RustVectorEnv>()?;
    m.add_function(wrap_pyfunction!(registry, m)?)?;
    m.add_function(wrap_pyfunction!(suite_tasks, m)?)?;
    m.add_function(wrap_pyfunction!(suite_names, m)?)?;
    m.add_function(wrap_pyfunction!(suite_dynamics, m)?)?;
    m.add_function(wrap_pyfunction!(trial_seeds, m)?)?;
    m.add_function(wrap_pyfunction!(run_base_seed, m)?)?;
    m.add_function(wrap_pyfunction!(split_of_seed, m)?)?;
    m.add_function(wrap_pyfunction!(seed_ranges, m)?)?;
    m.add_function(wrap_pyfunction!(protocol_version, m)?)?;
    m.add_function(wrap_pyfunction!(bench::rust_step_loop, m)?)?;
    Ok(())
}
