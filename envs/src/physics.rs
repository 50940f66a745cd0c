//! MuJoCo physics of one scene: the model and data, vertex look-ups, the gripper constraint
//! and exact state save/restore.
//!
//! This is the Physics layer of the Physics / Task / Environment split: it knows bodies,
//! vertices and constraints, nothing about goals or rewards.

use mujoco_rs::mujoco_c::{mjtState, mjtWarning};
use mujoco_rs::prelude::{MjData, MjModel, MjtObjBase};
use serde::{Deserialize, Serialize};

use crate::camera::Vec3;
use crate::error::{EnvError, Result};
use crate::physics_profile::{self, Phase, PhaseStats, StepProfile};
use crate::scenes::SceneSpec;

/// The MuJoCo state components that `get_state`/`set_state` save: everything MuJoCo integrates
/// (time, positions, velocities, warm-start accelerations, applied forces, mocap poses and the
/// active flags of the grasp constraints), so a restored simulation continues bit for bit.
const STATE_SPEC: u32 = mjtState::mjSTATE_INTEGRATION as u32;

/// MuJoCo's warnings that mean the simulation blew up. On each of them MuJoCo resets the data
/// to the model's initial state by itself (its auto-reset) and keeps going, so the only trace
/// is the warning counter: [`Physics::step`] reads the counters after every `mj_step`.
const BLOW_UP_WARNINGS: [(mjtWarning, &str); 3] = [
    (mjtWarning::mjWARN_BADQPOS, "Nan, Inf or huge value in QPOS"),
    (mjtWarning::mjWARN_BADQVEL, "Nan, Inf or huge value in QVEL"),
    (mjtWarning::mjWARN_BADQACC, "Nan, Inf or huge value in QACC"),
];

/// Physical parameters that domain randomisation scales, at their nominal values.
#[derive(Debug, Clone)]
struct Nominal {
    body_mass: Vec<f64>,
    dof_damping: Vec<f64>,
    flex_friction: Vec<[f64; 3]>,
}

/// Multipliers that domain randomisation applies to the nominal physics.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PhysicsScales {
    /// Multiplier of every vertex mass.
    pub mass: f64,
    /// Multiplier of the object's sliding friction.
    pub friction: f64,
    /// Extra joint damping added to every vertex degree of freedom.
    pub damping: f64,
}

impl Default for PhysicsScales {
    fn default() -> Self {
        Self {
            mass: 1.0,
            friction: 1.0,
            damping: 0.0,
        }
    }
}

/// A saved simulator state (see [`Physics::get_state`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PhysicsState {
    /// `mj_getState(mjSTATE_INTEGRATION)`.
    pub values: Vec<f64>,
    /// The physics parameters in force.
    pub scales: PhysicsScales,
}

/// Where a scene's object is and how it moves ([`Physics::motion`]): the part of a state
/// that every version of the same scene shares, on either MuJoCo line, where full states
/// ([`PhysicsState`]) may differ in layout. It is what `drape perf dynamics` carries from one
/// version (or one process) to another to start them from the same place.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Motion {
    /// Generalised positions (`qpos`).
    pub qpos: Vec<f64>,
    /// Generalised velocities (`qvel`).
    pub qvel: Vec<f64>,
    /// The constraint solver's warm start (`qacc_warmstart`).
    pub qacc_warmstart: Vec<f64>,
    /// The gripper's (mocap body's) position.
    pub gripper: [f64; 3],
    /// Whether each grasp constraint holds a vertex.
    pub grasps: Vec<bool>,
    /// The physics parameters in force.
    pub scales: PhysicsScales,
}

/// One MuJoCo scene ready to simulate.
#[derive(Debug)]
pub struct Physics {
    data: MjData<Box<MjModel>>,
    spec: SceneSpec,
    vertex_dof: Vec<usize>,
    vertex_qpos: Vec<usize>,
    grasp_eq: Vec<usize>,
    nominal: Nominal,
    scales: PhysicsScales,
    steps: u64,
    step_time: std::time::Duration,
    /// Blow-up warning counts when the current simulation started (reset or restore).
    warning_base: [i32; 3],
    /// What blew up since the last reset or restore, if anything.
    divergence: Option<String>,
    /// Where the steps go, when profiling ([`Physics::start_profile`]).
    profile: Option<Box<StepProfile>>,
    /// The phase the next steps count for.
    phase: Phase,
    /// While set (during a reset), [`Physics::set_phase`] changes nothing: a reset's pulls
    /// count as reset.
    phase_locked: bool,
}

/// The MuJoCo version the simulator links (the `mujoco-rs` build pins it).
pub const MUJOCO_VERSION: &str = "3.17.0";

/// Physics steps a flat reset lets the object fall onto an obstacle (0.8 s).
pub const DROP_STEPS: usize = 400;

impl Physics {
    /// Compiles the scene's model and places the object at rest in its flat configuration.
    pub fn new(spec: SceneSpec) -> Result<Self> {
        let model_err = |message: String| EnvError::Model {
            scene: spec.kind.name().into(),
            message,
        };
        spec.mujoco
            .require_linked(format!("this {} scene", spec.kind.name()))?;
        crate::mujoco_log::install();
        let model =
            MjModel::from_xml_string(&spec.to_mjcf()).map_err(|e| model_err(e.to_string()))?;
        let name = spec.kind.name();
        let mut vertex_dof = Vec::with_capacity(spec.n_vertices());
        let mut vertex_qpos = Vec::with_capacity(spec.n_vertices());
        let mut grasp_eq = Vec::with_capacity(spec.n_vertices());
        for i in 0..spec.n_vertices() {
            let body = model
                .name_to_id(MjtObjBase::mjOBJ_BODY, &format!("{name}_{i}"))
                .ok_or_else(|| model_err(format!("vertex body {name}_{i} missing")))?;
            vertex_dof.push(model.body_dofadr()[body] as usize);
            let joint = model.body_jntadr()[body] as usize;
            vertex_qpos.push(model.jnt_qposadr()[joint] as usize);
            let eq = model
                .name_to_id(MjtObjBase::mjOBJ_EQUALITY, &format!("grasp_{i}"))
                .ok_or_else(|| model_err(format!("grasp constraint grasp_{i} missing")))?;
            grasp_eq.push(eq);
        }
        let nominal = Nominal {
            body_mass: model.body_mass().to_vec(),
            dof_damping: model.dof_damping().to_vec(),
            flex_friction: model.flex_friction().to_vec(),
        };
        let mut data = MjData::new(Box::new(model));
        data.forward();
        let mut physics = Self {
            data,
            spec,
            vertex_dof,
            vertex_qpos,
            grasp_eq,
            nominal,
            scales: PhysicsScales::default(),
            steps: 0,
            step_time: std::time::Duration::ZERO,
            warning_base: [0; 3],
            divergence: None,
            profile: None,
            phase: Phase::Reset,
            phase_locked: false,
        };
        // the scene's own vertex damping is part of the nominal parameters
        physics.set_scales(PhysicsScales::default());
        Ok(physics)
    }

    /// The scene this physics simulates.
    pub fn spec(&self) -> &SceneSpec {
        &self.spec
    }

    /// Resets time, positions and velocities to the flat rest configuration. In a scene with
    /// an obstacle the object starts above it and is first dropped over it
    /// ([`DROP_STEPS`] physics steps).
    pub fn reset_flat(&mut self) {
        self.data.reset();
        self.restart_divergence_watch();
        self.data.forward();
        if self.spec.obstacle.is_some() {
            self.step(DROP_STEPS);
            self.sync();
        }
    }

    /// Places the flat object moved by `shift` (x, y metres) and turned by `angle` (radians)
    /// about the vertical axis through the scene centre, at rest.
    pub fn reset_flat_moved(&mut self, shift: [f64; 2], angle: f64) {
        self.data.reset();
        self.restart_divergence_watch();
        let (s, c) = angle.sin_cos();
        let qpos = self.data.qpos_mut();
        for (p, &adr) in self.spec.points.iter().zip(&self.vertex_qpos) {
            let x = c * p[0] - s * p[1] + shift[0];
            let y = s * p[0] + c * p[1] + shift[1];
            qpos[adr] = x - p[0];
            qpos[adr + 1] = y - p[1];
        }
        self.data.forward();
        if self.spec.obstacle.is_some() {
            self.step(DROP_STEPS);
            self.sync();
        }
    }

    /// Advances the simulation by `n` physics steps. Positions read afterwards (vertices,
    /// pictures) need a [`Physics::sync`] first; velocities do not.
    ///
    /// When profiling ([`Physics::start_profile`]), what the steps did goes to the current
    /// [`Phase`].
    ///
    /// After every `mj_step` the blow-up warning counters are read; once the simulation has
    /// blown up ([`Physics::divergence`]) no further step is taken until the next reset or
    /// restore, since MuJoCo has already thrown the state away.
    pub fn step(&mut self, n: usize) {
        let profiling = self.profile.is_some();
        let timers_before = profiling.then(|| physics_profile::timer_seconds(self.data.timer()));
        let mut counts = PhaseStats::default();
        let t = std::time::Instant::now();
        for _ in 0..n {
            if self.divergence.is_some() {
                break;
            }
            self.data.step();
            self.steps += 1;
            if profiling {
                let d = self.data.ffi();
                let islands = (d.nisland.max(1) as usize).min(d.solver_niter.len());
                counts.add_step(d.ncon, d.nefc, d.solver_niter[..islands].iter().sum());
            }
            self.watch_divergence();
        }
        let elapsed = t.elapsed();
        self.step_time += elapsed;
        if let (Some(before), Some(p)) = (timers_before, self.profile.as_mut()) {
            let after = physics_profile::timer_seconds(self.data.timer());
            counts.step_seconds = elapsed.as_secs_f64();
            counts.mj_step_seconds = after[0] - before[0];
            counts.collision_seconds = after[1] - before[1];
            counts.make_constraint_seconds = after[2] - before[2];
            counts.solve_seconds = after[3] - before[3];
            p.get_mut(self.phase).merge(&counts);
        }
    }

    /// Starts (or restarts) profiling where the steps go, per [`Phase`]; see [`crate::physics_profile`].
    pub fn start_profile(&mut self) {
        self.profile = Some(Box::default());
    }

    /// The profile since [`Physics::start_profile`], if profiling.
    pub fn profile(&self) -> Option<&StepProfile> {
        self.profile.as_deref()
    }

    /// Says which phase the following steps belong to (ignored during a reset, whose steps all
    /// count as [`Phase::Reset`]).
    pub fn set_phase(&mut self, phase: Phase) {
        if !self.phase_locked {
            self.phase = phase;
        }
    }

    /// Counts every step as [`Phase::Reset`] until [`Physics::end_reset_phase`].
    pub fn begin_reset_phase(&mut self) {
        self.phase = Phase::Reset;
        self.phase_locked = true;
    }

    /// Ends [`Physics::begin_reset_phase`].
    pub fn end_reset_phase(&mut self) {
        self.phase_locked = false;
    }

    /// The current blow-up warning counts.
    fn blow_up_counts(&self) -> [i32; 3] {
        let warning = self.data.warning();
        BLOW_UP_WARNINGS.map(|(w, _)| warning[w as usize].number)
    }

    /// Starts watching for blow-ups from the current state (after a reset or restore).
    fn restart_divergence_watch(&mut self) {
        self.warning_base = self.blow_up_counts();
        self.divergence = None;
    }

    /// Records a blow-up if a warning counter rose since the watch started.
    fn watch_divergence(&mut self) {
        let counts = self.blow_up_counts();
        if counts == self.warning_base {
            return;
        }
        let warning = self.data.warning();
        for (((w, text), now), base) in BLOW_UP_WARNINGS.iter().zip(counts).zip(self.warning_base) {
            if now > base {
                let dof = warning[*w as usize].lastinfo;
                self.divergence = Some(format!(
                    "{text} at DOF {dof} after {:.4} s: MuJoCo reset the simulation (the step is not physics)",
                    self.data.time()
                ));
                return;
            }
        }
    }

    /// Recomputes positions and other derived quantities for the current state (`mj_forward`);
    /// it does not change the state.
    pub fn sync(&mut self) {
        self.data.forward();
    }

    /// Wall time spent inside `mj_step` since construction.
    pub fn step_time(&self) -> std::time::Duration {
        self.step_time
    }

    /// Sets MuJoCo's timestep (s) from now on; [`SceneSpec::timestep`] is the scene's own.
    pub fn set_timestep(&mut self, seconds: f64) {
        // SAFETY: one option value changes, no size or index.
        unsafe { self.data.model_mut() }.opt_mut().timestep = seconds;
    }

    /// MuJoCo's timestep now (s).
    pub fn model_timestep(&self) -> f64 {
        self.data.model().opt().timestep
    }

    /// The compiled model's `ccd_tolerance` (for the tests of the scene changes).
    #[cfg(test)]
    pub(crate) fn ccd_tolerance(&self) -> f64 {
        self.data.model().opt().ccd_tolerance
    }

    /// Total physics steps taken since construction (for throughput measurements).
    pub fn total_steps(&self) -> u64 {
        self.steps
    }

    /// Vertex positions (world, metres) as of the last [`Physics::sync`].
    pub fn vertices(&self) -> Vec<Vec3> {
        self.data.flexvert_xpos().to_vec()
    }

    /// Largest vertex speed (m/s).
    pub fn max_vertex_speed(&self) -> f64 {
        self.vertex_speeds().fold(0.0, f64::max)
    }

    /// Speed of the `n`-th fastest of the object's vertices (m/s; `n` = 1 is the fastest, as
    /// [`Physics::max_vertex_speed`]); 0 when the object has fewer than `n` vertices.
    pub fn nth_fastest_vertex_speed(&self, n: usize) -> f64 {
        let mut speeds: Vec<f64> = self.vertex_speeds().collect();
        if n == 0 || n > speeds.len() {
            return 0.0;
        }
        let (_, nth, _) = speeds.select_nth_unstable_by(n - 1, |a, b| b.total_cmp(a));
        *nth
    }

    /// Mean speed of the object's vertices (m/s).
    pub fn mean_vertex_speed(&self) -> f64 {
        self.vertex_speeds().sum::<f64>() / self.vertex_dof.len().max(1) as f64
    }

    /// The speed of every vertex of the object (m/s), in vertex order.
    fn vertex_speeds(&self) -> impl Iterator<Item = f64> + '_ {
        let qvel = self.data.qvel();
        self.vertex_dof.iter().map(move |&a| {
            (qvel[a] * qvel[a] + qvel[a + 1] * qvel[a + 1] + qvel[a + 2] * qvel[a + 2]).sqrt()
        })
    }

    /// Whether the simulation has diverged since the last reset or restore: MuJoCo flagged a
    /// bad position, velocity or acceleration (and reset itself), or positions or velocities
    /// are non-finite or runaway.
    pub fn diverged(&self) -> bool {
        self.divergence().is_some()
    }

    /// What diverged since the last reset or restore, in words, or `None` if nothing did.
    pub fn divergence(&self) -> Option<String> {
        if let Some(d) = &self.divergence {
            return Some(d.clone());
        }
        let runaway = self
            .data
            .qpos()
            .iter()
            .chain(self.data.qvel())
            .any(|x| !x.is_finite() || x.abs() > 1e3);
        runaway.then(|| "non-finite or runaway (> 1e3) position or velocity".to_string())
    }

    /// Sets an external force (N, world frame) on vertex `i`; zero to clear.
    pub fn set_vertex_force(&mut self, i: usize, force: Vec3) {
        let dof = self.vertex_dof[i];
        let qfrc = self.data.qfrc_applied_mut();
        qfrc[dof..dof + 3].copy_from_slice(&force);
    }

    /// Clears every applied force.
    pub fn clear_forces(&mut self) {
        self.data
            .qfrc_applied_mut()
            .iter_mut()
            .for_each(|f| *f = 0.0);
    }

    /// Moves vertex `i` by `by` (metres) without changing any velocity: a perturbation of
    /// the state, e.g. to measure how much an outcome depends on the last digits of its start.
    pub fn displace_vertex(&mut self, i: usize, by: Vec3) {
        let adr = self.vertex_qpos[i];
        let qpos = self.data.qpos_mut();
        for (k, d) in by.iter().enumerate() {
            qpos[adr + k] += d;
        }
        self.data.forward();
    }

    /// Moves the gripper point to `p` (it is massless: it goes exactly there).
    pub fn set_gripper(&mut self, p: Vec3) {
        self.data.mocap_pos_mut()[0] = p;
    }

    /// Grasps vertex `i`: puts the gripper on it and switches its constraint on.
    pub fn grasp(&mut self, i: usize) {
        let p = self.data.flexvert_xpos()[i];
        self.set_gripper(p);
        self.hold(self.grasp_eq[i], true);
    }

    /// Switches grasp constraint `eq` on, holding its vertex at the gripper with zero
    /// offset, or off.
    fn hold(&mut self, eq: usize, on: bool) {
        if on {
            // SAFETY: only the constraint's anchor values change; no size or index does.
            unsafe {
                self.data.model_mut().eq_data_mut()[eq][..6]
                    .iter_mut()
                    .for_each(|x| *x = 0.0)
            };
        }
        self.data.eq_active_mut()[eq] = on;
    }

    /// Releases whatever the gripper holds.
    pub fn release(&mut self) {
        for &eq in &self.grasp_eq {
            self.data.eq_active_mut()[eq] = false;
        }
    }

    /// Applies physics multipliers to the nominal parameters (domain randomisation).
    pub fn set_scales(&mut self, scales: PhysicsScales) {
        self.scales = scales;
        // SAFETY: only parameter values change, never sizes or indices.
        let model = unsafe { self.data.model_mut() };
        for (m, &m0) in model
            .body_mass_mut()
            .iter_mut()
            .zip(&self.nominal.body_mass)
        {
            *m = m0 * scales.mass;
        }
        let damping = model.dof_damping_mut();
        damping.copy_from_slice(&self.nominal.dof_damping);
        let extra = self.spec.vertex_damping + scales.damping;
        for &a in &self.vertex_dof {
            for d in &mut damping[a..a + 3] {
                *d += extra;
            }
        }
        for (f, f0) in model
            .flex_friction_mut()
            .iter_mut()
            .zip(&self.nominal.flex_friction)
        {
            f[0] = f0[0] * scales.friction;
        }
        // body inertias follow the masses (vertex bodies are points, so this is exact)
        self.data.forward();
    }

    /// Saves the complete simulator state.
    pub fn get_state(&self) -> PhysicsState {
        PhysicsState {
            values: self.data.state(STATE_SPEC).into_vec(),
            scales: self.scales,
        }
    }

    /// Where this scene's object is and how it moves: positions, velocities, the solver's
    /// warm start, the gripper, the grasps and the physics scales (see [`Motion`]).
    pub fn motion(&self) -> Motion {
        Motion {
            qpos: self.data.qpos().to_vec(),
            qvel: self.data.qvel().to_vec(),
            qacc_warmstart: self.data.qacc_warmstart().to_vec(),
            gripper: self.data.mocap_pos()[0],
            grasps: self
                .grasp_eq
                .iter()
                .map(|&eq| self.data.eq_active()[eq])
                .collect(),
            scales: self.scales,
        }
    }

    /// Puts this scene's object in `motion` (saved by [`Physics::motion`] from another
    /// version of the same scene, possibly in another process on another MuJoCo line). The
    /// object's degrees of freedom and grasps must be the same in number.
    pub fn set_motion(&mut self, motion: &Motion) -> Result<()> {
        let m = self.data.model().ffi();
        let (nq, nv) = (m.nq as usize, m.nv as usize);
        if (nq, nv, self.grasp_eq.len())
            != (motion.qpos.len(), motion.qvel.len(), motion.grasps.len())
            || motion.qacc_warmstart.len() != nv
        {
            return Err(EnvError::StateMismatch(format!(
                "the {} scene has {nq} positions, {nv} velocities and {} grasps, the given motion {}, {} ({} warm-start values) and {}",
                self.spec.kind.name(),
                self.grasp_eq.len(),
                motion.qpos.len(),
                motion.qvel.len(),
                motion.qacc_warmstart.len(),
                motion.grasps.len()
            )));
        }
        self.set_scales(motion.scales);
        self.data.qpos_mut().copy_from_slice(&motion.qpos);
        self.data.qvel_mut().copy_from_slice(&motion.qvel);
        self.data
            .qacc_warmstart_mut()
            .copy_from_slice(&motion.qacc_warmstart);
        self.data.mocap_pos_mut()[0] = motion.gripper;
        // a held vertex gets the grasp's zero offset, not the model's default anchor
        for (k, &on) in motion.grasps.iter().enumerate() {
            self.hold(self.grasp_eq[k], on);
        }
        self.restart_divergence_watch();
        self.data.forward();
        Ok(())
    }

    /// Puts this scene's object where `other`'s is, moving as it moves ([`Physics::motion`]).
    /// It compares two dynamics of the same object from one state, also where their full
    /// states ([`Physics::get_state`]) differ in layout (a flex without edge equality rows
    /// has one equality fewer). The object's vertices must be the same.
    pub fn take_motion(&mut self, other: &Physics) -> Result<()> {
        self.set_motion(&other.motion())
    }

    /// Restores a state saved by [`Physics::get_state`] on the same scene.
    pub fn set_state(&mut self, state: &PhysicsState) -> Result<()> {
        let need = self.data.model().state_size(STATE_SPEC);
        if state.values.len() != need {
            return Err(EnvError::StateMismatch(format!(
                "the {} scene's state has {need} values, the given state has {}",
                self.spec.kind.name(),
                state.values.len()
            )));
        }
        self.set_scales(state.scales);
        self.data
            .set_state(&state.values, STATE_SPEC)
            .map_err(|e| EnvError::StateMismatch(e.to_string()))?;
        self.restart_divergence_watch();
        self.data.forward();
        Ok(())
    }
}
