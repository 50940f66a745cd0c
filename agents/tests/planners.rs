//! The planners on synthetic latent dynamics with a known optimal action: the latent is the
//! object's mask centroid, and a pull moves it by half the pull (Δv, Δu). The optimal action
//! is the pull that lands the centroid on the goal's.

use drape_agents::control::{
    Agent, Aim, CemAgent, CemConfig, Criterion, EpisodeContext, HybridAgent, HybridConfig,
    LatentModel, MpcAgent, MpcConfig, Result, ZeroAction, squared_distance,
};
use drape_envs::Observation;

/// z = scale · (mean row, mean col) of the mask in [-1, 1]; f(z, u) = z + scale · gain · (Δv, Δu).
struct Centroid {
    scale: f32,
}

const GAIN: f32 = 0.5;

impl LatentModel for Centroid {
    fn latent_size(&self) -> usize {
        2
    }
    fn label(&self) -> String {
        format!("centroid-x{}", self.scale)
    }
    fn encode(&self, obs: &[&Observation]) -> Result<Vec<f32>> {
        Ok(obs
            .iter()
            .flat_map(|o| centroid(o).map(|c| c * self.scale))
            .collect())
    }
    fn predict(&self, z: &[f32], actions: &[[f32; 6]]) -> Vec<f32> {
        z.chunks(2)
            .zip(actions)
            .flat_map(|(z, a)| {
                [
                    z[0] + self.scale * GAIN * a[3],
                    z[1] + self.scale * GAIN * a[4],
                ]
            })
            .collect()
    }
}

fn centroid(o: &Observation) -> [f32; 2] {
    let (mut r, mut c, mut n) = (0.0, 0.0, 0.0);
    for ((row, col), m) in o.mask.indexed_iter() {
        if *m != 0 {
            r += row as f32;
            c += col as f32;
            n += 1.0;
        }
    }
    let s = o.height() as f32 - 1.0;
    [r / n / s * 2.0 - 1.0, c / n / s * 2.0 - 1.0]
}

/// A 5×5 blob centred on pixel (row, col) of a 64×64 image.
fn blob(row: usize, col: usize) -> Observation {
    let mut o = Observation::blank(64, 64);
    for r in row - 2..=row + 2 {
        for c in col - 2..=col + 2 {
            o.mask[[r, c]] = 1;
        }
    }
    o
}

fn context(goal: Observation) -> EpisodeContext {
    EpisodeContext::single(goal, 20, 7)
}

/// The pull (Δv, Δu) that moves the blob from `obs` to `goal` under the synthetic dynamics.
fn optimal(obs: &Observation, goal: &Observation) -> [f32; 2] {
    let (a, b) = (centroid(obs), centroid(goal));
    [(b[0] - a[0]) / GAIN, (b[1] - a[1]) / GAIN]
}

#[test]
fn mpc_finds_the_known_optimal_pull_with_picks_on_the_object() {
    let (obs, goal) = (blob(20, 20), blob(30, 36));
    let [dv, du] = optimal(&obs, &goal);
    let mut agent = MpcAgent::new(Box::new(Centroid { scale: 1.0 }), MpcConfig::default()).unwrap();
    agent.reset(&context(goal.clone())).unwrap();
    let d = agent.act(&obs).unwrap();
    let a = d.action;
    assert!(
        (a.0[3] - dv).abs() < 0.1 && (a.0[4] - du).abs() < 0.1,
        "{a:?} vs optimum ({dv}, {du})"
    );
    let (col, row) = (
        ((a.u() + 1.0) * 32.0) as usize,
        ((a.v() + 1.0) * 32.0) as usize,
    );
    assert_eq!(obs.mask[[row, col]], 1, "the pick is on the object");
    assert!(!d.trace.stay);
    assert_eq!(d.trace.latent_size, Some(2));
    assert!(d.trace.cost.unwrap() < 0.01 * d.trace.distance.unwrap());
    let predicted = d.trace.predicted.clone().unwrap();
    assert!(squared_distance(&predicted, &centroid(&goal)) < 0.01);
}

#[test]
fn mpc_stays_put_at_the_goal() {
    let goal = blob(30, 36);
    let mut agent = MpcAgent::new(Box::new(Centroid { scale: 1.0 }), MpcConfig::default()).unwrap();
    agent.reset(&context(goal.clone())).unwrap();
    let d = agent.act(&goal).unwrap();
    assert!(d.trace.stay, "{:?}", d.trace);
    let (col, row) = (
        ((d.action.u() + 1.0) * 32.0) as usize,
        ((d.action.v() + 1.0) * 32.0) as usize,
    );
    assert_eq!(goal.mask[[row, col]], 0, "the no-op picks off the object");
}

#[test]
fn cem_beats_random_shooting_of_the_same_budget_and_plans_two_steps() {
    let (obs, goal) = (blob(18, 18), blob(40, 40));
    // one pull moves the centroid by at most 0.5 per axis; the goal is 0.7 away on both: two steps
    let evaluations = 120;
    let (mut mpc_err, mut cem_err) = (0.0, 0.0);
    for seed in 0..6 {
        let mut ctx = context(goal.clone());
        ctx.seed = seed;
        let mut mpc = MpcAgent::new(
            Box::new(Centroid { scale: 1.0 }),
            MpcConfig {
                candidates: evaluations,
                horizon: 2,
            },
        )
        .unwrap();
        let mut cem = CemAgent::new(
            Box::new(Centroid { scale: 1.0 }),
            CemConfig {
                population: evaluations / 4,
                elites: 5,
                iterations: 4,
                horizon: 2,
            },
        )
        .unwrap();
        mpc.reset(&ctx).unwrap();
        cem.reset(&ctx).unwrap();
        mpc_err += mpc.act(&obs).unwrap().trace.cost.unwrap();
        cem_err += cem.act(&obs).unwrap().trace.cost.unwrap();
    }
    assert!(
        cem_err < 0.5 * mpc_err,
        "cem {cem_err} vs shooting {mpc_err}"
    );
    assert!(
        cem_err / 6.0 < 0.02,
        "two CEM steps reach the far goal: {cem_err}"
    );
}

#[test]
fn hybrid_switches_to_the_fine_model_near_the_goal_and_back_when_pushed_away() {
    let goal = blob(32, 32);
    let models: Vec<Box<dyn LatentModel>> = vec![
        Box::new(Centroid { scale: 1.0 }),
        Box::new(Centroid { scale: 4.0 }),
    ];
    let config = HybridConfig {
        criterion: Criterion::Prox,
        epsilon: 0.05,
        candidates: 200,
        horizon: 1,
    };
    let mut agent = HybridAgent::new(models, config).unwrap();
    assert_eq!(agent.name(), "hybrid-prox0.05-k2-2");
    agent.reset(&context(goal.clone())).unwrap();
    // scripted observations: far, near, near, far again (d² = 0.40, 0.016, 0.004, 0.40)
    let seen = [blob(12, 32), blob(28, 32), blob(30, 32), blob(12, 32)];
    let mut used = Vec::new();
    for (i, obs) in seen.iter().enumerate() {
        let mut d = agent.act(obs).unwrap();
        // the runner shows the agent the observation its next act() will get
        agent
            .observe(&seen[(i + 1).min(seen.len() - 1)], &mut d.trace)
            .unwrap();
        used.push(d.trace.model.unwrap());
        let value = d.trace.selector_value.unwrap();
        let z = centroid(obs);
        assert!((value - squared_distance(&z, &centroid(&goal))).abs() < 1e-5);
        assert_eq!(d.trace.actual.as_ref().unwrap().len(), 2);
    }
    assert_eq!(used, [0, 1, 1, 0]);
}

#[test]
fn hybrid_conv_switches_once_the_coarse_latent_stops_moving() {
    let goal = blob(50, 50);
    let models: Vec<Box<dyn LatentModel>> = vec![
        Box::new(Centroid { scale: 1.0 }),
        Box::new(Centroid { scale: 4.0 }),
    ];
    let mut agent = HybridAgent::new(
        models,
        HybridConfig {
            epsilon: 0.01,
            ..HybridConfig::thesis(Criterion::Conv)
        },
    )
    .unwrap();
    agent.reset(&context(goal)).unwrap();
    let seen = [
        blob(10, 10),
        blob(20, 10),
        blob(21, 10),
        blob(21, 11),
        blob(40, 10),
    ];
    let used: Vec<usize> = seen
        .iter()
        .map(|o| agent.act(o).unwrap().trace.model.unwrap())
        .collect();
    assert_eq!(used, [0, 0, 1, 1, 0]);
}

#[test]
fn stages_advance_with_the_budget() {
    let goals = vec![blob(20, 20), blob(40, 40)];
    let mut agent = MpcAgent::new(
        Box::new(Centroid { scale: 1.0 }),
        MpcConfig {
            candidates: 50,
            horizon: 1,
        },
    )
    .unwrap();
    agent
        .reset(&EpisodeContext {
            subgoals: goals,
            stage_budget: 2,
            seed: 0,
        })
        .unwrap();
    let obs = blob(30, 30);
    let stages: Vec<usize> = (0..5)
        .map(|_| agent.act(&obs).unwrap().trace.stage)
        .collect();
    assert_eq!(stages, [0, 0, 1, 1, 1]);
}

#[test]
fn the_aim_chooses_the_sub_goal_planned_for() {
    // three sub-goals on a diagonal, each within one pull of the start; the blob starts on
    // the first
    let goals = vec![blob(20, 20), blob(26, 26), blob(32, 32)];
    let obs = blob(20, 20);
    let run = |aim: Aim, reach: f32, observations: &[Observation]| {
        let mut agent = MpcAgent::new(Box::new(Centroid { scale: 1.0 }), MpcConfig::default())
            .unwrap()
            .with_aim(aim, reach)
            .unwrap();
        agent
            .reset(&EpisodeContext {
                subgoals: goals.clone(),
                stage_budget: 10,
                seed: 3,
            })
            .unwrap();
        observations
            .iter()
            .map(|o| agent.act(o).unwrap())
            .collect::<Vec<_>>()
    };
    let pulls_toward = |d: &drape_agents::control::Decision, from: &Observation, goal| {
        let [dv, du] = optimal(from, goal);
        !d.trace.stay && (d.action.0[3] - dv).abs() < 0.1 && (d.action.0[4] - du).abs() < 0.1
    };
    // the schedule: stage 0's sub-goal is reached, so it holds
    let stage = run(Aim::Stage, 0.0, std::slice::from_ref(&obs));
    assert!(stage[0].trace.stay, "{:?}", stage[0].trace);
    // the final goal from the first step
    let last = run(Aim::Final, 0.0, std::slice::from_ref(&obs));
    assert!(
        pulls_toward(&last[0], &obs, &goals[2]),
        "{:?}",
        last[0].action
    );
    assert_eq!(last[0].trace.stage, 0, "the trace keeps the task's stage");
    // ahead: sub-goal 0 is within reach, so it plans for sub-goal 1 at once ...
    let ahead = run(
        Aim::Ahead,
        1e-3,
        &[obs.clone(), goals[1].clone(), obs.clone()],
    );
    assert!(
        pulls_toward(&ahead[0], &obs, &goals[1]),
        "{:?}",
        ahead[0].action
    );
    // ... on sub-goal 1 for the last one, and pushed back to the start it does not go back
    assert!(
        pulls_toward(&ahead[1], &goals[1], &goals[2]),
        "{:?}",
        ahead[1].action
    );
    assert!(
        pulls_toward(&ahead[2], &obs, &goals[2]),
        "{:?}",
        ahead[2].action
    );
    // off the sub-goal (by a pixel) with no reach radius it follows the schedule
    let near = blob(21, 21);
    let unreached = run(Aim::Ahead, 0.0, std::slice::from_ref(&near));
    let to_first = squared_distance(&centroid(&near), &centroid(&goals[0]));
    assert_eq!(unreached[0].trace.distance, Some(to_first));
    let err = MpcAgent::new(Box::new(Centroid { scale: 1.0 }), MpcConfig::default())
        .unwrap()
        .with_aim(Aim::Ahead, f32::NAN)
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("reach radius"), "{err}");
}

#[test]
fn act_before_reset_is_an_error_that_says_what_to_call() {
    let mut agent = MpcAgent::new(Box::new(Centroid { scale: 1.0 }), MpcConfig::default()).unwrap();
    let err = agent.act(&blob(20, 20)).unwrap_err().to_string();
    assert!(err.contains("reset"), "{err}");
    let err = MpcAgent::new(
        Box::new(Centroid { scale: 1.0 }),
        MpcConfig {
            candidates: 0,
            horizon: 1,
        },
    )
    .err()
    .unwrap()
    .to_string();
    assert!(err.contains("candidates"), "{err}");
}

/// The centroid dynamics with a constant, action-independent error `bias` in every prediction:
/// what an absolute forward model's systematic error looks like to the planner.
struct BiasedCentroid {
    bias: [f32; 2],
}

impl LatentModel for BiasedCentroid {
    fn latent_size(&self) -> usize {
        2
    }
    fn label(&self) -> String {
        "biased-centroid".into()
    }
    fn encode(&self, obs: &[&Observation]) -> Result<Vec<f32>> {
        Centroid { scale: 1.0 }.encode(obs)
    }
    fn predict(&self, z: &[f32], actions: &[[f32; 6]]) -> Vec<f32> {
        let exact = Centroid { scale: 1.0 }.predict(z, actions);
        exact
            .chunks(2)
            .flat_map(|p| [p[0] + self.bias[0], p[1] + self.bias[1]])
            .collect()
    }
}

/// Larger than one pull can move the latent (0.5 per axis).
const BIAS: [f32; 2] = [0.6, -0.6];

fn biased_mpc(zero: ZeroAction) -> MpcAgent {
    MpcAgent::new(
        Box::new(BiasedCentroid { bias: BIAS }),
        MpcConfig::default(),
    )
    .unwrap()
    .with_zero(zero)
}

#[test]
fn under_fair_scoring_a_biased_model_still_moves_toward_the_goal() {
    // the goal is 0.16 / 0.19 away in the latent: well inside one pull, but the bias is larger
    let (obs, goal) = (blob(30, 30), blob(35, 36));
    let [dv, du] = optimal(&obs, &goal);
    let start = squared_distance(&centroid(&obs), &centroid(&goal));

    // the exact hold wins against every biased candidate: the agent does nothing
    let mut exact = biased_mpc(ZeroAction::Exact);
    exact.reset(&context(goal.clone())).unwrap();
    let d = exact.act(&obs).unwrap();
    assert!(
        d.trace.stay,
        "exact scoring should hold here: {:?}",
        d.trace
    );
    assert!(d.trace.hold_cost.unwrap() <= d.trace.best_cost.unwrap());

    // relative scoring cancels the bias: the known optimal pull
    let mut relative = biased_mpc(ZeroAction::Relative);
    relative.reset(&context(goal.clone())).unwrap();
    let d = relative.act(&obs).unwrap();
    assert!(!d.trace.stay, "{:?}", d.trace);
    let a = d.action.0;
    assert!(
        (a[3] - dv).abs() < 0.1 && (a[4] - du).abs() < 0.1,
        "{a:?} vs optimum ({dv}, {du})"
    );
    assert!(d.trace.best_cost.unwrap() < 0.05 * start);
    assert_eq!(
        d.trace.hold_cost,
        Some(start),
        "the relative hold is exactly z"
    );

    // the thesis's form: the hold goes through the model too, so it pays the bias as well and
    // a pull wins (whose direction the bias still skews: only the relative form removes it)
    let mut model = biased_mpc(ZeroAction::Model);
    model.reset(&context(goal.clone())).unwrap();
    let d = model.act(&obs).unwrap();
    assert!(!d.trace.stay, "{:?}", d.trace);
    let held = [centroid(&obs)[0] + BIAS[0], centroid(&obs)[1] + BIAS[1]];
    let hold = d.trace.hold_cost.unwrap();
    assert!((hold - squared_distance(&held, &centroid(&goal))).abs() < 1e-5);

    // at the goal, relative scoring holds
    let mut relative = biased_mpc(ZeroAction::Relative);
    relative.reset(&context(goal.clone())).unwrap();
    assert!(relative.act(&goal).unwrap().trace.stay);
}

#[test]
fn the_zero_action_scoring_is_in_the_config() {
    let agent = biased_mpc(ZeroAction::Model);
    assert_eq!(agent.config()["zero"], "model");
    let agent = MpcAgent::new(Box::new(Centroid { scale: 1.0 }), MpcConfig::default()).unwrap();
    assert_eq!(agent.config()["zero"], "exact");
}

#[test]
fn a_hold_margin_makes_only_pulls_predicted_to_gain_more_than_it() {
    let (obs, goal) = (blob(30, 30), blob(35, 36));
    let start = squared_distance(&centroid(&obs), &centroid(&goal));
    let mpc = |margin: f32| {
        let mut a = MpcAgent::new(Box::new(Centroid { scale: 1.0 }), MpcConfig::default())
            .unwrap()
            .with_hold_margin(vec![margin])
            .unwrap();
        a.reset(&context(goal.clone())).unwrap();
        a
    };
    // the best pull predicts a gain of almost the whole start distance
    let d = mpc(0.0).act(&obs).unwrap();
    assert!(!d.trace.stay, "{:?}", d.trace);
    let gain = d.trace.hold_cost.unwrap() - d.trace.best_cost.unwrap();
    assert!(gain > 0.9 * start && gain <= start, "{gain} vs {start}");
    // a margin below that gain still pulls, one above it holds
    assert!(!mpc(0.5 * gain).act(&obs).unwrap().trace.stay);
    let held = mpc(1.01 * start).act(&obs).unwrap();
    assert!(held.trace.stay, "{:?}", held.trace);
    // the margin is in the record's config only when set
    assert_eq!(mpc(0.25).config()["hold_margin"], serde_json::json!([0.25]));
    assert!(mpc(0.0).config().get("hold_margin").is_none());
    // one margin per model, finite and not negative
    let agent = || MpcAgent::new(Box::new(Centroid { scale: 1.0 }), MpcConfig::default()).unwrap();
    let err = agent()
        .with_hold_margin(vec![-1.0])
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("-1") && err.contains("≥ 0"), "{err}");
    let err = agent()
        .with_hold_margin(vec![1.0, 2.0])
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("one per model"), "{err}");
}

#[test]
fn small_candidate_pulls_make_the_fine_correction_uniform_ones_hold_on() {
    // the goal is one pixel away: a pull of about 0.06, which 50 uniform candidates never hit
    let (obs, goal) = (blob(30, 30), blob(30, 31));
    let [dv, du] = optimal(&obs, &goal);
    let config = MpcConfig {
        candidates: 50,
        horizon: 1,
    };
    let act = |small: f32, seed: u64| {
        let mut a = MpcAgent::new(Box::new(Centroid { scale: 1.0 }), config)
            .unwrap()
            .with_small_pulls(small)
            .unwrap();
        a.reset(&EpisodeContext::single(goal.clone(), 20, seed))
            .unwrap();
        a.act(&obs).unwrap()
    };
    // about one in seven draws of 50 uniform candidates has one near enough to beat holding
    let uniform_holds = (0..10).filter(|&seed| act(0.0, seed).trace.stay).count();
    assert!(
        uniform_holds >= 7,
        "uniform candidates held in {uniform_holds} of 10"
    );
    for seed in 0..10 {
        let d = act(0.8, seed);
        assert!(!d.trace.stay, "seed {seed}: {:?}", d.trace);
        let a = d.action.0;
        assert!(
            (a[3] - dv).abs() < 0.05 && (a[4] - du).abs() < 0.05,
            "seed {seed}: {a:?} vs ({dv}, {du})"
        );
        let (cost, hold) = (d.trace.cost.unwrap(), d.trace.hold_cost.unwrap());
        assert!(cost < 0.5 * hold, "seed {seed}: {cost} vs hold {hold}");
    }
    // the share is in the record's search settings only when set
    let agent = |small: f32| {
        MpcAgent::new(Box::new(Centroid { scale: 1.0 }), config)
            .unwrap()
            .with_small_pulls(small)
    };
    assert_eq!(
        agent(0.3).unwrap().config()["search"]["small_pulls"],
        0.3f32
    );
    assert!(
        agent(0.0).unwrap().config()["search"]
            .get("small_pulls")
            .is_none()
    );
    let err = agent(2.0).err().unwrap().to_string();
    assert!(err.contains("between 0 and 1"), "{err}");
}

/// The centroid dynamics with a planning cost of its own: the squared distance of the
/// prediction to a fixed point, whatever the goal (as a goal critic overrides ‖ẑ′ − z_g‖²).
struct CostedCentroid {
    target: [f32; 2],
}

impl LatentModel for CostedCentroid {
    fn latent_size(&self) -> usize {
        2
    }
    fn label(&self) -> String {
        "centroid+cost".into()
    }
    fn encode(&self, obs: &[&Observation]) -> Result<Vec<f32>> {
        Centroid { scale: 1.0 }.encode(obs)
    }
    fn predict(&self, z: &[f32], actions: &[[f32; 6]]) -> Vec<f32> {
        Centroid { scale: 1.0 }.predict(z, actions)
    }
    fn cost(&self, z: &[f32], next: &[f32], actions: &[[f32; 6]], _goal: &[f32]) -> Vec<f32> {
        assert_eq!(z.len(), next.len(), "one start latent per candidate");
        assert_eq!(next.len(), 2 * actions.len());
        next.chunks(2)
            .map(|n| squared_distance(n, &self.target))
            .collect()
    }
}

#[test]
fn the_planner_orders_candidates_and_the_hold_by_the_models_own_cost() {
    let (obs, goal, elsewhere) = (blob(20, 20), blob(30, 36), blob(30, 28));
    let target = centroid(&elsewhere);
    let model = CostedCentroid { target };
    let mut agent = MpcAgent::new(Box::new(model), MpcConfig::default()).unwrap();
    agent.reset(&context(goal.clone())).unwrap();
    // it heads for the cost's optimum, not the goal's latent
    let d = agent.act(&obs).unwrap();
    let [dv, du] = optimal(&obs, &elsewhere);
    assert!(
        (d.action.0[3] - dv).abs() < 0.1 && (d.action.0[4] - du).abs() < 0.1,
        "{:?} vs the cost's optimum ({dv}, {du})",
        d.action
    );
    assert!(d.trace.cost.unwrap() < 0.01);
    // and holds there, though the goal is elsewhere: the hold is scored by the same cost
    let d = agent.act(&elsewhere).unwrap();
    assert!(d.trace.stay, "{:?}", d.trace);
    assert_eq!(d.trace.hold_cost, Some(0.0));
    assert!(d.trace.distance.unwrap() > 0.05, "the goal is not reached");
}
