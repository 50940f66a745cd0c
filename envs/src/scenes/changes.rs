//! Candidate changes to a scene's dynamics that aim to make it cheaper to simulate without
//! changing what it does: the one list that `drape perf dynamics` measures (speed, and
//! agreement with the unchanged scene from the same states and actions) and from which a new
//! env version takes the changes it keeps.

use super::{
    Cone, EdgeEquality, Integrator, PullPath, ResetSettle, SceneSpec, SelfCollision, SettleMeasure,
    steps_lasting,
};

/// One change to a [`SceneSpec`]'s dynamics.
#[derive(Debug, Clone, Copy)]
pub struct DynamicsChange {
    /// Its name on the command line, e.g. `tolerance-1e-6`.
    pub name: &'static str,
    /// What it changes, in a sentence.
    pub description: &'static str,
    apply: fn(&mut SceneSpec),
}

impl DynamicsChange {
    /// Applies the change to `spec`.
    pub fn apply(&self, spec: &mut SceneSpec) {
        (self.apply)(spec)
    }
}

/// Every candidate change, in the order they are reported.
pub const CHANGES: [DynamicsChange; 39] = [
    DynamicsChange {
        name: "tolerance-1e-6",
        description: "CG tolerance 1e-6 instead of 1e-8 (as MuJoCo's own cloth models)",
        apply: |s| s.solver.tolerance = 1e-6,
    },
    DynamicsChange {
        name: "iterations-25",
        description: "at most 25 CG iterations per step instead of 30",
        apply: |s| s.solver.iterations = 25,
    },
    DynamicsChange {
        name: "iterations-20",
        description: "at most 20 CG iterations per step instead of 30",
        apply: |s| s.solver.iterations = 20,
    },
    DynamicsChange {
        name: "iterations-15",
        description: "at most 15 CG iterations per step instead of 30",
        apply: |s| s.solver.iterations = 15,
    },
    DynamicsChange {
        name: "timestep-4ms",
        description: "timestep 4 ms instead of 2 ms (solref time constants stay >= 2 x timestep); the settle rule keeps its durations in seconds",
        apply: |s| set_timestep(s, 0.004),
    },
    DynamicsChange {
        name: "timestep-5ms",
        description: "timestep 5 ms (the grasp's 0.01 s time constant is then exactly 2 x timestep); the settle rule keeps its durations in seconds",
        apply: |s| set_timestep(s, 0.005),
    },
    DynamicsChange {
        name: "timestep-8ms",
        description: "timestep 8 ms (the edges' and contacts' 0.02 s time constants allow up to 10 ms; the grasp's needs grasp-0.02s); the settle rule keeps its durations in seconds",
        apply: |s| set_timestep(s, 0.008),
    },
    DynamicsChange {
        name: "grasp-0.02s",
        description: "the grasp's connect constraint with a 0.02 s time constant instead of 0.01 s (as the edges and contacts), so it allows steps up to 10 ms",
        apply: |s| s.pull.grasp_timeconst = 0.02,
    },
    DynamicsChange {
        name: "settle-check-every-step",
        description: "the settle rule checks the speed after every step instead of every 10",
        apply: |s| s.pull.settle_check_every = 1,
    },
    DynamicsChange {
        name: "settle-2cm/s",
        description: "the settle rule stops below 2 cm/s instead of 1 cm/s",
        apply: |s| s.pull.settle_speed = 0.02,
    },
    DynamicsChange {
        name: "settle-cap-0.2s",
        description: "the settle rule stops after at most 0.2 s instead of 0.6 s",
        apply: |s| settle_cap(s, 0.2),
    },
    DynamicsChange {
        name: "settle-cap-0.3s",
        description: "the settle rule stops after at most 0.3 s instead of 0.6 s",
        apply: |s| settle_cap(s, 0.3),
    },
    DynamicsChange {
        name: "settle-cap-0.4s",
        description: "the settle rule stops after at most 0.4 s instead of 0.6 s",
        apply: |s| settle_cap(s, 0.4),
    },
    DynamicsChange {
        name: "settle-mean-speed",
        description: "the settle rule stops when the vertices' mean speed is below 1 cm/s instead of the fastest vertex's",
        apply: |s| s.pull.settle_measure = SettleMeasure::MeanVertex,
    },
    DynamicsChange {
        name: "settle-mean-2mm/s",
        description: "the settle rule stops when the vertices' mean speed is below 2 mm/s",
        apply: |s| {
            s.pull.settle_measure = SettleMeasure::MeanVertex;
            s.pull.settle_speed = 0.002;
        },
    },
    DynamicsChange {
        name: "settle-3rd-fastest",
        description: "the settle rule stops when fewer than 3 vertices move faster than 1 cm/s (the 3rd-fastest vertex's speed) instead of none",
        apply: |s| s.pull.settle_measure = SettleMeasure::NthFastest(3),
    },
    DynamicsChange {
        name: "settle-5th-fastest",
        description: "the settle rule stops when fewer than 5 vertices move faster than 1 cm/s",
        apply: |s| s.pull.settle_measure = SettleMeasure::NthFastest(5),
    },
    DynamicsChange {
        name: "settle-9th-fastest",
        description: "the settle rule stops when fewer than 9 vertices move faster than 1 cm/s",
        apply: |s| s.pull.settle_measure = SettleMeasure::NthFastest(9),
    },
    DynamicsChange {
        name: "settle-8ms",
        description: "the settle phase steps 8 ms at a time (nothing is grasped then, and the edges' and contacts' 0.02 s time constants allow up to 10 ms); its durations kept in seconds",
        apply: |s| s.pull.settle_timestep = Some(0.008),
    },
    DynamicsChange {
        name: "settle-9ms",
        description: "the settle phase steps 9 ms at a time",
        apply: |s| s.pull.settle_timestep = Some(0.009),
    },
    DynamicsChange {
        name: "settle-10ms",
        description: "the settle phase steps 10 ms at a time",
        apply: |s| s.pull.settle_timestep = Some(0.010),
    },
    DynamicsChange {
        name: "vertex-damping-0.005",
        description: "damping 0.005 N·s/m on every vertex (like air drag; time constant about 0.6 s for the cloth's 3 g vertices), so a pull's aftermath dies out sooner",
        apply: |s| s.vertex_damping = 0.005,
    },
    DynamicsChange {
        name: "vertex-damping-0.02",
        description: "damping 0.02 N·s/m on every vertex (time constant about 0.15 s for the cloth's vertices)",
        apply: |s| s.vertex_damping = 0.02,
    },
    DynamicsChange {
        name: "euler",
        description: "integrator Euler instead of implicitfast (no per-step factorisation for the edge damping)",
        apply: |s| s.solver.integrator = Integrator::Euler,
    },
    DynamicsChange {
        name: "elliptic",
        description: "elliptic friction cones (3 rows per contact instead of 4)",
        apply: |s| s.solver.cone = Cone::Elliptic,
    },
    DynamicsChange {
        name: "condim-1",
        description: "flex contact condim 1: frictionless contacts, one row each (also against the table)",
        apply: |s| s.solver.contact_condim = 1,
    },
    DynamicsChange {
        name: "edge-vert",
        description: "edge equality=\"vert\" instead of one row per edge",
        apply: |s| s.solver.edge_equality = EdgeEquality::Vert,
    },
    DynamicsChange {
        name: "discrete",
        description: "integrator discrete (MuJoCo 3.13+, experimental) instead of implicitfast, without the edge damping it refuses; the edge rows stay",
        apply: |s| {
            s.solver.integrator = Integrator::Discrete;
            s.edge_damping = 0.0;
        },
    },
    DynamicsChange {
        name: "membrane-100",
        description: "no edge rows: each triangle a stretch membrane (elastic2d=\"stretch\") of Young modulus x thickness 100 N/m, a force outside the constraint solver, integrated implicitly by the discrete integrator (which refuses edge damping: the membrane's own damping replaces it)",
        apply: |s| membrane(s, 100),
    },
    DynamicsChange {
        name: "membrane-300",
        description: "the same membrane at 300 N/m",
        apply: |s| membrane(s, 300),
    },
    DynamicsChange {
        name: "membrane-1000",
        description: "the same membrane at 1,000 N/m",
        apply: |s| membrane(s, 1000),
    },
    DynamicsChange {
        name: "membrane-6000",
        description: "the same membrane at 6,000 N/m (as MuJoCo's own bag model: Young 3e6 Pa, 2 mm thick)",
        apply: |s| membrane(s, 6000),
    },
    DynamicsChange {
        name: "ccd-tolerance-1e-4",
        description: "the convex collision search that finds the flex's element contacts stops at 0.1 mm (ccd_tolerance 1e-4) instead of MuJoCo's 1e-6",
        apply: |s| s.solver.ccd_tolerance = 1e-4,
    },
    DynamicsChange {
        name: "ccd-tolerance-1e-3",
        description: "the same search stopping at 1 mm (ccd_tolerance 1e-3)",
        apply: |s| s.solver.ccd_tolerance = 1e-3,
    },
    DynamicsChange {
        name: "selfcollide-bvh",
        description: "the flex's self-collision pairs from a bounding-volume hierarchy (selfcollide=\"bvh\") instead of MuJoCo's automatic choice: the same contacts, found another way",
        apply: |s| s.solver.self_collision = SelfCollision::Bvh,
    },
    DynamicsChange {
        name: "selfcollide-sap",
        description: "the flex's self-collision pairs by sweep-and-prune (selfcollide=\"sap\") instead of MuJoCo's automatic choice",
        apply: |s| s.solver.self_collision = SelfCollision::Sap,
    },
    DynamicsChange {
        name: "selfcollide-narrow",
        description: "no midphase for the flex's self-collisions (selfcollide=\"narrow\"): every pair of elements without a shared vertex goes to the narrowphase",
        apply: |s| s.solver.self_collision = SelfCollision::Narrow,
    },
    DynamicsChange {
        name: "rise-while-carrying",
        description: "the gripper rises while it carries (one straight segment from the grasp to above the midpoint, at the same speed) instead of lifting first",
        apply: |s| s.pull.path = PullPath::RiseWhileCarrying,
    },
    DynamicsChange {
        name: "reset-settle-last",
        description: "the cloth's random start settles only after the last of its two crumpling pulls (the second grasps the cloth as the first released it) instead of after each: a cheaper reset, another start distribution",
        apply: |s| s.reset_settle = ResetSettle::LastPull,
    },
];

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
        let ccd = |name: Option<&str>| {
            let mut s = base.clone();
            if let Some(n) = name {
                change(n).unwrap().apply(&mut s);
            }
            crate::physics::Physics::new(s).unwrap().ccd_tolerance()
        };
        assert_eq!(ccd(None), 1e-6, "v0 keeps MuJoCo's default");
        assert_eq!(ccd(Some("ccd-tolerance-1e-4")), 1e-4);
        assert_eq!(ccd(Some("ccd-tolerance-1e-3")), 1e-3);
        let selfcollide = |name: Option<&str>| {
            let mut s = base.clone();
            if let Some(n) = name {
                change(n).unwrap().apply(&mut s);
            }
            let mjcf = s.to_mjcf();
            let line = mjcf
                .lines()
                .find(|l| l.contains("<contact selfcollide="))
                .unwrap();
            line.split('"').nth(1).unwrap().to_string()
        };
        assert_eq!(selfcollide(None), "auto");
        assert_eq!(selfcollide(Some("selfcollide-bvh")), "bvh");
        assert_eq!(selfcollide(Some("selfcollide-sap")), "sap");
        assert_eq!(selfcollide(Some("selfcollide-narrow")), "narrow");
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
        change("grasp-0.02s").unwrap().apply(&mut soft);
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
        change("vertex-damping-0.02").unwrap().apply(&mut damped);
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
        let edge_after = |change_name: &str| {
            let mut spec = SceneKind::Cloth.spec();
            change(change_name).unwrap().apply(&mut spec);
            let mut p = crate::physics::Physics::new(spec).unwrap();
            p.displace_vertex(0, [-0.01, 0.0, 0.0]);
            p.step(100);
            let v = p.vertices();
            ((v[0][0] - v[1][0]).powi(2) + (v[0][1] - v[1][1]).powi(2)).sqrt()
        };
        let rest = crate::scenes::cloth::SPACING;
        for name in ["membrane-1000", "membrane-6000"] {
            let length = edge_after(name);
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
                change("reset-settle-last").unwrap().apply(&mut spec);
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
            change("timestep-4ms").unwrap().apply(&mut spec);
            if settle_8ms {
                change("settle-8ms").unwrap().apply(&mut spec);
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
        change("timestep-4ms").unwrap().apply(&mut s);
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
}
