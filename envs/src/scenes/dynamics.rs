//! Versions of a scene's dynamics: the `-vN` of an env id.
//!
//! Every version is the reference scene ([`SceneKind::spec`], version 0) with a list of the
//! measured [`changes`](super::changes) applied in order, so what a version changes is written
//! in exactly one place and `drape perf dynamics` can measure any version against version 0.
//! A version never changes once released: records, demonstrations and models made on it stay
//! reproducible, and changed dynamics get the next number.
//!
//! A version is also the [`MujocoLine`] it is defined on: the same changes on another MuJoCo
//! release are other dynamics, so a version on a new line gets a new number, and a build runs
//! only the versions of the line it links.
//!
//! Exactly one version of a scene is **current**: its newest on the default build's MuJoCo
//! line, the one the suites, the README and `drape envs` use (a candidate change is measured
//! with `drape perf dynamics` before it becomes a version, so a version is only added once it is
//! chosen). Version 0 stays the **reference** of the thesis's tables; every other older version
//! is **deprecated**: it still loads (its records rerun bit for bit), but `make` warns, as
//! Gymnasium does for an out-of-date id. A version on a newer MuJoCo line is a **preview** until
//! the board moves to it: it runs in the build that links that line only.

use std::fmt;

use serde::{Deserialize, Serialize};

use super::changes::{
    DynamicsChange, ITERATIONS_25, SETTLE_8MS, TIMESTEP_4MS, TIMESTEP_5MS, TOLERANCE_1E_6,
};
use super::{SceneKind, SceneSpec};
use crate::mujoco_line::MujocoLine;

/// A version of the dynamics of the scenes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Dynamics {
    /// The reference: 2 ms steps, CG tolerance 1e-8, settling for up to 0.6 s (rope and cloth).
    #[default]
    V0,
    /// Cloth only: CG tolerance 1e-6 and 4 ms steps (the settle rule keeps its durations in
    /// seconds); about 2× the pick-pulls per second of v0 with the same folds
    /// (docs/experiments/2026-12-16-cloth-speed.md).
    V1,
    /// Cloth only: v1 with the settle phase stepped 8 ms at a time (nothing is grasped then;
    /// its durations kept in seconds); about 1.4× the pick-pulls per second of v1 with the
    /// same folds (docs/experiments/2026-12-16-cloth-speed.md).
    V2,
    /// Cloth only: v2 with 5 ms moving steps instead of 4 ms (the grasp's 0.01 s time
    /// constant is then exactly 2 × the step); about 1.1× the pick-pulls per second of v2 with
    /// the same folds and no layer crossing in 10,000 random pulls
    /// (docs/experiments/2026-12-16-cloth-speed.md).
    V3,
    /// Cloth only: v3 with at most 25 CG iterations per step instead of 30; about 1.03× the
    /// pick-pulls per second of v3 with the same folds and no layer crossing in 10,000 random
    /// pulls (docs/experiments/2026-12-16-cloth-speed.md).
    V4,
    /// v4's cloth and v0's rope on MuJoCo 4.2 (a preview, in the build that links it:
    /// `bash scripts/build-mujoco4.sh`); 4.2 steps the -v4 cloth about 1.85× as fast
    /// (docs/experiments/2026-12-25-mujoco4.md), but lets one layer through another after 8
    /// of 10,000 random pulls where v4 lets none (docs/experiments/2026-12-25-v5-gates.md).
    V5,
}

/// How a version of a scene's dynamics stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Standing {
    /// The scene's newest version: what the suites, the README and `drape envs` use.
    Current,
    /// Version 0 of a scene that has newer ones: the thesis's reference, kept for its tables.
    Reference,
    /// Any other older version: loadable, so its records rerun, but `make` warns.
    Deprecated,
    /// A version on a newer MuJoCo line than the default build's: it runs only in a build
    /// that links that line, and is not current until the board moves to it.
    Preview,
}

impl Standing {
    /// How `drape envs` names it.
    pub fn name(self) -> &'static str {
        match self {
            Standing::Current => "current",
            Standing::Reference => "thesis reference",
            Standing::Deprecated => "deprecated",
            Standing::Preview => "preview",
        }
    }
}

impl Dynamics {
    /// Every version, oldest first.
    pub const ALL: [Dynamics; 6] = [
        Dynamics::V0,
        Dynamics::V1,
        Dynamics::V2,
        Dynamics::V3,
        Dynamics::V4,
        Dynamics::V5,
    ];

    /// The version number, as in `-v1`.
    pub fn number(self) -> u32 {
        match self {
            Dynamics::V0 => 0,
            Dynamics::V1 => 1,
            Dynamics::V2 => 2,
            Dynamics::V3 => 3,
            Dynamics::V4 => 4,
            Dynamics::V5 => 5,
        }
    }

    /// What the version is, in a few words.
    pub fn summary(self) -> &'static str {
        match self {
            Dynamics::V0 => "the reference dynamics (2 ms steps)",
            Dynamics::V1 => "the faster cloth (CG tolerance 1e-6, 4 ms steps)",
            Dynamics::V2 => "the faster cloth settling in 8 ms steps (v1 + settle-8ms)",
            Dynamics::V3 => "v2 moving in 5 ms steps (tolerance-1e-6, timestep-5ms, settle-8ms)",
            Dynamics::V4 => "v3 with at most 25 CG iterations (v3 + iterations-25)",
            Dynamics::V5 => "v4 on MuJoCo 4.2 (the rope: v0 on MuJoCo 4.2)",
        }
    }

    /// The MuJoCo line the version is defined on: 4.2 for v5, 3.17 for the others.
    pub fn mujoco(self) -> MujocoLine {
        match self {
            Dynamics::V5 => MujocoLine::Mujoco4_2,
            _ => MujocoLine::Mujoco3_17,
        }
    }

    /// Whether this build links the version's MuJoCo line, so that it can run it.
    pub fn runs_here(self) -> bool {
        self.mujoco().is_linked()
    }

    /// The [`changes`](super::changes::CHANGES) this version applies to `scene`'s reference, in
    /// order; `None` where the version does not exist for the scene. The one place a version's
    /// changes are written: each change's [`kept_in`](DynamicsChange::kept_in) is read from here.
    pub fn changes(self, scene: SceneKind) -> Option<&'static [&'static DynamicsChange]> {
        match (self, scene) {
            (Dynamics::V0, _) => Some(&[]),
            (Dynamics::V1, SceneKind::Cloth) => Some(&[&TOLERANCE_1E_6, &TIMESTEP_4MS]),
            (Dynamics::V2, SceneKind::Cloth) => {
                Some(&[&TOLERANCE_1E_6, &TIMESTEP_4MS, &SETTLE_8MS])
            }
            (Dynamics::V3, SceneKind::Cloth) => {
                Some(&[&TOLERANCE_1E_6, &TIMESTEP_5MS, &SETTLE_8MS])
            }
            (Dynamics::V4 | Dynamics::V5, SceneKind::Cloth) => {
                Some(&[&TOLERANCE_1E_6, &TIMESTEP_5MS, &SETTLE_8MS, &ITERATIONS_25])
            }
            (Dynamics::V5, SceneKind::Rope) => Some(&[]),
            (Dynamics::V1 | Dynamics::V2 | Dynamics::V3 | Dynamics::V4, SceneKind::Rope) => None,
        }
    }

    /// The command-line names of [`Dynamics::changes`], in order (join them with `+` for
    /// `drape perf dynamics --variants`); `None` where the version does not exist for the scene.
    pub fn change_names(self, scene: SceneKind) -> Option<Vec<&'static str>> {
        self.changes(scene)
            .map(|changes| changes.iter().map(|c| c.name).collect())
    }

    /// Whether `scene` has this version.
    pub fn exists_for(self, scene: SceneKind) -> bool {
        self.changes(scene).is_some()
    }

    /// Nothing where `scene` has this version; else an error naming the versions it has.
    pub fn require_for(self, scene: SceneKind) -> crate::error::Result<()> {
        if self.exists_for(scene) {
            return Ok(());
        }
        let have: Vec<String> = Self::of_scene(scene)
            .iter()
            .map(|d| d.to_string())
            .collect();
        Err(crate::error::EnvError::Config(format!(
            "the {} scene has no dynamics {self}; it has {}",
            scene.name(),
            have.join(", ")
        )))
    }

    /// The versions `scene` has, oldest first.
    pub fn of_scene(scene: SceneKind) -> Vec<Dynamics> {
        Self::ALL
            .into_iter()
            .filter(|d| d.exists_for(scene))
            .collect()
    }

    /// The versions of `scene` this build runs (those on the MuJoCo line it links), oldest
    /// first.
    pub fn here(scene: SceneKind) -> Vec<Dynamics> {
        Self::of_scene(scene)
            .into_iter()
            .filter(|d| d.runs_here())
            .collect()
    }

    /// The current version of `scene`: its newest on the default build's MuJoCo line.
    pub fn current(scene: SceneKind) -> Dynamics {
        *Self::of_scene(scene)
            .iter()
            .rfind(|d| d.mujoco() == MujocoLine::default())
            .expect("every scene has version 0")
    }

    /// How this version stands for `scene`; `None` where the scene does not have it.
    pub fn standing(self, scene: SceneKind) -> Option<Standing> {
        if !self.exists_for(scene) {
            None
        } else if self.mujoco() != MujocoLine::default() {
            Some(Standing::Preview)
        } else if self == Self::current(scene) {
            Some(Standing::Current)
        } else if self == Dynamics::V0 {
            Some(Standing::Reference)
        } else {
            Some(Standing::Deprecated)
        }
    }

    /// `spec` (a version-0 scene, possibly with an obstacle) moved to this version. Panics
    /// where the version does not exist for the scene: the registry only pairs scenes with
    /// their versions, and [`Dynamics::exists_for`] says which.
    pub fn apply(self, mut spec: SceneSpec) -> SceneSpec {
        let changes = self.changes(spec.kind).unwrap_or_else(|| {
            panic!(
                "the {} scene has no dynamics {self}; it has {:?}",
                spec.kind.name(),
                Self::of_scene(spec.kind)
            )
        });
        for c in changes {
            c.apply(&mut spec);
        }
        spec.mujoco = self.mujoco();
        spec
    }

    /// The scene of `kind` at this version.
    pub fn scene(self, kind: SceneKind) -> SceneSpec {
        self.apply(kind.spec())
    }
}

impl fmt::Display for Dynamics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "v{}", self.number())
    }
}

impl std::str::FromStr for Dynamics {
    type Err = String;

    /// Parses `v0`, `v1`, … (or the bare number).
    fn from_str(text: &str) -> Result<Self, String> {
        let digits = text.strip_prefix('v').unwrap_or(text);
        Self::ALL
            .into_iter()
            .find(|d| d.number().to_string() == digits)
            .ok_or_else(|| {
                format!(
                    "unknown dynamics version '{text}'; the versions are {}",
                    Self::ALL.map(|d| d.to_string()).join(", ")
                )
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_version_names_known_changes_and_builds_on_its_mujoco_line_only() {
        for d in Dynamics::ALL {
            for kind in SceneKind::ALL.into_iter().filter(|k| d.exists_for(*k)) {
                let built = crate::physics::Physics::new(d.scene(kind));
                if d.runs_here() {
                    built.unwrap_or_else(|e| panic!("{d} {kind:?}: {e}"));
                } else {
                    match built {
                        Err(crate::EnvError::OtherMujoco { needs, linked, .. }) => {
                            assert_eq!((needs, linked), (d.mujoco(), MujocoLine::linked()))
                        }
                        Err(e) => panic!("{d} {kind:?}: refused for another reason: {e}"),
                        Ok(_) => panic!("{d} {kind:?} built without its MuJoCo line"),
                    }
                }
            }
        }
    }

    #[test]
    fn v5_is_v4_and_the_rope_v0_on_mujoco_4_2() {
        for (kind, same_as) in [
            (SceneKind::Cloth, Dynamics::V4),
            (SceneKind::Rope, Dynamics::V0),
        ] {
            let mut v5 = Dynamics::V5.scene(kind);
            assert_eq!(v5.mujoco, MujocoLine::Mujoco4_2);
            v5.mujoco = MujocoLine::Mujoco3_17;
            assert_eq!(v5, same_as.scene(kind), "{kind:?}");
            assert_eq!(Dynamics::V5.standing(kind), Some(Standing::Preview));
        }
        for d in Dynamics::ALL.into_iter().filter(|d| *d != Dynamics::V5) {
            assert_eq!(d.mujoco(), MujocoLine::Mujoco3_17, "{d}");
        }
    }

    #[test]
    fn v0_is_the_reference_and_v1_cloth_is_the_fast_candidate() {
        assert_eq!(
            Dynamics::V0.scene(SceneKind::Cloth),
            SceneKind::Cloth.spec()
        );
        assert_eq!(Dynamics::V0.scene(SceneKind::Rope), SceneKind::Rope.spec());
        let v1 = Dynamics::V1.scene(SceneKind::Cloth);
        assert_eq!((v1.timestep, v1.solver.tolerance), (0.004, 1e-6));
        assert_eq!(
            (
                v1.pull.settle_min_steps,
                v1.pull.settle_max_steps,
                v1.pull.settle_check_every
            ),
            (10, 150, 5),
            "0.04 s, 0.6 s and 0.02 s of 4 ms steps"
        );
        assert!(!Dynamics::V1.exists_for(SceneKind::Rope));
        let v2 = Dynamics::V2.scene(SceneKind::Cloth);
        assert_eq!(
            (v2.timestep, v2.pull.settle_timestep),
            (0.004, Some(0.008)),
            "4 ms steps, 8 ms while settling"
        );
        let mut v2_without_settle = v2.clone();
        v2_without_settle.pull.settle_timestep = None;
        assert_eq!(v2_without_settle, v1, "v2 is v1 but for the settle step");
        assert!(!Dynamics::V2.exists_for(SceneKind::Rope));
    }

    #[test]
    fn v3_is_v2_but_for_the_moving_timestep() {
        let v3 = Dynamics::V3.scene(SceneKind::Cloth);
        assert_eq!(
            (v3.timestep, v3.solver.tolerance, v3.pull.settle_timestep),
            (0.005, 1e-6, Some(0.008)),
            "5 ms steps, 8 ms while settling"
        );
        assert!(
            v3.pull.grasp_timeconst >= 2.0 * v3.timestep,
            "the grasp's time constant stays at least 2 x the step"
        );
        let v2 = Dynamics::V2.scene(SceneKind::Cloth);
        let mut v2_at_5ms = v2.clone();
        TIMESTEP_5MS.apply(&mut v2_at_5ms);
        assert_eq!(v3, v2_at_5ms, "v3 is v2 but for the moving timestep");
        assert_ne!(v3, v2);
        assert!(!Dynamics::V3.exists_for(SceneKind::Rope));
    }

    #[test]
    fn v4_is_v3_but_for_the_iteration_cap() {
        let v4 = Dynamics::V4.scene(SceneKind::Cloth);
        assert_eq!(v4.solver.iterations, 25);
        let mut v4_at_30 = v4.clone();
        v4_at_30.solver.iterations = Dynamics::V3.scene(SceneKind::Cloth).solver.iterations;
        assert_eq!(v4_at_30, Dynamics::V3.scene(SceneKind::Cloth));
        assert_eq!(
            v4_at_30.solver.iterations, 30,
            "v3 keeps v0's 30 iterations"
        );
        assert!(!Dynamics::V4.exists_for(SceneKind::Rope));
    }

    #[test]
    fn each_scene_has_one_current_version_and_v0_is_never_deprecated() {
        assert_eq!(Dynamics::current(SceneKind::Cloth), Dynamics::V4);
        assert_eq!(Dynamics::current(SceneKind::Rope), Dynamics::V0);
        for scene in SceneKind::ALL {
            let standings: Vec<_> = Dynamics::of_scene(scene)
                .into_iter()
                .map(|d| d.standing(scene).unwrap())
                .collect();
            assert_eq!(
                standings
                    .iter()
                    .filter(|s| **s == Standing::Current)
                    .count(),
                1,
                "{scene:?}: {standings:?}"
            );
            assert_ne!(Dynamics::V0.standing(scene), Some(Standing::Deprecated));
        }
        assert_eq!(
            Dynamics::V1.standing(SceneKind::Cloth),
            Some(Standing::Deprecated)
        );
        assert_eq!(Dynamics::V1.standing(SceneKind::Rope), None);
    }

    #[test]
    fn a_rope_task_on_v1_is_an_error_that_names_the_versions() {
        use crate::tasks::{Goal, Start, TaskSpec};
        let task =
            TaskSpec::short(SceneKind::Rope, Start::Flat, Goal::Flat).with_dynamics(Dynamics::V1);
        let e = crate::ManipulationEnv::new(task, crate::EnvConfig::default())
            .expect_err("refused")
            .to_string();
        assert!(
            e.contains("no dynamics v1") && e.contains("it has v0"),
            "{e}"
        );
    }

    #[test]
    fn versions_parse_with_or_without_the_v() {
        assert_eq!("v1".parse::<Dynamics>(), Ok(Dynamics::V1));
        assert_eq!("0".parse::<Dynamics>(), Ok(Dynamics::V0));
        let e = "v7".parse::<Dynamics>().unwrap_err();
        assert!(
            e.contains("'v7'") && e.contains("v0, v1, v2, v3, v4"),
            "{e}"
        );
    }
}
