//! drape's own Python envs through the adapter, with the native [`Observation`] and
//! [`PickPull`] types.

use ndarray::{Array2, ArrayView3, Axis};
use numpy::{PyReadonlyArray3, ToPyArray};
use pyo3::prelude::*;

use super::gym::GymSpace;
use super::{Codec, py_err};
use crate::error::{EnvError, Result};
use crate::obs::Observation;
use crate::primitive::PickPull;
use crate::space::{ObservationSpace, PickPullSpace};

/// drape's manipulation envs, with the native [`Observation`] and [`PickPull`].
#[derive(Debug, Clone, Copy)]
pub struct ManipulationCodec;

impl Codec for ManipulationCodec {
    type Obs = Observation;
    type Act = PickPull;
    type ObsSpace = ObservationSpace;
    type ActSpace = PickPullSpace;

    fn observation_space(space: &Bound<'_, PyAny>) -> Result<ObservationSpace> {
        match GymSpace::from_py(space)? {
            GymSpace::Dict(s) => match (s.get("rgb"), s.get("depth"), s.get("mask")) {
                (
                    Some(GymSpace::Box { low: rgb, .. }),
                    Some(GymSpace::Box { high, .. }),
                    Some(_),
                ) if rgb.ndim() == 3 => Ok(ObservationSpace {
                    height: rgb.shape()[0],
                    width: rgb.shape()[1],
                    max_depth: high.iter().cloned().fold(0.0, f64::max) as f32,
                }),
                _ => Err(EnvError::Python(
                    "the observation space is not drape's Dict(rgb, depth, mask)".into(),
                )),
            },
            other => Err(EnvError::Python(format!(
                "the observation space {other:?} is not drape's Dict(rgb, depth, mask)"
            ))),
        }
    }

    fn action_space(space: &Bound<'_, PyAny>) -> Result<PickPullSpace> {
        match GymSpace::from_py(space)? {
            GymSpace::Box { low, .. } if low.shape() == [6] => Ok(PickPullSpace),
            other => Err(EnvError::Python(format!(
                "the action space {other:?} is not drape's Box(-1, 1, (6,))"
            ))),
        }
    }

    fn obs_from_py(obs: &Bound<'_, PyAny>, _space: &ObservationSpace) -> Result<Observation> {
        let item = |k: &str| obs.get_item(k).map_err(py_err);
        let rgb: PyReadonlyArray3<'_, u8> = item("rgb")?.extract().map_err(py_err)?;
        let depth: PyReadonlyArray3<'_, f32> = item("depth")?.extract().map_err(|_| {
            EnvError::Python(
                "depth is not a float32 (H, W, 1) image in metres; drive the env's sensor form \
                 from Rust (obs_type=\"sensor\", the default)"
                    .into(),
            )
        })?;
        let mask: PyReadonlyArray3<'_, u8> = item("mask")?.extract().map_err(py_err)?;
        Ok(Observation {
            rgb: rgb.as_array().to_owned(),
            depth: single_channel(depth.as_array(), "depth")?,
            mask: single_channel(mask.as_array(), "mask")?,
        })
    }

    fn act_to_py<'py>(
        py: Python<'py>,
        act: &PickPull,
        _: &PickPullSpace,
    ) -> Result<Bound<'py, PyAny>> {
        Ok(act.0.to_pyarray(py).into_any())
    }
}

/// The H×W image of an `(H, W, 1)` array, or an error naming the key and the shape.
fn single_channel<T: Copy>(image: ArrayView3<'_, T>, key: &str) -> Result<Array2<T>> {
    match image.dim() {
        (_, _, 1) => Ok(image.index_axis(Axis(2), 0).to_owned()),
        shape => Err(EnvError::Python(format!(
            "{key} has shape {shape:?}; drape's observations give it as (H, W, 1)"
        ))),
    }
}
