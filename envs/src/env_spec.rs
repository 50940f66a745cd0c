//! `EnvSpec`: what the registry says about one environment id.

use serde::{Deserialize, Serialize};

use crate::tasks::TaskSpec;

/// A registered environment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EnvSpec {
    /// The id, e.g. `drape/SmoothCloth-v0`.
    pub id: String,
    /// One line saying what the task is.
    pub description: String,
    /// The task.
    pub task: TaskSpec,
}

impl EnvSpec {
    /// The task's name: the id without `drape/` and the version (`SmoothCloth`).
    pub fn name(&self) -> &str {
        crate::ids::task_name(&self.id)
    }
}
