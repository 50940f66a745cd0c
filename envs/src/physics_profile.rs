//! Where the physics time goes: per phase of a pick-pull (lift, carry, descend, settle) and for
//! resets, the physics steps, the wall time inside `mj_step`, MuJoCo's own timers (collision,
//! constraint construction, constraint solve), solver iterations, contacts and constraint rows.
//!
//! Off by default: [`Physics::start_profile`](crate::physics::Physics::start_profile) turns it
//! on for one simulator. MuJoCo's timers need a clock callback, which [`enable_mujoco_timers`]
//! installs for the whole process (MuJoCo keeps it in a global); it does not change the physics.

use std::sync::OnceLock;
use std::time::Instant;

use mujoco_rs::mujoco_c::mjtTimer;
use serde::Serialize;

/// A phase of the env's work.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// Everything a reset simulates (the random start's pulls, an obstacle drop).
    Reset,
    /// The gripper rises with the grasped vertex.
    Lift,
    /// It travels to above the midpoint of pick and place.
    Carry,
    /// It descends to the place point.
    Descend,
    /// After the release, until the object is at rest.
    Settle,
}

impl Phase {
    /// Every phase, in the order of a pick-pull (reset first).
    pub const ALL: [Phase; 5] = [
        Phase::Reset,
        Phase::Lift,
        Phase::Carry,
        Phase::Descend,
        Phase::Settle,
    ];

    /// The phase's name.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Reset => "reset",
            Phase::Lift => "lift",
            Phase::Carry => "carry",
            Phase::Descend => "descend",
            Phase::Settle => "settle",
        }
    }
}

/// What the physics did in one phase, summed over the profiled steps.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct PhaseStats {
    /// Physics steps.
    pub steps: u64,
    /// Wall time inside `mj_step`, seconds.
    pub step_seconds: f64,
    /// MuJoCo's timer of the whole step, seconds (zero without [`enable_mujoco_timers`]).
    pub mj_step_seconds: f64,
    /// MuJoCo's collision timer (broad and narrow phase), seconds.
    pub collision_seconds: f64,
    /// MuJoCo's timer of building the constraint rows (`mj_makeConstraint`), seconds.
    pub make_constraint_seconds: f64,
    /// MuJoCo's constraint-solver timer, seconds.
    pub solve_seconds: f64,
    /// Solver iterations, summed over islands and steps.
    pub solver_iterations: u64,
    /// Contacts, summed over steps.
    pub contacts: u64,
    /// Constraint rows, summed over steps.
    pub constraint_rows: u64,
}

impl PhaseStats {
    /// Adds one step's counts.
    pub(crate) fn add_step(&mut self, contacts: i32, rows: i32, iterations: i32) {
        self.steps += 1;
        self.contacts += contacts.max(0) as u64;
        self.constraint_rows += rows.max(0) as u64;
        self.solver_iterations += iterations.max(0) as u64;
    }

    /// Adds another phase's sums.
    pub fn merge(&mut self, other: &PhaseStats) {
        self.steps += other.steps;
        self.step_seconds += other.step_seconds;
        self.mj_step_seconds += other.mj_step_seconds;
        self.collision_seconds += other.collision_seconds;
        self.make_constraint_seconds += other.make_constraint_seconds;
        self.solve_seconds += other.solve_seconds;
        self.solver_iterations += other.solver_iterations;
        self.contacts += other.contacts;
        self.constraint_rows += other.constraint_rows;
    }
}

/// The profile of one simulator: one [`PhaseStats`] per [`Phase`].
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct StepProfile {
    /// The sums, indexed like [`Phase::ALL`].
    pub phases: [PhaseStats; 5],
}

impl StepProfile {
    /// The sums of `phase`.
    pub fn get(&self, phase: Phase) -> &PhaseStats {
        &self.phases[phase as usize]
    }

    pub(crate) fn get_mut(&mut self, phase: Phase) -> &mut PhaseStats {
        &mut self.phases[phase as usize]
    }
}

/// MuJoCo's timers read at one moment (seconds): step, collision, constraint rows, solve.
pub(crate) fn timer_seconds(timers: &[mujoco_rs::wrappers::MjTimerStat]) -> [f64; 4] {
    let t = |which: mjtTimer| timers[which as usize].duration;
    [
        t(mjtTimer::mjTIMER_STEP),
        t(mjtTimer::mjTIMER_POS_COLLISION),
        t(mjtTimer::mjTIMER_POS_MAKE),
        t(mjtTimer::mjTIMER_CONSTRAINT),
    ]
}

fn clock() -> &'static Instant {
    static START: OnceLock<Instant> = OnceLock::new();
    START.get_or_init(Instant::now)
}

extern "C" fn seconds_since_start() -> f64 {
    clock().elapsed().as_secs_f64()
}

/// Installs MuJoCo's clock callback (`mjcb_time`), so that its per-stage timers run, in
/// seconds. Process-wide and idempotent; the simulation itself is unchanged.
pub fn enable_mujoco_timers() {
    clock();
    // SAFETY: MuJoCo reads this global callback pointer from the stepping threads; it is set
    // once, to a function that is valid for the whole process, before it is first needed.
    unsafe {
        mujoco_rs::mujoco_c::mjcb_time = Some(seconds_since_start);
    }
}
