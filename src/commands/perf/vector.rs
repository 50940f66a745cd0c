//! `drape perf vector`: vector-env scaling — the same trajectories (env seed i, random picks on
//! the mask from stream 7 + i) played one after another in single envs and together in a
//! `VectorEnv` of N sub-environments on a pool of T threads, step by step in turn; pick-pulls
//! per second of both, the speed-up, and the most a synchronous vector step allows given the
//! measured step times.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Result, bail};
use clap::Args;
use drape_envs::wrappers::{CallClock, Timed};
use drape_envs::{AutoReset, Env, EnvConfig, PickPullSpace, VectorEnv, make};
use rand::SeedableRng;
use serde_json::json;

/// Options of `drape perf vector`.
#[derive(Debug, Args)]
pub struct PerfVectorArgs {
    /// Environment id.
    #[arg(long, default_value = "drape/FlattenRope-v0")]
    pub env: String,
    /// Worker threads of the vector env (the baseline plays every trajectory one after another
    /// in one env on one thread).
    #[arg(long, default_value_t = std::thread::available_parallelism().map_or(2, |n| n.get()))]
    pub threads: usize,
    /// Sub-environments of the vector env, one row each (comma-separated); default one per
    /// thread and four per thread. More sub-environments than threads even out the pulls'
    /// unequal durations at the vector step's barrier.
    #[arg(long, value_delimiter = ',')]
    pub envs: Vec<usize>,
    /// Vector steps timed per run.
    #[arg(long, default_value_t = 40)]
    pub steps: usize,
    /// Rounds, each playing every row once (both sides step by step in turn, so a host whose
    /// speed drifts slows them alike); the report gives medians over rounds.
    #[arg(long, default_value_t = 3)]
    pub rounds: usize,
    /// Write the numbers as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

/// One row of one round: the same `n` trajectories (env seed `i`, random picks on the mask
/// from the stream `7 + i`) stepped one after another in single envs and together in a vector
/// env of `n` on `threads` threads, interleaved step by step (every single env's pull `s`,
/// then the vector's step `s`), so a host whose speed drifts slows both sides alike. Returns
/// every single pull's duration per trajectory, the vector steps' summed wall time (s) and the
/// summed time of the vector's pulls on its worker threads (s).
fn interleaved(
    id: &str,
    n: usize,
    threads: usize,
    steps: usize,
) -> Result<(Vec<Vec<f64>>, f64, f64)> {
    let mut singles = (0..n)
        .map(|_| make(id, &EnvConfig::default()))
        .collect::<drape_envs::Result<Vec<_>>>()?;
    let mut single_obs = singles
        .iter_mut()
        .enumerate()
        .map(|(i, e)| e.reset(Some(i as u64)).map(|(o, _)| o))
        .collect::<drape_envs::Result<Vec<_>>>()?;
    // each sub-env adds its own calls' time on its worker thread
    let busy = CallClock::new();
    let mut venv = VectorEnv::with_threads(n, threads, AutoReset::NextStep, |_| {
        Ok(Timed::new(make(id, &EnvConfig::default())?, &busy))
    })?;
    let (mut obs, _) = venv.reset(Some(0))?;
    busy.clear();
    let rngs = || -> Vec<_> {
        (0..n)
            .map(|i| rand_chacha::ChaCha8Rng::seed_from_u64(7 + i as u64))
            .collect()
    };
    let (mut single_rngs, mut rngs) = (rngs(), rngs());
    let mut durations = vec![Vec::with_capacity(steps); n];
    let mut ended = vec![false; n];
    let mut wall = 0.0;
    for _ in 0..steps {
        for (i, env) in singles.iter_mut().enumerate() {
            let action = PickPullSpace.sample_on_mask(&single_obs[i], &mut single_rngs[i]);
            let t = Instant::now();
            // as the vector env's default autoreset: the step after an episode's end resets
            if ended[i] {
                single_obs[i] = env.reset(None)?.0;
                ended[i] = false;
            } else {
                let step = env.step(&action)?;
                ended[i] = step.terminated || step.truncated;
                single_obs[i] = step.obs;
            }
            durations[i].push(t.elapsed().as_secs_f64());
        }
        let actions: Vec<_> = obs
            .iter()
            .zip(&mut rngs)
            .map(|(o, rng)| PickPullSpace.sample_on_mask(o, rng))
            .collect();
        let t = Instant::now();
        obs = venv.step(&actions)?.obs;
        wall += t.elapsed().as_secs_f64();
        if obs != single_obs {
            bail!(
                "the vector env's sub-environments left the single envs' trajectories: the two sides no longer do the same work"
            );
        }
    }
    Ok((durations, wall, busy.seconds()))
}

/// How long one vector step takes on `threads` threads that each take the next
/// sub-environment in index order when free (the pool's order), given each one's step time.
fn makespan(durations: &[f64], threads: usize) -> f64 {
    let mut free_at = vec![0.0_f64; threads.max(1)];
    for &d in durations {
        let first = free_at
            .iter_mut()
            .min_by(|a, b| a.total_cmp(b))
            .expect("at least one thread");
        *first += d;
    }
    free_at.into_iter().fold(0.0, f64::max)
}

/// The median of some numbers.
fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    let n = xs.len();
    if n % 2 == 1 {
        xs[n / 2]
    } else {
        (xs[n / 2 - 1] + xs[n / 2]) / 2.0
    }
}

/// One row's numbers from one round.
struct Round {
    one: f64,
    many: f64,
    bound: f64,
    /// The vector's pulls on the worker threads over the same pulls in single envs: above 1
    /// when the threads slow each other's physics (shared caches, memory, the host).
    slowdown: f64,
    /// The worker threads' share of the vector steps' wall time spent without a pull.
    idle: f64,
}

pub fn run(args: &PerfVectorArgs) -> Result<()> {
    // an unknown id fails here, with the list of ids, before any thread starts
    make(&args.env, &EnvConfig::default())?;
    let t = args.threads;
    if t == 0 || args.steps == 0 || args.rounds == 0 {
        bail!("--threads, --steps and --rounds must each be at least 1");
    }
    let rows = if args.envs.is_empty() {
        vec![t, 4 * t]
    } else {
        args.envs.clone()
    };
    if rows.contains(&0) {
        bail!(
            "--envs {:?} holds 0; every row needs at least 1 sub-environment",
            rows
        );
    }
    let mut rounds: Vec<Vec<Round>> = rows.iter().map(|_| Vec::new()).collect();
    for r in 0..args.rounds {
        for (row, &n) in rows.iter().enumerate() {
            eprintln!(
                "[perf vector] round {}/{}: {n} trajectories of {} pick-pulls, one after another and on {t} threads",
                r + 1,
                args.rounds,
                args.steps
            );
            let (durations, wall, busy) = interleaved(&args.env, n, t, args.steps)?;
            let serial: f64 = durations.iter().flatten().sum();
            // A vector step waits for its slowest thread: even with free cores the speed-up
            // cannot exceed the summed step times over the summed per-step makespans.
            let slowest: f64 = (0..args.steps)
                .map(|s| {
                    let step: Vec<f64> = durations.iter().map(|d| d[s]).collect();
                    makespan(&step, t.min(n))
                })
                .sum();
            let pulls = (args.steps * n) as f64;
            rounds[row].push(Round {
                one: pulls / serial,
                many: pulls / wall,
                bound: serial / slowest,
                slowdown: busy / serial,
                idle: 1.0 - busy / (wall * t.min(n) as f64),
            });
        }
    }
    let mut out = Vec::new();
    for (&n, rs) in rows.iter().zip(&rounds) {
        let one = median(rs.iter().map(|r| r.one).collect());
        let many = median(rs.iter().map(|r| r.many).collect());
        let scaling = median(rs.iter().map(|r| r.many / r.one).collect());
        let bound = median(rs.iter().map(|r| r.bound).collect());
        let slowdown = median(rs.iter().map(|r| r.slowdown).collect());
        let idle = median(rs.iter().map(|r| r.idle).collect());
        println!(
            "{}: {n} sub-environments on {t} threads, {} pick-pulls each: one after another {one:.1} pick-pulls/s, together {many:.1} pick-pulls/s: scaling {scaling:.2}× (ideal {}; {bound:.2}× is the most a synchronous step allows with these step times); in the vector a pull took {slowdown:.2}× as long as alone, and the threads were idle {:.0} % of the steps' time; medians of {} rounds",
            args.env,
            args.steps,
            t.min(n),
            100.0 * idle,
            args.rounds,
        );
        out.push(json!({"envs": n, "one_per_s": one, "many_per_s": many, "scaling": scaling, "sync_bound": bound,
            "pull_slowdown": slowdown, "idle_share": idle,
            "rounds": rs.iter().map(|r| json!({"one_per_s": r.one, "many_per_s": r.many, "sync_bound": r.bound,
                "pull_slowdown": r.slowdown, "idle_share": r.idle})).collect::<Vec<_>>()}));
    }
    if let Some(p) = &args.json {
        let j = json!({"env": args.env, "threads": t, "steps": args.steps, "rows": out});
        std::fs::write(p, serde_json::to_string_pretty(&j)?)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::makespan;

    #[test]
    fn the_pool_takes_sub_environments_in_order_when_a_thread_is_free() {
        // one thread per sub-environment: the slowest decides
        assert_eq!(makespan(&[1.0, 3.0], 2), 3.0);
        // 1 and 3 start; the 2 goes to the thread free at 1; 3 and 3 end together
        assert_eq!(makespan(&[1.0, 3.0, 2.0], 2), 3.0);
        assert_eq!(makespan(&[1.0, 1.0, 1.0, 1.0], 2), 2.0);
        assert_eq!(makespan(&[2.0, 1.0], 1), 3.0);
    }
}
