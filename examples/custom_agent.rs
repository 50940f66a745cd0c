//! A user-written agent in a few lines: pull the object pixel that lies outside the goal's
//! mask towards the goal pixel nearest to it, then run it on a task and compare with random.
//!
//! ```sh
//! cargo run --release --example custom_agent -- drape/SmoothCloth-v0 10
//! ```

use drape_agents::control::{
    Agent, Decision, EpisodeContext, EpisodeSeeds, RandomAgent, Result, run_episode,
};
use drape_envs::{EnvConfig, Observation, PickPull, make};
use serde_json::{Value, json};

/// Greedy mask matching: grab the object pixel farthest outside the goal mask and pull it to
/// the nearest goal pixel.
#[derive(Default)]
struct MaskMatcher {
    goal: Option<Observation>,
}

impl Agent for MaskMatcher {
    fn name(&self) -> String {
        "mask-matcher".into()
    }

    fn config(&self) -> Value {
        json!({})
    }

    fn reset(&mut self, episode: &EpisodeContext) -> Result<()> {
        self.goal = episode.subgoals.last().cloned();
        Ok(())
    }

    fn act(&mut self, obs: &Observation) -> Result<Decision> {
        let goal = self.goal.as_ref().expect("reset gives the goal");
        let pixels = |o: &Observation, want: bool| -> Vec<(usize, usize)> {
            o.mask
                .indexed_iter()
                .filter(|(_, m)| (**m != 0) == want)
                .map(|(ix, _)| ix)
                .collect()
        };
        let targets = pixels(goal, true);
        let d2 = |a: (usize, usize), b: (usize, usize)| {
            (a.0.abs_diff(b.0).pow(2) + a.1.abs_diff(b.1).pow(2)) as f32
        };
        let nearest = |p: (usize, usize)| {
            targets
                .iter()
                .copied()
                .min_by(|a, b| d2(p, *a).total_cmp(&d2(p, *b)))
        };
        // the object pixel farthest from the goal, and the goal pixel nearest to it
        let (pick, place) = pixels(obs, true)
            .into_iter()
            .filter_map(|p| nearest(p).map(|q| (p, q)))
            .max_by(|a, b| d2(a.0, a.1).total_cmp(&d2(b.0, b.1)))
            .unwrap_or(((0, 0), (0, 0)));
        let (w, h) = (obs.width(), obs.height());
        let (u, v) = PickPull::normalised_pixel(pick.1, pick.0, w, h);
        let (pu, pv) = PickPull::normalised_pixel(place.1, place.0, w, h);
        // the pull is γ·(Δu, Δv) metres; on the cloth table γ is about one normalised image unit
        let action = PickPull::new(
            u,
            v,
            -1.0,
            (pv - v).clamp(-1.0, 1.0),
            (pu - u).clamp(-1.0, 1.0),
            0.0,
        );
        Ok(Decision::plain(action, 0, 0))
    }
}

fn main() -> std::result::Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let id = args.next().unwrap_or_else(|| "drape/SmoothCloth-v0".into());
    let actions: usize = args.next().map_or(Ok(10), |a| a.parse())?;
    let mut env = make(&id, &EnvConfig::default())?;
    for agent in [
        &mut MaskMatcher::default() as &mut dyn Agent,
        &mut RandomAgent::new(),
    ] {
        let out = run_episode(
            &mut env,
            agent,
            EpisodeSeeds { env: 1, agent: 1 },
            Some(actions),
        )?;
        println!(
            "{:>12} on {id}: IoU {:.3} → {:.3} after {} actions",
            agent.name(),
            out.start_iou,
            out.final_iou,
            out.steps.len()
        );
    }
    Ok(())
}
