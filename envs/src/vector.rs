//! `VectorEnv`: several environments stepped in parallel, one worker thread each, with an
//! explicit autoreset mode (Gymnasium 1.x `AutoresetMode`).
//!
//! Seeding follows Gymnasium: `reset(Some(s))` seeds sub-environment `i` with `s + i`, so a
//! vector run is reproducible and its sub-environments differ.

use std::sync::mpsc::{Receiver, Sender, channel};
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

struct Worker<E: Env> {
    commands: Sender<Command<E::Act>>,
    replies: Receiver<Reply<E::Obs>>,
    handle: Option<JoinHandle<()>>,
}

/// Environments on worker threads.
pub struct VectorEnv<E: Env> {
    workers: Vec<Worker<E>>,
    mode: AutoReset,
    done: Vec<bool>,
}

impl<E> VectorEnv<E>
where
    E: Env + 'static,
    E::Obs: Send + 'static,
    E::Act: Send + 'static,
{
    /// Builds `n` environments with `factory(i)` (each on its own thread).
    pub fn new<F>(n: usize, mode: AutoReset, factory: F) -> Result<Self>
    where
        F: Fn(usize) -> Result<E>,
    {
        let mut workers = Vec::with_capacity(n);
        for i in 0..n {
            let env = factory(i)?;
            let (commands, command_rx) = channel::<Command<E::Act>>();
            let (reply_tx, replies) = channel::<Reply<E::Obs>>();
            let handle = std::thread::Builder::new()
                .name(format!("drape-env-{i}"))
                .spawn(move || serve(env, mode, command_rx, reply_tx))
                .map_err(|e| EnvError::Config(format!("could not start worker thread {i}: {e}")))?;
            workers.push(Worker {
                commands,
                replies,
                handle: Some(handle),
            });
        }
        Ok(Self {
            workers,
            mode,
            done: vec![false; n],
        })
    }

    /// Number of sub-environments.
    pub fn len(&self) -> usize {
        self.workers.len()
    }

    /// Whether there are no sub-environments.
    pub fn is_empty(&self) -> bool {
        self.workers.is_empty()
    }

    /// The autoreset mode.
    pub fn mode(&self) -> AutoReset {
        self.mode
    }

    /// Resets every sub-environment; `Some(s)` seeds sub-environment `i` with `s + i`.
    pub fn reset(&mut self, seed: Option<u64>) -> Result<(Vec<E::Obs>, Vec<Info>)> {
        for (i, w) in self.workers.iter().enumerate() {
            w.commands
                .send(Command::Reset(seed.map(|s| s + i as u64)))
                .map_err(|_| EnvError::WorkerLost(i))?;
        }
        let mut obs = Vec::with_capacity(self.len());
        let mut infos = Vec::with_capacity(self.len());
        let replies: Vec<_> = (0..self.len()).map(|i| self.receive(i)).collect();
        for (i, reply) in replies.into_iter().enumerate() {
            let (o, _, _, _, info, _) = reply?;
            obs.push(o);
            infos.push(info);
            self.done[i] = false;
        }
        Ok((obs, infos))
    }

    /// Resets sub-environment `i` alone (needed with [`AutoReset::Disabled`]).
    pub fn reset_one(&mut self, i: usize, seed: Option<u64>) -> Result<(E::Obs, Info)> {
        self.workers
            .get(i)
            .ok_or(EnvError::WorkerLost(i))?
            .commands
            .send(Command::Reset(seed))
            .map_err(|_| EnvError::WorkerLost(i))?;
        let (o, _, _, _, info, _) = self.receive(i)?;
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
        for (i, (w, a)) in self.workers.iter().zip(actions).enumerate() {
            let command = if self.done[i] && self.mode == AutoReset::NextStep {
                Command::Reset(None)
            } else {
                Command::Step(a.clone())
            };
            w.commands
                .send(command)
                .map_err(|_| EnvError::WorkerLost(i))?;
        }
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
        // read every reply before reporting an error, so no stale reply stays in a channel
        let replies: Vec<_> = (0..n).map(|i| self.receive(i)).collect();
        for (i, reply) in replies.into_iter().enumerate() {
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

    fn receive(&self, i: usize) -> Reply<E::Obs> {
        self.workers[i]
            .replies
            .recv()
            .map_err(|_| EnvError::WorkerLost(i))?
    }
}

fn serve<E: Env>(
    mut env: E,
    mode: AutoReset,
    commands: Receiver<Command<E::Act>>,
    replies: Sender<Reply<E::Obs>>,
) {
    while let Ok(command) = commands.recv() {
        let reply = match command {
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
        };
        if replies.send(reply).is_err() {
            break;
        }
    }
}

impl<E: Env> Drop for VectorEnv<E> {
    fn drop(&mut self) {
        let handles: Vec<_> = self
            .workers
            .iter_mut()
            .filter_map(|w| w.handle.take())
            .collect();
        self.workers.clear(); // closes the command channels, so the workers' loops end
        for h in handles {
            let _ = h.join();
        }
    }
}
