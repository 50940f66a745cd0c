//! Search over action sequences: random shooting (one round of sampled candidates) and the
//! cross-entropy method (rounds that refit a Gaussian to the best candidates). The cost of a
//! batch of candidates comes from a callback, so the same search plans through a learned
//! latent model ([`LatentAgent`](super::LatentAgent)) or through the true simulator
//! ([`TrueDynamicsCem`](super::TrueDynamicsCem)).

use rand::Rng;
use rand_distr::{Distribution, Normal};
use serde::{Deserialize, Serialize};

use super::error::{AgentError, Result};
use super::picks::MaskPicks;

/// Settings of a search. Random shooting is `iterations = 1`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SearchConfig {
    /// Candidate sequences per round (the thesis: 1000).
    pub population: usize,
    /// Best candidates the Gaussian is refitted to after a round (CEM only).
    pub elites: usize,
    /// Rounds (1 = random shooting).
    pub iterations: usize,
    /// Actions per candidate sequence (the look-ahead n; the thesis baseline: 1).
    pub horizon: usize,
    /// Smallest standard deviation of a refitted Gaussian, so the search keeps exploring.
    pub min_std: f32,
    /// Share of the first round's candidate actions whose pull is shrunk to a small pull
    /// ([`SMALL_PULL_SCALE`](super::SMALL_PULL_SCALE) of its length), so fine corrections are
    /// proposed: a uniform pull is shorter than a tenth of its range in about 1 % of draws.
    /// 0 (the default) draws every pull uniformly, as the thesis does; left out of records then.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub small_pulls: f32,
}

fn is_zero(x: &f32) -> bool {
    *x == 0.0
}

impl SearchConfig {
    /// Random shooting: `candidates` sequences of `horizon` actions, one round.
    pub fn shooting(candidates: usize, horizon: usize) -> Self {
        Self {
            population: candidates,
            elites: 1,
            iterations: 1,
            horizon,
            min_std: 0.05,
            small_pulls: 0.0,
        }
    }

    /// The cross-entropy method.
    pub fn cem(population: usize, elites: usize, iterations: usize, horizon: usize) -> Self {
        Self {
            population,
            elites,
            iterations,
            horizon,
            min_std: 0.05,
            small_pulls: 0.0,
        }
    }

    /// The same search with a share `small_pulls` of small candidate pulls.
    pub fn with_small_pulls(self, small_pulls: f32) -> Self {
        Self {
            small_pulls,
            ..self
        }
    }

    /// Checks that every setting is usable.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: &str| Err(AgentError::Config(what.into()));
        if self.population == 0 {
            return bad("population (candidates) must be at least 1");
        }
        if self.iterations == 0 {
            return bad("iterations must be at least 1");
        }
        if self.horizon == 0 {
            return bad("horizon must be at least 1 action");
        }
        if self.iterations > 1 && (self.elites == 0 || self.elites > self.population) {
            return bad("elites must be between 1 and the population");
        }
        if !(self.min_std.is_finite() && self.min_std > 0.0) {
            return bad("min_std must be a positive number");
        }
        if !(0.0..=1.0).contains(&self.small_pulls) {
            return bad("the share of small pulls must be between 0 and 1");
        }
        Ok(())
    }
}

/// The best sequence found.
#[derive(Debug, Clone, PartialEq)]
pub struct Best {
    /// Its actions, `horizon` of them.
    pub sequence: Vec<[f32; 6]>,
    /// Its cost.
    pub cost: f32,
}

/// Runs the search. `cost` gets a round's candidates — `population × horizon` actions, one
/// sequence after the other — and returns one cost per sequence (lower is better). Picks are
/// drawn from (first round) or snapped to (later rounds) the object pixels in `picks`.
pub fn search<R, F>(
    config: &SearchConfig,
    picks: &MaskPicks,
    rng: &mut R,
    mut cost: F,
) -> Result<Best>
where
    R: Rng + ?Sized,
    F: FnMut(&[[f32; 6]]) -> Result<Vec<f32>>,
{
    config.validate()?;
    let (n, h) = (config.population, config.horizon);
    let mut best: Option<Best> = None;
    let mut gaussian: Option<(Vec<f32>, Vec<f32>)> = None;
    for _ in 0..config.iterations {
        let actions: Vec<[f32; 6]> = match &gaussian {
            None => (0..n * h)
                .map(|_| picks.sample_candidate(rng, config.small_pulls).0)
                .collect(),
            Some((mean, std)) => (0..n)
                .flat_map(|_| sample_sequence(mean, std, picks, rng))
                .collect(),
        };
        let costs = cost(&actions)?;
        debug_assert_eq!(costs.len(), n);
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&a, &b| costs[a].total_cmp(&costs[b]));
        let top = order[0];
        if best.as_ref().is_none_or(|b| costs[top] < b.cost) {
            best = Some(Best {
                sequence: actions[top * h..(top + 1) * h].to_vec(),
                cost: costs[top],
            });
        }
        let elites: Vec<&[[f32; 6]]> = order[..config.elites.min(n)]
            .iter()
            .map(|&i| &actions[i * h..(i + 1) * h])
            .collect();
        gaussian = Some(fit(&elites, config.min_std));
    }
    Ok(best.expect("at least one round ran"))
}

fn sample_sequence<R: Rng + ?Sized>(
    mean: &[f32],
    std: &[f32],
    picks: &MaskPicks,
    rng: &mut R,
) -> Vec<[f32; 6]> {
    mean.chunks(6)
        .zip(std.chunks(6))
        .map(|(m, s)| {
            let mut a: [f32; 6] = std::array::from_fn(|i| {
                let x = Normal::new(m[i], s[i]).map_or(m[i], |d| d.sample(rng));
                x.clamp(-1.0, 1.0)
            });
            (a[0], a[1]) = picks.snap((a[0], a[1]));
            a
        })
        .collect()
}

fn fit(elites: &[&[[f32; 6]]], min_std: f32) -> (Vec<f32>, Vec<f32>) {
    let dims = elites[0].len() * 6;
    let n = elites.len() as f32;
    let flat = |e: &[[f32; 6]], i: usize| e[i / 6][i % 6];
    let mean: Vec<f32> = (0..dims)
        .map(|i| elites.iter().map(|e| flat(e, i)).sum::<f32>() / n)
        .collect();
    let std = (0..dims)
        .map(|i| {
            let var = elites
                .iter()
                .map(|e| (flat(e, i) - mean[i]).powi(2))
                .sum::<f32>()
                / n;
            var.sqrt().max(min_std)
        })
        .collect();
    (mean, std)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::SMALL_PULL_SCALE;
    use drape_envs::Observation;
    use rand::SeedableRng;

    fn everywhere() -> MaskPicks {
        let mut obs = Observation::blank(64, 64);
        obs.mask.fill(1);
        MaskPicks::new(&obs)
    }

    /// Cost: distance of the summed displacements (Δv, Δu) to a target.
    fn reach(target: [f32; 2], h: usize) -> impl FnMut(&[[f32; 6]]) -> Result<Vec<f32>> {
        move |actions| {
            Ok(actions
                .chunks(h)
                .map(|seq| {
                    let (dv, du) = seq.iter().fold((0.0, 0.0), |s, a| (s.0 + a[3], s.1 + a[4]));
                    (dv - target[0]).powi(2) + (du - target[1]).powi(2)
                })
                .collect())
        }
    }

    #[test]
    fn cem_gets_closer_than_one_round_of_the_same_budget() {
        let picks = everywhere();
        let target = [0.7, -0.4];
        let mut shooting = 0.0;
        let mut cem = 0.0;
        for seed in 0..10 {
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
            let s = search(
                &SearchConfig::shooting(60, 1),
                &picks,
                &mut rng,
                reach(target, 1),
            )
            .unwrap();
            let c = search(
                &SearchConfig::cem(20, 4, 3, 1),
                &picks,
                &mut rng,
                reach(target, 1),
            )
            .unwrap();
            shooting += s.cost;
            cem += c.cost;
        }
        assert!(cem < shooting * 0.5, "cem {cem} vs shooting {shooting}");
    }

    #[test]
    fn longer_horizons_reach_targets_one_action_cannot() {
        let picks = everywhere();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let best = search(
            &SearchConfig::cem(200, 20, 5, 2),
            &picks,
            &mut rng,
            reach([1.6, 1.6], 2),
        )
        .unwrap();
        assert_eq!(best.sequence.len(), 2);
        assert!(best.cost < 0.05, "{best:?}");
    }

    #[test]
    fn bad_settings_are_refused() {
        let picks = everywhere();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
        for config in [
            SearchConfig::shooting(0, 1),
            SearchConfig::shooting(10, 0),
            SearchConfig::cem(10, 11, 2, 1),
            SearchConfig::shooting(10, 1).with_small_pulls(1.5),
            SearchConfig::shooting(10, 1).with_small_pulls(f32::NAN),
        ] {
            let err = search(&config, &picks, &mut rng, reach([0.0, 0.0], 1)).unwrap_err();
            assert!(matches!(err, AgentError::Config(_)), "{err}");
        }
    }

    /// Every candidate action of one shooting round.
    fn candidates(config: &SearchConfig, seed: u64) -> Vec<[f32; 6]> {
        let mut seen = Vec::new();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        search(config, &everywhere(), &mut rng, |actions| {
            seen.extend_from_slice(actions);
            Ok(vec![0.0; actions.len()])
        })
        .unwrap();
        seen
    }

    #[test]
    fn without_small_pulls_the_candidates_are_the_uniform_draws() {
        let picks = everywhere();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let uniform: Vec<[f32; 6]> = (0..50).map(|_| picks.sample_action(&mut rng).0).collect();
        assert_eq!(candidates(&SearchConfig::shooting(50, 1), 5), uniform);
    }

    #[test]
    fn small_pulls_come_in_the_share_asked_for_and_keep_pick_and_height() {
        let pull = |a: &[f32; 6]| a[3].abs().max(a[4].abs());
        let all = candidates(&SearchConfig::shooting(400, 1).with_small_pulls(1.0), 9);
        assert!(all.iter().all(|a| pull(a) <= SMALL_PULL_SCALE), "{all:?}");
        assert!(
            all.iter().any(|a| a[2].abs() > 0.5),
            "the height is not shrunk"
        );
        let half = candidates(&SearchConfig::shooting(400, 1).with_small_pulls(0.5), 9);
        let small = half.iter().filter(|a| pull(a) <= SMALL_PULL_SCALE).count();
        // 200 expected, plus about 1 % of the uniform ones; ± 4 sd
        assert!((160..=245).contains(&small), "{small} of 400 small");
    }

    #[test]
    fn small_pulls_find_fine_corrections_the_uniform_draws_miss() {
        let picks = everywhere();
        let target = [0.03, -0.02];
        let (mut uniform, mut mixed) = (0.0, 0.0);
        for seed in 0..20 {
            let run = |config: SearchConfig| {
                let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
                search(&config, &picks, &mut rng, reach(target, 1))
                    .unwrap()
                    .cost
            };
            uniform += run(SearchConfig::shooting(100, 1));
            mixed += run(SearchConfig::shooting(100, 1).with_small_pulls(0.3));
        }
        assert!(mixed < uniform * 0.2, "mixed {mixed} vs uniform {uniform}");
    }
}
