//! `VectorEnv`: several environments stepped in parallel on a pool of worker threads, with an
//! explicit autoreset mode (Gymnasium 1.x `AutoresetMode`).
//!
//! Seeding follows Gymnasium: `reset(Some(s))` seeds sub-environment `i` with `s + i`, so a
//! vector run is reproducible and its sub-environments differ.
//!
//! The pool may hold fewer threads than there are sub-environments: a step hands every
//! sub-environment to the pool as one job, and a thread that is done takes the next. A vector
//! step waits for its slowest sub-environment, and pick-pulls differ several-fold in duration
//! (a pull that drags the object settles longer), so with one sub-environment per thread the
//! threads idle at the barrier; with several per thread the long and short pulls even out.
//! Which thread steps a sub-environment never changes what it returns: its whole state moves
//! with it.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::mpsc::{Receiver, Sender, channel};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;

use crate::env::{Env, Info, Step};
use crate::error::{EnvError, Result};

/// What happens to a sub-environment whose episode ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum AutoReset {
    /// Gymnasium's default: the next `step` resets it (its action is ignored) and returns the
    /// reset observation with reward 0 and both flags false.
    NextStep,
    /// It is reset within the same `step`: the returned observation is the reset one and the
    /// final observation is in [`VectorStep::final_obs`].
    SameStep,
    /// Never: the caller must call [`VectorEnv::reset_one`]; stepping it again is an error.
    Disabled,
}

/// Results of one vector step, one entry per sub-environment.
#[derive(Debug, Clone)]
pub struct VectorStep<O> {
    /// Observations.
    pub obs: Vec<O>,
    /// Rewards.
    pub rewards: Vec<f64>,
    /// Terminated flags.
    pub terminated: Vec<bool>,
    /// Truncated flags.
    pub truncated: Vec<bool>,
    /// Infos. With [`AutoReset::SameStep`], a sub-environment that was reset within the step
    /// reports its reset info here (as Gymnasium's `SyncVectorEnv` does) and the ended step's
    /// info in [`VectorStep::final_infos`].
    pub infos: Vec<Info>,
    /// With [`AutoReset::SameStep`]: the last observation of episodes that ended in this step.
    pub final_obs: Vec<Option<O>>,
    /// With [`AutoReset::SameStep`]: the info of the step that ended an episode.
    pub final_infos: Vec<Option<Info>>,
}

enum Command<A> {
    Reset(Option<u64>),
    Step(A),
}

/// `(obs, reward, terminated, truncated, info, the ended episode's last obs and info)`.
type Reply<O> = Result<(O, f64, bool, bool, Info, Option<(O, Info)>)>;

/// A sub-environment handed to the pool with what to do with it.
struct Job<E: Env> {
    index: usize,
    env: E,
    command: Command<E::Act>,
}

/// A job's outcome: the sub-environment back (none if its call panicked) and its reply.
struct Done<E: Env> {
    index: usize,
    env: Option<E>,
    reply: Reply<E::Obs>,
}

/// Environments stepped on a pool of worker threads.
pub struct VectorEnv<E: Env> {
    /// The sub-environments between calls; `None` for one lost to a panic.
    envs: Vec<Option<E>>,
    jobs: Option<Sender<Job<E>>>,
    results: Receiver<Done<E>>,
    handles: Vec<JoinHandle<()>>,
    mode: AutoReset,
    done: Vec<bool>,
}

impl<E> VectorEnv<E>
where
    E: Env + 'static,
    E::Obs: Send + 'static,
    E::Act: Send + 'static,
{
    /// Builds `n` environments with `factory(i)`, stepped on one thread per environment up to
    /// the machine's available parallelism (the rest share those threads).
    pub fn new<F>(n: usize, mode: AutoReset, factory: F) -> Result<Self>
    where
        F: Fn(usize) -> Result<E>,
    {
        let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
        Self::with_threads(n, n.min(cores).max(1), mode, factory)
    }

    /// Builds `n` environments with `factory(i)`, stepped on a pool of `threads` worker threads
    /// (more threads than environments would idle, so at most `n` start). Several environments
    /// per thread balance the pulls' unequal durations (see the module's docs).
    pub fn with_threads<F>(n: usize, threads: usize, mode: AutoReset, factory: F) -> Result<Self>
    where
        F: Fn(usize) -> Result<E>,
    {
        if threads == 0 {
            return Err(EnvError::Config(
                "threads = 0 is not allowed; a vector env needs at least 1 worker thread".into(),
            ));
        }
        let envs = (0..n)
            .map(|i| factory(i).map(Some))
            .collect::<Result<Vec<_>>>()?;
        let (jobs, job_rx) = channel::<Job<E>>();
        let (result_tx, results) = channel::<Done<E>>();
        let job_rx = Arc::new(Mutex::new(job_rx));
        let mut handles = Vec::new();
        for t in 0..threads.min(n) {
            let (job_rx, result_tx) = (Arc::clone(&job_rx), result_tx.clone());
            let handle = std::thread::Builder::new()
                .name(format!("drape-env-{t}"))
                .spawn(move || serve(mode, &job_rx, &result_tx))
                .map_err(|e| EnvError::Config(format!("could not start worker thread {t}: {e}")))?;
            handles.push(handle);
        }
        Ok(Self {
            envs,
            jobs: Some(jobs),
            results,
            handles,
            mode,
            done: vec![false; n],
        })
    }

    /// Number of sub-environments.
    pub fn len(&self) -> usize {
        self.envs.len()
    }

    /// Whether there are no sub-environments.
    pub fn is_empty(&self) -> bool {
        self.envs.is_empty()
    }

    /// Worker threads in the pool.
    pub fn threads(&self) -> usize {
        self.handles.len()
    }

    /// The autoreset mode.
    pub fn mode(&self) -> AutoReset {
        self.mode
    }

    /// Resets every sub-environment; `Some(s)` seeds sub-environment `i` with `s + i`.
    pub fn reset(&mut self, seed: Option<u64>) -> Result<(Vec<E::Obs>, Vec<Info>)> {
        let commands = (0..self.len())
            .map(|i| Command::Reset(seed.map(|s| s + i as u64)))
            .collect();
        let mut obs = Vec::with_capacity(self.len());
        let mut infos = Vec::with_capacity(self.len());
        for (i, reply) in self.run(commands)?.into_iter().enumerate() {
            let (o, _, _, _, info, _) = reply?;
            obs.push(o);
            infos.push(info);
            self.done[i] = false;
        }
        Ok((obs, infos))
    }

    /// Resets sub-environment `i` alone (needed with [`AutoReset::Disabled`]).
    pub fn reset_one(&mut self, i: usize, seed: Option<u64>) -> Result<(E::Obs, Info)> {
        if i >= self.len() {
            return Err(EnvError::Config(format!(
                "sub-environment {i} does not exist; this vector env has {} (0 to {})",
                self.len(),
                self.len().saturating_sub(1)
            )));
        }
        let env = self.envs[i].take().ok_or(EnvError::WorkerLost(i))?;
        self.submit(i, env, Command::Reset(seed))?;
        let (o, _, _, _, info, _) = self.collect(1)?.pop().ok_or(EnvError::WorkerLost(i))?.1?;
        self.done[i] = false;
        Ok((o, info))
    }

    /// Steps every sub-environment with its action, in parallel.
    pub fn step(&mut self, actions: &[E::Act]) -> Result<VectorStep<E::Obs>> {
        if actions.len() != self.len() {
            return Err(EnvError::Config(format!(
                "{} actions given for {} sub-environments; give one per sub-environment",
                actions.len(),
                self.len()
            )));
        }
        let commands = actions
            .iter()
            .enumerate()
            .map(|(i, a)| {
                if self.done[i] && self.mode == AutoReset::NextStep {
                    Command::Reset(None)
                } else {
                    Command::Step(a.clone())
                }
            })
            .collect();
        let n = self.len();
        let mut out = VectorStep {
            obs: Vec::with_capacity(n),
            rewards: vec![],
            terminated: vec![],
            truncated: vec![],
            infos: vec![],
            final_obs: vec![],
            final_infos: vec![],
        };
        for (i, reply) in self.run(commands)?.into_iter().enumerate() {
            let (o, r, term, trunc, info, fin) = reply?;
            out.obs.push(o);
            out.rewards.push(r);
            out.terminated.push(term);
            out.truncated.push(trunc);
            out.infos.push(info);
            let (fin_obs, fin_info) = fin.unzip();
            out.final_obs.push(fin_obs);
            out.final_infos.push(fin_info);
            self.done[i] = (term || trunc) && self.mode != AutoReset::SameStep;
        }
        Ok(out)
    }

    /// Hands sub-environment `i` its command on the pool, and returns every reply in index
    /// order once all have come back (so no reply is left behind for a later call, even when
    /// one of them is an error).
    fn run(&mut self, commands: Vec<Command<E::Act>>) -> Result<Vec<Reply<E::Obs>>> {
        if let Some(lost) = self.envs.iter().position(Option::is_none) {
            return Err(EnvError::WorkerLost(lost));
        }
        let n = commands.len();
        for (i, command) in commands.into_iter().enumerate() {
            let env = self.envs[i].take().ok_or(EnvError::WorkerLost(i))?;
            self.submit(i, env, command)?;
        }
        let mut replies: Vec<Option<Reply<E::Obs>>> = (0..n).map(|_| None).collect();
        for (i, reply) in self.collect(n)? {
            replies[i] = Some(reply);
        }
        Ok(replies
            .into_iter()
            .enumerate()
            .map(|(i, r)| r.unwrap_or(Err(EnvError::WorkerLost(i))))
            .collect())
    }

    fn submit(&mut self, index: usize, env: E, command: Command<E::Act>) -> Result<()> {
        let jobs = self.jobs.as_ref().ok_or(EnvError::WorkerLost(index))?;
        jobs.send(Job {
            index,
            env,
            command,
        })
        .map_err(|e| {
            // no worker is left to take it: keep the environment, report the pool's end
            self.envs[index] = Some(e.0.env);
            EnvError::WorkerLost(index)
        })
    }

    /// Waits for `count` jobs to come back, puts their environments back, and returns the
    /// replies with their sub-environment's index.
    fn collect(&mut self, count: usize) -> Result<Vec<(usize, Reply<E::Obs>)>> {
        let mut replies = Vec::with_capacity(count);
        for _ in 0..count {
            let done = self.results.recv().map_err(|_| EnvError::WorkerLost(0))?;
            self.envs[done.index] = done.env;
            replies.push((done.index, done.reply));
        }
        Ok(replies)
    }
}

/// A worker's loop: take the next job, run its command, send the environment back.
fn serve<E: Env>(mode: AutoReset, jobs: &Mutex<Receiver<Job<E>>>, results: &Sender<Done<E>>) {
    loop {
        // the lock is held only while waiting for the next job, never while stepping
        let job = match jobs.lock() {
            Ok(rx) => rx.recv(),
            Err(_) => return,
        };
        let Ok(Job {
            index,
            mut env,
            command,
        }) = job
        else {
            return; // the vector env was dropped
        };
        let done = match catch_unwind(AssertUnwindSafe(|| execute(&mut env, mode, command))) {
            Ok(reply) => Done {
                index,
                env: Some(env),
                reply,
            },
            Err(_) => Done {
                index,
                env: None,
                reply: Err(EnvError::WorkerLost(index)),
            },
        };
        if results.send(done).is_err() {
            return;
        }
    }
}

fn execute<E: Env>(env: &mut E, mode: AutoReset, command: Command<E::Act>) -> Reply<E::Obs> {
    match command {
        Command::Reset(seed) => env
            .reset(seed)
            .map(|(o, info)| (o, 0.0, false, false, info, None)),
        Command::Step(a) => env.step(&a).and_then(
            |Step {
                 obs,
                 reward,
                 terminated,
                 truncated,
                 info,
             }| {
                if mode == AutoReset::SameStep && (terminated || truncated) {
                    let (reset_obs, reset_info) = env.reset(None)?;
                    Ok((
                        reset_obs,
                        reward,
                        terminated,
                        truncated,
                        reset_info,
                        Some((obs, info)),
                    ))
                } else {
                    Ok((obs, reward, terminated, truncated, info, None))
                }
            },
        ),
    }
}

impl<E: Env> Drop for VectorEnv<E> {
    fn drop(&mut self) {
        self.jobs = None; // closes the job channel, so the workers' loops end
        for h in self.handles.drain(..) {
            let _ = h.join();
        }
    }
}
