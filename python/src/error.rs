//! Mapping of the Rust error types to Python exceptions.
//!
//! Bad actions, ids and configuration values raise `ValueError` (the message names what is
//! allowed); a step without a reset raises `RuntimeError`; every other failure (MuJoCo, a
//! state that does not fit, a lost worker thread, the oracle) raises `drape.DrapeError`.

use drape_envs::EnvError;
use drape_oracle::OracleError;
use pyo3::PyErr;
use pyo3::exceptions::{PyRuntimeError, PyValueError};

pyo3::create_exception!(
    drape,
    DrapeError,
    PyRuntimeError,
    "An error of the drape simulator, renderer or oracle."
);

/// Converts an environment error into the Python exception of its kind.
pub fn env_err(e: EnvError) -> PyErr {
    let msg = e.to_string();
    match e {
        EnvError::InvalidAction { .. }
        | EnvError::ActionLength { .. }
        | EnvError::UnknownEnvId { .. }
        | EnvError::Config(_) => PyValueError::new_err(msg),
        EnvError::NeedsReset(_) => PyRuntimeError::new_err(msg),
        _ => DrapeError::new_err(msg),
    }
}

/// Converts an oracle error (building a tracking env) into a Python exception.
pub fn oracle_err(e: OracleError) -> PyErr {
    match e {
        OracleError::Env(e) => env_err(e),
        other => DrapeError::new_err(other.to_string()),
    }
}
