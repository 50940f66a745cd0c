//! `ManipulationEnv`: the Environment layer that joins a scene's physics, a task, the camera
//! and the renderer into an [`Env`].
//!
//! Reward is the mask IoU to the goal after the action (the thesis's score, dense). An episode
//! terminates when the object has left the camera's view or the simulation diverged; only the
//! [`TimeLimit`](crate::wrappers::TimeLimit) wrapper truncates.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use serde_json::json;

use crate::camera::{Camera, Vec3};
use crate::env::{Env, GoalEnv, Info, StatefulEnv, Step};
use crate::env_spec::EnvSpec;
use crate::error::{EnvError, Result};
use crate::metrics::{iou, shape_distance};
use crate::obs::Observation;
use crate::physics::{Physics, PhysicsState};
use crate::primitive::{self, PickPull};
use crate::randomisation::DomainParams;
use crate::render::{Geometry, Renderer, Shape, object_shapes, table_shape};
use crate::scenes::{SceneSpec, TABLE_HALF};
use crate::space::{ObservationSpace, PickPullSpace};
use crate::tasks::{Goal, Start, TaskSpec, Tracking, initial};

/// Options of an environment, given to [`make`](crate::make). Unknown keys are rejected.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EnvConfig {
    /// Randomise lighting, colours, mass, friction and damping per episode.
    pub domain_randomization: bool,
    /// Observation size in pixels (square); the thesis uses 64.
    pub image_size: usize,
    /// Episode length in actions; `None` uses the task's horizon (rope 20, cloth 40).
    pub max_episode_steps: Option<usize>,
}

impl Default for EnvConfig {
    fn default() -> Self {
        Self {
            domain_randomization: false,
            image_size: 64,
            max_episode_steps: None,
        }
    }
}

impl EnvConfig {
    /// Parses a TOML configuration, naming the bad key or value on error.
    pub fn from_toml(text: &str) -> Result<Self> {
        let c: Self = toml::from_str(text).map_err(|e| EnvError::Config(e.to_string()))?;
        c.validate()?;
        Ok(c)
    }

    /// Checks the values.
    pub fn validate(&self) -> Result<()> {
        if !(16..=1024).contains(&self.image_size) {
            return Err(EnvError::Config(format!(
                "image_size = {} is not allowed; use 16 to 1024 pixels (64 is the thesis's size)",
                self.image_size
            )));
        }
        if self.max_episode_steps == Some(0) {
            return Err(EnvError::Config("max_episode_steps = 0 is not allowed; use at least 1 or leave it unset for the task's horizon".into()));
        }
        Ok(())
    }
}

/// The complete state of an episode: simulator, randomised domain, goal and step count.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EnvState {
    /// Simulator state.
    pub physics: PhysicsState,
    /// Domain parameters of the episode.
    pub domain: DomainParams,
    /// Goal vertex positions.
    pub goal_vertices: Vec<Vec3>,
    /// Goal observation.
    pub goal: Observation,
    /// Actions taken so far in the episode.
    pub elapsed_steps: usize,
    /// The sub-goal sequence of a tracking episode (`None` for short-horizon tasks).
    #[serde(default)]
    pub tracking: Option<Tracking>,
}

/// Makes the reference start of a tracking episode for a reset seed (the oracle's
/// demonstration on that seed: its own placement and sub-goals). Called on each seeded reset;
/// it should cache.
pub type ReferenceSource = std::sync::Arc<dyn Fn(u64) -> Result<EnvState> + Send + Sync>;

/// A rope or cloth manipulation environment.
pub struct ManipulationEnv {
    task: TaskSpec,
    config: EnvConfig,
    spec: Option<EnvSpec>,
    physics: Physics,
    camera: Camera,
    renderer: Renderer,
    rng: ChaCha8Rng,
    seeded: bool,
    domain: DomainParams,
    goal: Option<(Observation, Vec<Vec3>)>,
    tracking: Option<Tracking>,
    references: Vec<EnvState>,
    reference_source: Option<ReferenceSource>,
    /// The seed of the reset under way (a reference source makes the start of this seed).
    reset_seed: Option<u64>,
    obs: Option<Observation>,
    elapsed: usize,
    needs_reset: bool,
}

impl std::fmt::Debug for ManipulationEnv {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ManipulationEnv")
            .field("task", &self.task)
            .field("config", &self.config)
            .field("elapsed", &self.elapsed)
            .finish()
    }
}

impl ManipulationEnv {
    /// Builds the environment of `task` (compiles its MuJoCo scene). A task on a dynamics
    /// version its scene does not have (the rope has only v0) is an error.
    pub fn new(task: TaskSpec, config: EnvConfig) -> Result<Self> {
        task.dynamics.require_for(task.scene)?;
        let scene = task.scene_spec();
        Self::with_scene(task, config, scene)
    }

    /// Builds the environment of `task` on `scene` instead of the task's own scene, e.g. the
    /// scene with changed dynamics (`scenes::changes`) to check what a change does to a task.
    pub fn with_scene(task: TaskSpec, config: EnvConfig, scene: SceneSpec) -> Result<Self> {
        config.validate()?;
        let camera = scene.camera(config.image_size);
        let domain = DomainParams::nominal(&scene);
        let physics = Physics::new(scene)?;
        Ok(Self {
            task,
            config,
            spec: None,
            physics,
            camera,
            renderer: Renderer::new(),
            rng: ChaCha8Rng::seed_from_u64(0),
            seeded: false,
            domain,
            goal: None,
            tracking: None,
            references: Vec::new(),
            reference_source: None,
            reset_seed: None,
            obs: None,
            elapsed: 0,
            needs_reset: true,
        })
    }

    /// Attaches the registry entry the env was made from.
    pub fn with_spec(mut self, spec: EnvSpec) -> Self {
        self.spec = Some(spec);
        self
    }

    /// Gives a tracking task the reference start states a seeded reset chooses from (each
    /// must carry its sub-goals); other tasks take none.
    pub fn with_references(mut self, references: Vec<EnvState>) -> Result<Self> {
        if !references.is_empty() && self.task.tracking.is_none() {
            return Err(EnvError::Config(
                "references were given to a short-horizon task; only tracking tasks start from references".into(),
            ));
        }
        for r in &references {
            self.check_state(r)?;
        }
        self.references = references;
        Ok(self)
    }

    /// Starts every seeded reset of a tracking task from `source`'s reference for that seed
    /// (an unseeded reset draws the seed), instead of one of a fixed list of references.
    pub fn with_reference_source(mut self, source: ReferenceSource) -> Result<Self> {
        if self.task.tracking.is_none() {
            return Err(EnvError::Config(
                "a reference source was given to a short-horizon task; only tracking tasks start from references".into(),
            ));
        }
        self.reference_source = Some(source);
        Ok(self)
    }

    /// The reference start states of a tracking task.
    pub fn references(&self) -> &[EnvState] {
        &self.references
    }

    /// The task.
    pub fn task(&self) -> &TaskSpec {
        &self.task
    }

    /// The scene parameters.
    pub fn scene(&self) -> &SceneSpec {
        self.physics.spec()
    }

    /// The observation camera.
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// The simulator (read-only; agents must not use it unless they are privileged).
    pub fn physics(&self) -> &Physics {
        &self.physics
    }

    /// The simulator, to change (fault injection, diagnostics). Whatever is changed here
    /// outside [`Env::step`] is not part of the env's seeded dynamics: episodes that use it are
    /// not reproducible from their seed.
    pub fn physics_mut(&mut self) -> &mut Physics {
        &mut self.physics
    }

    /// Current vertex positions (ground truth).
    pub fn vertices(&self) -> Vec<Vec3> {
        self.physics.vertices()
    }

    /// Goal vertex positions (ground truth) of the current episode.
    pub fn goal_vertices(&self) -> Option<&[Vec3]> {
        self.goal.as_ref().map(|g| g.1.as_slice())
    }

    /// The shapes that make up the current scene.
    fn shapes(&self) -> Vec<Shape> {
        let spec = self.physics.spec();
        let d = &self.domain;
        let mut shapes = vec![table_shape(TABLE_HALF, d.table_color)];
        for wall in spec.walls() {
            shapes.push(Shape {
                geometry: Geometry::Cuboid {
                    center: wall.center,
                    half: wall.half,
                },
                color: d.wall_color,
                object: 2,
            });
        }
        shapes.extend(object_shapes(spec, self.physics.vertices(), d.object_color));
        shapes
    }

    /// Renders the current scene through `camera`, or the observation camera when `None`.
    /// Reseeds the RNG for a reset (`None`: continue the stream, or draw a seed from the
    /// operating system on the first reset of an env never seeded, as Gymnasium does).
    fn reseed(&mut self, seed: Option<u64>) {
        self.reset_seed = seed;
        match seed {
            Some(s) => self.rng = ChaCha8Rng::seed_from_u64(s),
            None if !self.seeded => self.rng = ChaCha8Rng::seed_from_u64(rand::rng().random()),
            None => {}
        }
        self.seeded = true;
    }

    /// Draws and places the start of a new episode (and its goal).
    fn place_start(&mut self) -> Result<()> {
        if let (Start::Reference, Some(source)) = (self.task.start, &self.reference_source) {
            let seed = match self.reset_seed {
                Some(seed) => seed,
                None => self.rng.random(),
            };
            let state = source(seed)?;
            self.set_state(&state)?;
        } else if self.task.start == Start::Reference {
            if self.references.is_empty() {
                let name = self
                    .task
                    .tracking
                    .map_or("this tracking task", |t| t.name());
                return Err(EnvError::Config(format!(
                    "{name} starts from oracle demonstrations and this env has none: build it with drape_oracle::make, or start it with reset_from and the start state of a demonstration (drape oracle generate)"
                )));
            }
            let pick = self.rng.random_range(0..self.references.len());
            let state = self.references[pick].clone();
            self.set_state(&state)?;
        } else {
            self.draw_domain();
            match self.task.goal {
                Goal::Flat => self.physics.reset_flat(),
                Goal::Random => self.draw_configuration(Start::Random),
            }
            let goal_obs = self.render_with(None);
            self.goal = Some((goal_obs, self.physics.vertices()));
            self.tracking = None;
            self.draw_configuration(self.task.start);
            self.elapsed = 0;
        }
        Ok(())
    }

    /// The first observation and info of an episode whose scene is in place.
    fn episode_start(&mut self) -> (Observation, Info) {
        self.needs_reset = false;
        let obs = self.render_with(None);
        let mut info = Info::new();
        self.metrics_info(&obs, self.elapsed, &mut info);
        self.obs = Some(obs.clone());
        (obs, info)
    }

    fn render_with(&mut self, camera: Option<&Camera>) -> Observation {
        let shapes = self.shapes();
        self.renderer.render(
            camera.unwrap_or(&self.camera),
            &shapes,
            &self.domain.lighting,
        )
    }

    /// The goal after `elapsed` actions: the task's goal, or the sub-goal active then in a
    /// tracking episode.
    fn active_goal(&self, elapsed: usize) -> Option<(&Observation, &[Vec3])> {
        match &self.tracking {
            Some(t) => {
                let s = t.stage(elapsed);
                Some((&t.subgoals[s], t.subgoal_vertices[s].as_slice()))
            }
            None => self.goal.as_ref().map(|(o, v)| (o, v.as_slice())),
        }
    }

    /// Scores `obs` against the goal active when the last action was chosen (`scored_at`
    /// actions into the episode) and fills in the metrics of `info`.
    fn metrics_info(&self, obs: &Observation, scored_at: usize, info: &mut Info) -> f64 {
        let (goal_obs, goal_vertices) = self
            .active_goal(scored_at)
            .expect("goal exists after reset");
        let score = iou(&obs.mask, &goal_obs.mask);
        let vertices = self.physics.vertices();
        info.insert("iou".into(), json!(score));
        info.insert(
            "shape_distance".into(),
            json!(shape_distance(self.task.scene, &vertices, goal_vertices)),
        );
        info.insert("mask_area".into(), json!(obs.mask_area()));
        if let Some(t) = &self.tracking {
            let (final_obs, final_vertices) = self.goal.as_ref().expect("goal exists after reset");
            info.insert("stage".into(), json!(t.stage(scored_at)));
            info.insert("next_stage".into(), json!(t.stage(self.elapsed)));
            info.insert("stages".into(), json!(t.subgoals.len()));
            info.insert("stage_iou".into(), json!(score));
            info.insert("final_iou".into(), json!(iou(&obs.mask, &final_obs.mask)));
            info.insert(
                "final_shape_distance".into(),
                json!(shape_distance(self.task.scene, &vertices, final_vertices)),
            );
        }
        score
    }

    /// Checks that `state` belongs to this environment.
    fn check_state(&self, state: &EnvState) -> Result<()> {
        let n = self.physics.spec().n_vertices();
        if state.goal_vertices.len() != n {
            return Err(EnvError::StateMismatch(format!(
                "the state has {} goal vertices, this {} scene has {n}",
                state.goal_vertices.len(),
                self.physics.spec().kind.name()
            )));
        }
        if state.goal.height() != self.config.image_size
            || state.goal.width() != self.config.image_size
        {
            return Err(EnvError::StateMismatch(format!(
                "the state's goal image is {}×{}, this env renders {}×{}",
                state.goal.height(),
                state.goal.width(),
                self.config.image_size,
                self.config.image_size
            )));
        }
        match (&self.task.tracking, &state.tracking) {
            (Some(task), None) => Err(EnvError::StateMismatch(format!(
                "{} is a tracking task and the state carries no sub-goals; use a demonstration's start state",
                task.name()
            ))),
            (None, Some(_)) => Err(EnvError::StateMismatch(
                "the state carries sub-goals (a tracking demonstration) but this task is short-horizon".into(),
            )),
            (Some(_), Some(t)) if t.subgoals.is_empty() || t.subgoals.len() != t.subgoal_vertices.len() || t.budget == 0 => {
                Err(EnvError::StateMismatch(format!(
                    "the state's tracking part is inconsistent: {} sub-goal images, {} vertex sets, budget {}",
                    t.subgoals.len(),
                    t.subgoal_vertices.len(),
                    t.budget
                )))
            }
            _ => Ok(()),
        }
    }

    /// Draws the episode's domain (randomised or nominal) and applies it to the physics.
    fn draw_domain(&mut self) {
        let scene = self.physics.spec().clone();
        self.domain = if self.config.domain_randomization {
            DomainParams::sample(&scene, &mut self.rng)
        } else {
            DomainParams::nominal(&scene)
        };
        self.physics.set_scales(self.domain.physics);
    }

    /// Starts an episode from the flat object moved by `shift` (x, y metres) and turned by
    /// `turn` (radians) about the vertical axis, which is also the episode's goal; the domain is
    /// drawn from `seed` as [`Env::reset`] draws it. Demonstrations start from such placements.
    pub fn reset_placed(&mut self, seed: u64, shift: [f64; 2], turn: f64) -> Result<Observation> {
        self.rng = ChaCha8Rng::seed_from_u64(seed);
        self.seeded = true;
        self.draw_domain();
        self.physics.reset_flat_moved(shift, turn);
        let obs = self.render_with(None);
        self.goal = Some((obs.clone(), self.physics.vertices()));
        self.tracking = None;
        self.elapsed = 0;
        self.needs_reset = false;
        self.obs = Some(obs.clone());
        Ok(obs)
    }

    fn draw_configuration(&mut self, source: Start) {
        match source {
            Start::Flat => self.physics.reset_flat(),
            Start::Random => initial::randomize(&mut self.physics, &mut self.rng),
            Start::Fixed(seed) => {
                initial::randomize(&mut self.physics, &mut ChaCha8Rng::seed_from_u64(seed))
            }
            Start::Reference => unreachable!("tracking tasks start from a reference state"),
        }
    }
}

impl Env for ManipulationEnv {
    type Obs = Observation;
    type Act = PickPull;
    type ObsSpace = ObservationSpace;
    type ActSpace = PickPullSpace;
    type Frame = Observation;

    fn reset(&mut self, seed: Option<u64>) -> Result<(Observation, Info)> {
        self.reseed(seed);
        // everything a reset simulates counts as the reset phase of a profile
        self.physics.begin_reset_phase();
        let placed = self.place_start();
        self.physics.end_reset_phase();
        placed?;
        Ok(self.episode_start())
    }

    fn step(&mut self, action: &PickPull) -> Result<Step<Observation>> {
        if self.needs_reset {
            return Err(EnvError::NeedsReset(if self.obs.is_none() {
                "step() before the first reset()"
            } else {
                "step() after the episode terminated"
            }));
        }
        action.validate()?;
        let before = self.obs.as_ref().expect("observation exists after reset");
        let outcome = primitive::execute(&mut self.physics, &self.camera, before, action);
        self.elapsed += 1;
        let mut info = Info::new();
        let divergence = self.physics.divergence();
        let diverged = divergence.is_some();
        if diverged {
            // keep the episode's goal but bring the simulator back to a valid state
            self.physics.reset_flat();
        }
        let obs = self.render_with(None);
        let reward = self.metrics_info(&obs, self.elapsed - 1, &mut info);
        info.insert("grasped".into(), json!(outcome.grasped.is_some()));
        info.insert("grasped_vertex".into(), json!(outcome.grasped));
        if let Some(r) = &outcome.miss_reason {
            info.insert("miss_reason".into(), json!(r));
        }
        info.insert("pick".into(), json!(outcome.pick));
        info.insert("place".into(), json!(outcome.place));
        info.insert("physics_steps".into(), json!(outcome.physics_steps));
        info.insert("diverged".into(), json!(diverged));
        if let Some(what) = divergence {
            info.insert("divergence".into(), json!(what));
        }
        let out_of_view = obs.mask_area() == 0;
        let terminated = diverged || out_of_view;
        self.needs_reset = terminated;
        self.obs = Some(obs.clone());
        Ok(Step {
            obs,
            reward,
            terminated,
            truncated: false,
            info,
        })
    }

    fn observation_space(&self) -> ObservationSpace {
        ObservationSpace {
            height: self.config.image_size,
            width: self.config.image_size,
            max_depth: self.physics.spec().camera_height as f32 + 0.1,
        }
    }

    fn action_space(&self) -> PickPullSpace {
        PickPullSpace
    }

    fn render(&mut self, size: usize) -> Result<Observation> {
        if !(16..=4096).contains(&size) {
            return Err(EnvError::Config(format!(
                "render size {size} is not allowed; use 16 to 4096 pixels"
            )));
        }
        let camera = self.camera.resized(size, size);
        Ok(self.render_with(Some(&camera)))
    }

    fn spec(&self) -> Option<&EnvSpec> {
        self.spec.as_ref()
    }

    fn elapsed_steps(&self) -> usize {
        self.elapsed
    }
}

impl GoalEnv for ManipulationEnv {
    fn goal(&self) -> Option<&Observation> {
        self.active_goal(self.elapsed).map(|g| g.0)
    }

    fn subgoals(&self) -> &[Observation] {
        self.tracking
            .as_ref()
            .map_or(&[], |t| t.subgoals.as_slice())
    }

    fn stage_budget(&self) -> Option<usize> {
        self.tracking.as_ref().map(|t| t.budget)
    }
}

impl StatefulEnv for ManipulationEnv {
    type State = EnvState;

    fn get_state(&self) -> Result<EnvState> {
        let (goal, goal_vertices) = self
            .goal
            .clone()
            .ok_or(EnvError::NeedsReset("get_state() before the first reset()"))?;
        Ok(EnvState {
            physics: self.physics.get_state(),
            domain: self.domain.clone(),
            goal_vertices,
            goal,
            elapsed_steps: self.elapsed,
            tracking: self.tracking.clone(),
        })
    }

    fn set_state(&mut self, state: &EnvState) -> Result<()> {
        self.check_state(state)?;
        self.physics.set_state(&state.physics)?;
        self.tracking = state.tracking.clone();
        self.domain = state.domain.clone();
        self.goal = Some((state.goal.clone(), state.goal_vertices.clone()));
        self.elapsed = state.elapsed_steps;
        self.obs = Some(self.render_with(None));
        self.needs_reset = false;
        Ok(())
    }

    fn reset_from(&mut self, seed: Option<u64>, state: &EnvState) -> Result<(Observation, Info)> {
        self.reseed(seed);
        self.set_state(state)?;
        Ok(self.episode_start())
    }
}
