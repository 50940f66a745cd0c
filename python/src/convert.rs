//! Conversions between drape's Rust values and Python objects: observations to dicts of numpy
//! arrays, `info` JSON to Python dicts, actions from numpy arrays.

use drape_envs::{Info, Observation, PickPull};
use ndarray::{Array3, Array4, Axis};
use numpy::{IntoPyArray, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// An observation as `{"rgb": (H, W, 3) uint8, "depth": (H, W) float32, "mask": (H, W) uint8}`,
/// moving the buffers into numpy.
pub fn obs_to_py<'py>(py: Python<'py>, obs: Observation) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("rgb", obs.rgb.into_pyarray(py))?;
    d.set_item("depth", obs.depth.into_pyarray(py))?;
    d.set_item("mask", obs.mask.into_pyarray(py))?;
    Ok(d)
}

/// A sequence of observations of one size stacked along a new first axis:
/// `{"rgb": (N, H, W, 3), "depth": (N, H, W), "mask": (N, H, W)}`.
pub fn stack_to_py<'py>(
    py: Python<'py>,
    frames: &[Observation],
    height: usize,
    width: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let n = frames.len();
    let mut rgb = Array4::<u8>::zeros((n, height, width, 3));
    let mut depth = Array3::<f32>::zeros((n, height, width));
    let mut mask = Array3::<u8>::zeros((n, height, width));
    for (i, o) in frames.iter().enumerate() {
        rgb.index_axis_mut(Axis(0), i).assign(&o.rgb);
        depth.index_axis_mut(Axis(0), i).assign(&o.depth);
        mask.index_axis_mut(Axis(0), i).assign(&o.mask);
    }
    let d = PyDict::new(py);
    d.set_item("rgb", rgb.into_pyarray(py))?;
    d.set_item("depth", depth.into_pyarray(py))?;
    d.set_item("mask", mask.into_pyarray(py))?;
    Ok(d)
}

/// A JSON value as the matching Python object (null → None, arrays → lists, objects → dicts).
pub fn json_to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use pyo3::IntoPyObjectExt;
    use serde_json::Value;
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_bound_py_any(py)?,
        Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                i.into_bound_py_any(py)?
            } else if let Some(u) = n.as_u64() {
                u.into_bound_py_any(py)?
            } else {
                n.as_f64().unwrap_or(f64::NAN).into_bound_py_any(py)?
            }
        }
        Value::String(s) => s.into_bound_py_any(py)?,
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(json_to_py(py, item)?)?;
            }
            list.into_any()
        }
        Value::Object(map) => info_to_py(py, map)?.into_any(),
    })
}

/// An `info` map as a Python dict.
pub fn info_to_py<'py>(py: Python<'py>, info: &Info) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in info {
        d.set_item(k, json_to_py(py, v)?)?;
    }
    Ok(d)
}

/// A `PickPull` from a float32 array of shape `(6,)`. Values are checked by the environment's
/// action checker, which names the component and the allowed range.
pub fn action_from_py(action: &PyReadonlyArray1<'_, f32>) -> PyResult<PickPull> {
    let view = action.as_array();
    if view.len() != 6 {
        return Err(PyValueError::new_err(format!(
            "action has shape {:?}, expected (6,): [u, v, d, dv, du, dd], each in [-1, 1]",
            action.shape()
        )));
    }
    let mut a = [0.0f32; 6];
    for (dst, src) in a.iter_mut().zip(view.iter()) {
        *dst = *src;
    }
    Ok(PickPull(a))
}

/// One `PickPull` per row of a float32 array of shape `(n, 6)`.
pub fn actions_from_py(actions: &PyReadonlyArray2<'_, f32>, n: usize) -> PyResult<Vec<PickPull>> {
    let view = actions.as_array();
    if view.nrows() != n || view.ncols() != 6 {
        return Err(PyValueError::new_err(format!(
            "actions have shape {:?}, expected ({n}, 6): one [u, v, d, dv, du, dd] row per sub-environment, each in [-1, 1]",
            actions.shape()
        )));
    }
    Ok(view
        .rows()
        .into_iter()
        .map(|r| PickPull([r[0], r[1], r[2], r[3], r[4], r[5]]))
        .collect())
}
