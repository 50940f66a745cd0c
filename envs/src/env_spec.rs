//! `EnvSpec`: what the registry says about one environment id.

use serde::{Deserialize, Serialize};

use crate::ids::env_id;
use crate::scenes::{Dynamics, Standing};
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

    /// How the id's dynamics version stands: current, the thesis's reference (`-v0` of a
    /// cloth task), deprecated, or a preview on a newer MuJoCo line.
    pub fn standing(&self) -> Standing {
        self.task
            .dynamics
            .standing(self.task.scene)
            .expect("the registry pairs each task with its scene's versions only")
    }

    /// The id of the same task on its scene's current dynamics.
    pub fn current_id(&self) -> String {
        env_id(self.name(), Dynamics::current(self.task.scene))
    }

    /// For a deprecated id, what to tell the user who makes it (which id is current and why the
    /// old one still loads); `None` otherwise.
    pub fn deprecation(&self) -> Option<String> {
        (self.standing() == Standing::Deprecated).then(|| {
            format!(
                "{} is deprecated: its dynamics ({}) are an older version of the {} scene; use {} (current) or {} (the thesis's reference). It still loads, so records made on it rerun bit for bit",
                self.id,
                self.task.dynamics,
                self.task.scene.name(),
                self.current_id(),
                env_id(self.name(), Dynamics::V0),
            )
        })
    }
}
