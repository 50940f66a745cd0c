//! Candidate changes to a scene's dynamics that aim to make it cheaper to simulate without
//! changing what it does: the one list that `drape perf dynamics` measures (speed, and
//! agreement with the unchanged scene from the same states and actions) and from which a new
//! env version takes the changes it keeps.
//!
//! Each change is a named constant, so a [`Dynamics`] version lists the constants it applies
//! (a misspelt one does not compile) and the command line finds them by [`DynamicsChange::name`].
//! Each carries its measured [`Verdict`], so what was tried and why it was not kept is read
//! beside the change instead of only in docs/experiments/2026-12-16-cloth-speed.md, where the
//! measurements are.

use super::{
    Cone, Dynamics, EdgeEquality, Integrator, PullPath, ResetSettle, SceneKind, SceneSpec,
    SelfCollision, SettleMeasure, steps_lasting,
};

/// One change to a [`SceneSpec`]'s dynamics.
#[derive(Debug, Clone, Copy)]
pub struct DynamicsChange {
    /// Its name on the command line, e.g. `tolerance-1e-6`.
    pub name: &'static str,
    /// What it changes, in a sentence.
    pub description: &'static str,
    /// What its measurements decided.
    pub verdict: Verdict,
    apply: fn(&mut SceneSpec),
}

/// What the measurements of a candidate change decided
/// (docs/experiments/2026-12-16-cloth-speed.md has them).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// A version applies it. Which versions is not written here but read from
    /// [`Dynamics::changes`] ([`DynamicsChange::kept_in`]), so the two cannot disagree; a test
    /// checks that exactly the changes some version applies say `Kept`.
    Kept,
    /// Measured and not kept.
    Rejected {
        /// Why, with its number.
        reason: &'static str,
        /// Where the number comes from.
        evidence: Evidence,
    },
    /// Measured in part, or not on its own.
    Undecided {
        /// What is known, and what was not measured.
        reason: &'static str,
        /// Where what is known comes from.
        evidence: Evidence,
    },
}

/// What shows a verdict's number.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Evidence {
    /// A kept run file of `drape perf dynamics` or `drape perf stability`, relative to the
    /// repository root; it names the change (a test checks both).
    RunFile(&'static str),
    /// Measured before run files were kept: the tables of
    /// docs/experiments/2026-12-16-cloth-speed.md are the only record, and `drape perf
    /// dynamics --variants NAME` measures it again.
    DocsOnly,
}

impl Evidence {
    /// The evidence in words, e.g. `run file docs/perf-runs/…` or `docs only`.
    pub fn text(&self) -> String {
        match self {
            Evidence::RunFile(path) => format!("run file {path}"),
            Evidence::DocsOnly => {
                "measured before run files were kept: docs/experiments/2026-12-16-cloth-speed.md"
                    .into()
            }
        }
    }
}

impl DynamicsChange {
    /// Applies the change to `spec`.
    pub fn apply(&self, spec: &mut SceneSpec) {
        (self.apply)(spec)
    }

    /// The versions that apply this change, with their scene, oldest first.
    pub fn kept_in(&self) -> Vec<(SceneKind, Dynamics)> {
        SceneKind::ALL
            .into_iter()
            .flat_map(|scene| Dynamics::ALL.into_iter().map(move |d| (scene, d)))
            .filter(|(scene, d)| {
                d.changes(*scene)
                    .is_some_and(|cs| cs.iter().any(|c| c.name == self.name))
            })
            .collect()
    }

    /// The verdict in words, e.g. `kept in cloth v1, v2` or `rejected: …`.
    pub fn verdict_text(&self) -> String {
        match self.verdict {
            Verdict::Kept => {
                let kept = self.kept_in();
                let per_scene: Vec<String> = SceneKind::ALL
                    .into_iter()
                    .filter_map(|scene| {
                        let versions: Vec<String> = kept
                            .iter()
                            .filter(|(s, _)| *s == scene)
                            .map(|(_, d)| d.to_string())
                            .collect();
                        (!versions.is_empty())
                            .then(|| format!("{} {}", scene.name(), versions.join(", ")))
                    })
                    .collect();
                if per_scene.is_empty() {
                    "kept, but in no version".to_string()
                } else {
                    format!("kept in {}", per_scene.join("; "))
                }
            }
            Verdict::Rejected { reason, evidence } => {
                format!("rejected: {reason} ({})", evidence.text())
            }
            Verdict::Undecided { reason, evidence } => {
                format!("undecided: {reason} ({})", evidence.text())
            }
        }
    }
}

/// Every candidate change, in the order they are reported.
pub const CHANGES: [DynamicsChange; 39] = [
    TOLERANCE_1E_6,
    ITERATIONS_25,
    ITERATIONS_20,
    ITERATIONS_15,
    TIMESTEP_4MS,
    TIMESTEP_5MS,
    TIMESTEP_8MS,
    GRASP_0_02S,
    SETTLE_CHECK_EVERY_STEP,
    SETTLE_2CM_S,
    SETTLE_CAP_0_2S,
    SETTLE_CAP_0_3S,
    SETTLE_CAP_0_4S,
    SETTLE_MEAN_SPEED,
    SETTLE_MEAN_2MM_S,
    SETTLE_3RD_FASTEST,
    SETTLE_5TH_FASTEST,
    SETTLE_9TH_FASTEST,
    SETTLE_8MS,
    SETTLE_9MS,
    SETTLE_10MS,
    VERTEX_DAMPING_0_005,
    VERTEX_DAMPING_0_02,
    EULER,
    ELLIPTIC,
    CONDIM_1,
    EDGE_VERT,
    DISCRETE,
    MEMBRANE_100,
    MEMBRANE_300,
    MEMBRANE_1000,
    MEMBRANE_6000,
    CCD_TOLERANCE_1E_4,
    CCD_TOLERANCE_1E_3,
    SELFCOLLIDE_BVH,
    SELFCOLLIDE_SAP,
    SELFCOLLIDE_NARROW,
    RISE_WHILE_CARRYING,
    RESET_SETTLE_LAST,
];

/// The change `tolerance-1e-6`.
pub const TOLERANCE_1E_6: DynamicsChange = DynamicsChange {
    name: "tolerance-1e-6",
    description: "CG tolerance 1e-6 instead of 1e-8 (as MuJoCo's own cloth models)",
    verdict: Verdict::Kept,
    apply: |s| s.solver.tolerance = 1e-6,
};

/// The change `iterations-25`.
pub const ITERATIONS_25: DynamicsChange = DynamicsChange {
    name: "iterations-25",
    description: "at most 25 CG iterations per step instead of 30",
    verdict: Verdict::Kept,
    apply: |s| s.solver.iterations = 25,
};

/// The change `iterations-20`.
pub const ITERATIONS_20: DynamicsChange = DynamicsChange {
    name: "iterations-20",
    description: "at most 20 CG iterations per step instead of 30",
    verdict: Verdict::Rejected {
        reason: "on v2 one layer through another after 2 of 4,000 random pulls; with 5 ms steps after 35 of 4,000",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-20-v3/stability-v2-it20.jsonl"),
    },
    apply: |s| s.solver.iterations = 20,
};

/// The change `iterations-15`.
pub const ITERATIONS_15: DynamicsChange = DynamicsChange {
    name: "iterations-15",
    description: "at most 15 CG iterations per step instead of 30",
    verdict: Verdict::Undecided {
        reason: "on v1 mask IoU to v0 0.912 (worst state 0.442), 2.38x v0; never through the stability run",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-16-v1-cloth/dynamics-100.json"),
    },
    apply: |s| s.solver.iterations = 15,
};

/// The change `timestep-4ms`.
pub const TIMESTEP_4MS: DynamicsChange = DynamicsChange {
    name: "timestep-4ms",
    description: "timestep 4 ms instead of 2 ms (solref time constants stay >= 2 x timestep); the settle rule keeps its durations in seconds",
    verdict: Verdict::Kept,
    apply: |s| set_timestep(s, 0.004),
};

/// The change `timestep-5ms`.
pub const TIMESTEP_5MS: DynamicsChange = DynamicsChange {
    name: "timestep-5ms",
    description: "timestep 5 ms (the grasp's 0.01 s time constant is then exactly 2 x timestep); the settle rule keeps its durations in seconds",
    verdict: Verdict::Kept,
    apply: |s| set_timestep(s, 0.005),
};

/// The change `timestep-8ms`.
pub const TIMESTEP_8MS: DynamicsChange = DynamicsChange {
    name: "timestep-8ms",
    description: "timestep 8 ms (the edges' and contacts' 0.02 s time constants allow up to 10 ms; the grasp's needs grasp-0.02s); the settle rule keeps its durations in seconds",
    verdict: Verdict::Rejected {
        reason: "needs grasp-0.02s, and with it the two-pull fold as v0 on 0 of 8 seeds, mask IoU to v0 0.790",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-20-v3/dynamics-v3-candidates.txt"),
    },
    apply: |s| set_timestep(s, 0.008),
};

/// The change `grasp-0.02s`.
pub const GRASP_0_02S: DynamicsChange = DynamicsChange {
    name: "grasp-0.02s",
    description: "the grasp's connect constraint with a 0.02 s time constant instead of 0.01 s (as the edges and contacts), so it allows steps up to 10 ms",
    verdict: Verdict::Rejected {
        reason: "on v2 the two-pull fold as v0 on 0 of 8 seeds, mask IoU to v0 0.784: the held vertex lags the gripper",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-20-v3/dynamics-v3-candidates.txt"),
    },
    apply: |s| s.pull.grasp_timeconst = 0.02,
};

/// The change `settle-check-every-step`.
pub const SETTLE_CHECK_EVERY_STEP: DynamicsChange = DynamicsChange {
    name: "settle-check-every-step",
    description: "the settle rule checks the speed after every step instead of every 10",
    verdict: Verdict::Rejected {
        reason: "saves one step in 174 on v3 and costs the check: 3.20x v0 against v3's 3.23x",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-21-v3/dynamics-100-v3-settle.txt"),
    },
    apply: |s| s.pull.settle_check_every = 1,
};

/// The change `settle-2cm/s`.
pub const SETTLE_2CM_S: DynamicsChange = DynamicsChange {
    name: "settle-2cm/s",
    description: "the settle rule stops below 2 cm/s instead of 1 cm/s",
    verdict: Verdict::Rejected {
        reason: "on v3 stops 6 % sooner and folds as v0 on 3 of 8 seeds",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-21-v3/dynamics-100-v3-settle.txt"),
    },
    apply: |s| s.pull.settle_speed = 0.02,
};

/// The change `settle-cap-0.2s`.
pub const SETTLE_CAP_0_2S: DynamicsChange = DynamicsChange {
    name: "settle-cap-0.2s",
    description: "the settle rule stops after at most 0.2 s instead of 0.6 s",
    verdict: Verdict::Rejected {
        reason: "the two-pull fold as v0 on 5 of 8 seeds at 2 ms, 4 of 8 with 4 ms",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-16-v1-cloth/folds.json"),
    },
    apply: |s| settle_cap(s, 0.2),
};

/// The change `settle-cap-0.3s`.
pub const SETTLE_CAP_0_3S: DynamicsChange = DynamicsChange {
    name: "settle-cap-0.3s",
    description: "the settle rule stops after at most 0.3 s instead of 0.6 s",
    verdict: Verdict::Rejected {
        reason: "the two-pull fold as v0 on 7 of 8 seeds at 2 ms, 6 of 8 with tolerance 1e-6 + 4 ms",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-16-v1-cloth/folds.json"),
    },
    apply: |s| settle_cap(s, 0.3),
};

/// The change `settle-cap-0.4s`.
pub const SETTLE_CAP_0_4S: DynamicsChange = DynamicsChange {
    name: "settle-cap-0.4s",
    description: "the settle rule stops after at most 0.4 s instead of 0.6 s",
    verdict: Verdict::Rejected {
        reason: "the two-pull fold as v0 on 7 of 8 seeds with tolerance 1e-6 + 4 ms (8 of 8 at 2 ms)",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-16-v1-cloth/folds.json"),
    },
    apply: |s| settle_cap(s, 0.4),
};

/// The change `settle-mean-speed`.
pub const SETTLE_MEAN_SPEED: DynamicsChange = DynamicsChange {
    name: "settle-mean-speed",
    description: "the settle rule stops when the vertices' mean speed is below 1 cm/s instead of the fastest vertex's",
    verdict: Verdict::Rejected {
        reason: "the two-pull fold as v0 on 4 of 8 seeds, 3 of 8 with tolerance 1e-6 + 4 ms",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-16-v1-cloth/folds.json"),
    },
    apply: |s| s.pull.settle_measure = SettleMeasure::MeanVertex,
};

/// The change `settle-mean-2mm/s`.
pub const SETTLE_MEAN_2MM_S: DynamicsChange = DynamicsChange {
    name: "settle-mean-2mm/s",
    description: "the settle rule stops when the vertices' mean speed is below 2 mm/s",
    verdict: Verdict::Rejected {
        reason: "the two-pull fold as v0 on 4 of 8 seeds with tolerance 1e-6 + 4 ms",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-16-v1-cloth/folds.json"),
    },
    apply: |s| {
        s.pull.settle_measure = SettleMeasure::MeanVertex;
        s.pull.settle_speed = 0.002;
    },
};

/// The change `settle-3rd-fastest`.
pub const SETTLE_3RD_FASTEST: DynamicsChange = DynamicsChange {
    name: "settle-3rd-fastest",
    description: "the settle rule stops when fewer than 3 vertices move faster than 1 cm/s (the 3rd-fastest vertex's speed) instead of none",
    verdict: Verdict::Rejected {
        reason: "on v1 saves 2 % of the steps and folds as v0 on 7 of 8 seeds",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-18-settle-nth/dynamics-nth.json"),
    },
    apply: |s| s.pull.settle_measure = SettleMeasure::NthFastest(3),
};

/// The change `settle-5th-fastest`.
pub const SETTLE_5TH_FASTEST: DynamicsChange = DynamicsChange {
    name: "settle-5th-fastest",
    description: "the settle rule stops when fewer than 5 vertices move faster than 1 cm/s",
    verdict: Verdict::Rejected {
        reason: "on v1 saves 6 % of the steps and folds as v0 on 3 of 8 seeds",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-18-settle-nth/dynamics-nth.json"),
    },
    apply: |s| s.pull.settle_measure = SettleMeasure::NthFastest(5),
};

/// The change `settle-9th-fastest`.
pub const SETTLE_9TH_FASTEST: DynamicsChange = DynamicsChange {
    name: "settle-9th-fastest",
    description: "the settle rule stops when fewer than 9 vertices move faster than 1 cm/s",
    verdict: Verdict::Rejected {
        reason: "on v1 saves 9 % of the steps and folds as v0 on 3 of 8 seeds",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-18-settle-nth/dynamics-nth.json"),
    },
    apply: |s| s.pull.settle_measure = SettleMeasure::NthFastest(9),
};

/// The change `settle-8ms`.
pub const SETTLE_8MS: DynamicsChange = DynamicsChange {
    name: "settle-8ms",
    description: "the settle phase steps 8 ms at a time (nothing is grasped then, and the edges' and contacts' 0.02 s time constants allow up to 10 ms); its durations kept in seconds",
    verdict: Verdict::Kept,
    apply: |s| s.pull.settle_timestep = Some(0.008),
};

/// The change `settle-9ms`.
pub const SETTLE_9MS: DynamicsChange = DynamicsChange {
    name: "settle-9ms",
    description: "the settle phase steps 9 ms at a time",
    verdict: Verdict::Rejected {
        reason: "on v3 one layer through another after 1 of 4,000 random pulls (v3: none in 10,000)",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-21-v3/stability-v3-settle9-4000.txt"),
    },
    apply: |s| s.pull.settle_timestep = Some(0.009),
};

/// The change `settle-10ms`.
pub const SETTLE_10MS: DynamicsChange = DynamicsChange {
    name: "settle-10ms",
    description: "the settle phase steps 10 ms at a time",
    verdict: Verdict::Rejected {
        reason: "on v1 the two-pull fold as v0 on 3 of 8 seeds",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-20-settle-8ms/dynamics-settle-dt.txt"),
    },
    apply: |s| s.pull.settle_timestep = Some(0.010),
};

/// The change `vertex-damping-0.005`.
pub const VERTEX_DAMPING_0_005: DynamicsChange = DynamicsChange {
    name: "vertex-damping-0.005",
    description: "damping 0.005 N·s/m on every vertex (like air drag; time constant about 0.6 s for the cloth's 3 g vertices), so a pull's aftermath dies out sooner",
    verdict: Verdict::Rejected {
        reason: "does not bring the cloth to rest (mean drift after a pull 15.3 mm, v0 13.8); mask IoU to v0 0.920",
        evidence: Evidence::DocsOnly,
    },
    apply: |s| s.vertex_damping = 0.005,
};

/// The change `vertex-damping-0.02`.
pub const VERTEX_DAMPING_0_02: DynamicsChange = DynamicsChange {
    name: "vertex-damping-0.02",
    description: "damping 0.02 N·s/m on every vertex (time constant about 0.15 s for the cloth's vertices)",
    verdict: Verdict::Rejected {
        reason: "does not bring the cloth to rest (mean drift after a pull 16.6 mm, v0 13.8); mask IoU to v0 0.848, under the 0.9 gate",
        evidence: Evidence::DocsOnly,
    },
    apply: |s| s.vertex_damping = 0.02,
};

/// The change `euler`.
pub const EULER: DynamicsChange = DynamicsChange {
    name: "euler",
    description: "integrator Euler instead of implicitfast (no per-step factorisation for the edge damping)",
    verdict: Verdict::Rejected {
        reason: "1.03x v0 and leaves the cloth moving more: largest drift after a pull 103.6 mm, v0 64.8",
        evidence: Evidence::DocsOnly,
    },
    apply: |s| s.solver.integrator = Integrator::Euler,
};

/// The change `elliptic`.
pub const ELLIPTIC: DynamicsChange = DynamicsChange {
    name: "elliptic",
    description: "elliptic friction cones (3 rows per contact instead of 4)",
    verdict: Verdict::Rejected {
        reason: "mask IoU to v0 0.813, under the 0.9 gate",
        evidence: Evidence::DocsOnly,
    },
    apply: |s| s.solver.cone = Cone::Elliptic,
};

/// The change `condim-1`.
pub const CONDIM_1: DynamicsChange = DynamicsChange {
    name: "condim-1",
    description: "flex contact condim 1: frictionless contacts, one row each (also against the table)",
    verdict: Verdict::Rejected {
        reason: "mask IoU to v0 0.836, under the 0.9 gate",
        evidence: Evidence::DocsOnly,
    },
    apply: |s| s.solver.contact_condim = 1,
};

/// The change `edge-vert`.
pub const EDGE_VERT: DynamicsChange = DynamicsChange {
    name: "edge-vert",
    description: "edge equality=\"vert\" instead of one row per edge",
    verdict: Verdict::Rejected {
        reason: "diverged on the first state",
        evidence: Evidence::DocsOnly,
    },
    apply: |s| s.solver.edge_equality = EdgeEquality::Vert,
};

/// The change `discrete`.
pub const DISCRETE: DynamicsChange = DynamicsChange {
    name: "discrete",
    description: "integrator discrete (MuJoCo 3.13+, experimental) instead of implicitfast, without the edge damping it refuses; the edge rows stay",
    verdict: Verdict::Rejected {
        reason: "1.03x v1 and mask IoU to v0 0.896, under the 0.9 gate",
        evidence: Evidence::RunFile(
            "docs/perf-runs/2026-12-20-settle-8ms/dynamics-v2-candidates.txt",
        ),
    },
    apply: |s| {
        s.solver.integrator = Integrator::Discrete;
        s.edge_damping = 0.0;
    },
};

/// The change `membrane-100`.
pub const MEMBRANE_100: DynamicsChange = DynamicsChange {
    name: "membrane-100",
    description: "no edge rows: each triangle a stretch membrane (elastic2d=\"stretch\") of Young modulus x thickness 100 N/m, a force outside the constraint solver, integrated implicitly by the discrete integrator (which refuses edge damping: the membrane's own damping replaces it)",
    verdict: Verdict::Rejected {
        reason: "slower than v1 (1.73x v0, v1 2.00x); mask IoU to v0 0.674, folds as v0 on 0 of 8 seeds",
        evidence: Evidence::RunFile(
            "docs/perf-runs/2026-12-20-settle-8ms/dynamics-v2-candidates.txt",
        ),
    },
    apply: |s| membrane(s, 100),
};

/// The change `membrane-300`.
pub const MEMBRANE_300: DynamicsChange = DynamicsChange {
    name: "membrane-300",
    description: "the same membrane at 300 N/m",
    verdict: Verdict::Rejected {
        reason: "slower than v1 (1.66x v0, v1 2.00x); mask IoU to v0 0.772, under the 0.9 gate",
        evidence: Evidence::RunFile(
            "docs/perf-runs/2026-12-20-settle-8ms/dynamics-v2-candidates.txt",
        ),
    },
    apply: |s| membrane(s, 300),
};

/// The change `membrane-1000`.
pub const MEMBRANE_1000: DynamicsChange = DynamicsChange {
    name: "membrane-1000",
    description: "the same membrane at 1,000 N/m",
    verdict: Verdict::Rejected {
        reason: "slower than v1 (1.62x v0, v1 2.00x); mask IoU to v0 0.751, folds as v0 on 2 of 8 seeds",
        evidence: Evidence::RunFile(
            "docs/perf-runs/2026-12-20-settle-8ms/dynamics-v2-candidates.txt",
        ),
    },
    apply: |s| membrane(s, 1000),
};

/// The change `membrane-6000`.
pub const MEMBRANE_6000: DynamicsChange = DynamicsChange {
    name: "membrane-6000",
    description: "the same membrane at 6,000 N/m (as MuJoCo's own bag model: Young 3e6 Pa, 2 mm thick)",
    verdict: Verdict::Rejected {
        reason: "slower than v1 (1.79x v0, v1 2.00x); mask IoU to v0 0.660, folds as v0 on 1 of 8 seeds",
        evidence: Evidence::RunFile(
            "docs/perf-runs/2026-12-20-settle-8ms/dynamics-v2-candidates.txt",
        ),
    },
    apply: |s| membrane(s, 6000),
};

/// The change `ccd-tolerance-1e-4`.
pub const CCD_TOLERANCE_1E_4: DynamicsChange = DynamicsChange {
    name: "ccd-tolerance-1e-4",
    description: "the convex collision search that finds the flex's element contacts stops at 0.1 mm (ccd_tolerance 1e-4) instead of MuJoCo's 1e-6",
    verdict: Verdict::Rejected {
        reason: "1.09x v4, but one layer through another after 40 of 10,000 random pulls (v4: none)",
        evidence: Evidence::RunFile(
            "docs/perf-runs/2026-12-21-selfcollide/stability-v4-ccd4-10000.txt",
        ),
    },
    apply: |s| s.solver.ccd_tolerance = 1e-4,
};

/// The change `ccd-tolerance-1e-3`.
pub const CCD_TOLERANCE_1E_3: DynamicsChange = DynamicsChange {
    name: "ccd-tolerance-1e-3",
    description: "the same search stopping at 1 mm (ccd_tolerance 1e-3)",
    verdict: Verdict::Undecided {
        reason: "1.03x v4, mask IoU to v0 0.911 (worst state 0.482); never through the stability run",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-21-selfcollide/dynamics-100-ccd.txt"),
    },
    apply: |s| s.solver.ccd_tolerance = 1e-3,
};

/// The change `selfcollide-bvh`.
pub const SELFCOLLIDE_BVH: DynamicsChange = DynamicsChange {
    name: "selfcollide-bvh",
    description: "the flex's self-collision pairs from a bounding-volume hierarchy (selfcollide=\"bvh\") instead of MuJoCo's automatic choice: the same contacts, found another way",
    verdict: Verdict::Rejected {
        reason: "0.89x v4: slower than the automatic choice",
        evidence: Evidence::RunFile(
            "docs/perf-runs/2026-12-21-selfcollide/dynamics-100-selfcollide.txt",
        ),
    },
    apply: |s| s.solver.self_collision = SelfCollision::Bvh,
};

/// The change `selfcollide-sap`.
pub const SELFCOLLIDE_SAP: DynamicsChange = DynamicsChange {
    name: "selfcollide-sap",
    description: "the flex's self-collision pairs by sweep-and-prune (selfcollide=\"sap\") instead of MuJoCo's automatic choice",
    verdict: Verdict::Rejected {
        reason: "what the automatic choice already is for this cloth: 1.01x v4, the same outcomes",
        evidence: Evidence::RunFile(
            "docs/perf-runs/2026-12-21-selfcollide/dynamics-100-selfcollide.txt",
        ),
    },
    apply: |s| s.solver.self_collision = SelfCollision::Sap,
};

/// The change `selfcollide-narrow`.
pub const SELFCOLLIDE_NARROW: DynamicsChange = DynamicsChange {
    name: "selfcollide-narrow",
    description: "no midphase for the flex's self-collisions (selfcollide=\"narrow\"): every pair of elements without a shared vertex goes to the narrowphase",
    verdict: Verdict::Rejected {
        reason: "0.88x v4: slower than the automatic choice",
        evidence: Evidence::RunFile(
            "docs/perf-runs/2026-12-21-selfcollide/dynamics-100-selfcollide.txt",
        ),
    },
    apply: |s| s.solver.self_collision = SelfCollision::Narrow,
};

/// The change `rise-while-carrying`.
pub const RISE_WHILE_CARRYING: DynamicsChange = DynamicsChange {
    name: "rise-while-carrying",
    description: "the gripper rises while it carries (one straight segment from the grasp to above the midpoint, at the same speed) instead of lifting first",
    verdict: Verdict::Rejected {
        reason: "a different pull: on v1 mask IoU to v0 0.759 (worst state 0.214)",
        evidence: Evidence::RunFile(
            "docs/perf-runs/2026-12-20-settle-8ms/dynamics-v2-candidates.txt",
        ),
    },
    apply: |s| s.pull.path = PullPath::RiseWhileCarrying,
};

/// The change `reset-settle-last`.
pub const RESET_SETTLE_LAST: DynamicsChange = DynamicsChange {
    name: "reset-settle-last",
    description: "the cloth's random start settles only after the last of its two crumpling pulls (the second grasps the cloth as the first released it) instead of after each: a cheaper reset, another start distribution",
    verdict: Verdict::Rejected {
        reason: "1.28x faster v4 resets, under 3 % of any job, for other random starts (a new version)",
        evidence: Evidence::RunFile("docs/perf-runs/2026-12-21-reset/resets-100.txt"),
    },
    apply: |s| s.reset_settle = ResetSettle::LastPull,
};

/// Replaces the edge rows with a membrane of `stiffness` N/m under the `discrete` integrator.
fn membrane(s: &mut SceneSpec, stiffness: u32) {
    s.solver.edge_equality = EdgeEquality::Membrane { stiffness };
    s.solver.integrator = Integrator::Discrete;
    s.edge_damping = 0.0;
}

/// Sets the scene's timestep to `dt` and rescales the settle rule's step counts so that its
/// durations stay the same in seconds.
fn set_timestep(s: &mut SceneSpec, dt: f64) {
    let (from, p) = (s.timestep, &mut s.pull);
    p.settle_min_steps = steps_lasting(p.settle_min_steps, from, dt);
    p.settle_max_steps = steps_lasting(p.settle_max_steps, from, dt);
    p.settle_check_every = steps_lasting(p.settle_check_every, from, dt);
    s.timestep = dt;
}

/// Caps the settle rule at `seconds` (at least its minimum).
fn settle_cap(s: &mut SceneSpec, seconds: f64) {
    s.pull.settle_max_steps =
        ((seconds / s.timestep).round() as usize).max(s.pull.settle_min_steps);
}

/// The change called `name`.
pub fn change(name: &str) -> Option<&'static DynamicsChange> {
    CHANGES.iter().find(|c| c.name == name)
}

/// The names of every change, for help texts and errors.
pub fn change_names() -> Vec<&'static str> {
    CHANGES.iter().map(|c| c.name).collect()
}

/// Parses a combination `a+b+c` of change names; an unknown name is an error naming the
/// allowed ones.
pub fn parse_combination(text: &str) -> Result<Vec<&'static DynamicsChange>, String> {
    text.split('+')
        .map(|name| {
            change(name.trim()).ok_or_else(|| {
                format!(
                    "unknown dynamics change '{}'; the changes are {} (join several with '+')",
                    name.trim(),
                    change_names().join(", ")
                )
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenes::SceneKind;

    #[test]
    fn every_refused_change_names_a_kept_run_file_that_measured_it() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .parent()
            .unwrap();
        let mut docs_only = Vec::new();
        for c in &CHANGES {
            let evidence = match c.verdict {
                Verdict::Kept => continue,
                Verdict::Rejected { evidence, .. } | Verdict::Undecided { evidence, .. } => {
                    evidence
                }
            };
            match evidence {
                Evidence::RunFile(path) => {
                    let text = std::fs::read_to_string(root.join(path))
                        .unwrap_or_else(|e| panic!("{}: run file {path}: {e}", c.name));
                    assert!(text.contains(c.name), "{}: {path} does not name it", c.name);
                }
                Evidence::DocsOnly => docs_only.push(c.name),
            }
        }
        // the first candidates, measured before run files were kept; no new one may join them
        assert_eq!(
            docs_only,
            [
                "vertex-damping-0.005",
                "vertex-damping-0.02",
                "euler",
                "elliptic",
                "condim-1",
                "edge-vert"
            ]
        );
    }

    #[test]
    fn every_change_changes_the_model_and_the_scene_still_compiles() {
        let base = SceneKind::Cloth.spec();
        for c in &CHANGES {
            let mut s = base.clone();
            c.apply(&mut s);
            assert_ne!(s, base, "{} changes nothing", c.name);
            crate::physics::Physics::new(s).unwrap_or_else(|e| panic!("{}: {e}", c.name));
        }
    }

    #[test]
    fn the_collision_options_reach_the_model() {
        let base = SceneKind::Cloth.spec();
        let ccd = |change: Option<DynamicsChange>| {
            let mut s = base.clone();
            if let Some(c) = change {
                c.apply(&mut s);
            }
            crate::physics::Physics::new(s).unwrap().ccd_tolerance()
        };
        assert_eq!(ccd(None), 1e-6, "v0 keeps MuJoCo's default");
        assert_eq!(ccd(Some(CCD_TOLERANCE_1E_4)), 1e-4);
        assert_eq!(ccd(Some(CCD_TOLERANCE_1E_3)), 1e-3);
        let selfcollide = |change: Option<DynamicsChange>| {
            let mut s = base.clone();
            if let Some(c) = change {
                c.apply(&mut s);
            }
            let mjcf = s.to_mjcf();
            let line = mjcf
                .lines()
                .find(|l| l.contains("<contact selfcollide="))
                .unwrap();
            line.split('"').nth(1).unwrap().to_string()
        };
        assert_eq!(selfcollide(None), "auto");
        assert_eq!(selfcollide(Some(SELFCOLLIDE_BVH)), "bvh");
        assert_eq!(selfcollide(Some(SELFCOLLIDE_SAP)), "sap");
        assert_eq!(selfcollide(Some(SELFCOLLIDE_NARROW)), "narrow");
    }

    #[test]
    fn the_grasp_time_constant_reaches_the_model() {
        let grasp = |spec: &SceneSpec| {
            spec.to_mjcf()
                .lines()
                .filter(|l| l.contains("<connect name=\"grasp_"))
                .map(|l| l.contains("solref=\"0.02 1\""))
                .collect::<Vec<_>>()
        };
        let base = SceneKind::Cloth.spec();
        let mut soft = base.clone();
        GRASP_0_02S.apply(&mut soft);
        assert_eq!(grasp(&base).len(), base.n_vertices());
        assert!(
            grasp(&base).iter().all(|&s| !s),
            "v0 keeps the 0.01 s grasp"
        );
        assert!(grasp(&soft).iter().all(|&s| s), "every grasp at 0.02 s");
    }

    #[test]
    fn vertex_damping_reaches_the_model_and_slows_a_falling_cloth() {
        let fall = |spec: crate::scenes::SceneSpec| {
            let mut p = crate::physics::Physics::new(spec).unwrap();
            p.displace_vertex(40, [0.0, 0.0, 0.05]);
            p.step(20);
            p.max_vertex_speed()
        };
        let mut damped = SceneKind::Cloth.spec();
        VERTEX_DAMPING_0_02.apply(&mut damped);
        let (free, slowed) = (fall(SceneKind::Cloth.spec()), fall(damped));
        assert!(slowed < free, "damped {slowed} m/s, free {free} m/s");
    }

    #[test]
    fn the_nth_fastest_vertex_orders_the_speeds_of_a_moving_cloth() {
        let mut p = crate::physics::Physics::new(SceneKind::Cloth.spec()).unwrap();
        p.displace_vertex(40, [0.0, 0.0, 0.05]);
        p.step(20);
        let speeds: Vec<f64> = (1..=81).map(|n| p.nth_fastest_vertex_speed(n)).collect();
        assert_eq!(speeds[0], p.max_vertex_speed());
        assert!(speeds[0] > 0.0 && speeds[0] > speeds[80], "{speeds:?}");
        assert!(speeds.windows(2).all(|w| w[0] >= w[1]), "{speeds:?}");
        assert_eq!(p.nth_fastest_vertex_speed(82), 0.0);
    }

    #[test]
    fn a_membrane_pulls_a_stretched_cloth_back_without_edge_rows() {
        // vertex 0's edge to vertex 1 stretched by a centimetre, in the plane of the cloth
        let edge_after = |change: DynamicsChange| {
            let mut spec = SceneKind::Cloth.spec();
            change.apply(&mut spec);
            let mut p = crate::physics::Physics::new(spec).unwrap();
            p.displace_vertex(0, [-0.01, 0.0, 0.0]);
            p.step(100);
            let v = p.vertices();
            ((v[0][0] - v[1][0]).powi(2) + (v[0][1] - v[1][1]).powi(2)).sqrt()
        };
        let rest = crate::scenes::cloth::SPACING;
        for c in [MEMBRANE_1000, MEMBRANE_6000] {
            let (name, length) = (c.name, edge_after(c));
            assert!(
                (length - rest).abs() < 0.004,
                "{name}: edge {length} m after the stretch, rest {rest} m"
            );
        }
    }

    #[test]
    fn rising_while_carrying_takes_fewer_steps_for_the_same_pull() {
        let steps = |path: PullPath| {
            let mut spec = SceneKind::Cloth.spec();
            spec.pull.path = path;
            spec.pull.settle_max_steps = spec.pull.settle_min_steps;
            let mut p = crate::physics::Physics::new(spec).unwrap();
            let before = p.total_steps();
            crate::primitive::pull_vertex(&mut p, 0, [0.1, 0.1, 0.004], 0.1);
            (p.total_steps() - before, p.vertices()[0])
        };
        let (lift_first, at_a) = steps(PullPath::LiftThenCarry);
        let (rising, at_b) = steps(PullPath::RiseWhileCarrying);
        assert!(
            rising < lift_first,
            "{rising} steps rising, {lift_first} lifting first"
        );
        for at in [at_a, at_b] {
            let off = ((at[0] - 0.1).powi(2) + (at[1] - 0.1).powi(2)).sqrt();
            assert!(
                off < 0.02,
                "the pulled vertex ended {off} m from the place point"
            );
        }
    }

    #[test]
    fn settling_only_after_the_last_reset_pull_makes_the_same_pulls_in_fewer_steps() {
        let reset = |settle_last: bool| {
            let mut spec = SceneKind::Cloth.spec();
            if settle_last {
                RESET_SETTLE_LAST.apply(&mut spec);
            }
            let mut p = crate::physics::Physics::new(spec).unwrap();
            let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(3);
            let before = p.total_steps();
            crate::tasks::initial::randomize(&mut p, &mut rng);
            let draws: u64 = rand::Rng::random(&mut rng);
            (p.total_steps() - before, draws)
        };
        let (every, draws_every) = reset(false);
        let (last, draws_last) = reset(true);
        assert!(
            last < every,
            "{last} steps settling once, {every} settling after each pull"
        );
        assert_eq!(
            draws_every, draws_last,
            "both draw the same pulls from the same stream"
        );
    }

    #[test]
    fn a_longer_settle_step_settles_as_long_in_fewer_steps_and_restores_the_timestep() {
        // a settle that never finds the cloth at rest runs its full 0.6 s: 150 steps of 4 ms,
        // 75 of 8 ms
        let full_settle = |settle_8ms: bool| {
            let mut spec = SceneKind::Cloth.spec();
            TIMESTEP_4MS.apply(&mut spec);
            if settle_8ms {
                SETTLE_8MS.apply(&mut spec);
            }
            spec.pull.settle_speed = 0.0;
            let mut p = crate::physics::Physics::new(spec.clone()).unwrap();
            p.displace_vertex(40, [0.0, 0.0, 0.05]);
            let before = p.total_steps();
            crate::primitive::settle(&mut p, &spec.pull);
            (p.total_steps() - before, p)
        };
        assert_eq!(full_settle(false).0, 150);
        let (steps, p) = full_settle(true);
        assert_eq!(steps, 75);
        assert_eq!(
            p.model_timestep(),
            0.004,
            "the scene's timestep after the settle"
        );
    }

    #[test]
    fn timestep_change_keeps_the_settle_durations() {
        let mut s = SceneKind::Cloth.spec();
        TIMESTEP_4MS.apply(&mut s);
        assert_eq!(s.timestep, 0.004);
        assert_eq!(
            (
                s.pull.settle_min_steps,
                s.pull.settle_max_steps,
                s.pull.settle_check_every
            ),
            (10, 150, 5)
        );
    }

    #[test]
    fn an_unknown_change_names_the_allowed_ones() {
        let e = parse_combination("tolerance-1e-6+faster").unwrap_err();
        assert!(e.contains("'faster'") && e.contains("edge-vert"), "{e}");
        assert_eq!(parse_combination("euler+elliptic").unwrap().len(), 2);
    }

    #[test]
    fn every_change_a_version_applies_is_kept_and_every_kept_change_is_in_a_version() {
        for scene in SceneKind::ALL {
            for d in Dynamics::of_scene(scene) {
                for c in d.changes(scene).unwrap() {
                    assert_eq!(
                        c.verdict,
                        Verdict::Kept,
                        "{d} {scene:?} applies {}: {}",
                        c.name,
                        c.verdict_text()
                    );
                    let listed = change(c.name)
                        .unwrap_or_else(|| panic!("{d} applies {}, not in CHANGES", c.name));
                    assert_eq!(listed.description, c.description, "{}", c.name);
                    assert!(c.kept_in().contains(&(scene, d)), "{}", c.name);
                }
            }
        }
        for c in &CHANGES {
            let in_a_version = !c.kept_in().is_empty();
            assert_eq!(
                c.verdict == Verdict::Kept,
                in_a_version,
                "{}: {} (applied by {:?})",
                c.name,
                c.verdict_text(),
                c.kept_in()
            );
            if let Verdict::Rejected { reason: why, .. } | Verdict::Undecided { reason: why, .. } =
                c.verdict
            {
                assert!(!why.trim().is_empty(), "{} says why", c.name);
            }
        }
        assert_eq!(
            TOLERANCE_1E_6.verdict_text(),
            "kept in cloth v1, v2, v3, v4, v5"
        );
        assert_eq!(TIMESTEP_4MS.verdict_text(), "kept in cloth v1, v2");
        assert!(
            ITERATIONS_20.verdict_text().starts_with("rejected: ")
                && ITERATIONS_20.verdict_text().contains("35 of 4,000"),
            "{}",
            ITERATIONS_20.verdict_text()
        );
    }

    #[test]
    fn every_command_line_name_round_trips() {
        let names = change_names();
        for (i, c) in CHANGES.iter().enumerate() {
            assert!(
                !c.name.is_empty() && !c.name.contains(['+', ',', ' ']) && c.name.trim() == c.name,
                "'{}' cannot be written in --variants",
                c.name
            );
            assert_eq!(
                names.iter().position(|n| *n == c.name),
                Some(i),
                "{} named once",
                c.name
            );
            assert_eq!(change(c.name).map(|f| f.description), Some(c.description));
            let parsed = parse_combination(c.name).unwrap();
            assert_eq!(parsed.len(), 1);
            assert_eq!(parsed[0].name, c.name);
        }
        let all: Vec<_> = parse_combination(&names.join("+"))
            .unwrap()
            .iter()
            .map(|c| c.name)
            .collect();
        assert_eq!(all, names);
        // a version's names, as the command line takes them, give back its changes (and a
        // version is its MuJoCo line and its changes: the rope's v5 changes nothing but the line)
        for scene in SceneKind::ALL {
            for d in Dynamics::of_scene(scene).into_iter().skip(1) {
                let text = d.change_names(scene).unwrap().join("+");
                let mut by_name = scene.spec();
                if !text.is_empty() {
                    for c in parse_combination(&text).unwrap() {
                        c.apply(&mut by_name);
                    }
                }
                by_name.mujoco = d.mujoco();
                assert_eq!(by_name, d.scene(scene), "{d} {scene:?}: {text}");
            }
        }
    }
}
