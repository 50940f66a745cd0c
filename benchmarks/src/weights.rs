//! The weights a trial planned with, named by checksum: every record of a learned agent carries
//! the sha256 of each model and critic file it loaded, so a board can prove which weights made
//! it (a folder's name alone does not: a retrained model keeps its name).

use std::collections::BTreeMap;
use std::path::Path;

use drape_agents::control::Agent;
use drape_envs::EnvSpec;
use serde_json::Value;

use crate::error::{BenchError, Result};
use crate::spec::{AgentContext, AgentSpec};

/// The file of a model folder that holds the encoder and forward model.
pub const MODEL_FILE: &str = "cfm.bpk";

/// The file of a model folder that holds its goal critic.
pub const CRITIC_FILE: &str = "critic.bpk";

/// The suffix a model's label gets when the agent plans with its goal critic.
const CRITIC_SUFFIX: &str = "+critic";

/// The weight files an agent's config names (its `models` list of `{k, label}`; a label with
/// `+critic` adds the folder's critic), as paths relative to the models folder.
pub fn weight_files(agent_config: &Value) -> Vec<String> {
    let mut files = Vec::new();
    let models = agent_config.get("models").and_then(Value::as_array);
    for label in models
        .into_iter()
        .flatten()
        .filter_map(|m| m.get("label").and_then(Value::as_str))
    {
        let (folder, critic) = match label.strip_suffix(CRITIC_SUFFIX) {
            Some(folder) => (folder, true),
            None => (label, false),
        };
        files.push(format!("{folder}/{MODEL_FILE}"));
        if critic {
            files.push(format!("{folder}/{CRITIC_FILE}"));
        }
    }
    files.sort();
    files.dedup();
    files
}

/// The sha256 of every weight file the agent's config names, read from `models`.
pub fn weight_checksums(models: &Path, agent_config: &Value) -> Result<BTreeMap<String, String>> {
    weight_files(agent_config)
        .into_iter()
        .map(|file| {
            let path = models.join(&file);
            let sum = drape_agents::dataset::manifest::sha256_file(&path).map_err(|e| {
                BenchError::Usage(format!(
                    "cannot checksum the weights {} the agent loaded: {e}",
                    path.display()
                ))
            })?;
            Ok((file, sum))
        })
        .collect()
}

/// An agent built for a task, with the checksums of the weights it loaded, read once when it
/// loaded them (every trial it plays names the same files).
pub struct WeighedAgent {
    /// The agent.
    pub agent: Box<dyn Agent>,
    /// [`weight_checksums`] of its config.
    pub weights: BTreeMap<String, String>,
}

impl WeighedAgent {
    /// Builds `spec` for `task` and checksums the weights it names.
    pub fn build(spec: &AgentSpec, task: &EnvSpec, context: &AgentContext) -> Result<Self> {
        let agent = spec.build(task, context)?;
        let weights = weight_checksums(&context.models, &agent.config())?;
        Ok(Self { agent, weights })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_files_come_from_the_model_labels() {
        let config = serde_json::json!({"models": [
            {"k": 8, "label": "cloth-k8-c4+critic"},
            {"k": 32, "label": "cloth-k32-c4"},
        ]});
        assert_eq!(
            weight_files(&config),
            [
                "cloth-k32-c4/cfm.bpk",
                "cloth-k8-c4/cfm.bpk",
                "cloth-k8-c4/critic.bpk"
            ]
        );
        assert!(weight_files(&serde_json::json!({"picks": "anywhere"})).is_empty());
    }
}
