//! Conversions between drape's Rust values and Python objects: observations to dicts of numpy
//! arrays, `info` JSON to Python dicts, actions from numpy arrays.

use drape_envs::{Info, Observation, ObservationSpace, PickPull};
use ndarray::{Array2, Array4, Axis, Zip};
use numpy::{IntoPyArray, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// How observations reach Python (`obs_type=` of the env classes).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObsType {
    /// Raw sensor units, as the Rust env returns them: `rgb` uint8, `depth` float32 metres,
    /// `mask` uint8 0 or 1.
    Sensor,
    /// Every key a uint8 image in `[0, 255]`, what RL libraries feed to a CNN: `rgb` as is,
    /// `depth` scaled from `[0, max_depth]` and rounded (steps of `max_depth / 255`), `mask`
    /// 0 or 255.
    Image,
}

impl ObsType {
    /// Every form with its spelling and what it gives, in the order the docs list them: the one
    /// list that parsing, the error and `drape._drape.OBS_TYPES` read.
    pub const ALL: [(ObsType, &'static str, &'static str); 2] = [
        (
            ObsType::Sensor,
            "sensor",
            "raw units: depth in metres, mask 0/1",
        ),
        (
            ObsType::Image,
            "image",
            "every key a uint8 image in [0, 255], for CNN policies",
        ),
    ];

    /// The accepted spellings, in the order of [`ObsType::ALL`].
    pub fn names() -> Vec<&'static str> {
        Self::ALL.iter().map(|(_, name, _)| *name).collect()
    }

    /// The form named `name`, or an error listing the allowed ones.
    pub fn parse(name: &str) -> PyResult<Self> {
        Self::ALL
            .iter()
            .find(|(_, n, _)| *n == name)
            .map(|(t, _, _)| *t)
            .ok_or_else(|| {
                let allowed: Vec<String> = Self::ALL
                    .iter()
                    .map(|(_, n, what)| format!("\"{n}\" ({what})"))
                    .collect();
                PyValueError::new_err(format!(
                    "obs_type {name:?} is not known; use {}",
                    allowed.join(" or ")
                ))
            })
    }
}

/// The shape and form of one env's observations in Python, every image `(H, W, channels)`
/// with the channel counts of
/// [`IMAGE_CHANNELS`](drape_envs::obs::IMAGE_CHANNELS).
#[derive(Debug, Clone, Copy)]
pub struct ObsLayout {
    /// Image height in pixels.
    pub height: usize,
    /// Image width in pixels.
    pub width: usize,
    /// Largest depth in metres (the top of the image form's depth scale).
    pub max_depth: f32,
    /// Sensor or image form.
    pub obs_type: ObsType,
}

impl ObsLayout {
    /// The layout of an env with observation space `space`.
    pub fn new(space: &ObservationSpace, obs_type: ObsType) -> Self {
        Self {
            height: space.height,
            width: space.width,
            max_depth: space.max_depth,
            obs_type,
        }
    }

    /// An observation as `{"rgb": (H, W, 3), "depth": (H, W, 1), "mask": (H, W, 1)}`.
    pub fn to_py<'py>(&self, py: Python<'py>, obs: Observation) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("rgb", obs.rgb.into_pyarray(py))?;
        match self.obs_type {
            ObsType::Sensor => {
                d.set_item("depth", obs.depth.insert_axis(Axis(2)).into_pyarray(py))?;
                d.set_item("mask", obs.mask.insert_axis(Axis(2)).into_pyarray(py))?;
            }
            ObsType::Image => {
                let depth = obs.depth.mapv(|v| depth_level(v, self.max_depth));
                d.set_item("depth", depth.insert_axis(Axis(2)).into_pyarray(py))?;
                let mask = obs.mask.mapv(mask_level);
                d.set_item("mask", mask.insert_axis(Axis(2)).into_pyarray(py))?;
            }
        }
        Ok(d)
    }

    /// Observations of this layout stacked along a new first axis of length N:
    /// `{"rgb": (N, H, W, 3), "depth": (N, H, W, 1), "mask": (N, H, W, 1)}`.
    pub fn stack_to_py<'py>(
        &self,
        py: Python<'py>,
        frames: &[Observation],
    ) -> PyResult<Bound<'py, PyDict>> {
        let (n, h, w) = (frames.len(), self.height, self.width);
        let mut rgb = Array4::<u8>::zeros((n, h, w, 3));
        for (i, o) in frames.iter().enumerate() {
            rgb.index_axis_mut(Axis(0), i).assign(&o.rgb);
        }
        let d = PyDict::new(py);
        d.set_item("rgb", rgb.into_pyarray(py))?;
        match self.obs_type {
            ObsType::Sensor => {
                d.set_item(
                    "depth",
                    stack(frames, (h, w), |o| &o.depth, |v| v).into_pyarray(py),
                )?;
                d.set_item(
                    "mask",
                    stack(frames, (h, w), |o| &o.mask, |v| v).into_pyarray(py),
                )?;
            }
            ObsType::Image => {
                let max = self.max_depth;
                let depth = stack(frames, (h, w), |o| &o.depth, |v| depth_level(v, max));
                d.set_item("depth", depth.into_pyarray(py))?;
                d.set_item(
                    "mask",
                    stack(frames, (h, w), |o| &o.mask, mask_level).into_pyarray(py),
                )?;
            }
        }
        Ok(d)
    }
}

/// One single-channel image of every frame, mapped by `f` as it is written, as `(N, H, W, 1)`.
fn stack<T: Copy, U: Clone + Default>(
    frames: &[Observation],
    (height, width): (usize, usize),
    image: impl Fn(&Observation) -> &Array2<T>,
    f: impl Fn(T) -> U,
) -> Array4<U> {
    let mut out = Array4::from_elem((frames.len(), height, width, 1), U::default());
    for (i, o) in frames.iter().enumerate() {
        let mut slot = out.index_axis_mut(Axis(0), i);
        Zip::from(slot.index_axis_mut(Axis(2), 0))
            .and(image(o))
            .for_each(|dst, &src| *dst = f(src));
    }
    out
}

/// A depth in metres as the image form's level: `[0, max_depth]` onto `0..=255`, rounded.
fn depth_level(depth: f32, max_depth: f32) -> u8 {
    (depth.clamp(0.0, max_depth) / max_depth * 255.0).round() as u8
}

/// A mask value (0 or 1) as the image form's level (0 or 255).
fn mask_level(m: u8) -> u8 {
    if m != 0 { 255 } else { 0 }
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
